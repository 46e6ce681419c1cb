#version 450 core
// accumulation: one lens sample's render, blended into the running mean (constant-alpha
// blending weighs it 1/k against the mean of the k − 1 before it).
layout(binding = 0) uniform sampler2D u_sample;
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(texelFetch(u_sample, ivec2(gl_FragCoord.xy), 0).rgb, 1.0); }
