// The environment at infinity: an equirectangular map looked up by view direction. Shared by
// the background of pinhole renders, the sky nodes of ppll_build, the image-based light of the
// scene's shading and its pre-filtering (core/scene/environment_light.cpp mirrors the mapping).
uniform mat4 u_inverseViewProjection;  // of the rotation-only view (directionUnprojection)

vec2 equirectUv(vec3 d) {
  const float kPi = 3.14159265358979;
  return vec2(atan(d.x, -d.z) / (2.0 * kPi) + 0.5, asin(clamp(d.y, -1.0, 1.0)) / kPi + 0.5);
}

vec3 equirectDirection(vec2 uv) {
  const float kPi = 3.14159265358979;
  float phi = (uv.x - 0.5) * 2.0 * kPi, theta = (uv.y - 0.5) * kPi;
  return vec3(sin(phi) * cos(theta), sin(theta), -cos(phi) * cos(theta));
}

vec3 environmentAt(sampler2D environment, vec2 ndc) {
  vec4 far = u_inverseViewProjection * vec4(ndc, 0.5, 1.0);
  return textureLod(environment, equirectUv(normalize(far.xyz / far.w)), 0.0).rgb;
}
