#version 450 core
// viewer: the displayed picture (8-bit sRGB, bottom row first) stretched over the framebuffer,
// nearest texel, so a window the picture's size shows it pixel for pixel.
layout(binding = 0) uniform sampler2D u_image;
uniform vec2 u_framebuffer;
layout(location = 0) out vec4 o_color;

void main() { o_color = texture(u_image, gl_FragCoord.xy / u_framebuffer); }
