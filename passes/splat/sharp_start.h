#pragma once
// splat: the layer the in-focus nodes resolved in place (ppll_sort's sharp) start. A copy of
// sharp; with their light spread by its own CoC under a pixel (sharp_spread, where a pixel is
// parted), shaders/splat/start_from_sharp.frag over the 8-px tiles within a pixel of some of
// that light (shaders/splat/spread_tiles.comp), where alone it gives more than the copy.
#include <functional>

#include "graph/pass.h"

namespace dof {

class SharpStart {
 public:
  // The tiles the spread is drawn over (the internal slot "spread_tiles").
  static SlotDecl slot();
  // Starts `layer` from "sharp"; with `spread`, the light spread, the parts and "coc" bound by
  // `bindSources` as the shader reads them.
  static void start(PassContext& ctx, const char* layer, bool spread,
                    const std::function<void()>& bindSources);
};

}  // namespace dof
