#version 450 core
// image_splats: one splat per pixel of a pinhole image (the single-layer scatter method):
// no hidden surfaces, so no partial occlusion.
#include "include/lens.glsl"
#include "include/splat_list.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0) uniform sampler2D u_color;
layout(binding = 1) uniform sampler2D u_depth;  // reversed Z: 0 where nothing was drawn
layout(binding = 1, SHARP_FORMAT) uniform writeonly image2D u_sharp;  // sharpDefine
uniform float u_sharpCoc;
uniform float u_near;
uniform float u_far;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(u_sharp)))) return;
  vec3 color = texelFetch(u_color, p, 0).rgb;
  float window = texelFetch(u_depth, p, 0).r;
  float a = u_near / (u_far - u_near), b = u_near * u_far / (u_far - u_near);
  float z = window > 0.0 ? b / (window + a) : kSkyDepth;
  float coc = signedCoc(z);
  if (abs(coc) < u_sharpCoc) {
    imageStore(u_sharp, p, vec4(color, 1.0));
  } else {
    imageStore(u_sharp, p, vec4(0.0));
    appendSplat(p, color, 1.0, coc, false);
  }
}
