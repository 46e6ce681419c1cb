#pragma once
// The buffers a learning pipeline takes beside a defocused render (render --aov, the Python
// module's aov=): the all-in-focus image, the planar depth, the signed CoC, the disparity, of
// the same scene, camera and frame. A graph of its own makes the first three (a forward, a
// depth and a coc pass, with the render's camera and background); disparity is 1 / depth.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graph/renderer.h"

namespace dof {

// allfocus: the pinhole render at 16 samples a pixel, linear RGBA. depth: planar view depth in
// metres, +inf where the sky is. coc: signed CoC in pixels (negative in front of the focus).
// disparity: 1 / depth in 1/m, 0 for the sky. The scalar ones fill R, G and B, alpha one.
inline const std::vector<std::string>& aovNames() {
  static const std::vector<std::string> names = {"allfocus", "depth", "coc", "disparity"};
  return names;
}

// "depth,coc" as names; InputError naming `where` and an unknown one.
std::vector<std::string> parseAovList(const std::string& list, const std::string& where);

class AovRenderer {
 public:
  // The AOVs of what `main` renders: its scene (through `request`'s scene cache where it has
  // one), size, camera block and background (main's overrides already in them).
  AovRenderer(const Renderer& main, const RenderRequest& request, const GlContext& context);

  // Those of `names` for the camera with `cameraOverrides` (camera.FIELD=VALUE) on top, as
  // main's setCameraOverrides; each cropped to the frame.
  std::map<std::string, ImageF> render(const std::vector<std::string>& names,
                                       const std::vector<std::string>& cameraOverrides = {});

 private:
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace dof
