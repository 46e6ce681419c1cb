// The splat a thread of dispatchOverSplats (passes/shared/splat_list.h) takes: groups of 64 laid
// over x and then y, as a list of millions (3840x2160: 8.7 million) needs more groups than the
// 65535 one axis is sure to have.
layout(local_size_x = 64) in;

uint splatInvocation() {
  return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * 64u + gl_LocalInvocationIndex;
}
