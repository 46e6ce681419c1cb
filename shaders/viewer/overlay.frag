#version 450 core
// viewer overlay: flat colour, blended over the picture.
in vec4 v_colour;
layout(location = 0) out vec4 o_color;

void main() { o_color = v_colour; }
