#version 330 core
// The folded sheet: 3D position (or pattern position in the 2D view), pattern coordinates, the
// triangle's error colour and normal (the same on its three vertices, so not interpolated).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_pattern;
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec3 a_normal;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec2 v_pattern;
flat out vec3 v_color;
flat out vec3 v_normal;
void main() {
  v_world = a_position;
  v_pattern = a_pattern;
  v_color = a_color;
  v_normal = a_normal;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
