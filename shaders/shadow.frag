#version 330 core
// Darkness falls off with the height above the ground (paper that touches it casts the darkest
// shadow); the map keeps the darkest value over each texel (blending with GL_MAX).
in float v_height;
out vec4 frag_color;
void main() {
  float d = 1.0 - clamp(v_height, 0.0, 1.0);
  frag_color = vec4(d * d, 0.0, 0.0, 1.0);
}
