#version 330 core
// Paper under soft studio light: a front and a back colour (or the sheet's image), a sky that is
// brighter from above, dimmed by the baked ambient occlusion of the side seen, and one key light.
// Creases and the outline are drawn as thin lines a little darker than the paper, their width in
// pixels (times the export scale) and antialiased by screen-space derivatives, so they stay crisp
// at any resolution.
in vec3 v_world;
in vec2 v_pattern;
in vec3 v_bary;
in vec2 v_open;
in vec3 v_normal;
flat in vec3 v_face;
flat in vec4 v_edge[3];
uniform vec3 u_eye;
uniform vec3 u_key_dir;
uniform vec3 u_front;
uniform vec3 u_back;
uniform float u_occlusion;   // 0: none, 1: the baked occlusion in full
uniform float u_line_width;  // pixels
uniform int u_use_image;
uniform sampler2D u_image;
uniform vec2 u_uv_offset;
uniform float u_uv_scale;
out vec4 frag_color;
void main() {
  bool back = dot(v_face, u_eye - v_world) < 0.0;
  vec3 n = normalize(v_normal);
  if (dot(n, v_face) < 0.0) n = -n;
  if (back) n = -n;
  vec3 albedo = back ? u_back : u_front;
  if (u_use_image == 1 && !back) albedo = texture(u_image, (v_pattern - u_uv_offset) / u_uv_scale).rgb;
  float open = mix(1.0, clamp(back ? v_open.y : v_open.x, 0.0, 1.0), u_occlusion);
  float sky = mix(0.62, 1.0, 0.5 + 0.5 * n.z) * open;
  float key = max(dot(n, u_key_dir), 0.0) * mix(0.5, 1.0, open);
  vec3 color = albedo * (0.62 * sky + 0.48 * key);
  vec3 px = v_bary / max(fwidth(v_bary), vec3(1e-6));
  float cover = 0.0;
  float shade = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (v_edge[k].a <= 0.0) continue;
    float half_width = u_line_width * (v_edge[k].a > 1.5 ? 1.0 : 0.5);
    float c = 1.0 - smoothstep(half_width - 0.5, half_width + 0.5, px[k]);
    if (c > cover) { cover = c; shade = v_edge[k].r; }
  }
  frag_color = vec4(mix(color, color * shade, cover), 1.0);
}
