#version 450 core
// The largest far and near CoC radius of each 16-px tile (passes/shared/coc_tiles.h).
layout(local_size_x = 16, local_size_y = 16) in;
layout(binding = 0) uniform sampler2D u_coc;
layout(binding = 0, rg32f) uniform writeonly image2D u_tiles;

shared uint s_far;
shared uint s_near;

void main() {
  if (gl_LocalInvocationIndex == 0) {
    s_far = 0u;
    s_near = 0u;
  }
  barrier();
  ivec2 size = textureSize(u_coc, 0);
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (all(lessThan(p, size))) {
    float coc = texelFetch(u_coc, p, 0).r;
    // Non-negative floats order as their bits do.
    atomicMax(s_far, floatBitsToUint(max(coc, 0.0) * 0.5));
    atomicMax(s_near, floatBitsToUint(max(-coc, 0.0) * 0.5));
  }
  barrier();
  if (gl_LocalInvocationIndex == 0)
    imageStore(u_tiles, ivec2(gl_WorkGroupID.xy),
               vec4(uintBitsToFloat(s_far), uintBitsToFloat(s_near), 0.0, 0.0));
}
