// The gather's three fields (passes/gather/gather_pass.cpp): a pixel whose CoC is under half a
// field texel is in the focus field and keeps its sharp colour; past a texel and a half behind
// the focus it is wholly far, in front wholly near, with a smooth share between. The far and
// near fields are premultiplied by their shares, so mip levels average them correctly, and
// the focus field is in neither: a sharp object never bleeds into the blurred background.

// The share of a pixel of CoC diameter `coc` (signed: negative in front) that belongs to the
// far field, for a field texel `texelPx` output pixels wide; nearShare is its mirror.
float farShare(float coc, float texelPx) {
  return smoothstep(0.5 * texelPx, 1.5 * texelPx, coc);
}

float nearShare(float coc, float texelPx) {
  return farShare(-coc, texelPx);
}
