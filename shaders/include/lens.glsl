// The thin-lens CoC (core/lens/lens.h), set by setLensUniforms (core/lens/lens_uniforms.h).
uniform float u_lensCocScale;  // A·f/Zf·W/S (A·f/(Zf−f)·W/S for the thesis' model), pixels
uniform float u_lensFocus;     // Zf, metres
uniform float u_lensNearLimit; // nearer than this, the blurred foreground can turn see-through
uniform float u_lensMaxCoc;    // the largest CoC drawn, pixels

const float kSkyDepth = 1e30;  // linear depth where there is no geometry (core/lens/lens_uniforms.h)

// Diameter of the circle of confusion at planar depth z, pixels; negative in front of the
// focus plane (the bokeh there is point-reflected).
float signedCoc(float z) {
  // 1 − Zf/z rather than (z − Zf)/z: no large intermediate, exact limit for z = kSkyDepth.
  float c = u_lensCocScale * (1.0 - u_lensFocus / max(z, 1e-9));
  return clamp(c, -u_lensMaxCoc, u_lensMaxCoc);
}
