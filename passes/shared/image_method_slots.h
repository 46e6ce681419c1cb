#pragma once
// The slots of a pass that makes the depth-of-field image from the sharp image and its CoC in
// one step (sayg, layered).
#include <vector>

#include "graph/resources.h"

namespace dof {

inline std::vector<SlotDecl> imageMethodSlots() {
  return {SlotDecl::textureIn("color", Format::Any, "the sharp image (a pinhole render)"),
          SlotDecl::textureIn("coc", Format::R32F, "signed CoC, from coc"),
          SlotDecl::textureOut("color_out", Format::RGBA32F, "the depth-of-field image, linear")};
}

}  // namespace dof
