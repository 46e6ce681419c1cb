#version 450 core
// Copies a texture into the bound framebuffer, texel for texel.
layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) out vec4 o_color;

void main() { o_color = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0); }
