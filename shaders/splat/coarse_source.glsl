// A splat too wide for level 0, as the sprite pyramid sees it: the level it merges on, its
// kind, its block's cell on that level, colour and weight. Needs include/splat_list.glsl,
// splat/pyramid.glsl and splat/flat_background.glsl first.
struct CoarseSource {
  int level;
  int kind;
  ivec2 pixel;
  ivec2 cell;
  vec4 colorWeight;
  float absCoc;
};

// False where the splat is drawn exactly at level 0, left out with the flat background, or
// weighs nothing.
bool coarseSource(uvec4 s, out CoarseSource c) {
  float coc = splatCoc(s);
  c.absCoc = abs(coc);
  c.level = pyramidLevel(c.absCoc);
  c.kind = coc >= 0.0 ? kKindBehind : (splatBehind(s) ? kKindHiddenFront : kKindNear);
  c.pixel = splatPixel(s);
  c.cell = c.pixel >> c.level;
  c.colorWeight = splatColorWeight(s);
  return c.level != 0 && !flatLeftOut(s) && c.colorWeight.a > 0.0;
}

// What a block's sources of one kind agree on: per cell, their summed weight and luminance ×
// weight (block_stats.comp), in the cells' buffer before that kind gathers.
layout(std430, binding = 5) buffer BlockStats { float blockStats[]; };
uniform int u_sourceKind;  // the kind the cells (or the block stats in them) hold

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

// How far past `contrast` times its block's mean luminance the source is (1: at it).
float contrastPast(CoarseSource c, float contrast) {
  uint at = blockStatsOffset(c.level, c.cell);
  float light = blockStats[at + 1u];
  return light > 0.0 ? luminance(c.colorWeight.rgb) * blockStats[at] / (contrast * light) : 0.0;
}

// The histogram of contrastPast over the coarse sources past 1: quarter octaves, the last bucket
// open (apart_histogram.comp), and the first bucket kept apart (apart_threshold.comp).
const int kContrastBuckets = 32;
layout(std430, binding = 7) buffer ApartHistogram {
  uint apartHistogram[kContrastBuckets];
  int apartFrom;
};
int contrastBucket(float past) { return min(int(4.0 * log2(past)), kContrastBuckets - 1); }

// Each splat's bucket, a byte (its bucket + 1; 0: not past the contrast), as the histogram
// counted it: the gather keeps apart what was counted, whatever a later sum would say.
layout(std430, binding = 8) buffer ApartBuckets { uint apartBuckets[]; };
void setApartBucket(uint splat, int bucket) {
  atomicOr(apartBuckets[splat >> 2u], uint(bucket + 1) << (8u * (splat & 3u)));
}
int apartBucket(uint splat) { return int((apartBuckets[splat >> 2u] >> (8u * (splat & 3u))) & 0xFFu) - 1; }

// The sources kept out of their block's merged sprite, drawn each on its own
// (gather_sources.comp appends, level_sprite.vert with UNMERGED draws).
layout(std430, binding = 6) buffer Unmerged {
  uint unmergedCount;
  uint unmergedPad[3];
  uint unmerged[];  // indices into the splat list
};
