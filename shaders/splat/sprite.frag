#version 450 core
// splat: each pixel gets the PSF integrated over its own square, from the PSF's summed-area
// table. The integrals of neighbouring pixels share corners exactly, so a sprite's weights sum
// to the PSF's whole integral, one, for any sub-pixel size and position.
flat in vec4 v_colorWeight;
flat in vec2 v_origin;
flat in float v_size;
flat in float v_mirror;

layout(binding = 0) uniform sampler2D u_psfSat;  // (n+1)², texel i holds ∫ over [0, i/n]
layout(location = 0) out vec4 o_accum;

vec4 sat(vec2 uv) {
  if (v_mirror > 0.5) uv = 1.0 - uv;
  float n = float(textureSize(u_psfSat, 0).x - 1);
  return texture(u_psfSat, (clamp(uv, 0.0, 1.0) * n + 0.5) / (n + 1.0));
}

void main() {
  vec2 pixel = floor(gl_FragCoord.xy);
  vec2 lo = (pixel - v_origin) / v_size;
  vec2 hi = (pixel + 1.0 - v_origin) / v_size;
  // Mirrored, the square [lo, hi] maps to [1 − hi, 1 − lo]; the four-corner sum has the
  // same signs at the same corners, so one formula serves both.
  vec4 w = sat(hi) - sat(vec2(lo.x, hi.y)) - sat(vec2(hi.x, lo.y)) + sat(lo);
  // Where the PSF is zero the four corners cancel to ±1 ulp: never let that be a negative weight.
  w = max(w, vec4(0.0)) * v_colorWeight.a;
  o_accum = vec4(v_colorWeight.rgb * w.rgb, w.a);
}
