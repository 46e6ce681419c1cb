#version 450 core
// gather, step 4: each field texel gathers the far and the near field on taps over the
// aperture's shape, on the mip level whose texels are as wide as the rings are apart (a cost
// that does not grow with the blur).
//
// Far: within the texel's own CoC, a tap counts as far as its own CoC reaches back here
// (scatter as gather), normalized: a sharper neighbour never smears into a blurred one.
//
// Hidden: what lies behind a near texel is unknown; it is guessed as the mean of the far and
// focus taps within the near field's reach, so a blurred foreground turning see-through shows
// the background, blurred by that reach (the gather's one-layer guess; PPLL keeps the layer).
//
// Near: within the tile's near reach (dilated), each tap adds its coverage spread over its
// own CoC's area (1 / (π r²) a pixel), so the near field's alpha is its coverage after the
// blur and spreads past its silhouette. Taps stand for equal areas πR²/taps.
layout(binding = 0) uniform sampler2D u_far;
layout(binding = 1) uniform sampler2D u_near;
layout(binding = 2) uniform sampler2D u_focus;
layout(binding = 3) uniform sampler2D u_radius;     // Σ share·radius: far, near
layout(binding = 4) uniform sampler2D u_nearReach;  // per tile, output pixels
layout(std430, binding = 0) readonly buffer Taps {
  vec4 taps[];  // offset on the unit shape (x, y), its gauge, the gauge of −offset
};
uniform int u_tapCount;
uniform float u_ringSpacing;  // share of the radius between rings
uniform int u_block;          // output pixels per field texel
uniform int u_tilePx;

layout(location = 0) out vec4 o_far;     // colour; the far share of the taps that counted
layout(location = 1) out vec4 o_near;    // premultiplied colour, coverage
layout(location = 2) out vec4 o_hidden;  // colour; 1 where some far or focus texel was found

float lodFor(float radiusPx) {
  return max(0.0, log2(radiusPx * u_ringSpacing / float(u_block)));
}

vec2 tapAt(vec2 uv, vec2 offset, float radiusPx) {
  return uv + offset * (radiusPx / float(u_block)) / vec2(textureSize(u_far, 0));
}

vec4 gatherFar(vec2 uv, float radius) {
  float lod = lodFor(radius);
  vec4 sum = vec4(0.0);
  float counted = 0.0;
  for (int k = 0; k < u_tapCount; ++k) {
    vec2 q = tapAt(uv, -taps[k].xy, radius);  // a far source lies opposite its bokeh's reach
    vec4 far = textureLod(u_far, q, lod);
    float r = far.a > 1e-4 ? textureLod(u_radius, q, lod).r / far.a : 0.0;
    float reach = clamp(r - taps[k].z * radius + 0.5, 0.0, 1.0);
    sum += far * reach;
    counted += reach;
  }
  return vec4(sum.a > 1e-6 ? sum.rgb / sum.a : vec3(0.0), counted > 0.0 ? sum.a / counted : 0.0);
}

vec4 gatherHidden(vec2 uv, float radius) {
  float lod = lodFor(radius) + 0.8;  // a third of the taps, each on texels √3 wider
  vec4 sum = vec4(0.0);
  for (int k = 0; k < u_tapCount; k += 3) {
    vec2 q = tapAt(uv, taps[k].xy, radius);
    sum += textureLod(u_far, q, lod) + textureLod(u_focus, q, lod);
  }
  return sum.a > 1e-4 ? vec4(sum.rgb / sum.a, 1.0) : vec4(0.0);
}

vec4 gatherNear(vec2 uv, float radius) {
  float lod = lodFor(radius);
  vec4 sum = vec4(0.0);
  for (int k = 0; k < u_tapCount; ++k) {
    vec2 q = tapAt(uv, taps[k].xy, radius);  // in front the bokeh is point-reflected
    vec4 near = textureLod(u_near, q, lod);
    if (near.a < 1e-4) continue;
    float r = max(textureLod(u_radius, q, lod).g / near.a, 0.5);
    float reach = clamp(r - taps[k].z * radius + 0.5, 0.0, 1.0);
    sum += near * (reach / (r * r));
  }
  sum *= radius * radius / float(u_tapCount);
  return sum.a > 1.0 ? sum / sum.a : sum;  // overlapping foregrounds: their mean, opaque
}

void main() {
  ivec2 f = ivec2(gl_FragCoord.xy);
  vec2 uv = gl_FragCoord.xy / vec2(textureSize(u_far, 0));
  float texel = float(u_block);
  vec4 far = texelFetch(u_far, f, 0);
  vec4 near = texelFetch(u_near, f, 0);
  // Bilinear between tiles: no seam where the reach steps (a little short of it at the step).
  float nearReach = texture(u_nearReach, gl_FragCoord.xy * float(u_block) / float(u_tilePx) /
                                             vec2(textureSize(u_nearReach, 0))).r;

  float farRadius = far.a > 1e-4 ? texelFetch(u_radius, f, 0).r / far.a : 0.0;
  o_far = farRadius < 0.5 * texel ? vec4(far.a > 1e-4 ? far.rgb / far.a : vec3(0.0), far.a)
                                  : gatherFar(uv, farRadius);
  o_near = nearReach < 0.5 * texel ? near : gatherNear(uv, nearReach);
  o_hidden = near.a > 1e-4 ? gatherHidden(uv, max(nearReach, 0.5 * texel)) : vec4(0.0);
}
