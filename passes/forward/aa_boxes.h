#pragma once
// Where the forward pass anti-aliases: the box of the pixels whose CoC is under aa_coc_px,
// widened by two pixels (an edge pixel's in-focus part is its neighbour's surface; a pixel's
// supersamples reach half a pixel out), or the whole frame where that box covers more than half
// of it (the one-sample render everywhere would cost more than it saves); empty where no pixel
// is that sharp. And, found in the same pass over the depth (shaders/forward/aa_region.comp),
// the box of those under ms_coc_px, widened alike (the first box itself where that box is the
// whole frame or empty: nothing to split then).
#include "forward/pixel_box.h"
#include "graph/pass.h"
#include "shared/visible_coc.h"

namespace dof {

// aa_region.comp's two boxes: lo and hi of each, four ints (the internal slot "aa_box").
inline constexpr size_t kAaBoxBytes = 8 * sizeof(int);

struct AaBoxes {
  PixelBox aa, ms;
};

// `seen`, what the view can see, answers it without reading the depth where all or none of it
// is sharp.
AaBoxes findAaBoxes(PassContext& ctx, const VisibleCoc& seen, float aaCocPx, float msCocPx);

}  // namespace dof
