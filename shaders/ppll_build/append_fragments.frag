#version 450 core
// ppll_build: appends to each pixel's list the visible fragment and, where Phi < 1, the hidden
// ones with weight 1 − Phi. With COUNT_ONLY it only counts what it would append. A visible
// fragment in focus (CoC under u_resolveSharpPx) with nothing hidden behind it needs no list:
// its pixel costs no node, and ppll_sort takes the (anti-aliased) pinhole render there; not
// where the scene has translucent surfaces (u_listEveryPixel), whose pixels need their lists.
// A translucent fragment appends two nodes at its depth: its own light, over its opacity (one
// minus the mean of what passes), and a tint node (weight kTintNode) holding what passes per
// channel, by which ppll_sort lets the nodes behind it through. Tested against early_depth.frag's
// depth before it runs: where Phi is one, a fragment behind the visible surface never does.
#include "include/scene.glsl"
#include "include/ppll.glsl"
#include "include/lens.glsl"

layout(early_fragment_tests) in;

in vec3 v_worldPosition;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_tangent;
in float v_viewDepth;

layout(binding = 4) uniform sampler2D u_linearDepth;
layout(binding = 5) uniform sampler2D u_occlusion;
layout(binding = 0, offset = 0) uniform atomic_uint u_counter;
uniform uint u_capacity;
uniform float u_ambient;
uniform float u_resolveSharpPx;
uniform bool u_listEveryPixel;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 base = baseColorAt(v_uv);
  if (!alphaKeeps(base.a)) discard;
  float visibleDepth = texelFetch(u_linearDepth, p, 0).r;
  float weight;
  if (v_viewDepth <= visibleDepth * (1.0 + 1e-5)) {
    weight = 1.0;
    if (abs(signedCoc(v_viewDepth)) < u_resolveSharpPx && texelFetch(u_occlusion, p, 0).r >= 1.0 &&
        !u_listEveryPixel)
      return;
  } else {
    float phi = texelFetch(u_occlusion, p, 0).r;
    if (phi >= 1.0) discard;
    weight = 1.0 - phi;
  }
  uint node = atomicCounterIncrement(u_counter);
  uint tint = translucentMaterial() ? atomicCounterIncrement(u_counter) : kNullNode;
#ifndef COUNT_ONLY
  if (node < u_capacity && (tint == kNullNode || tint < u_capacity)) {
    vec3 n = shadingNormal(v_normal, v_tangent, v_uv, gl_FrontFacing);
    Shaded s = shadeMaterial(v_worldPosition, n, base, v_uv, u_ambient);
    // The colour per unit of coverage, as an opaque node's is; what passes in the tint node.
    float opacity = tint == kNullNode ? 1.0 : 1.0 - dot(s.transmittance, vec3(1.0 / 3.0));
    vec3 color = s.radiance / max(opacity, 1e-3);
    uint next = imageAtomicExchange(u_heads, p, node);
    nodes[node] = packNode(color, weight * opacity, v_viewDepth, next);
    if (tint != kNullNode) {
      next = imageAtomicExchange(u_heads, p, tint);
      nodes[tint] = packNode(s.transmittance, kTintNode, tintDepth(v_viewDepth), next);
    }
  }
#endif
}
