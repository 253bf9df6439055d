#version 330 core
// The ground under the sheet: a square in the plane z = u_height, given as (x, y) corners.
layout(location = 0) in vec2 a_xy;
uniform mat4 u_view_proj;
uniform float u_height;
out vec2 v_xy;
void main() {
  v_xy = a_xy;
  gl_Position = u_view_proj * vec4(a_xy, u_height, 1.0);
}
