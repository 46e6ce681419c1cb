#version 450 core
// splat (sharp_spread): the 8-px tiles start_from_sharp.frag is drawn over, those within a pixel
// of some in-focus light (a pixel gathers from its eight neighbours). Elsewhere the shader gives
// the nothing the copy of sharp gives: builtin:cubes at f/1 holds in-focus light in 6 % of its
// pixels, 12 % of its tiles: the spread over every pixel took about 30 ms at 512², 7 now.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_sharp;
layout(binding = 0, r32ui) uniform writeonly uimage2D u_tiles;
const int kTilePx = 8;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy), size = textureSize(u_sharp, 0);
  if (any(greaterThanEqual(p, size)) || texelFetch(u_sharp, p, 0) == vec4(0.0)) return;
  ivec2 lo = max(p - 1, ivec2(0)) / kTilePx, hi = min(p + 1, size - 1) / kTilePx;
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x) imageStore(u_tiles, ivec2(x, y), uvec4(1u));
}
