#version 450 core
// ppll_build: the depth its scene draw tests each fragment against before shading it
// (early_fragment_tests): the visible surface's where Phi is one, so what lies behind it, which
// no list there wants, is turned away unshaded; the far plane (0, reversed-Z) where Phi < 1,
// so every hidden fragment there reaches the shader.
layout(binding = 0) uniform sampler2D u_depth;
layout(binding = 1) uniform sampler2D u_occlusion;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  gl_FragDepth = texelFetch(u_occlusion, p, 0).r >= 1.0 ? texelFetch(u_depth, p, 0).r : 0.0;
}
