#version 450 core
// ppll_build, second draw: the background at infinity as nodes too. Visible where no geometry
// is; hidden, with weight 1 − Phi, behind a see-through blurred foreground (so partial
// occlusion reveals the sky, as the thesis asks of a skybox).
#include "include/ppll.glsl"
#include "include/lens.glsl"
#include "include/environment.glsl"

in vec2 v_ndc;

layout(binding = 4) uniform sampler2D u_linearDepth;
layout(binding = 5) uniform sampler2D u_occlusion;
layout(binding = 10) uniform sampler2D u_environment;
layout(binding = 0, offset = 0) uniform atomic_uint u_counter;
uniform uint u_capacity;
uniform float u_resolveSharpPx;
uniform bool u_listEveryPixel;  // translucent surfaces: their pixels need what is behind them
uniform bool u_hasEnvironment;
uniform vec3 u_backgroundColor;
uniform float u_exposure;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  bool sky = texelFetch(u_linearDepth, p, 0).r >= kSkyDepth;
  float weight = sky ? 1.0 : 1.0 - texelFetch(u_occlusion, p, 0).r;
  if (weight <= 0.0) discard;
  // A sharp sky: no list either.
  if (sky && abs(signedCoc(kSkyDepth)) < u_resolveSharpPx && !u_listEveryPixel) return;
  uint node = atomicCounterIncrement(u_counter);
#ifndef COUNT_ONLY
  if (node < u_capacity) {
    vec3 color = u_backgroundColor;
    if (u_hasEnvironment) color = environmentAt(u_environment, v_ndc);
    uint next = imageAtomicExchange(u_heads, p, node);
    nodes[node] = packNode(color * u_exposure, weight, kSkyDepth, next);
  }
#endif
}
