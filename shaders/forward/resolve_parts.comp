#version 450 core
// forward (part_coc_px): each pixel's samples parted in two by their CoC, as an A-buffer parts
// an edge pixel. Where the samples' CoCs span at least u_partCocPx, those under the span's
// middle are the pixel's near part, the others its far part, and the pixel gets a record of the
// parts list (include/pixel_parts.glsl) and its number in `part_index`: the near part's colour ×
// coverage and its coverage, the mean signed CoC of each part (the CoC is linear in 1/z, so
// that is the CoC of the part's mean inverse depth), and where in the pixel each part's light
// lies: the mean of its samples' positions weighted by their luminance (pixels from the pixel's
// centre) and the sides of the box of the same variance (a part of n of the N samples, each
// standing for 1/N of the pixel: 12·variance + 1/N per axis; a whole pixel's is one). A part
// that is a lit face and a dark one spreads from the lit one: weighted by coverage alone, a
// cube's edge pixel on builtin:rows at f/1.4 (CoC 0.93) sent the sky beside it 0.013 of the dark
// face's light where the lens sends 0.002 (47.80 dB -> 48.34). A pixel not parted gets kSampledWhole:
// its samples are one surface (the pass clears the index to zero, no sample, first). A pixel's
// samples are its supersample block's (u_supersample² texels of the supersampled render) ×
// u_samples multisamples each. With FINE, the edge pixels again from their finer samples.
#include "include/lens.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
#ifdef MULTISAMPLED
layout(binding = 0) uniform sampler2DMS u_color;
layout(binding = 1) uniform sampler2DMS u_depth;
#else
layout(binding = 0) uniform sampler2D u_color;
layout(binding = 1) uniform sampler2D u_depth;
#endif
#define PIXEL_PARTS_BINDING 0
#include "include/pixel_parts.glsl"
#ifdef RESOLVED_LIGHT
// The supersampled texels' colours, each its multisamples' mean (the resolve before this): a
// whole pixel's light is placed from these, u_supersample² texels, not from every sample, whose
// colours llvmpipe reads slowly (builtin:cubes at f/1, 512²: the pass 103 -> 74 ms; and
// builtin:rows at f/1.4 48.34 -> 48.49 dB, TransmissionTest 36.13 -> 36.10).
layout(binding = 3) uniform sampler2D u_resolved;
#endif

#ifdef FINE
// The edge pixels drawn again finer (edge_mask.comp): their colour as well, and a record in
// place of the one their coarser samples gave them.
layout(binding = 0, r32ui) uniform uimage2D u_partIndex;
layout(binding = 1, rgba16f) uniform writeonly image2D u_colorOut;
layout(binding = 2) uniform usampler2D u_edges;
uniform ivec2 u_edgesLo;  // the pixel u_edges starts at (the tile's)
#else
layout(binding = 0, r32ui) uniform writeonly uimage2D u_partIndex;
#endif
uniform ivec4 u_box;  // output pixels: lo x, y, hi x, y (hi excluded)
uniform int u_samples;
uniform int u_supersample;
uniform ivec2 u_sampleOrigin;  // the supersampled texel the tile bound starts at
uniform vec2 u_windowToDepth;  // a, b of the reversed-Z depth: z = b / (window + a)
uniform float u_partCocPx;
uniform vec2 u_samplePositions[16];  // each multisample's, in its texel ([0, 1]²)

// The work group's parted pixels take consecutive records: one atomic a group on the list's
// count, not one a pixel.
shared uint groupParted;
shared uint groupFirst;

// Where sample s of supersample texel (x, y) lies in its pixel, pixels from the centre.
vec2 positionOf(int x, int y, int s) {
  return (vec2(x, y) + u_samplePositions[s]) / float(u_supersample) - 0.5;
}

// The mean position and the box sides of a part's samples (`total` in the pixel), from the sums
// of their weights, and their positions and squares each times its weight.
vec4 shapeOf(vec2 sum, vec2 squares, float weight, int total) {
  vec2 mean = sum / weight;
  vec2 variance = max(squares / weight - mean * mean, vec2(0.0));
  return vec4(mean, sqrt(1.0 + 12.0 * variance + 1.0 / float(total)));
}

// A supersampled texel's sample, in the tile bound.
vec4 colorAt(ivec2 texel, int s) {
#ifdef MULTISAMPLED
  return texelFetch(u_color, texel - u_sampleOrigin, s);
#else
  return texelFetch(u_color, texel - u_sampleOrigin, 0);
#endif
}

float windowAt(ivec2 texel, int s) {
#ifdef MULTISAMPLED
  return texelFetch(u_depth, texel - u_sampleOrigin, s).r;
#else
  return texelFetch(u_depth, texel - u_sampleOrigin, 0).r;
#endif
}
float cocOfWindow(float window) {
  // Window depth 0 is the far plane's, where the sky is drawn: the sky at infinity.
  return signedCoc(window > 0.0 ? u_windowToDepth.y / (window + u_windowToDepth.x) : kSkyDepth);
}
float cocAt(ivec2 texel, int s) { return cocOfWindow(windowAt(texel, s)); }

float luminance(vec3 color) { return dot(color, vec3(0.2126, 0.7152, 0.0722)); }

bool resolve(ivec2 p, out PixelParts q, out uint whole);

// The mean of pixel p's samples.
vec4 meanColor(ivec2 p) {
  vec4 sum = vec4(0.0);
  for (int y = 0; y < u_supersample; ++y)
    for (int x = 0; x < u_supersample; ++x)
      for (int s = 0; s < u_samples; ++s) sum += colorAt(p * u_supersample + ivec2(x, y), s);
  return sum / float(u_supersample * u_supersample * u_samples);
}

void main() {
  if (gl_LocalInvocationIndex == 0u) groupParted = 0u;
  barrier();
  ivec2 p = u_box.xy + ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(p, u_box.zw));
  uint had = 0u;  // the pixel's record so far, one more than its number (FINE)
#ifdef FINE
  inside = inside && texelFetch(u_edges, p - u_edgesLo, 0).r != 0u;
  if (inside) imageStore(u_colorOut, p, meanColor(p));
#ifdef NO_PARTS
  return;
#endif
  if (inside) had = imageLoad(u_partIndex, p).r;
#endif
  bool reused = namesParts(had);
  PixelParts q;
  uint whole = kSampledWhole;
  bool parted = inside && resolve(p, q, whole);
  uint within = parted && !reused ? atomicAdd(groupParted, 1u) : 0u;
  barrier();
  if (gl_LocalInvocationIndex == 0u && groupParted > 0u)
    groupFirst = atomicAdd(pixelPartsCount, groupParted);  // room made by the pass
  barrier();
  if (!inside) return;
  if (!parted) {
    imageStore(u_partIndex, p, uvec4(whole));
    return;
  }
  uint record = reused ? had - 1u : groupFirst + within;
  storePixelParts(record, q);
  imageStore(u_partIndex, p, uvec4(record + 1u));
}

// Parts pixel p's samples into q; false where they are not parted, `whole` its index then.
bool resolve(ivec2 p, out PixelParts q, out uint whole) {
  // Most pixels are not parted: their depths are read once, the parted pixels' twice (an
  // array of the samples' CoCs instead measured slower on llvmpipe). The CoC is monotonic in
  // depth: the span's ends are the nearest and the farthest sample's, two CoCs a pixel, not
  // one a sample (builtin:cubes at f/1, 512²: the pass 87 -> 76 ms, the same parts).
  float nearest = -1.0, farthest = 2.0;
  for (int y = 0; y < u_supersample; ++y)
    for (int x = 0; x < u_supersample; ++x)
      for (int s = 0; s < u_samples; ++s) {
        float w = windowAt(p * u_supersample + ivec2(x, y), s);
        nearest = max(nearest, w);
        farthest = min(farthest, w);
      }
  float least = cocOfWindow(nearest), largest = cocOfWindow(farthest);
  whole = kSampledWhole;
  if (largest - least < u_partCocPx) {
    // Splatted (a CoC of a pixel or more), a whole pixel's sprite starts where its light is.
    if (min(abs(least), abs(largest)) < 1.0) return false;
    vec3 sum = vec3(0.0);
    for (int y = 0; y < u_supersample; ++y)
      for (int x = 0; x < u_supersample; ++x) {
#ifdef RESOLVED_LIGHT
        ivec2 texel = p * u_supersample + ivec2(x, y) - u_sampleOrigin;
        float w = luminance(texelFetch(u_resolved, texel, 0).rgb);
        sum += vec3(((vec2(x, y) + 0.5) / float(u_supersample) - 0.5) * w, w);
#else
        for (int s = 0; s < u_samples; ++s) {
          float w = luminance(colorAt(p * u_supersample + ivec2(x, y), s).rgb);
          sum += vec3(positionOf(x, y, s) * w, w);
        }
#endif
      }
    if (sum.z > 1e-6) whole = sampledWholeIndex(sum.xy / sum.z);
    return false;
  }
  float middle = 0.5 * (least + largest);
  vec3 nearColor = vec3(0.0);
  vec2 cocSum = vec2(0.0);
  vec2 positions[2] = vec2[2](vec2(0.0), vec2(0.0)), squares[2] = positions;
  float weights[2] = float[2](0.0, 0.0);
  int nearCount = 0, n = 0;
  for (int y = 0; y < u_supersample; ++y)
    for (int x = 0; x < u_supersample; ++x)
      for (int s = 0; s < u_samples; ++s, ++n) {
        ivec2 texel = p * u_supersample + ivec2(x, y);
        float coc = cocAt(texel, s);
        int part = coc < middle ? 0 : 1;
        vec2 at = positionOf(x, y, s);
        vec3 color = colorAt(texel, s).rgb;
        // A black part lies where its samples are.
        float w = luminance(color) + 1e-4;
        positions[part] += at * w;
        squares[part] += at * at * w;
        weights[part] += w;
        if (part == 0) {
          nearColor += color;
          cocSum.x += coc;
          ++nearCount;
        } else {
          cocSum.y += coc;
        }
      }
  q.nearPart = vec4(nearColor, float(nearCount)) / float(n);
  q.cocs = cocSum / vec2(nearCount, n - nearCount);
  q.nearShape = shapeOf(positions[0], squares[0], weights[0], n);
  q.farShape = shapeOf(positions[1], squares[1], weights[1], n);
  return true;
}
