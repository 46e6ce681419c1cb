#version 450 core
// splat (pyramid): how far the PSF spreads, its variance along each axis (mean of the two) in
// sprite sides², from its summed-area table: the last row holds the integrals over the whole
// height up to each column, the last column over the whole width up to each row. Merged sprites
// are drawn narrower by the blur of the level they are drawn on (level_sprite.vert), and how
// much narrower depends on the shape (a disc 1/16, a pentagon 0.048).
layout(local_size_x = 1) in;

layout(binding = 0) uniform sampler2D u_psfSat;  // (n+1)², texel i holds ∫ over [0, i/n]
layout(std430, binding = 4) writeonly buffer PsfSpread { float psfVariance; };

float variance(ivec2 along) {
  int n = textureSize(u_psfSat, 0).x - 1;
  ivec2 across = ivec2(n) - along * n;  // the last row (along x) or column (along y)
  float mass = 0.0, first = 0.0, second = 0.0;
  for (int i = 0; i < n; ++i) {
    float m = texelFetch(u_psfSat, across + along * (i + 1), 0).a -
              texelFetch(u_psfSat, across + along * i, 0).a;
    float u = (float(i) + 0.5) / float(n);
    mass += m;
    first += m * u;
    second += m * u * u;
  }
  float mean = first / mass;
  // The spread within each of the n strips, as if the PSF were even across it.
  return second / mass - mean * mean + 1.0 / (12.0 * float(n * n));
}

void main() { psfVariance = 0.5 * (variance(ivec2(1, 0)) + variance(ivec2(0, 1))); }
