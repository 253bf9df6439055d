#version 330 core
// Contour points as round sprites; colour carries hover/selection state.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view_proj;
uniform float u_size;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
  gl_Position.z -= 2e-4 * gl_Position.w;
  gl_PointSize = u_size;
}
