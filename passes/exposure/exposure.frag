#version 450 core
// exposure (sample plugin): colour × 2^stops.
layout(binding = 0) uniform sampler2D u_color;
uniform float u_scale;
layout(location = 0) out vec4 o_color;

void main() {
  vec4 c = texelFetch(u_color, ivec2(gl_FragCoord.xy), 0);
  o_color = vec4(c.rgb * u_scale, c.a);
}
