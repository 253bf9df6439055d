#version 330 core
// Thick lines (creases, folds, contour, wireframe) without a geometry shader: each segment arrives as
// two triangles whose six vertices all carry both ends; a_corner = (which end, which side) pushes the
// vertex u_width pixels across the segment's screen direction (core profile has no wide lines).
layout(location = 0) in vec3 a_p;
layout(location = 1) in vec3 a_q;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec2 a_corner;
uniform mat4 u_view_proj;
uniform vec2 u_viewport;
uniform float u_width;
out vec4 f_color;
void main() {
  vec4 p0 = u_view_proj * vec4(a_p, 1.0), p1 = u_view_proj * vec4(a_q, 1.0);
  vec2 s0 = p0.xy / p0.w * u_viewport, s1 = p1.xy / p1.w * u_viewport;
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 n = len > 1e-6 ? vec2(-d.y, d.x) / len : vec2(0.0, 1.0);
  vec2 off = n * (a_corner.y * u_width) / u_viewport;
  vec4 c = a_corner.x < 0.5 ? p0 : p1;
  f_color = a_color;
  gl_Position = vec4(c.xy + off * c.w, c.z - 1e-4 * c.w, c.w);
}
