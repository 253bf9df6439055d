#version 330 core
// Paper-like shading: two-sided diffuse + soft ambient, a grid and optionally an image mapped through
// the pattern coordinates (stretch shows as distortion; the image spans the pattern's bounding square
// as in a textured OBJ export), optional per-triangle error colour blended in, and the triangle's
// edge lines (creases, outline, new folds, wireframe) drawn about u_line_width pixels wide: 0.7 of it
// on each side of a shared edge (a mountain seen from the front shows one side only), the whole width
// inside an outline edge.
in vec3 v_world;
in vec2 v_pattern;
in vec3 v_bary;
flat in vec3 v_color;
flat in vec3 v_normal;  // unit face normal, computed once per triangle on upload
flat in vec4 v_edge[3];
uniform vec3 u_eye;
uniform vec3 u_light_dir;
uniform float u_grid_spacing;
uniform float u_error_mix;   // 0: paper only, 1: error colours only
uniform int u_flat;          // 1 in the 2D pattern view (no lighting)
uniform float u_line_width;  // pixels
uniform float u_grid_strength;  // 0: no grid lines
uniform int u_use_image;
uniform sampler2D u_image;
uniform vec2 u_uv_offset;    // uv = (pattern - u_uv_offset) / u_uv_scale
uniform float u_uv_scale;
out vec4 frag_color;
void main() {
  vec3 n = v_normal;
  bool back = dot(n, u_eye - v_world) < 0.0;
  if (back) n = -n;
  vec3 paper = back ? vec3(0.86, 0.83, 0.74) : vec3(0.97, 0.95, 0.89);
  if (u_use_image == 1) paper = texture(u_image, (v_pattern - u_uv_offset) / u_uv_scale).rgb * (back ? 0.85 : 1.0);
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float light = u_flat == 1 ? 1.0 : 0.35 + 0.65 * diffuse;
  // Grid lines every u_grid_spacing pattern units, antialiased by screen-space derivatives.
  vec2 g = v_pattern / u_grid_spacing;
  vec2 w = fwidth(g);
  vec2 line = smoothstep(vec2(0.0), 1.5 * w, abs(fract(g - 0.5) - 0.5));
  float grid = 1.0 - (1.0 - min(line.x, line.y)) * u_grid_strength;
  vec3 color = mix(paper * grid, v_color, u_error_mix) * light;
  // Edge lines: pixels to each drawn edge, the nearest one wins.
  vec3 px = v_bary / max(fwidth(v_bary), vec3(1e-6));
  float cover = 0.0;
  vec3 edge_color = vec3(0.0);
  for (int k = 0; k < 3; ++k) {
    if (v_edge[k].a <= 0.0) continue;
    float half_width = u_line_width * (v_edge[k].a > 1.5 ? 1.0 : 0.7);
    float c = 1.0 - smoothstep(half_width - 0.5, half_width + 0.5, px[k]);
    if (c > cover) { cover = c; edge_color = v_edge[k].rgb; }
  }
  frag_color = vec4(mix(color, edge_color, cover), 1.0);
}
