#pragma once
// IEEE 754 half floats, as GLSL's packHalf2x16 writes them into the PPLL and splat lists.
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

namespace dof::test {

inline float halfToFloat(uint16_t h) {
  const uint32_t sign = (h >> 15) & 1, exp = (h >> 10) & 31, mant = h & 1023;
  const float v =
      exp == 0 ? std::ldexp(float(mant), -24) : std::ldexp(float(mant | 1024), int(exp) - 25);
  return sign ? -v : v;
}

// Positive normal values and zero, rounded to nearest: what the tests' inputs use.
inline uint16_t floatToHalf(float v) {
  if (v == 0.0f) return 0;
  int e;
  const float m = std::frexp(v, &e);  // v = m·2^e, m ∈ [0.5, 1)
  return uint16_t((e + 14) << 10 | std::lround((m * 2.0f - 1.0f) * 1024.0f));
}

// Two halves in one word as packHalf2x16 writes them, the first in the low 16 bits.
inline uint32_t packHalf2(float low, float high) {
  return uint32_t(floatToHalf(low)) | uint32_t(floatToHalf(high)) << 16;
}
inline glm::vec2 unpackHalf2(uint32_t word) {
  return {halfToFloat(uint16_t(word & 0xFFFF)), halfToFloat(uint16_t(word >> 16))};
}

}  // namespace dof::test
