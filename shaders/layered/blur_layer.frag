#version 450 core
// layered, step 2: one layer convolved with its bokeh (a disc or N-gon of the layer's CoC;
// point-reflected in front of the focus) on aperture taps that read the mip level as coarse as
// the rings are apart; premultiplied, so its coverage blurs with it and it goes over what is
// behind it by blending (dst = src + (1 − src.a)·dst). Under a pixel that belongs to a nearer
// layer this layer has a hole (what the nearer surface hides); there it takes the mip level as
// wide as that surface's blur where that covers more, so the layer runs on into the part of
// the hole a see-through edge can show, with the coverage it really has around.
layout(binding = 0) uniform sampler2D u_layer;
layout(binding = 1) uniform sampler2D u_coc;
layout(std430, binding = 0) readonly buffer Taps {
  vec4 taps[];  // offset on the unit shape (x, y), its gauge, the gauge of −offset
};
uniform int u_tapCount;
uniform float u_ringSpacing;
uniform float u_radiusPx;  // the layer's CoC radius
uniform float u_mirror;    // −1 behind the focus (a source lies opposite its bokeh's reach), 1 in front
uniform float u_nearer;    // a pixel of CoC under this belongs to nearer layers only
layout(location = 0) out vec4 o_color;

void main() {
  vec2 size = vec2(textureSize(u_layer, 0));
  vec2 uv = gl_FragCoord.xy / size;
  float lod = u_radiusPx < 0.5 ? 0.0 : max(0.0, log2(u_radiusPx * u_ringSpacing));
  vec4 blurred = vec4(0.0);
  if (u_radiusPx < 0.5) {
    blurred = texelFetch(u_layer, ivec2(gl_FragCoord.xy), 0);
  } else {
    for (int k = 0; k < u_tapCount; ++k)
      blurred += textureLod(u_layer, uv + u_mirror * taps[k].xy * u_radiusPx / size, lod);
    blurred /= float(u_tapCount);
  }
  float coc = texelFetch(u_coc, ivec2(gl_FragCoord.xy), 0).r;
  vec4 around = coc < u_nearer ? textureLod(u_layer, uv, max(lod, log2(max(1.0, -0.5 * coc))))
                               : vec4(0.0);
  o_color = around.a > blurred.a ? around : blurred;
}
