// What the receivers' shaders share (passes/splat/splat_receivers.h): a weight or an in-focus
// coverage this close to one covers its pixel wholly, and so is a surface that hides what lies
// behind it.
const float kWholeCoverage = 0.999;  // one, to rounding
