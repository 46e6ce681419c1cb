#version 450 core
// sayg, step 1: the sharp image and its CoC into the pass' mipmapped copies.
layout(binding = 0) uniform sampler2D u_color;
layout(binding = 1) uniform sampler2D u_coc;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_coc;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  o_color = vec4(texelFetch(u_color, p, 0).rgb, 1.0);
  o_coc = texelFetch(u_coc, p, 0).r;
}
