#version 450 core
// splat (flat background): see flat_fill.vert.
uniform vec3 u_flatBackground;
layout(location = 0) out vec4 o_accum;

void main() { o_accum = vec4(u_flatBackground, 1.0); }
