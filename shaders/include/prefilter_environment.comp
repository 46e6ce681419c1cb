#version 450 core
// One level of the environment's specular chain: the sky seen through the GGX lobe of
// u_roughness (view along the normal, Karis 2013), importance-sampled with each sample read
// from the source's mip level of its own solid angle (filtered importance sampling), so a few
// samples give a smooth result. Level 0 (roughness 0) is the sky itself, resampled.
#include "include/environment.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D u_source;
layout(rgba16f, binding = 0) uniform writeonly image2D u_target;
uniform float u_roughness;
uniform int u_sampleCount;
uniform float u_sourceTexelSolidAngle;
uniform float u_sourceLevelOfTarget;  // log2(source width / target level 0 width)

const float kPi = 3.14159265358979;

vec2 hammersley(uint i, uint n) {
  return vec2(float(i) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

void main() {
  ivec2 size = imageSize(u_target);
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= size.x || p.y >= size.y) return;
  vec2 uv = (vec2(p) + 0.5) / vec2(size);
  if (u_roughness == 0.0) {
    imageStore(u_target, p, vec4(textureLod(u_source, uv, u_sourceLevelOfTarget).rgb, 1.0));
    return;
  }
  vec3 n = equirectDirection(uv);
  vec3 t = normalize(cross(abs(n.y) < 0.999 ? vec3(0, 1, 0) : vec3(1, 0, 0), n));
  vec3 b = cross(n, t);
  float a = u_roughness * u_roughness, a2 = a * a;
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int i = 0; i < u_sampleCount; ++i) {
    vec2 xi = hammersley(uint(i), uint(u_sampleCount));
    float phi = 2.0 * kPi * xi.x;
    float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
    float sinTheta = sqrt(1.0 - cosTheta * cosTheta);
    vec3 h = t * (sinTheta * cos(phi)) + b * (sinTheta * sin(phi)) + n * cosTheta;
    vec3 l = 2.0 * dot(n, h) * h - n;
    float nl = dot(n, l);
    if (nl <= 0.0) continue;
    // With v = n the sample's pdf over directions is D(h) / 4.
    float d = a2 / (kPi * pow(cosTheta * cosTheta * (a2 - 1.0) + 1.0, 2.0));
    float sampleSolidAngle = 4.0 / (float(u_sampleCount) * d + 1e-6);
    float lod = max(0.5 * log2(sampleSolidAngle / u_sourceTexelSolidAngle) + 1.0, 0.0);
    sum += textureLod(u_source, equirectUv(l), lod).rgb * nl;
    weight += nl;
  }
  imageStore(u_target, p, vec4(sum / max(weight, 1e-6), 1.0));
}
