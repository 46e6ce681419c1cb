#version 450 core
// accumulation: adds one lens sample's render, weighted, into the running mean (additive
// blending does the sum).
layout(binding = 0) uniform sampler2D u_sample;
uniform float u_weight;
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(texelFetch(u_sample, ivec2(gl_FragCoord.xy), 0).rgb * u_weight, u_weight); }
