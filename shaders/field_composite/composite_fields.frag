#version 450 core
// field_composite: behind = sharp × focus share + far × far share + (what gather guessed a near
// pixel hides, else the near field's own colour) × near share; then the near field over it:
// near + (1 − its coverage) × behind. The field texel's width (1 or 2 output pixels) sets
// the shares, as in gather's split.
#include "gather/fields.glsl"

layout(binding = 0) uniform sampler2D u_sharp;
layout(binding = 1) uniform sampler2D u_coc;
layout(binding = 2) uniform sampler2D u_far;   // colour, the share of it found
layout(binding = 3) uniform sampler2D u_near;    // premultiplied colour, coverage
layout(binding = 4) uniform sampler2D u_hidden;  // colour, 1 where found
layout(location = 0) out vec4 o_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(u_sharp, 0));
  vec2 uv = gl_FragCoord.xy / size;
  float texel = size.x / float(textureSize(u_far, 0).x);
  vec3 sharp = texelFetch(u_sharp, p, 0).rgb;
  float coc = texelFetch(u_coc, p, 0).r;
  vec4 far = texture(u_far, uv);
  vec4 near = texture(u_near, uv);
  float farPart = farShare(coc, texel), nearPart = nearShare(coc, texel);
  vec4 guess = texture(u_hidden, uv);
  vec3 hidden = guess.a > 1e-3 ? guess.rgb / guess.a : (near.a > 1e-4 ? near.rgb / near.a : sharp);
  vec3 behind = sharp * (1.0 - farPart - nearPart) + far.rgb * farPart + hidden * nearPart;
  o_color = vec4(near.rgb + (1.0 - min(near.a, 1.0)) * behind, 1.0);
}
