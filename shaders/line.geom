#version 330 core
// Expands each line segment into a screen-space quad u_width pixels wide (core profile has no wide lines).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 g_color[];
out vec4 f_color;
uniform vec2 u_viewport;
uniform float u_width;
void main() {
  vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position;
  vec2 s0 = p0.xy / p0.w * u_viewport, s1 = p1.xy / p1.w * u_viewport;
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 n = len > 1e-6 ? vec2(-d.y, d.x) / len : vec2(0.0, 1.0);
  vec2 off = n * u_width / u_viewport;
  f_color = g_color[0]; gl_Position = vec4(p0.xy + off * p0.w, p0.z - 1e-4 * p0.w, p0.w); EmitVertex();
  f_color = g_color[0]; gl_Position = vec4(p0.xy - off * p0.w, p0.z - 1e-4 * p0.w, p0.w); EmitVertex();
  f_color = g_color[1]; gl_Position = vec4(p1.xy + off * p1.w, p1.z - 1e-4 * p1.w, p1.w); EmitVertex();
  f_color = g_color[1]; gl_Position = vec4(p1.xy - off * p1.w, p1.z - 1e-4 * p1.w, p1.w); EmitVertex();
  EndPrimitive();
}
