#version 450 core
// splat (receivers), second: a pixel's nearest node, where it lies behind the focus plane and
// covers the pixel wholly, is the surface that may hide farther splats from it: its CoC. Nodes
// hidden behind it, a nearest node in front of the focus plane (the near field, a layer over the
// rest), a translucent one (weight its opacity) and one that shares its pixel with an in-focus
// part hide nothing.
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
  if (splatBehind(s) || coc < 0.0 || splatColorWeight(s).a < kWholeCoverage) return;
  imageAtomicMin(u_surface, splatPixel(s), floatBitsToUint(coc));
}
