#version 330 core
// The presentation render's sheet: the shown mesh refined into small triangles so the baked ambient
// occlusion (one value per side of the paper at each vertex) varies smoothly across big facets. Per
// vertex: position, pattern coordinates, the open sky of the front and back sides, the smooth normal;
// per triangle (the same on its three vertices): the face normal and its three edges' line colours
// (edge k is opposite corner k; alpha 0: not drawn, 1: a crease, 2: the outline).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_pattern;
layout(location = 2) in vec2 a_open;
layout(location = 3) in vec3 a_normal;
layout(location = 4) in vec3 a_face;
layout(location = 5) in vec4 a_edge0;
layout(location = 6) in vec4 a_edge1;
layout(location = 7) in vec4 a_edge2;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec2 v_pattern;
out vec3 v_bary;
out vec2 v_open;
out vec3 v_normal;
flat out vec3 v_face;
flat out vec4 v_edge[3];
void main() {
  v_world = a_position;
  v_pattern = a_pattern;
  int k = gl_VertexID % 3;
  v_bary = vec3(k == 0, k == 1, k == 2);
  v_open = a_open;
  v_normal = a_normal;
  v_face = a_face;
  v_edge[0] = a_edge0;
  v_edge[1] = a_edge1;
  v_edge[2] = a_edge2;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
