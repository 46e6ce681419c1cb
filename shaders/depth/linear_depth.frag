#version 450 core
// depth: planar view depth in metres (and, through the attachment, the depth buffer).
#include "include/scene.glsl"

in vec2 v_uv;
in float v_viewDepth;

layout(location = 0) out float o_linearDepth;

void main() {
  if (!alphaKeeps(baseColorAt(v_uv).a)) discard;
  o_linearDepth = v_viewDepth;
}
