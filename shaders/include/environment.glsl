// The environment at infinity: an equirectangular map looked up by view direction. Shared by
// the background of pinhole renders and the sky nodes of ppll_build.
uniform mat4 u_inverseViewProjection;  // of the rotation-only view (directionUnprojection)

vec3 environmentAt(sampler2D environment, vec2 ndc) {
  const float kPi = 3.14159265358979;
  vec4 far = u_inverseViewProjection * vec4(ndc, 0.5, 1.0);
  vec3 d = normalize(far.xyz / far.w);
  vec2 uv = vec2(atan(d.x, -d.z) / (2.0 * kPi) + 0.5, asin(clamp(d.y, -1.0, 1.0)) / kPi + 0.5);
  return textureLod(environment, uv, 0.0).rgb;
}
