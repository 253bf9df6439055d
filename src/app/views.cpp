// The studio's two views: cameras, layout, projection between window pixels and the views, drawing.
#include "app/studio.h"
#include "core/sheet/geometry.h"
#include "core/sheet/pieces.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

// What the sheet view shows: the mesh on screen and the contour where it is drawn.
std::vector<Vec3> shown_points(const App& a) {
  std::vector<Vec3> x = shown_contour(a);
  for (const Piece& p : a.scene.pieces) x.insert(x.end(), p.contour.begin(), p.contour.end());  // before their fold
  if (a.have_result) {
    const FoldMesh& m = shown_mesh(a);
    x.insert(x.end(), m.position.begin(), m.position.end());
  }
  return x;
}

Eigen::AlignedBox3d bounds3(const App& a) {
  Eigen::AlignedBox3d b;
  for (const auto& p : shown_points(a)) b.extend(p);
  return b;
}

mat4 view_proj3(const App& a, float aspect) {
  vec3 dir(std::cos(a.cam3.pitch) * std::cos(a.cam3.yaw), std::cos(a.cam3.pitch) * std::sin(a.cam3.yaw),
           std::sin(a.cam3.pitch));
  vec3 eye = a.cam3.target + dir * a.cam3.distance;
  mat4 V = glm::lookAt(eye, a.cam3.target, vec3(0, 0, 1));
  mat4 P = glm::perspective(glm::radians(40.0f), aspect, 0.01f * a.cam3.distance, 100.0f * a.cam3.distance);
  return P * V;
}

vec3 eye3(const App& a) {
  vec3 dir(std::cos(a.cam3.pitch) * std::cos(a.cam3.yaw), std::cos(a.cam3.pitch) * std::sin(a.cam3.yaw),
           std::sin(a.cam3.pitch));
  return a.cam3.target + dir * a.cam3.distance;
}

mat4 view_proj2(const App& a, float aspect) {
  float h = a.cam2.half_height, w = h * aspect;
  return glm::ortho(a.cam2.center.x - w, a.cam2.center.x + w, a.cam2.center.y - h, a.cam2.center.y + h, -10.0f, 10.0f);
}

// The sheet view keeps its direction and fills with the sheet: the target at the middle of the
// sheet's extent across the view, the distance the least at which every shown point is inside the
// view with a small margin. The pattern view fits the pattern's box.
void frame_all(App& a) {
  frame_sheet(a, a.rect3.w / std::max(1.0f, a.rect3.h), 0.92f);
  const Eigen::AlignedBox2d p = pattern_box(a.scene);  // every piece
  if (!p.isEmpty()) {
    a.cam2.center = vec2(float(p.center().x()), float(p.center().y()));
    float aspect = a.rect2.w / std::max(1.0f, a.rect2.h);
    a.cam2.half_height = 0.6f * std::max(float(p.sizes().y()), float(p.sizes().x()) / std::max(0.2f, aspect));
    a.grid_spacing = std::pow(10.0f, std::floor(std::log10(std::max(1e-6f, float(p.diagonal().norm()))))) / 10.0f;
  }
}

void frame_sheet(App& a, float aspect, float margin) { frame_points(a, shown_points(a), aspect, margin); }

void frame_points(App& a, const std::vector<Vec3>& pts, float aspect, float margin) {
  if (!pts.empty()) {
    const vec3 dir(std::cos(a.cam3.pitch) * std::cos(a.cam3.yaw), std::cos(a.cam3.pitch) * std::sin(a.cam3.yaw),
                   std::sin(a.cam3.pitch));
    vec3 side = glm::cross(-dir, vec3(0, 0, 1));
    side = glm::length(side) > 1e-6f ? glm::normalize(side) : vec3(1, 0, 0);
    const vec3 up = glm::cross(side, -dir);
    const float tan_v = std::tan(glm::radians(20.0f)) * margin;
    const float tan_h = tan_v * aspect;
    float lo_x = 1e30f, hi_x = -1e30f, lo_y = 1e30f, hi_y = -1e30f, lo_z = 1e30f, hi_z = -1e30f;
    for (const Vec3& p : pts) {
      const vec3 q = to_glm(p);
      lo_x = std::min(lo_x, glm::dot(q, side)), hi_x = std::max(hi_x, glm::dot(q, side));
      lo_y = std::min(lo_y, glm::dot(q, up)), hi_y = std::max(hi_y, glm::dot(q, up));
      lo_z = std::min(lo_z, glm::dot(q, dir)), hi_z = std::max(hi_z, glm::dot(q, dir));
    }
    a.cam3.target = side * (0.5f * (lo_x + hi_x)) + up * (0.5f * (lo_y + hi_y)) + dir * (0.5f * (lo_z + hi_z));
    float distance = 0;
    for (const Vec3& p : pts) {
      const vec3 q = to_glm(p) - a.cam3.target;
      const float z = glm::dot(q, dir);
      distance = std::max({distance, z + std::abs(glm::dot(q, side)) / tan_h, z + std::abs(glm::dot(q, up)) / tan_v});
    }
    a.cam3.distance = std::max(1e-3f, distance);
  }
}

// The 3D camera above the sheet's mean plane (the side the pattern is seen unmirrored from), tilted 30
// degrees so the pattern's y axis points up on screen and its x axis right, as in the pattern view.
void view_from_sheet(App& a) {
  if (a.scene.pattern.size() < 3) return;
  std::vector<Vec2> p2(a.scene.pattern.begin(), a.scene.pattern.end());
  std::vector<Vec3> p3(a.scene.contour.begin(), a.scene.contour.end());
  const RigidFit fit = fit_rigid(p2, p3);
  const Vec3 ex = fit.rotation.col(0), ey = fit.rotation.col(1), n = fit.rotation.col(2);
  const Vec3 d = (std::cos(0.52) * n - std::sin(0.52) * ey).normalized();  // from the target to the eye
  a.cam3.pitch = float(std::clamp(std::asin(std::clamp(d.z(), -1.0, 1.0)), -1.45, 1.45));
  const double h = std::hypot(d.x(), d.y());
  a.cam3.yaw = h > 0.05 ? float(std::atan2(d.y(), d.x())) : float(std::atan2(-ex.x(), ex.y()) - 1.5708);
  frame_all(a);
}

// Frames the point (or the contour edge) a message names, selects it and turns the error colours on.
void show_message(App& a, const Message& m) {
  const int n = int(a.scene.contour.size());
  if (m.index < 0 || m.index >= n) return;
  const int i = m.index, j = (i + 1) % n;
  const bool edge = m.code == "stretched_edge" || m.text.find("contour edge") != std::string::npos;
  const Vec3 p3 = edge ? Vec3(0.5 * (a.scene.contour[i] + a.scene.contour[j])) : a.scene.contour[i];
  const Vec2 p2 = edge ? Vec2(0.5 * (a.scene.pattern[i] + a.scene.pattern[j])) : a.scene.pattern[i];
  frame_all(a);
  a.cam3.target = to_glm(p3);
  a.cam3.distance *= 0.4f;
  a.cam2.center = vec2(float(p2.x()), float(p2.y()));
  a.cam2.half_height *= 0.4f;
  a.selection.points = edge ? std::set<int>{i, j} : std::set<int>{i};
  a.show_error = true;
  a.mesh_dirty = true;
}

bool set_camera(App& a, const std::string& name) {
  if (name == "front") { a.cam3.yaw = -1.5708f; a.cam3.pitch = 0.0f; }
  else if (name == "back") { a.cam3.yaw = 1.5708f; a.cam3.pitch = 0.0f; }
  else if (name == "left") { a.cam3.yaw = 3.1416f; a.cam3.pitch = 0.0f; }
  else if (name == "right") { a.cam3.yaw = 0.0f; a.cam3.pitch = 0.0f; }
  else if (name == "top") { a.cam3.yaw = -1.5708f; a.cam3.pitch = 1.55f; }
  else if (name == "iso") { a.cam3.yaw = -0.9f; a.cam3.pitch = 0.6f; }
  else if (name == "sheet") { view_from_sheet(a); }
  else {
    float y, p;
    if (std::sscanf(name.c_str(), "%f,%f", &y, &p) != 2) return false;
    a.cam3.yaw = glm::radians(y);
    a.cam3.pitch = glm::radians(std::clamp(p, -89.0f, 89.0f));
  }
  return true;
}

// The sheet's image (if one is loaded) on texture unit 0, mapped through the pattern as in a textured
// OBJ export: the uniforms the working and the presentation sheet shaders share.
void bind_sheet_image(const App& a, GLuint program) {
  glUniform1i(glGetUniformLocation(program, "u_use_image"), a.image.get() ? 1 : 0);
  glUniform1i(glGetUniformLocation(program, "u_image"), 0);
  glUniform2f(glGetUniformLocation(program, "u_uv_offset"), a.uv_offset.x, a.uv_offset.y);
  glUniform1f(glGetUniformLocation(program, "u_uv_scale"), a.uv_scale);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, a.image.get());
}

// `scale`: pixels per window pixel (screenshots at 2x and 4x keep lines and points their look).
void draw_view(App& a, bool flat, const mat4& vp, const vec3& eye, int px, int py, int pw, int ph, float scale, bool markers) {
  if (!flat && a.presentation.enabled) {
    draw_presentation(a, vp, eye, px, py, pw, ph, scale, markers);
    return;
  }
  glViewport(px, py, pw, ph);
  glEnable(GL_SCISSOR_TEST);
  glScissor(px, py, pw, ph);
  glClearColor(flat ? 0.93f : 0.78f, flat ? 0.93f : 0.8f, flat ? 0.92f : 0.84f, 1);
  // The pattern is flat: drawn in order (sheet, lines, points) without a depth buffer. On a software
  // renderer every pass over the pixels counts.
  glClear(flat ? GL_COLOR_BUFFER_BIT : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  if (flat) glDisable(GL_DEPTH_TEST);
  else glEnable(GL_DEPTH_TEST);
  glUseProgram(a.shaders.sheet.get());
  GLuint sp = a.shaders.sheet.get();
  glUniformMatrix4fv(glGetUniformLocation(sp, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
  glUniform3f(glGetUniformLocation(sp, "u_eye"), eye.x, eye.y, eye.z);
  vec3 light = glm::normalize(eye - a.cam3.target + vec3(0.3f, 0.2f, 1.0f) * a.cam3.distance);
  glUniform3f(glGetUniformLocation(sp, "u_light_dir"), light.x, light.y, light.z);
  glUniform1f(glGetUniformLocation(sp, "u_grid_spacing"), a.grid_spacing);
  glUniform1f(glGetUniformLocation(sp, "u_error_mix"), a.show_error ? 0.85f : 0.0f);
  glUniform1i(glGetUniformLocation(sp, "u_flat"), flat ? 1 : 0);
  glUniform1f(glGetUniformLocation(sp, "u_line_width"), kLineWidth * scale);
  glUniform1f(glGetUniformLocation(sp, "u_grid_strength"), a.show_grid ? 0.35f : 0.0f);
  bind_sheet_image(a, sp);
  (flat ? a.sheet2d : a.sheet3d).draw(GL_TRIANGLES);
  GLuint lp = a.shaders.line.get();
  glUseProgram(lp);
  glUniformMatrix4fv(glGetUniformLocation(lp, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
  glUniform2f(glGetUniformLocation(lp, "u_viewport"), float(pw), float(ph));
  glUniform1f(glGetUniformLocation(lp, "u_width"), kLineWidth * scale);
  if (flat) {
    glUniform1f(glGetUniformLocation(lp, "u_width"), 1.2f * scale);
    a.flat2d.draw();
    glUniform1f(glGetUniformLocation(lp, "u_width"), kLineWidth * scale);
    a.lines2d.draw();
    glUniform1f(glGetUniformLocation(lp, "u_width"), 0.9f * scale);
    a.curved2d.draw();
  }
  glUniform1f(glGetUniformLocation(lp, "u_width"), 4.0f * scale);
  (flat ? a.flagged2d : a.flagged3d).draw();
  if (markers) draw_markers(a, flat, vp, ph, scale);
  glDisable(GL_DEPTH_TEST);
}

void draw_markers(App& a, bool flat, const mat4& vp, int ph, float scale) {
  GLuint pp = a.shaders.point.get();
  glUseProgram(pp);
  glUniformMatrix4fv(glGetUniformLocation(pp, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
  // Point markers shrink when the sheet is small on screen (zoomed far out), down to a third.
  float extent = 0;  // the sheet's size in this view, pixels
  if (flat) {
    const Eigen::AlignedBox2d b = pattern_box(a.scene);
    extent = float(b.diagonal().norm()) / (2 * a.cam2.half_height) * float(ph) / scale;
  } else {
    extent = float(bounds3(a).diagonal().norm()) / (2 * a.cam3.distance * std::tan(glm::radians(20.0f))) * float(ph) / scale;
  }
  glUniform1f(glGetUniformLocation(pp, "u_size"), 11.0f * scale * std::clamp(extent / 350.0f, 0.35f, 1.0f));
  glEnable(GL_PROGRAM_POINT_SIZE);
  (flat ? a.points2d : a.points3d).draw(GL_POINTS);
}

void layout_views(App& a) {
  glfwGetFramebufferSize(a.window, &a.width, &a.height);
  float x0 = kPanelWidth, w = std::max(100.0f, a.width - kPanelWidth);
  a.rect2 = {x0, 0, w * a.split, float(a.height)};
  a.rect3 = {x0 + w * a.split, 0, w * (1 - a.split), float(a.height)};
}

void draw_views(App& a, int scale, const std::function<void(int)>& after_view) {
  auto gl_rect = [&](const Rect& r) { return std::array<int, 4>{int(r.x * scale), int((a.height - r.y - r.h) * scale), int(r.w * scale), int(r.h * scale)}; };
  auto r2 = gl_rect(a.rect2), r3 = gl_rect(a.rect3);
  draw_view(a, true, view_proj2(a, a.rect2.w / a.rect2.h), vec3(a.cam2.center, 5.0f), r2[0], r2[1], r2[2], r2[3]);
  if (after_view) after_view(0);
  draw_view(a, false, view_proj3(a, a.rect3.w / a.rect3.h), eye3(a), r3[0], r3[1], r3[2], r3[3]);
  if (after_view) after_view(1);
}

vec2 project(const mat4& vp, const Rect& r, const vec3& p) {
  vec4 c = vp * vec4(p, 1);
  if (c.w <= 0) return vec2(-1e9f);
  vec2 ndc = vec2(c) / c.w;
  return vec2(r.x + (ndc.x * 0.5f + 0.5f) * r.w, r.y + (0.5f - ndc.y * 0.5f) * r.h);
}

std::vector<Vec3> shown_contour(const App& a) {
  std::vector<Vec3> contour = a.scene.contour;
  if (a.have_result && a.result.crease_pattern.solved) {
    const Scene& F = a.result.crease_pattern.folded_frame;
    for (size_t i = 0, j = 0; i < contour.size() && j < F.pattern.size(); ++j)
      if (F.pattern[j] == a.scene.pattern[i]) contour[i++] = F.contour[j];
  }
  const Timeline& T = a.timeline;
  if (T.showing && T.animation && T.animation->contour_vertex.size() == contour.size())
    for (size_t i = 0; i < contour.size(); ++i) contour[i] = T.frame.position[T.animation->contour_vertex[i]];
  return contour;
}

std::vector<Vec2> screen_points(const App& a, ViewId v) {
  std::vector<Vec2> s;
  if (v == ViewId::Pattern) {
    mat4 vp = view_proj2(a, a.rect2.w / a.rect2.h);
    for (const auto& p : a.scene.pattern) {
      vec2 q = project(vp, a.rect2, vec3(float(p.x()), float(p.y()), 0));
      s.emplace_back(q.x, q.y);
    }
  } else {
    mat4 vp = view_proj3(a, a.rect3.w / a.rect3.h);
    for (const auto& p : shown_contour(a)) {
      vec2 q = project(vp, a.rect3, to_glm(p));
      s.emplace_back(q.x, q.y);
    }
  }
  return s;
}

std::vector<Vec2> anchor_screen_points(const App& a, ViewId v) {
  std::vector<Vec2> s;
  const bool pattern = v == ViewId::Pattern;
  const mat4 vp = pattern ? view_proj2(a, a.rect2.w / a.rect2.h) : view_proj3(a, a.rect3.w / a.rect3.h);
  for (const Anchor& k : a.scene.anchors) {
    const vec2 q = pattern ? project(vp, a.rect2, vec3(float(k.pattern.x()), float(k.pattern.y()), 0))
                           : project(vp, a.rect3, to_glm(k.position));
    s.emplace_back(q.x, q.y);
  }
  return s;
}

// Ray through a window pixel of the 3D view.
void ray3(const App& a, vec2 m, vec3& origin, vec3& dir) {
  mat4 inv = glm::inverse(view_proj3(a, a.rect3.w / a.rect3.h));
  vec2 ndc((m.x - a.rect3.x) / a.rect3.w * 2 - 1, 1 - (m.y - a.rect3.y) / a.rect3.h * 2);
  vec4 n = inv * vec4(ndc, -1, 1), f = inv * vec4(ndc, 1, 1);
  origin = vec3(n) / n.w;
  dir = glm::normalize(vec3(f) / f.w - origin);
}

vec2 to_pattern(const App& a, vec2 m) {
  mat4 inv = glm::inverse(view_proj2(a, a.rect2.w / a.rect2.h));
  vec2 ndc((m.x - a.rect2.x) / a.rect2.w * 2 - 1, 1 - (m.y - a.rect2.y) / a.rect2.h * 2);
  return vec2(inv * vec4(ndc, 0, 1));
}

}  // namespace paperfold::app
