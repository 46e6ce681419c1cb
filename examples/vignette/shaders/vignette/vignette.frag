#version 450 core
// vignette: the natural fall-off of a thin lens, cos⁴ of the angle off the axis, mixed in by
// u_strength. tan θ = (distance from the image centre) / (focal length), both in pixels.
layout(binding = 0) uniform sampler2D u_color;
uniform float u_focalPx;
uniform float u_strength;
layout(location = 0) out vec4 o_color;

void main() {
  vec4 c = texelFetch(u_color, ivec2(gl_FragCoord.xy), 0);
  vec2 offset = gl_FragCoord.xy - vec2(textureSize(u_color, 0)) * 0.5;
  float tan2 = dot(offset, offset) / (u_focalPx * u_focalPx);
  float cos4 = 1.0 / ((1.0 + tan2) * (1.0 + tan2));
  o_color = vec4(c.rgb * mix(1.0, cos4, u_strength), c.a);
}
