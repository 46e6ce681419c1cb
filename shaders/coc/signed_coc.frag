#version 450 core
// coc: signedCoc (include/lens.glsl) of each pixel's planar depth; the sky's depth gives the
// lens' limit at infinity.
#include "include/lens.glsl"

layout(binding = 0) uniform sampler2D u_linearDepth;
layout(location = 0) out float o_coc;

void main() {
  o_coc = signedCoc(texelFetch(u_linearDepth, ivec2(gl_FragCoord.xy), 0).r);
}
