#version 450 core
// resolve: the mean of the u_factor.x × u_factor.y input texels under this output pixel.
layout(binding = 0) uniform sampler2D u_color;
uniform ivec2 u_factor;
layout(location = 0) out vec4 o_color;

void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * u_factor;
  vec4 sum = vec4(0.0);
  for (int y = 0; y < u_factor.y; ++y)
    for (int x = 0; x < u_factor.x; ++x) sum += texelFetch(u_color, base + ivec2(x, y), 0);
  o_color = sum / float(u_factor.x * u_factor.y);
}
