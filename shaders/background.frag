#version 450 core
// The environment at infinity: an equirectangular map looked up by view direction.
in vec2 v_ndc;

uniform mat4 u_inverseViewProjection;  // of the rotation-only view
uniform float u_exposure;
layout(binding = 0) uniform sampler2D u_environment;

layout(location = 0) out vec4 o_color;

const float kPi = 3.14159265358979;

void main() {
  vec4 far = u_inverseViewProjection * vec4(v_ndc, 0.5, 1.0);
  vec3 d = normalize(far.xyz / far.w);
  vec2 uv = vec2(atan(d.x, -d.z) / (2.0 * kPi) + 0.5, asin(clamp(d.y, -1.0, 1.0)) / kPi + 0.5);
  o_color = vec4(textureLod(u_environment, uv, 0.0).rgb * u_exposure, 1.0);
}
