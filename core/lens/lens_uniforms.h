#pragma once
// The lens as the shaders see it (shaders/include/lens.glsl), set from the one Lens.
#include "gl/gl.h"
#include "lens/lens.h"

namespace dof {

// The linear depth written where no geometry is: finite, so every resource stays free of Inf,
// and far enough that the CoC there is the lens' limit for Z → ∞ to float precision.
constexpr float kSkyDepth = 1e30f;

inline void setLensUniforms(GLuint program, const Lens& lens, double maxCocPx) {
  auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
  const bool linear = lens.model == CocModel::Linear;
  // CoC(z) = A·f/denominator · W/S · |z − Zf| / z, or the linear model's largest CoC
  glProgramUniform1f(
      program, loc("u_lensCocScale"),
      static_cast<float>(linear ? lens.linearMaxCocPixels()
                                : lens.A * lens.f / lens.cocDenominator() * lens.pixelsPerMetre()));
  glProgramUniform1i(program, loc("u_lensLinear"), linear ? 1 : 0);
  glProgramUniform4f(program, loc("u_lensLinearRange"), static_cast<float>(lens.linear.nearEndM),
                     static_cast<float>(lens.linear.nearStartM),
                     static_cast<float>(lens.linear.farStartM),
                     static_cast<float>(lens.linear.farEndM));
  glProgramUniform1f(program, loc("u_lensFocus"), static_cast<float>(lens.zf));
  glProgramUniform1f(program, loc("u_lensNearLimit"), static_cast<float>(lens.nearLimit()));
  glProgramUniform1f(program, loc("u_lensMaxCoc"), static_cast<float>(maxCocPx));
}

}  // namespace dof
