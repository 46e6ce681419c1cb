// The thin-lens or linear CoC (core/lens/lens.h), set by setLensUniforms
// (core/lens/lens_uniforms.h).
uniform float u_lensCocScale;  // A·f/Zf·W/S (A·f/(Zf−f)·W/S for the thesis' model), pixels;
                               // the largest CoC for the linear model
uniform int u_lensLinear;      // 1: the linear model
uniform vec4 u_lensLinearRange;  // near blur end, near start, far start, far end, metres
uniform float u_lensFocus;     // Zf, metres
uniform float u_lensNearLimit; // nearer than this, the blurred foreground can turn see-through
uniform float u_lensMaxCoc;    // the largest CoC drawn, pixels

const float kSkyDepth = 1e30;  // linear depth where there is no geometry (core/lens/lens_uniforms.h)

// Diameter of the circle of confusion at planar depth z, pixels; negative in front of the
// focus plane (the bokeh there is point-reflected).
float signedCoc(float z) {
  if (u_lensLinear != 0) {
    vec4 r = u_lensLinearRange;
    // A ramp whose ends meet is a step: full blur past it.
    float c = z < r.y   ? -(r.x == r.y ? 1.0 : clamp((r.y - z) / (r.y - r.x), 0.0, 1.0))
              : z <= r.z ? 0.0
                         : (r.z == r.w ? 1.0 : clamp((z - r.z) / (r.w - r.z), 0.0, 1.0));
    return clamp(c * u_lensCocScale, -u_lensMaxCoc, u_lensMaxCoc);
  }
  // 1 − Zf/z rather than (z − Zf)/z: no large intermediate, exact limit for z = kSkyDepth.
  float c = u_lensCocScale * (1.0 - u_lensFocus / max(z, 1e-9));
  return clamp(c, -u_lensMaxCoc, u_lensMaxCoc);
}
