#version 450 core
// splat (flat background), second: a pixel with in-focus nodes resolved in place is not the
// background (its in-focus layer weighs against the splats behind it): reach one.
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_sharp;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, textureSize(u_sharp, 0)))) return;
  if (texelFetch(u_sharp, p, 0).a > 0.0) atomicMax(flatTiles[flatTileOf(p)], floatBitsToUint(1.0));
}
