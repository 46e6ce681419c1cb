#version 450 core
// splat (receivers), first: a pixel's nearest surface before its nodes are read. In-focus nodes
// resolved in place that cover the pixel wholly hide what is behind them: CoC zero. Elsewhere
// none (the largest float), until the pixel's nearest node says otherwise
// (receivers_nearest.comp): a pixel with no node has nothing in front of the background, and one
// partly in focus sees past the edge in it (the in-focus layer lies over the rest by its
// coverage).
#include "splat/receivers.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_sharp;
layout(r32ui, binding = 0) uniform writeonly uimage2D u_surface;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(u_surface)))) return;
  uint surface = texelFetch(u_sharp, p, 0).a >= kWholeCoverage ? receiverBits(0.0, 1.0) : 0x7F7FFFFFu;
  imageStore(u_surface, p, uvec4(surface));
}
