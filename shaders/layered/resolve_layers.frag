#version 450 core
// layered, step 3: the layers composited, divided by their summed coverage: where a nearer
// layer's blur uncovers what no layer holds (the scene hidden behind it), the rest is
// stretched over the hole instead of darkening it (the method's seam, made a smear).
layout(binding = 0) uniform sampler2D u_composite;  // premultiplied, over from far to near
layout(binding = 1) uniform sampler2D u_sharp;
layout(location = 0) out vec4 o_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c = texelFetch(u_composite, p, 0);
  o_color = vec4(c.a > 1e-4 ? c.rgb / c.a : texelFetch(u_sharp, p, 0).rgb, 1.0);
}
