// The per-pixel linked lists (PPLL): a head pointer per pixel and a pool of 16-byte nodes.
// A node: half-float rgb and weight, float linear depth, index of the next node.
const uint kNullNode = 0xFFFFFFFFu;

layout(binding = 0, r32ui) uniform coherent uimage2D u_heads;
layout(std430, binding = 0) coherent buffer PpllNodes { uvec4 nodes[]; };

uvec4 packNode(vec3 color, float weight, float depth, uint next) {
  return uvec4(packHalf2x16(color.rg), packHalf2x16(vec2(color.b, weight)), floatBitsToUint(depth), next);
}
vec3 nodeColor(uvec4 n) { return vec3(unpackHalf2x16(n.x), unpackHalf2x16(n.y).x); }
float nodeWeight(uvec4 n) { return unpackHalf2x16(n.y).y; }
float nodeDepth(uvec4 n) { return uintBitsToFloat(n.z); }
uint nodeNext(uvec4 n) { return n.w; }
