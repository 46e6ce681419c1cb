#version 450 core
// forward (aa_coc_px): the boxes of the pixels whose CoC is under u_cocPx.x (the anti-aliased
// render's) and under u_cocPx.y (its multisamples', ms_coc_px; 0: none), from the planar depth,
// in one pass over it. Gathered a work group at a time: four atomics a pixel on one address
// cost llvmpipe ~20 ms at 512², four a group nothing.
#include "include/lens.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_linearDepth;
layout(std430, binding = 0) buffer Boxes { ivec4 boxes[2]; };  // least x, y, greatest x, y
uniform vec2 u_cocPx;

shared ivec4 groupBox[2];

void main() {
  ivec2 size = textureSize(u_linearDepth, 0);
  if (gl_LocalInvocationIndex < 2u) groupBox[gl_LocalInvocationIndex] = ivec4(size, -1, -1);
  barrier();
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  float coc = all(lessThan(p, size)) ? abs(signedCoc(texelFetch(u_linearDepth, p, 0).r)) : 1e30;
  for (int b = 0; b < 2; ++b) {
    if (coc >= u_cocPx[b]) continue;
    atomicMin(groupBox[b].x, p.x);
    atomicMin(groupBox[b].y, p.y);
    atomicMax(groupBox[b].z, p.x);
    atomicMax(groupBox[b].w, p.y);
  }
  barrier();
  if (gl_LocalInvocationIndex < 2u && groupBox[gl_LocalInvocationIndex].z >= 0) {
    ivec4 g = groupBox[gl_LocalInvocationIndex];
    atomicMin(boxes[gl_LocalInvocationIndex].x, g.x);
    atomicMin(boxes[gl_LocalInvocationIndex].y, g.y);
    atomicMax(boxes[gl_LocalInvocationIndex].z, g.z);
    atomicMax(boxes[gl_LocalInvocationIndex].w, g.w);
  }
}
