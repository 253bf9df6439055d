#version 330 core
// The ground takes the background's colour, so it has no edge or horizon; only the sheet's contact
// shadow shows on it, read from the blurred shadow map over the square u_shadow_min .. u_shadow_max
// (the ground is drawn over that square alone, and the map is 0 at its border).
in vec2 v_xy;
uniform vec3 u_color;
uniform float u_strength;
uniform sampler2D u_shadow;
uniform vec2 u_shadow_min;
uniform vec2 u_shadow_max;
out vec4 frag_color;
void main() {
  vec2 uv = (v_xy - u_shadow_min) / (u_shadow_max - u_shadow_min);
  float inside = step(0.0, uv.x) * step(uv.x, 1.0) * step(0.0, uv.y) * step(uv.y, 1.0);
  float s = texture(u_shadow, clamp(uv, 0.0, 1.0)).r * inside;
  frag_color = vec4(u_color * (1.0 - u_strength * s), 1.0);
}
