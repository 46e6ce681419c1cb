#version 450 core
// viewer overlay: text and its box, in framebuffer pixels with y down.
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_colour;
uniform vec2 u_framebuffer;
out vec4 v_colour;

void main() {
  v_colour = a_colour;
  gl_Position = vec4(a_position.x / u_framebuffer.x * 2.0 - 1.0,
                     1.0 - a_position.y / u_framebuffer.y * 2.0, 0.0, 1.0);
}
