// The coarse sources' list (coarse_sources.comp): the splats the sprite pyramid merges or keeps
// apart, a count and their numbers in the splat list. The shaders over the sources run a thread
// a listed source, not a splat: llvmpipe runs every line of a shader for a thread that stopped
// at its first test, and at f/1 on builtin:cubes 7 % of the splats are coarse.
layout(std430, binding = 10) buffer CoarseSources {
  uint coarseCount;
  uint coarsePad[3];
  uint coarseSplats[];
};

// The splat this thread of a dispatch over the list takes (dispatchOverSplats of the count);
// false past the list's end.
bool coarseSplat(out uint splat) {
  uint t = splatInvocation();
  splat = t < coarseCount ? coarseSplats[t] : 0u;
  return t < coarseCount;
}
