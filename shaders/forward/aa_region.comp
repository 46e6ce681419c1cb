#version 450 core
// forward (aa_coc_px): the box of the pixels whose CoC is under u_aaCocPx, from the planar
// depth: the only ones the anti-aliased render is drawn over.
#include "include/lens.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_linearDepth;
layout(std430, binding = 0) buffer Box { ivec4 box; };  // least x, y, greatest x, y
uniform float u_aaCocPx;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, textureSize(u_linearDepth, 0)))) return;
  if (abs(signedCoc(texelFetch(u_linearDepth, p, 0).r)) >= u_aaCocPx) return;
  atomicMin(box.x, p.x);
  atomicMin(box.y, p.y);
  atomicMax(box.z, p.x);
  atomicMax(box.w, p.y);
}
