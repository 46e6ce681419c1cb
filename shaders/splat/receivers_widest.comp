#version 450 core
// splat (receivers), third, once a pyramid level drawn on: a texel reaches as far as the widest
// of the four finer ones it covers, so a coarse sprite is never kept from a pixel that sees it.
layout(local_size_x = 8, local_size_y = 8) in;
layout(r32ui, binding = 0) uniform readonly uimage2D u_finer;
layout(r32ui, binding = 1) uniform writeonly uimage2D u_reach;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(u_reach)))) return;
  ivec2 last = imageSize(u_finer) - 1;
  uint widest = 0u;
  for (int i = 0; i < 4; ++i)
    widest = max(widest, imageLoad(u_finer, min(2 * p + ivec2(i & 1, i >> 1), last)).r);
  imageStore(u_reach, p, uvec4(widest));
}
