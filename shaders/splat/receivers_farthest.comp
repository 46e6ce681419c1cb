#version 450 core
// splat (receivers), third, once a pyramid level drawn on: a texel's surface is the farthest
// (the largest CoC) of the four finer texels it covers, so a merged sprite is never kept from a
// texel that one of its pixels sees it from.
layout(local_size_x = 8, local_size_y = 8) in;
layout(r32ui, binding = 0) uniform readonly uimage2D u_finer;
layout(r32ui, binding = 1) uniform writeonly uimage2D u_surface;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(u_surface)))) return;
  ivec2 last = imageSize(u_finer) - 1;
  uint farthest = 0u;
  for (int i = 0; i < 4; ++i)
    farthest = max(farthest, imageLoad(u_finer, min(2 * p + ivec2(i & 1, i >> 1), last)).r);
  imageStore(u_surface, p, uvec4(farthest));
}
