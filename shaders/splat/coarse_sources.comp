#version 450 core
// splat (pyramid): the coarse sources of the splat list (coarseSource: those the pyramid merges
// or keeps apart), counted or, with LIST, listed in splat list order within each work group,
// at one atomic a group, after the cells in their buffer (passes/splat/sprite_pyramid.cpp). The
// list is as long as the count said.
#include "include/splat_list.glsl"
#include "include/splat_dispatch.glsl"
#include "splat/pyramid.glsl"
#include "splat/flat_background.glsl"
#include "splat/coarse_source.glsl"
#include "splat/coarse_dispatch.glsl"

uniform uint u_splatCount;

shared uint groupSources;
shared uint groupFirst;

void main() {
  if (gl_LocalInvocationIndex == 0u) groupSources = 0u;
  barrier();
  uint i = splatInvocation();
  CoarseSource c;
  bool coarse = i < u_splatCount && coarseSource(splats[i], c);
  uint within = coarse ? atomicAdd(groupSources, 1u) : 0u;
  barrier();
  if (gl_LocalInvocationIndex == 0u && groupSources > 0u)
    groupFirst = atomicAdd(coarseCount, groupSources);
  barrier();
#ifdef LIST
  if (coarse) coarseSplats[groupFirst + within] = i;
#endif
}
