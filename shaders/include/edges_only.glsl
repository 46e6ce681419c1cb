// forward (edge_supersample): the render of the edge pixels alone, finer (edge_mask.comp marks
// them): a fragment of any other pixel is discarded before it is shaded (with a discard in the
// shader llvmpipe tests depth after shading: a depth mask spares it no more). Empty unless
// EDGES_ONLY is defined: an #include inside an #ifdef would leave its #line out.
#ifdef EDGES_ONLY
layout(binding = 15) uniform usampler2D u_edges;
uniform ivec2 u_edgeOrigin;  // the fine texel the target starts at
uniform int u_edgeFactor;    // fine texels a pixel, along a side
uniform ivec2 u_edgesLo;     // the pixel u_edges starts at (a tile's)

bool outsideEdges() {
  ivec2 pixel = (ivec2(gl_FragCoord.xy) + u_edgeOrigin) / u_edgeFactor;
  return texelFetch(u_edges, pixel - u_edgesLo, 0).r == 0u;
}
#endif
