#version 330 core
in vec4 v_color;
out vec4 frag_color;
void main() {
  vec2 c = gl_PointCoord * 2.0 - 1.0;
  float r = dot(c, c);
  if (r > 1.0) discard;
  frag_color = vec4(r > 0.55 ? vec3(0.1) : v_color.rgb, v_color.a);
}
