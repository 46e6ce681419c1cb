#version 450 core
// ppll_sort: walks each pixel's list, keeps its K nearest nodes in depth order, and hands
// them on: a node whose CoC is under the sharp threshold goes straight into its own pixel of
// `sharp`; the others become splats. A pixel ppll_build gave no list (in focus, nothing hidden)
// takes the pinhole render, anti-aliased where that is multisampled, and so can each pixel's
// nearest node (nearest_color "pinhole"). Where the pinhole render parted a pixel's samples by
// their CoC (forward's part_index and parts: an edge, part sharp object, part blurred
// background), the part its centre is on goes with the nodes, the nearest in that part's own
// colour and every node's weight by that part's coverage, and the other part is a splat of its
// own colour, coverage and CoC (resolved in place where sharp): each part of the pixel blurs by
// its own CoC, as an A-buffer parts a pixel's samples. Also writes the list
// length (depth complexity) and counts the pixels with no list. A tint node (a translucent
// fragment's, include/ppll.glsl) lets the nodes behind it through by its colour, front to back:
// their weights by its mean (so that the weights still sum to one down a list of translucent
// layers), their colours by the rest. Translucent nodes do not count toward K.
#include "include/ppll.glsl"
#include "include/lens.glsl"
#include "include/splat_list.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 1, SHARP_FORMAT) uniform writeonly image2D u_sharp;  // sharpDefine
layout(binding = 2, r32f) uniform writeonly image2D u_complexity;
layout(binding = 3) uniform sampler2D u_pinhole;
layout(binding = 4) uniform usampler2D u_pinholePartIndex;  // with u_edgeParts
#define PIXEL_PARTS_BINDING 2
#include "include/pixel_parts.glsl"
uniform bool u_edgeParts;
uniform int u_keep;  // K
// K, or (where the scene has translucent surfaces) up to 4K: K opaque nodes and the translucent
// ones before them, each with its tint node. Defined by the pass (KEEP_SLOTS), the arrays of
// the nodes kept are as long as that: llvmpipe reads and writes a thread's array by a lane's
// index at a cost that grows with its length (builtin:cubes at f/1, 512²: the sort 27.5 -> 24
// ms with 2 slots, not 16).
const int kKeepSlots = KEEP_SLOTS;
uniform float u_sharpCoc;
uniform bool u_nearestFromPinhole;
uniform uint u_nodeCapacity;

// Pixels of this work group with no list: one atomic a group into the list's statistics, not
// one a pixel (262 144 atomics on one address at 512² cost llvmpipe ~10 ms).
shared uint groupUnlisted;

void countUnlisted(bool unlisted) {
  if (gl_LocalInvocationIndex == 0u) groupUnlisted = 0u;
  barrier();
  if (unlisted) atomicAdd(groupUnlisted, 1u);
  barrier();
  if (gl_LocalInvocationIndex == 0u && groupUnlisted > 0u) atomicAdd(splatStats.y, groupUnlisted);
}

// Where the pinhole render parted pixel p's samples (forward's parts): `own`, the part the centre
// is on (whose CoC lies nearer `centreCoc`), colour × coverage and coverage; the other part
// splatted on its own, or under u_sharpCoc added to `sharp`. False where it is not parted.
bool splitParted(ivec2 p, vec4 pinhole, float centreCoc, inout vec4 sharp, out vec4 own,
                 out uint ownPart) {
  ownPart = kWholePixel;
  PixelParts parts;
  if (!u_edgeParts || !pixelPartsAt(u_pinholePartIndex, p, parts)) return false;
  vec4 nearPart = parts.nearPart;
  if (nearPart.a <= 0.0 || nearPart.a >= 1.0) return false;
  vec2 partCoc = clamp(parts.cocs, -u_lensMaxCoc, u_lensMaxCoc);
  bool onFar = abs(centreCoc - partCoc.y) < abs(centreCoc - partCoc.x);
  vec4 farPart = vec4(max(pinhole.rgb - nearPart.rgb, vec3(0.0)), 1.0 - nearPart.a);
  own = onFar ? farPart : nearPart;
  vec4 other = onFar ? nearPart : farPart;
  float otherCoc = onFar ? partCoc.x : partCoc.y;
  if (abs(otherCoc) < u_sharpCoc)
    sharp += other;
  else
    appendPartSplat(p, other.rgb / other.a, other.a, otherCoc, !onFar, onFar ? kNearPart : kFarPart);
  ownPart = onFar ? kFarPart : kNearPart;
  return true;
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(p, imageSize(u_sharp)));
  uint head = inside ? imageLoad(u_heads, p).r : kNullNode;
  countUnlisted(inside && head == kNullNode);
  if (!inside) return;
  vec4 pinhole = texelFetch(u_pinhole, p, 0);
  if (head == kNullNode) {  // in focus, nothing hidden: most pixels where little is blurred
    // The pinhole render (alpha one where drawn: weight one), save where it parted the pixel's
    // samples: then its in-focus part, the other splatted on its own. The whole pinhole colour
    // kept a near leaf's share sharp over the in-focus pixels it veils (builtin:plant at
    // f/0.172, CoC 108: those pixels 0.27 where the lens gives 0.13).
    vec4 kept = vec4(0.0), own;
    uint ownPart;
    bool parted = u_nearestFromPinhole && pinhole.a > 0.0 && splitParted(p, pinhole, 0.0, kept, own, ownPart);
    kept = parted ? kept + own : pinhole;
    imageStore(u_sharp, p, kept);
    imageStore(u_complexity, p, vec4(0.0));
    return;
  }
  // The K nearest so far, nearest first: node indices and their depths.
  uint keptNode[kKeepSlots];
  float keptDepth[kKeepSlots];
  int count = 0;
  uint listLength = 0u;
  for (uint i = head; i != kNullNode && i < u_nodeCapacity; i = nodeNext(nodes[i])) {
    ++listLength;
    float z = nodeDepth(nodes[i]);
    if (count == kKeepSlots && z >= keptDepth[kKeepSlots - 1]) continue;
    // Insert: shift the farther ones back (the last falls off when the array is full).
    int j = count < kKeepSlots ? count : kKeepSlots - 1;
    for (; j > 0 && keptDepth[j - 1] > z; --j) {
      keptNode[j] = keptNode[j - 1];
      keptDepth[j] = keptDepth[j - 1];
    }
    keptNode[j] = i;
    keptDepth[j] = z;
    count = min(count + 1, kKeepSlots);
  }
  vec4 sharp = vec4(0.0);
  bool anyTint = false;
  for (int k = 0; k < count; ++k) anyTint = anyTint || isTintNode(nodes[keptNode[k]]);
  // The share of the pixel its nodes carry: all of it, unless the pinhole render parted its
  // samples. The nearest node then takes the colour of the part the centre is on (the nearer to
  // the centre's CoC of the two), the other part splats on its own.
  float share = 1.0;
  vec3 blurredColor = pinhole.rgb;
  uint ownPart = kWholePixel;  // the nearest node's part of the pixel
  // Alpha zero: forward left the pixel undrawn (outside_aa "none"); its nodes have their colour.
  bool fromPinhole = u_nearestFromPinhole && !anyTint && pinhole.a > 0.0;
  vec4 own;
  if (count > 0 && fromPinhole && splitParted(p, pinhole, signedCoc(keptDepth[0]), sharp, own, ownPart)) {
    share = own.a;
    blurredColor = own.rgb / own.a;
  }
  vec3 passing = vec3(1.0);  // of the light behind the translucent nodes so far, per channel
  float through = 1.0;        // and the product of their means
  int opaque = 0;
  for (int k = 0; k < count && opaque < u_keep; ++k) {
    uvec4 n = nodes[keptNode[k]];
    if (isTintNode(n)) {
      passing *= nodeColor(n);
      through *= dot(nodeColor(n), vec3(1.0 / 3.0));
      continue;
    }
    bool translucent = k + 1 < count && isTintNode(nodes[keptNode[k + 1]]);
    float coc = signedCoc(keptDepth[k]);
    vec3 color = nodeColor(n);
    // The nearest node's colour from the multisampled pinhole render: its pixel's area, not
    // its centre, so a slightly blurred edge is not an aliased edge blurred. Not where a
    // translucent surface is: the pinhole render holds it composited over what is behind.
    if (k == 0 && fromPinhole) color = blurredColor;
    if (through <= 0.0) break;
    color *= passing / through;
    float weight = nodeWeight(n) * through * share;
    if (!translucent) ++opaque;
    // Where translucent nodes are, an in-focus one is no coverage of what is behind it: it
    // goes with the splats behind (a one-pixel splat of CoC 0) rather than into `sharp`, which
    // splat may make a layer over them.
    if (abs(coc) < u_sharpCoc && !anyTint)
      sharp += vec4(color * weight, weight);
    else
      appendPartSplat(p, color, weight, abs(coc) < u_sharpCoc ? 0.0 : coc, k > 0,
                      k == 0 ? ownPart : kWholePixel);
  }
  imageStore(u_sharp, p, sharp);
  imageStore(u_complexity, p, vec4(float(listLength)));
}
