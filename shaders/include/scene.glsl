// The scene's uniforms and shading, shared by every pass that renders the scene
// (forward, depth, PPLL build, accumulation). Set by GpuScene (core/scene/gpu_scene.cpp).

uniform mat4 u_view;
uniform mat4 u_projection;
uniform vec3 u_cameraPosition;
uniform float u_exposure;  // 2^exposure_ev
uniform float u_textureLodBias;  // negative under many jittered samples a pixel (accumulation)
uniform vec3 u_backgroundColor;

uniform vec4 u_baseColor;
uniform vec3 u_emissive;
uniform bool u_unlit;
uniform int u_alphaMode;  // 0 opaque, 1 mask, 2 blend (drawn as mask: DOF here assumes opaque)
uniform float u_alphaCutoff;
uniform bool u_hasBaseTexture;
uniform bool u_hasNormalTexture;
uniform bool u_hasEmissiveTexture;
layout(binding = 0) uniform sampler2D u_baseTexture;
layout(binding = 1) uniform sampler2D u_normalTexture;
layout(binding = 2) uniform sampler2D u_emissiveTexture;

struct SceneLight {
  int type;  // 0 directional, 1 point
  vec3 color;
  vec3 position;
  vec3 direction;
};
const int kMaxLights = 8;
uniform SceneLight u_lights[kMaxLights];
uniform int u_lightCount;

vec4 baseColorAt(vec2 uv) {
  vec4 c = u_baseColor;
  if (u_hasBaseTexture) {
    c *= texture(u_baseTexture, uv, u_textureLodBias);  // an sRGB texture: decoded, then filtered
  }
  return c;
}

// False where alpha cuts the fragment out (alphaMode MASK, and BLEND at 0.5).
bool alphaKeeps(float alpha) {
  if (u_alphaMode == 1) return alpha >= u_alphaCutoff;
  if (u_alphaMode == 2) return alpha >= 0.5;
  return true;
}

vec3 shadingNormal(vec3 normal, vec4 tangent, vec2 uv, bool frontFacing) {
  vec3 n = normalize(normal);
  if (!frontFacing) n = -n;
  if (u_hasNormalTexture && dot(tangent.xyz, tangent.xyz) > 0.0) {
    vec3 t = normalize(tangent.xyz - n * dot(n, tangent.xyz));
    vec3 b = cross(n, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
    vec3 m = texture(u_normalTexture, uv, u_textureLodBias).xyz * 2.0 - 1.0;
    n = normalize(mat3(t, b, n) * m);
  }
  return n;
}

// Blinn-Phong with the scene's lights plus an ambient term, base colour and emissive;
// unlit materials give their base colour. Linear radiance, exposure applied.
vec3 shadeSurface(vec3 worldPosition, vec3 n, vec4 base, vec2 uv, float ambient) {
  vec3 emissive = u_emissive;
  if (u_hasEmissiveTexture) emissive *= texture(u_emissiveTexture, uv, u_textureLodBias).rgb;
  if (u_unlit) return base.rgb * u_exposure;
  vec3 v = normalize(u_cameraPosition - worldPosition);
  vec3 radiance = ambient * base.rgb + emissive;
  for (int i = 0; i < u_lightCount; ++i) {
    vec3 l = -u_lights[i].direction;
    vec3 e = u_lights[i].color;
    if (u_lights[i].type == 1) {
      vec3 d = u_lights[i].position - worldPosition;
      float d2 = max(dot(d, d), 1e-4);
      l = d * inversesqrt(d2);
      e /= d2;
    }
    float nl = max(dot(n, l), 0.0);
    if (nl <= 0.0) continue;
    vec3 h = normalize(l + v);
    float specular = 0.04 * pow(max(dot(n, h), 0.0), 48.0);
    radiance += (base.rgb * nl + specular * nl) * e;
  }
  return radiance * u_exposure;
}
