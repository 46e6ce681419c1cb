#pragma once
// splat's sharp_spread: the splats whose whole pixel's surface ends at a side of it, listed
// (shaders/splat/ends_list.comp) for the draw that adds the light crossing there as from the
// box (sprite.vert's ENDS_ONLY), so that draw takes those splats alone, not every splat.
#include <cstdint>

#include "graph/pass.h"

namespace dof {

class SurfaceEndsList {
 public:
  // The list: a count, then a splat's number each (the internal slot "ends_splats").
  static SlotDecl slot();
  // The SSBO binding the list is read from (splat/surface_ends.glsl's EndsList).
  static constexpr GLuint kBinding = 9;
  // Lists those of the `splatCount` splats of "splats" (with "part_index", "parts" and "coc"
  // bound as the sprites read them) and binds the list; returns how many. The list holds
  // nothing between frames (it may share its object with another such buffer): it is sized
  // from the frame before with a quarter more, and grown and made again where that is short.
  uint32_t list(PassContext& ctx, uint32_t splatCount);

 private:
  uint32_t capacity_ = 0;
};

}  // namespace dof
