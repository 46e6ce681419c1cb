#version 450 core
// The reach of the blur per tile (passes/shared/coc_tiles.h): the largest CoC radius, of the
// fields u_fields picks (far, near), of any tile whose blur reaches this one (its radius at
// least the gap between the two tiles), so a blurred source spreads past its silhouette.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_tiles;
layout(binding = 0, r32f) uniform writeonly image2D u_reach;
uniform int u_tilePx;
uniform int u_range;    // tiles searched each way: enough for the frame's largest radius
uniform vec2 u_fields;  // 1 where a field counts: far, near

void main() {
  ivec2 count = textureSize(u_tiles, 0);
  ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(t, count))) return;
  float reach = 0.0;
  for (int dy = -u_range; dy <= u_range; ++dy)
    for (int dx = -u_range; dx <= u_range; ++dx) {
      ivec2 n = t + ivec2(dx, dy);
      if (any(lessThan(n, ivec2(0))) || any(greaterThanEqual(n, count))) continue;
      vec2 radii = texelFetch(u_tiles, n, 0).rg * u_fields;
      float radius = max(radii.x, radii.y);
      float gap = length(vec2(max(abs(ivec2(dx, dy)) - 1, 0))) * float(u_tilePx);
      if (radius >= gap) reach = max(reach, radius);
    }
  imageStore(u_reach, t, vec4(reach));
}
