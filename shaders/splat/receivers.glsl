// What the receivers' shaders and their readers share (passes/splat/splat_receivers.h): a
// weight or an in-focus coverage this close to one covers its pixel wholly, and so is a surface
// that hides what lies behind it.
const float kWholeCoverage = 0.999;  // one, to rounding

// How much farther than a pixel's surface of CoC `cp` a splat must lie to be behind it, not on
// it: one surface's CoC changes this much from pixel to pixel where it is tilted.
float depthSlack(float cp) { return 1.0 + 0.1 * cp; }

// A receiver's surface as stored: the CoC in pixels, its float bits (ordered as uints), whose
// lowest 8 bits (2^-15 of the CoC) hold the share of the pixel it covers, to 1/255: a parted
// pixel's own part (include/pixel_parts.glsl) covers part of it, any other surface all. `box`:
// where the level lies in the texture (origin, size): the pixels' own texture, or a coarse
// level's region of the atlas of them (passes/splat/splat_receivers.h).
float receiverCocAt(usampler2D receivers, ivec4 box, ivec2 texel) {
  ivec2 t = box.xy + clamp(texel, ivec2(0), box.zw - 1);
  return uintBitsToFloat(texelFetch(receivers, t, 0).r);
}

uint receiverBits(float coc, float coverage) {
  return (floatBitsToUint(coc) & ~0xFFu) | uint(round(clamp(coverage, 0.0, 1.0) * 255.0));
}

float receiverCoverageAt(usampler2D receivers, ivec4 box, ivec2 texel) {
  ivec2 t = box.xy + clamp(texel, ivec2(0), box.zw - 1);
  return float(texelFetch(receivers, t, 0).r & 0xFFu) / 255.0;
}
