// The per-pixel linked lists (PPLL): a head pointer per pixel and a pool of nodes, laid out as
// include/ppll_node.h declares (shared with the C++ that sizes and reads the pool).
#include "ppll_node.h"
#if PPLL_NODE_WORDS != 4
#error "a PPLL node is stored as one uvec4"
#endif
const uint kNullNode = PPLL_NULL_NODE;

layout(binding = 0, r32ui) uniform coherent uimage2D u_heads;
layout(std430, binding = 0) coherent buffer PpllNodes { uvec4 nodes[]; };

uvec4 packNode(vec3 color, float weight, float depth, uint next) {
  uvec4 n;
  n[PPLL_WORD_RED_GREEN] = packHalf2x16(color.rg);
  n[PPLL_WORD_BLUE_WEIGHT] = packHalf2x16(vec2(color.b, weight));
  n[PPLL_WORD_DEPTH] = floatBitsToUint(depth);
  n[PPLL_WORD_NEXT] = next;
  return n;
}
vec3 nodeColor(uvec4 n) {
  return vec3(unpackHalf2x16(n[PPLL_WORD_RED_GREEN]), unpackHalf2x16(n[PPLL_WORD_BLUE_WEIGHT]).x);
}
float nodeWeight(uvec4 n) { return unpackHalf2x16(n[PPLL_WORD_BLUE_WEIGHT]).y; }
float nodeDepth(uvec4 n) { return uintBitsToFloat(n[PPLL_WORD_DEPTH]); }
uint nodeNext(uvec4 n) { return n[PPLL_WORD_NEXT]; }

// A translucent fragment's second node: its colour is what passes, per channel, to the nodes
// behind; it sorts just behind the fragment's own node and is not drawn.
const float kTintNode = -1.0;
bool isTintNode(uvec4 n) { return nodeWeight(n) < 0.0; }
float tintDepth(float depth) { return depth * (1.0 + 1e-6); }
