// The scene's uniforms and shading, shared by every pass that renders the scene (forward,
// depth, PPLL build, accumulation): glTF's metallic-roughness BRDF as the specification's
// appendix gives it, lit by the punctual lights and by the environment (split sum: nine
// spherical harmonics for diffuse, a pre-filtered mip chain and the BRDF table for specular).
// Set by GpuScene (core/scene/gpu_scene.cpp).
#include "include/environment.glsl"

uniform mat4 u_view;
uniform mat4 u_projection;
uniform vec3 u_cameraPosition;
uniform float u_exposure;        // 2^exposure_ev
uniform float u_textureLodBias;  // negative under many jittered samples a pixel (accumulation)
uniform vec3 u_backgroundColor;

uniform vec4 u_baseColor;
uniform float u_metallic;
uniform float u_roughness;
uniform float u_normalScale;
uniform float u_occlusionStrength;
uniform vec3 u_emissive;
uniform float u_transmission;
uniform bool u_unlit;
uniform int u_alphaMode;  // 0 opaque, 1 mask, 2 blend
uniform float u_alphaCutoff;
uniform bool u_hasBaseTexture;
uniform bool u_hasNormalTexture;
uniform bool u_hasEmissiveTexture;
uniform bool u_hasMetallicRoughnessTexture;
uniform bool u_hasOcclusionTexture;
// KHR_texture_transform of each texture: base, normal, emissive, metallic-roughness, occlusion.
uniform mat3 u_uvTransforms[5];
layout(binding = 0) uniform sampler2D u_baseTexture;
layout(binding = 1) uniform sampler2D u_normalTexture;
layout(binding = 2) uniform sampler2D u_emissiveTexture;
layout(binding = 6) uniform sampler2D u_metallicRoughnessTexture;
layout(binding = 7) uniform sampler2D u_occlusionTexture;

// The environment's light, or (without one) a uniform sky of radiance u_ambient.
uniform bool u_hasEnvironmentLight;
uniform vec3 u_irradianceSh[9];
uniform float u_specularLevels;
layout(binding = 8) uniform sampler2D u_specularEnvironment;
layout(binding = 9) uniform sampler2D u_brdfTable;

struct SceneLight {
  int type;    // 0 directional, 1 point, 2 spot
  vec3 color;  // irradiance (directional) or intensity (point, spot), W/m² and W/sr
  vec3 position;
  vec3 direction;
  float range;       // 0: unlimited
  float spotScale;   // 1 / (cos inner − cos outer)
  float spotOffset;  // −cos outer · spotScale
};
const int kMaxLights = 8;
uniform SceneLight u_lights[kMaxLights];
uniform int u_lightCount;

const float kPi = 3.14159265358979;

vec2 uvOf(int texture, vec2 uv) {
  return (u_uvTransforms[texture] * vec3(uv, 1.0)).xy;
}

vec4 baseColorAt(vec2 uv) {
  vec4 c = u_baseColor;
  if (u_hasBaseTexture) {
    // An sRGB texture: decoded, then filtered.
    c *= texture(u_baseTexture, uvOf(0, uv), u_textureLodBias);
  }
  return c;
}

// An alpha-blended or transmissive material: the light behind it passes in part.
bool translucentMaterial() {
  return u_alphaMode == 2 || u_transmission > 0.0;
}

// False where alpha cuts the fragment out (alphaMode MASK); BLEND keeps every fragment, its
// alpha becomes coverage.
bool alphaKeeps(float alpha) {
  return u_alphaMode != 1 || alpha >= u_alphaCutoff;
}

vec3 shadingNormal(vec3 normal, vec4 tangent, vec2 uv, bool frontFacing) {
  vec3 n = normalize(normal);
  if (!frontFacing) n = -n;
  if (u_hasNormalTexture && dot(tangent.xyz, tangent.xyz) > 0.0) {
    vec3 t = normalize(tangent.xyz - n * dot(n, tangent.xyz));
    vec3 b = cross(n, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
    vec3 m = texture(u_normalTexture, uvOf(1, uv), u_textureLodBias).xyz * 2.0 - 1.0;
    m.xy *= u_normalScale;
    n = normalize(mat3(t, b, n) * m);
  }
  return n;
}

// What a surface sends toward the camera over its coverage, and how much of the light behind it
// passes (per channel): 0 for an opaque surface; 1 − alpha for BLEND; for thin-walled
// transmission, its factor tinted by the base colour where the surface does not reflect.
struct Shaded {
  vec3 radiance;
  vec3 transmittance;
};

float ggxDistribution(float nh, float a2) {
  float d = nh * nh * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}
float smithVisibility(float nl, float nv, float a2) {
  float gv = nl * sqrt(nv * nv * (1.0 - a2) + a2), gl = nv * sqrt(nl * nl * (1.0 - a2) + a2);
  return gv + gl > 0.0 ? 0.5 / (gv + gl) : 0.0;
}

// The radiance a white Lambertian surface facing `n` reflects under the environment.
vec3 environmentDiffuse(vec3 n, float ambient) {
  if (!u_hasEnvironmentLight) return vec3(ambient);
  float b[9] =
      float[9](0.282095, 0.488603 * n.y, 0.488603 * n.z, 0.488603 * n.x, 1.092548 * n.x * n.y,
               1.092548 * n.y * n.z, 0.315392 * (3.0 * n.z * n.z - 1.0), 1.092548 * n.x * n.z,
               0.546274 * (n.x * n.x - n.y * n.y));
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i) e += u_irradianceSh[i] * b[i];
  return max(e, vec3(0.0));
}

// The environment seen in direction `r` through the GGX lobe of `roughness`.
vec3 environmentSpecular(vec3 r, float roughness, float ambient) {
  if (!u_hasEnvironmentLight) return vec3(ambient);
  return textureLod(u_specularEnvironment, equirectUv(r), roughness * (u_specularLevels - 1.0)).rgb;
}

// The light arriving at `worldPosition` from light i (irradiance on a surface facing it) and the
// direction to it.
vec3 lightArriving(int i, vec3 worldPosition, out vec3 l) {
  l = -u_lights[i].direction;
  vec3 e = u_lights[i].color;
  if (u_lights[i].type == 0) return e;
  vec3 d = u_lights[i].position - worldPosition;
  float d2 = max(dot(d, d), 1e-8);
  l = d * inversesqrt(d2);
  e /= d2;
  if (u_lights[i].range > 0.0) {
    // The falloff KHR_lights_punctual recommends: smooth to zero at the range.
    float r = sqrt(d2) / u_lights[i].range;
    e *= clamp(1.0 - r * r * r * r, 0.0, 1.0);
  }
  if (u_lights[i].type == 2) {
    float t = clamp(dot(u_lights[i].direction, -l) * u_lights[i].spotScale + u_lights[i].spotOffset,
                    0.0, 1.0);
    e *= t * t;
  }
  return e;
}

// Linear radiance, exposure applied. `ambient`: the uniform sky where there is no environment.
Shaded shadeMaterial(vec3 worldPosition, vec3 n, vec4 base, vec2 uv, float ambient) {
  vec3 emissive = u_emissive;
  if (u_hasEmissiveTexture)
    emissive *= texture(u_emissiveTexture, uvOf(2, uv), u_textureLodBias).rgb;
  float coverage = u_alphaMode == 2 ? clamp(base.a, 0.0, 1.0) : 1.0;
  if (u_unlit) return Shaded(base.rgb * coverage * u_exposure, vec3(1.0 - coverage));
  float metallic = u_metallic, roughness = u_roughness;
  if (u_hasMetallicRoughnessTexture) {
    vec4 mr = texture(u_metallicRoughnessTexture, uvOf(3, uv), u_textureLodBias);
    roughness *= mr.g;
    metallic *= mr.b;
  }
  metallic = clamp(metallic, 0.0, 1.0);
  // Under 0.03 a punctual light's highlight is narrower than a pixel and only aliases.
  roughness = clamp(roughness, 0.03, 1.0);
  float a2 = roughness * roughness * roughness * roughness;
  vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
  vec3 diffuseColor = base.rgb * (1.0 - metallic) * (1.0 - u_transmission);
  vec3 v = normalize(u_cameraPosition - worldPosition);
  float nv = max(dot(n, v), 1e-4);

  vec3 radiance = emissive;
  for (int i = 0; i < u_lightCount; ++i) {
    vec3 l;
    vec3 e = lightArriving(i, worldPosition, l);
    float nl = dot(n, l);
    if (nl <= 0.0) continue;
    vec3 h = normalize(l + v);
    // Clamped both ways: a dot of unit vectors can round past one, and pow of a negative base
    // is undefined (NaN on llvmpipe: one pixel in a thousand of a jittered render).
    float vh = clamp(dot(v, h), 0.0, 1.0);
    vec3 f = f0 + (1.0 - f0) * pow(1.0 - vh, 5.0);
    vec3 specular = f * ggxDistribution(max(dot(n, h), 0.0), a2) * smithVisibility(nl, nv, a2);
    radiance += ((1.0 - f) * diffuseColor / kPi + specular) * e * nl;
  }

  vec2 brdf = texture(u_brdfTable, vec2(nv, roughness)).rg;
  vec3 specularShare = f0 * brdf.x + brdf.y;
  vec3 irradiance = environmentDiffuse(n, ambient);
  vec3 reflected = environmentSpecular(reflect(-v, n), roughness, ambient);
  float occlusion = 1.0;
  if (u_hasOcclusionTexture)
    occlusion = 1.0 + u_occlusionStrength *
                          (texture(u_occlusionTexture, uvOf(4, uv), u_textureLodBias).r - 1.0);
  radiance +=
      (irradiance * diffuseColor * (1.0 - specularShare) + reflected * specularShare) * occlusion;

  vec3 passes = u_transmission * base.rgb * (1.0 - specularShare);
  return Shaded(radiance * coverage * u_exposure, (1.0 - coverage) + coverage * passes);
}
