#version 330 core
// A separable Gaussian blur along u_step (one texel across or down, times the spread), 13 taps.
in vec2 v_uv;
uniform sampler2D u_source;
uniform vec2 u_step;
out vec4 frag_color;
void main() {
  float w[7] = float[](0.1596, 0.1473, 0.1159, 0.0776, 0.0443, 0.0215, 0.0089);
  vec4 sum = texture(u_source, v_uv) * w[0];
  for (int i = 1; i < 7; ++i) {
    sum += texture(u_source, v_uv + float(i) * u_step) * w[i];
    sum += texture(u_source, v_uv - float(i) * u_step) * w[i];
  }
  frag_color = sum;
}
