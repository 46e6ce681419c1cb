#pragma once
// What Tab cycles through: every 2D texture of a compiled graph, and how one is shown. The
// graph's output looks as `dofgraph render` writes it; other colour textures are scaled to
// their largest value; single-channel ones go through a false-colour scale over their range.
#include <string>
#include <vector>

#include "graph/graph.h"
#include "image/image_io.h"

namespace dof::viewer {

struct ViewableTexture {
  int resource = 0;  // index into CompiledGraph::resources
  std::string name;  // producer pass . slot
  Format format = Format::Any;
  bool output = false;    // a graph output
  bool internal = false;  // a pass' scratch (an internal slot)
  bool image = true;      // sized as its pass' image (else a table: tiles, an atlas)
};

// The graph's outputs first, then the other textures of live passes in execution order, each
// pass' outputs before its internal textures.
std::vector<ViewableTexture> viewableTextures(const CompiledGraph& graph);

struct TextureDisplay {
  ImageF image;        // linear RGB to show (the window and P encode it as a PNG does)
  std::string legend;  // how to read it: the format, the scale, the range
  double low = 0.0;    // the range the false colour spans (single-channel textures)
  double high = 0.0;
};

// `values` as readTexture gives them, in `format`. Values that mean "nothing here" (the sky's
// depth, a cleared depth buffer, an empty list head) are grey and outside the range.
TextureDisplay displayTexture(const ImageF& values, Format format, bool output);

}  // namespace dof::viewer
