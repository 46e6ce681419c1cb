#version 450 core
// sayg, step 2: scatter as you gather (passes/sayg/sayg_pass.cpp). A tap at q is a source whose
// bokeh (radius r_q, density 1 / (π r_q²)) may cover this pixel: it counts by how far its own
// CoC reaches back here, along its bokeh's shape (behind the focus the aperture, in front
// point-reflected). Taps in front of the focus or nearer than the pixel (by more than a pixel
// of CoC) are the near field, the pixel's own foreground included: their colour, and their
// alpha as the coverage they bring (taps stand for equal areas πR²/taps). The rest count only
// within the pixel's own CoC, normalized; behind a pixel of the near field, where the rest is
// hidden, every tap not in front counts alike (a guess, as the gather's). The near field goes
// over the rest with its alpha.
layout(binding = 0) uniform sampler2D u_sources;    // colour, mipmapped
layout(binding = 1) uniform sampler2D u_sourceCoc;  // signed CoC, mipmapped
layout(binding = 2) uniform sampler2D u_reach;  // per tile, pixels: bilinear
layout(binding = 3) uniform sampler2D u_sharp;
layout(binding = 4) uniform sampler2D u_coc;
layout(std430, binding = 0) readonly buffer Taps {
  vec4 taps[];  // offset on the unit shape (x, y), its gauge, the gauge of −offset
};
uniform int u_tapCount;
uniform float u_ringSpacing;  // share of the radius between rings
uniform int u_tilePx;
layout(location = 0) out vec4 o_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(u_sharp, 0));
  vec3 sharp = texelFetch(u_sharp, p, 0).rgb;
  float coc = texelFetch(u_coc, p, 0).r;
  float reach =
      texture(u_reach, gl_FragCoord.xy / float(u_tilePx) / vec2(textureSize(u_reach, 0))).r;
  if (reach < 0.5) {
    o_color = vec4(sharp, 1.0);
    return;
  }
  float own = abs(coc) * 0.5;
  // One level finer than the rings are apart: less of a mixed-depth texel's halo, some aliasing.
  float lod = max(0.0, log2(reach * u_ringSpacing) - 1.0);
  vec4 front = vec4(0.0), behind = vec4(0.0), fill = vec4(0.0);
  for (int k = 0; k < u_tapCount; ++k) {
    // The centre tap is the pixel itself, sharp; the others read the coarse level.
    vec2 q = gl_FragCoord.xy / size + taps[k].xy * reach / size;
    vec3 color = k == 0 ? sharp : textureLod(u_sources, q, lod).rgb;
    float tapCoc = k == 0 ? coc : textureLod(u_sourceCoc, q, lod).r;
    float r = max(abs(tapCoc) * 0.5, 0.5);
    float distance = (tapCoc < 0.0 ? taps[k].z : taps[k].w) * reach;
    float weight = clamp(r - distance + 0.5, 0.0, 1.0) / (r * r);
    if (tapCoc < -1.0 || tapCoc < coc - 1.0)
      front += vec4(color, 1.0) * weight;
    else {
      behind += vec4(color, 1.0) * weight * clamp(own - taps[k].z * reach + 0.5, 0.0, 1.0);
      fill += vec4(color, 1.0);
    }
  }
  // A pixel of the near field hides what is behind it: the mean of the taps not in front.
  if (coc < -1.0 && fill.a > 0.0) behind = fill;
  float alpha = min(1.0, front.a * reach * reach / float(u_tapCount));
  vec3 rest = behind.a > 0.0 ? behind.rgb / behind.a : sharp;
  vec3 near = front.a > 0.0 ? front.rgb / front.a : vec3(0.0);
  o_color = vec4(mix(rest, near, alpha), 1.0);
}
