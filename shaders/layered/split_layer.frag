#version 450 core
// layered, step 1: one layer's share of each pixel, premultiplied: a tent over the layer's
// centre in signed CoC, falling to zero at its neighbours' centres (the nearest and farthest
// layers keep everything beyond them), so each pixel is shared by the two layers around it.
layout(binding = 0) uniform sampler2D u_color;
layout(binding = 1) uniform sampler2D u_coc;
uniform vec3 u_centres;  // the previous layer's centre, this one's, the next one's
layout(location = 0) out vec4 o_layer;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float coc = texelFetch(u_coc, p, 0).r;
  float share;
  if (coc <= u_centres.y)
    share = u_centres.x >= u_centres.y ? 1.0
                                        : clamp((coc - u_centres.x) / (u_centres.y - u_centres.x),
                                                0.0, 1.0);
  else
    share = u_centres.z <= u_centres.y ? 1.0
                                        : clamp((u_centres.z - coc) / (u_centres.z - u_centres.y),
                                                0.0, 1.0);
  o_layer = vec4(texelFetch(u_color, p, 0).rgb, 1.0) * share;
}
