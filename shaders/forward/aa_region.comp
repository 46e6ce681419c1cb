#version 450 core
// forward (aa_coc_px): the box of the pixels whose CoC is under u_aaCocPx, from the planar
// depth: the only ones the anti-aliased render is drawn over. Gathered a work group at a time:
// four atomics a pixel on one address cost llvmpipe ~20 ms at 512², four a group nothing.
#include "include/lens.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_linearDepth;
layout(std430, binding = 0) buffer Box { ivec4 box; };  // least x, y, greatest x, y
uniform float u_aaCocPx;

shared ivec4 groupBox;

void main() {
  ivec2 size = textureSize(u_linearDepth, 0);
  if (gl_LocalInvocationIndex == 0u) groupBox = ivec4(size, -1, -1);  // empty
  barrier();
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (all(lessThan(p, size)) &&
      abs(signedCoc(texelFetch(u_linearDepth, p, 0).r)) < u_aaCocPx) {
    atomicMin(groupBox.x, p.x);
    atomicMin(groupBox.y, p.y);
    atomicMax(groupBox.z, p.x);
    atomicMax(groupBox.w, p.y);
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u && groupBox.z >= 0) {
    atomicMin(box.x, groupBox.x);
    atomicMin(box.y, groupBox.y);
    atomicMax(box.z, groupBox.z);
    atomicMax(box.w, groupBox.w);
  }
}
