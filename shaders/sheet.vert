#version 330 core
// The folded sheet: 3D position (or pattern position in the 2D view), pattern coordinates, and per
// triangle (the same on its three vertices, so not interpolated) the error colour, the normal and the
// colours of its three edges (edge k is opposite corner k; alpha 0: not drawn, 1: drawn on a shared
// edge, 2: drawn on an outline edge). Vertices are not shared: corner k of a triangle is vertex 3t + k.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_pattern;
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec3 a_normal;
layout(location = 4) in vec4 a_edge0;
layout(location = 5) in vec4 a_edge1;
layout(location = 6) in vec4 a_edge2;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec2 v_pattern;
out vec3 v_bary;
flat out vec3 v_color;
flat out vec3 v_normal;
flat out vec4 v_edge[3];
void main() {
  v_world = a_position;
  v_pattern = a_pattern;
  int k = gl_VertexID % 3;
  v_bary = vec3(k == 0, k == 1, k == 2);
  v_color = a_color;
  v_normal = a_normal;
  v_edge[0] = a_edge0;
  v_edge[1] = a_edge1;
  v_edge[2] = a_edge2;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
