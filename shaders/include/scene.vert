#version 450 core
// The scene's vertices, world space already, for every pass that draws the scene.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_tangent;

uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_worldPosition;
out vec3 v_normal;
out vec2 v_uv;
out vec4 v_tangent;
out float v_viewDepth;  // planar distance from the camera along its axis, metres
// The same depth in every pass that draws the scene: ppll_build tests against the depth pass'.
invariant gl_Position;

void main() {
  vec4 view = u_view * vec4(a_position, 1.0);
  v_worldPosition = a_position;
  v_normal = a_normal;
  v_uv = a_uv;
  v_tangent = a_tangent;
  v_viewDepth = -view.z;
  gl_Position = u_projection * view;
}
