#version 450 core
// splat (receivers), second: a pixel's nearest node, where it lies behind the focus plane and
// covers the pixel wholly, is the surface that may hide farther splats from it: its CoC. The
// part of a parted pixel its centre is on hides them by the share of the pixel it covers. Nodes
// hidden behind it, a nearest node in front of the focus plane (the near field, a layer over the
// rest) and a translucent one (weight its opacity) hide nothing.
#include "include/splat_list.glsl"
#include "include/splat_dispatch.glsl"
#include "splat/receivers.glsl"

layout(r32ui, binding = 0) uniform uimage2D u_surface;
uniform uint u_splatCount;

void main() {
  uint i = splatInvocation();
  if (i >= u_splatCount) return;
  uvec4 s = splats[i];
  float coc = splatCoc(s);
  float weight = splatColorWeight(s).a;
  // A parted pixel's own part covers its share of the pixel; any other node weighing less than
  // one is translucent, or hidden in part, and hides nothing.
  bool part = splatPart(s) != kWholePixel;
  if (splatBehind(s) || coc < 0.0 || (weight < kWholeCoverage && !part)) return;
  imageAtomicMin(u_surface, splatPixel(s), receiverBits(coc, part ? weight : 1.0));
}
