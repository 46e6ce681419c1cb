#version 450 core
// gather, step 1: each field texel averages its block of output pixels (1×1 or 2×2) into the
// far, near and focus fields, premultiplied by each pixel's share, and their CoC radii likewise.
#include "gather/fields.glsl"

layout(binding = 0) uniform sampler2D u_color;
layout(binding = 1) uniform sampler2D u_coc;
uniform int u_block;  // output pixels per field texel side

layout(location = 0) out vec4 o_far;    // Σ share·colour, Σ share (÷ the block's pixels)
layout(location = 1) out vec4 o_near;
layout(location = 2) out vec4 o_focus;
layout(location = 3) out vec2 o_radius;  // Σ share·CoC radius: far, near

void main() {
  ivec2 size = textureSize(u_coc, 0);
  ivec2 origin = ivec2(gl_FragCoord.xy) * u_block;
  vec4 far = vec4(0.0), near = vec4(0.0), focus = vec4(0.0);
  vec2 radius = vec2(0.0);
  for (int dy = 0; dy < u_block; ++dy)
    for (int dx = 0; dx < u_block; ++dx) {
      ivec2 p = min(origin + ivec2(dx, dy), size - 1);  // an odd edge repeats its last pixel
      vec3 color = texelFetch(u_color, p, 0).rgb;
      float coc = texelFetch(u_coc, p, 0).r;
      float f = farShare(coc, float(u_block)), n = nearShare(coc, float(u_block));
      far += vec4(color, 1.0) * f;
      near += vec4(color, 1.0) * n;
      focus += vec4(color, 1.0) * (1.0 - f - n);
      radius += vec2(coc * f, -coc * n) * 0.5;
    }
  float pixels = float(u_block * u_block);
  o_far = far / pixels;
  o_near = near / pixels;
  o_focus = focus / pixels;
  o_radius = radius / pixels;
}
