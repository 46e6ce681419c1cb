#pragma once
// forward's edge_supersample: the pixels of a tile's multisampled box that show an edge where
// the image is sharp, found among their samples (shaders/forward/edge_mask.comp) and drawn
// again finer, a fine tile at a time, into the multisampled targets the tile was drawn in.
#include <functional>
#include <vector>

#include "forward/pixel_box.h"
#include "graph/pass.h"

namespace dof {

struct EdgeRefineSettings {
  int supersample = 2;       // the tile's render's
  int edgeSupersample = 4;   // the edge pixels' (4, 6 or 8)
  float contrast = 0.02f;    // edge_contrast
  float sharpCocPx = 1.0f;   // edge_coc_px
  bool limitToSharp = true;  // a `linear_depth` to read the CoC from (aa_coc_px); every edge else
};

// The internal slots refineEdges draws with: the tile's edge mask and its fine tiles' boxes.
void addEdgeRefineSlots(std::vector<SlotDecl>& slots, int tilePx);

// Resolves the edge pixels of `box` (output pixels) from the multisampled targets, which hold
// the fine image from fine texel `origin`; the tile's edge mask starts at pixel `tileLo`.
using EdgeResolve = std::function<void(PixelBox box, glm::ivec2 origin, glm::ivec2 tileLo)>;

// The edge pixels of `msRegion` (of `tile`, drawn over `region`) whose supersamples' colours
// (or the neighbours' beside them) stand apart where the image is sharp: drawn again at
// edge_supersample, every other fragment discarded before it is shaded, each fine tile then
// handed to `resolve`. Returns how many pixels were drawn again.
double refineEdges(PassContext& ctx, const EdgeRefineSettings& settings, PixelBox tile,
                   PixelBox region, PixelBox msRegion, const EdgeResolve& resolve);

}  // namespace dof
