#version 450 core
// splat (pyramid): each splat too wide for level 0 adds itself into its block's cell at the
// level its CoC picks: weight, colour × weight, and position and |CoC| × weight, the moments
// one merged sprite keeps. Float atomics (GL_NV_shader_atomic_float: Mesa and NVIDIA), as
// points blended into a float target cost llvmpipe ~0.6 µs each.
#extension GL_NV_shader_atomic_float : require
#include "include/splat_list.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"

layout(local_size_x = 64) in;

layout(std430, binding = 2) buffer Cells { float cells[]; };  // at cellOffset
uniform uint u_splatCount;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_splatCount) return;
  uvec4 s = splats[i];
  float coc = splatCoc(s);
  int level = pyramidLevel(abs(coc));
  if (level == 0 || flatLeftOut(s)) return;  // drawn exactly at level 0, or left out
  ivec2 pixel = splatPixel(s);
  bool behind = splatBehind(s);
  int kind = coc >= 0.0 ? kKindBehind : (behind ? kKindHiddenFront : kKindNear);
  ivec2 texel = regionOrigin(level, kind) + (pixel >> level);
  vec4 colorWeight = splatColorWeight(s);
  float w = colorWeight.a;
  if (w <= 0.0) return;
  vec2 center = vec2(pixel) + 0.5;
  uint at = cellOffset(texel);
  atomicAdd(cells[at + 0u], colorWeight.r * w);
  atomicAdd(cells[at + 1u], colorWeight.g * w);
  atomicAdd(cells[at + 2u], colorWeight.b * w);
  atomicAdd(cells[at + 3u], w);
  atomicAdd(cells[at + 4u], center.x * w);
  atomicAdd(cells[at + 5u], center.y * w);
  atomicAdd(cells[at + 6u], abs(coc) * w);
}
