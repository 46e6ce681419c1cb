#version 450 core
// splat (receivers), third, once a pyramid level drawn on: a texel's surface is the farthest
// (the largest CoC) of the four finer texels it covers, so a merged sprite is never kept from a
// texel that one of its pixels sees it from.
layout(local_size_x = 8, local_size_y = 8) in;
// The finer level and this one are regions (origin, size) of their textures: the coarse levels
// share one atlas, so the two may be the same texture.
layout(r32ui, binding = 0) uniform readonly uimage2D u_finer;
layout(r32ui, binding = 1) uniform writeonly uimage2D u_surface;
uniform ivec4 u_finerBox;
uniform ivec4 u_surfaceBox;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, u_surfaceBox.zw))) return;
  ivec2 last = u_finerBox.zw - 1;
  uint farthest = 0u;
  for (int i = 0; i < 4; ++i)
    farthest = max(farthest,
                   imageLoad(u_finer, u_finerBox.xy + min(2 * p + ivec2(i & 1, i >> 1), last)).r);
  imageStore(u_surface, u_surfaceBox.xy + p, uvec4(farthest));
}
