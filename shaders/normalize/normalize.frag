#version 450 core
// normalize: C / alpha (eq. 7) behind the focus plane, where no splat reached the background,
// never NaN; then the layers before it, far to near: the in-focus nodes, then the near field,
// each its own C / alpha with its summed weight as coverage (each splat's weights sum to one,
// and an in-focus node weighs what it brings, so a surface that covers a pixel wholly brings
// weight one there). Where nothing behind a partly covering layer arrived (no hidden node
// there: under the occlusion threshold), the layer fills the pixel, as one normalization of
// both would.
layout(binding = 0) uniform sampler2D u_accum;
layout(binding = 1) uniform sampler2D u_nearAccum;
layout(binding = 2) uniform sampler2D u_focusAccum;
layout(binding = 3) uniform sampler2D u_coc;  // with u_skyFill: coc's, signed
uniform bool u_skyFill;
uniform float u_skyCoc;  // the lens' CoC at infinity: no surface's is as large (to 1e-3)
uniform vec3 u_background;
uniform float u_minAlpha;
layout(location = 0) out vec4 o_color;

// `layer` (Σ colour × weight, Σ weight) over `color`; `filled`: whether anything arrived there.
void over(vec4 layer, inout vec3 color, inout bool filled) {
  if (layer.a <= u_minAlpha) return;
  float behind = filled ? 1.0 - min(layer.a, 1.0) : 0.0;  // the share left to what is behind
  color = mix(layer.rgb / layer.a, color, behind);
  filled = true;
}

bool seesSky(ivec2 p) { return texelFetch(u_coc, p, 0).r >= u_skyCoc * (1.0 - 1e-3); }

// Whether pixel p or one of its eight neighbours sees the sky (p first: most that pass the test
// see it themselves).
bool nearSky(ivec2 p) {
  if (seesSky(p)) return true;
  ivec2 size = textureSize(u_coc, 0);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if ((dx != 0 || dy != 0) && seesSky(clamp(p + ivec2(dx, dy), ivec2(0), size - 1)))
        return true;
  return false;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c = texelFetch(u_accum, p, 0);
  vec4 focus = texelFetch(u_focusAccum, p, 0);
  bool filled = c.a > u_minAlpha;
  vec3 color = filled ? c.rgb / c.a : u_background;
  // On a pixel of a one-coloured sky nothing hides what is behind: every lens ray the splats do
  // not account for meets the sky. Its own splats fall short where the sky lies hidden in the
  // image, behind a blurred object (the rays from the pixel pass that object and meet the sky).
  // So on a pixel beside the sky: what its light spread over the sky (splat's sharp_spread, and
  // a sprite's reach past its pixel) leaves of its weight is the sky's, where renormalized it
  // would shine whole (a cube's edge on the pixel grid at CoC 0.9 px in builtin:rows: 1.065
  // where the lens gives 0.947). Where the splats behind or the in-focus layer cover the
  // pixel, the sky has no share of it.
  if (u_skyFill && c.a < 1.0 && focus.a < 1.0 && nearSky(p)) {
    color = (c.rgb + u_background * max(1.0 - c.a, 0.0)) / max(c.a, 1.0);
    c.a = max(c.a, 1.0);
    filled = true;
  }
  if (focus.a > u_minAlpha) {
    // The in-focus layer over the splats behind, each by its coverage, renormalized where the
    // two do not cover the pixel: a hidden in-focus node's weight (1 − Phi) is not a coverage,
    // and the little that arrives behind it must not fill the rest at full strength.
    float front = min(focus.a, 1.0), back = filled ? (1.0 - front) * min(c.a, 1.0) : 0.0;
    color = (front * focus.rgb / focus.a + back * color) / (front + back);
    filled = true;
  }
  over(texelFetch(u_nearAccum, p, 0), color, filled);
  o_color = vec4(color, 1.0);
}
