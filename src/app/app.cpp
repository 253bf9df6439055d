// The studio. One App struct holds all state; the loop is Dear ImGui's example_glfw_opengl3 shape:
// poll, new frame, build UI, render, swap; shutdown in reverse.
#include "app/app.h"


#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <stb_image_write.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <iostream>
#include <optional>
#include <set>
#include <string_view>
#include <unordered_map>

#include "app/worker.h"
#include "editor/editor.h"
#include "io/image.h"
#include "io/mesh_formats.h"
#include "io/scene_json.h"
#include "render/render.h"

namespace paperfold::assets {
std::size_t count();
const char* name_at(std::size_t i);
std::string_view find(std::string_view name);
}  // namespace paperfold::assets

namespace paperfold::app {
namespace {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

constexpr float kPanelWidth = 340;
constexpr float kLineWidth = 2.5f;
constexpr std::chrono::microseconds kFoldWait{4000};  // how long a frame waits for a fold it asked for  // pixels: mesh edges and fold lines in both views

struct Camera3D {
  float yaw = 0.8f, pitch = 0.55f, distance = 5.0f;
  vec3 target{0.0f};
};
struct Camera2D {
  vec2 center{0.0f};
  float half_height = 1.5f;  // pattern units from centre to top edge
};
enum class ViewId { None, Pattern, Sheet };

struct Rect {
  float x = 0, y = 0, w = 1, h = 1;  // window pixels, y down
  bool contains(vec2 p) const { return p.x >= x && p.x < x + w && p.y >= y && p.y < y + h; }
};

struct DragState {
  ViewId view = ViewId::None;
  std::optional<editor::ContourDrag> contour;
  Scene pattern_start;
  std::vector<int> grabbed;
  vec3 plane_point{0}, plane_normal{0, 0, 1}, start_hit{0};
  vec2 start_pattern{0};
  bool boxing = false;
  vec2 box_start{0}, box_end{0};
  bool orbit = false, pan = false;
  vec2 last_mouse{0};
  bool was_left = false, was_right = false, was_middle = false;  // button states of the last frame
};

// What the point buffers were last built from; they are rebuilt only when it changes.
struct PointsKey {
  std::vector<Vec2> pattern;
  std::vector<Vec3> contour;
  std::set<int> selected, pinned;
  int hovered = -1;
  float flag_tolerance = 0;
  bool operator==(const PointsKey&) const = default;
};

struct App {
  GLFWwindow* window = nullptr;
  render::Shaders shaders;
  render::VertexStream sheet3d, sheet2d, points3d, points2d;
  render::LineStream lines2d, flagged3d, flagged2d;  // the 3D view's mesh edges are drawn by the sheet shader
  MeshStats shown_stats;        // statistics of the mesh on screen, computed once per new mesh
  PointsKey points_key;         // inputs of the point buffers last uploaded

  Scene scene;                 // what the user edits
  std::uint64_t shown_job = 0;  // worker job id of the mesh on screen
  bool fold_requested = false;  // a fold was asked for since the last frame was drawn
  std::string scene_path;      // where Save writes
  char path_buffer[512] = {0};
  char export_buffer[512] = "sheet.glb";
  char image_buffer[512] = {0};
  render::Texture image;     // the sheet's image, if one is loaded (else paper and the grid)
  std::string image_path;    // its file, also the texture of a textured OBJ export
  bool show_grid = true;
  vec2 uv_offset{0.0f};      // uv = (pattern - uv_offset) / uv_scale, as in a textured OBJ export
  float uv_scale = 1;
  bool export_textured = false;
  bool draft_while_dragging = true;  // straight folds only during a drag, the full fold on release
  FoldOptions options;
  FoldWorker worker;
  FoldResult result;           // last good result (full depth)
  FoldMesh level_mesh;         // mesh of stepper.level when below depth
  bool have_result = false;
  bool mesh_dirty = true;      // GPU buffers of the sheet need a rebuild
  std::vector<Message> messages;
  std::string status;
  bool unsaved = false;

  editor::Selection selection;
  editor::History history;
  editor::LevelStepper stepper;
  editor::DragMode drag_mode = editor::DragMode::LengthPreserving;
  std::set<int> pinned;
  int hovered = -1;
  DragState drag;

  Camera3D cam3;
  Camera2D cam2;
  float split = 0.5f;  // share of the view area given to the pattern view
  bool splitter_drag = false;
  Rect rect2, rect3;

  bool wireframe = false, show_creases = true, show_error = false, show_folds2d = true;
  float error_max = 0.02f;
  float flag_tolerance = 0.01f;  // contour edges whose 3D length is off their pattern length by more are flagged
  float grid_spacing = 0.1f;
  int shot_scale = 1, shot_target = 0;  // 0 window, 1 pattern view, 2 sheet view
  std::string last_shot;
  int shot_counter = 0;
  int width = 1400, height = 800;
  double last_time = 0;
  std::string shot_dir = ".";
  std::vector<std::pair<int, int>> key_presses;  // (key, mods) since the last frame
  // What waits for an answer to "unsaved changes": quitting, or opening a file or an example.
  enum class Pending { None, Quit, OpenFile, OpenExample } pending = Pending::None;
  std::string pending_target;
  bool quit = false;
  // --bench-drag's stage breakdown: when set, frame() waits for the GL work of each stage and adds
  // its milliseconds here (CPU panel + upload, pattern view, sheet view, ImGui draw).
  std::array<double, 4>* stage_ms = nullptr;
};

// ---------- helpers ----------

vec3 to_glm(const Vec3& v) { return vec3(float(v.x()), float(v.y()), float(v.z())); }

vec3 colormap(float t) {  // blue -> cyan -> yellow -> red
  t = std::clamp(t, 0.0f, 1.0f);
  const vec3 c[4] = {{0.15f, 0.3f, 0.9f}, {0.1f, 0.85f, 0.9f}, {0.95f, 0.9f, 0.15f}, {0.9f, 0.15f, 0.1f}};
  float s = t * 3;
  int i = std::min(2, int(s));
  return glm::mix(c[i], c[i + 1], s - i);
}

vec3 level_color(int level) {
  float h = std::fmod(level * 0.61803f, 1.0f) * 6;
  int i = int(h);
  float f = h - i;
  vec3 rgb[6] = {{1, f, 0}, {1 - f, 1, 0}, {0, 1, f}, {0, 1 - f, 1}, {f, 0, 1}, {1, 0, 1 - f}};
  return rgb[i % 6] * 0.85f;
}

const FoldMesh& shown_mesh(const App& a) {
  return (a.stepper.level < a.stepper.depth && !a.level_mesh.triangles.empty()) ? a.level_mesh : a.result.mesh;
}

Eigen::AlignedBox3d bounds3(const App& a) {
  Eigen::AlignedBox3d b;
  for (const auto& p : a.scene.contour) b.extend(p);
  if (a.have_result)
    for (const auto& p : a.result.mesh.position) b.extend(p);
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

void frame_all(App& a) {
  auto b = bounds3(a);
  if (!b.isEmpty()) {
    a.cam3.target = to_glm(b.center());
    a.cam3.distance = std::max(0.1f, float(b.diagonal().norm()) * 2.4f);
  }
  Eigen::AlignedBox2d p;
  for (const auto& q : a.scene.pattern) p.extend(q);
  if (!p.isEmpty()) {
    a.cam2.center = vec2(float(p.center().x()), float(p.center().y()));
    float aspect = a.rect2.w / std::max(1.0f, a.rect2.h);
    a.cam2.half_height = 0.6f * std::max(float(p.sizes().y()), float(p.sizes().x()) / std::max(0.2f, aspect));
    a.grid_spacing = std::pow(10.0f, std::floor(std::log10(std::max(1e-6f, float(p.diagonal().norm()))))) / 10.0f;
  }
}

bool set_camera(App& a, const std::string& name) {
  if (name == "front") { a.cam3.yaw = -1.5708f; a.cam3.pitch = 0.0f; }
  else if (name == "back") { a.cam3.yaw = 1.5708f; a.cam3.pitch = 0.0f; }
  else if (name == "left") { a.cam3.yaw = 3.1416f; a.cam3.pitch = 0.0f; }
  else if (name == "right") { a.cam3.yaw = 0.0f; a.cam3.pitch = 0.0f; }
  else if (name == "top") { a.cam3.yaw = -1.5708f; a.cam3.pitch = 1.55f; }
  else if (name == "iso") { a.cam3.yaw = -0.9f; a.cam3.pitch = 0.6f; }
  else {
    float y, p;
    if (std::sscanf(name.c_str(), "%f,%f", &y, &p) != 2) return false;
    a.cam3.yaw = glm::radians(y);
    a.cam3.pitch = glm::radians(std::clamp(p, -89.0f, 89.0f));
  }
  return true;
}

// Imported files (.fold, .svg) are saved as a scene next to them, never over the original.
std::string save_path_for(const std::string& opened) {
  const bool scene = opened.size() >= 5 && opened.compare(opened.size() - 5, 5, ".json") == 0;
  return scene ? opened : opened + ".json";
}

// Folds the current scene off the UI thread. A draft (while a drag is in progress, when the panel's
// "draft while dragging" is on) uses straight folds only, which is several times cheaper on bent
// sheets; releasing the drag asks for the full fold.
std::uint64_t request_fold(App& a, bool draft = false) {
  FoldOptions o = a.options;
  if (draft && a.draft_while_dragging) o.curved_folds = o.kinked_folds = false;
  FoldJob job{a.scene, o, a.stepper.level < a.stepper.depth ? a.stepper.level : -1};
  a.fold_requested = true;
  return a.worker.submit(std::move(job));
}

void set_scene(App& a, const Scene& s, const std::string& path) {
  a.scene = s;
  a.options = s.settings;
  a.scene_path = path;
  std::snprintf(a.path_buffer, sizeof a.path_buffer, "%s", path.c_str());
  a.history = {};
  a.selection.clear();
  a.pinned.clear();
  a.have_result = false;
  a.stepper = {};
  a.unsaved = false;
  request_fold(a);
}

// Moves the result of the worker onto the screen; a failed fold keeps the last good mesh.
void collect(App& a) {
  auto out = a.worker.take();
  if (!out) return;
  if (!out->result.ok) {
    a.messages = out->result.errors;
    a.status = "kept the last good mesh";
    return;
  }
  a.messages = out->result.warnings;
  a.status.clear();
  a.result = std::move(out->result);
  a.level_mesh = std::move(out->level_mesh);
  a.have_result = true;
  a.shown_job = out->id;
  a.stepper.set_depth(a.result.depth);
  a.mesh_dirty = true;  // a new mesh arrived: the sheet buffers are rebuilt once, here only
}

// ---------- drawing ----------

void push_line(std::vector<float>& v, const vec3& p, const vec3& q, const vec4& c) {
  for (const vec3& x : {p, q}) v.insert(v.end(), {x.x, x.y, x.z, c.r, c.g, c.b, c.a});
}

// Rebuilds the sheet and line buffers from the shown mesh (only when a new mesh arrived). In the 3D
// view the mesh's edge lines (creases, boundary, the level's new folds, error colours, wireframe) are
// drawn by the sheet shader itself, from three edge colours per triangle: no separate line geometry,
// which a software rasteriser pays for by the length of every thin quad.
void upload_mesh(App& a) {
  const FoldMesh& M = shown_mesh(a);
  const int level = a.stepper.level;
  const auto& splits = a.result.tree.splits;
  // Per edge: its colour in the 3D view (alpha 0: not drawn, 1: drawn) and its lines in the pattern view.
  std::vector<vec4> edge_color(M.edges.size(), vec4(0.0f));
  std::vector<float> l2;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    const auto [u, v] = M.edges[e];
    vec3 pu(float(M.pattern[u].x()), float(M.pattern[u].y()), 0), pv(float(M.pattern[v].x()), float(M.pattern[v].y()), 0);
    const int s = M.edge_split[e];
    const EdgeClass c = M.edge_class[e];
    const bool new_fold = s >= 0 && s < int(splits.size()) && splits[s].level == level && level < a.stepper.depth;
    vec4& col = edge_color[e];
    if (new_fold) {
      col = vec4(1.0f, 0.85f, 0.0f, 1);
      push_line(l2, pu, pv, col);
      continue;
    }
    if (a.show_error) {
      col = vec4(colormap(float(M.edge_rel_error[e] / std::max(1e-9f, a.error_max))), 1);
      push_line(l2, pu, pv, col);
      continue;
    }
    if (a.show_creases && (c == EdgeClass::Mountain || c == EdgeClass::Valley)) {
      float k = std::clamp(float(std::abs(M.edge_dihedral[e]) / 3.1416f) * 1.5f + 0.35f, 0.35f, 1.0f);
      vec3 mv = c == EdgeClass::Mountain ? vec3(0.9f, 0.1f, 0.1f) : vec3(0.1f, 0.25f, 0.95f);
      col = vec4(glm::mix(vec3(0.95f), mv, k), 1);
    } else if (c == EdgeClass::Boundary) {
      col = vec4(0.25f, 0.22f, 0.2f, 1);
      push_line(l2, pu, pv, col);
    } else if (a.wireframe) {
      col = vec4(0.55f, 0.55f, 0.6f, 1);
      push_line(l2, pu, pv, col);
    }
    if (a.show_folds2d && s >= 0 && s < int(splits.size())) push_line(l2, pu, pv, vec4(level_color(splits[s].level), 1));
  }
  std::unordered_map<long long, int> edge_of;  // edge lookup by vertex pair
  for (size_t e = 0; e < M.edges.size(); ++e) edge_of[(long long)M.edges[e][0] << 32 | M.edges[e][1]] = int(e);
  auto eid = [&](int u, int v) {
    if (u > v) std::swap(u, v);
    auto it = edge_of.find((long long)u << 32 | v);
    return it == edge_of.end() ? -1 : it->second;
  };
  Eigen::AlignedBox2d box;
  for (const Vec2& p : M.pattern) box.extend(p);
  a.uv_offset = vec2(float(box.min().x()), float(box.min().y()));
  a.uv_scale = float(std::max(box.sizes().maxCoeff(), 1e-12));
  std::vector<float> s3, s2;
  s3.reserve(M.triangles.size() * 3 * 23);
  for (const Tri& t : M.triangles) {
    // Edge k is the one opposite corner k; the triangle's error colour is the worst of its edges.
    int te[3];
    double err = 0;
    for (int k = 0; k < 3; ++k) {
      te[k] = eid(t[(k + 1) % 3], t[(k + 2) % 3]);
      if (te[k] >= 0) err = std::max(err, M.edge_rel_error[te[k]]);
    }
    vec3 c = colormap(float(err / std::max(1e-9f, a.error_max)));
    const Vec3 n3 = (M.position[t[1]] - M.position[t[0]]).cross(M.position[t[2]] - M.position[t[0]]);
    const vec3 n = n3.norm() > 0 ? to_glm(n3.normalized()) : vec3(0.0f);
    for (int k : t) {
      vec3 p = to_glm(M.position[k]);
      vec2 u(float(M.pattern[k].x()), float(M.pattern[k].y()));
      s3.insert(s3.end(), {p.x, p.y, p.z, u.x, u.y, c.r, c.g, c.b, n.x, n.y, n.z});
      for (int j = 0; j < 3; ++j) {
        vec4 ec = te[j] >= 0 ? edge_color[te[j]] : vec4(0.0f);
        // An outline edge has the sheet on one side only: drawn at full width there.
        if (te[j] >= 0 && M.edge_class[te[j]] == EdgeClass::Boundary && ec.a > 0) ec.a = 2;
        s3.insert(s3.end(), {ec.r, ec.g, ec.b, ec.a});
      }
      if (a.show_error) s2.insert(s2.end(), {u.x, u.y, 0.0f, u.x, u.y, c.r, c.g, c.b, 0.0f, 0.0f, 1.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    }
  }
  // Without error colours the pattern view is plain paper: the outline as a few large triangles
  // (collinear outline points dropped, then a fan; patterns are convex) instead of the mesh, whose
  // long thin triangles are what a software rasteriser is slowest at.
  if (!a.show_error) {
    const auto& T = a.result.tree;
    const int n = T.contour_points;
    std::vector<vec2> corner;
    for (int i = 0; i < n; ++i) {
      const Vec2 d0 = T.pattern[i] - T.pattern[(i + n - 1) % n], d1 = T.pattern[(i + 1) % n] - T.pattern[i];
      const double c = d0.x() * d1.y() - d0.y() * d1.x();
      if (std::abs(c) > 1e-9 * d0.norm() * d1.norm()) corner.push_back(vec2(float(T.pattern[i].x()), float(T.pattern[i].y())));
    }
    for (size_t i = 1; i + 1 < corner.size(); ++i) {
      for (const vec2& u : {corner[0], corner[i], corner[i + 1]})
        s2.insert(s2.end(), {u.x, u.y, 0.0f, u.x, u.y, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 1.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    }
  }
  a.sheet3d.upload(s3);
  a.sheet2d.upload(s2);
  a.lines2d.upload(l2);
  a.shown_stats = compute_stats(M);
  a.mesh_dirty = false;
}

// Contour points and mismatched contour edges change every drag frame: a small buffer of their own.
void upload_points(App& a) {
  PointsKey key{a.scene.pattern, a.scene.contour, a.selection.points, a.pinned, a.hovered, a.flag_tolerance};
  if (key == a.points_key) return;
  a.points_key = std::move(key);
  std::vector<float> p3, p2;
  for (size_t i = 0; i < a.scene.contour.size(); ++i) {
    vec4 c(0.95f, 0.55f, 0.1f, 1);
    if (a.pinned.count(int(i))) c = vec4(0.8f, 0.1f, 0.1f, 1);
    if (a.selection.contains(int(i))) c = vec4(0.15f, 0.8f, 0.25f, 1);
    if (int(i) == a.hovered) c = vec4(1.0f, 1.0f, 0.3f, 1);
    vec3 x = to_glm(a.scene.contour[i]);
    p3.insert(p3.end(), {x.x, x.y, x.z, c.r, c.g, c.b, c.a});
    p2.insert(p2.end(), {float(a.scene.pattern[i].x()), float(a.scene.pattern[i].y()), 0.0f, c.r, c.g, c.b, c.a});
  }
  a.points3d.upload(p3);
  a.points2d.upload(p2);
  // Contour edges whose 3D length differs from the pattern length (free drags, stretched input).
  std::vector<float> f3, f2;
  const vec4 magenta(0.9f, 0.0f, 0.8f, 1);
  for (int e : editor::mismatched_edges(a.scene, a.flag_tolerance)) {
    size_t j = (e + 1) % a.scene.contour.size();
    push_line(f3, to_glm(a.scene.contour[e]), to_glm(a.scene.contour[j]), magenta);
    push_line(f2, vec3(float(a.scene.pattern[e].x()), float(a.scene.pattern[e].y()), 0),
              vec3(float(a.scene.pattern[j].x()), float(a.scene.pattern[j].y()), 0), magenta);
  }
  a.flagged3d.upload(f3);
  a.flagged2d.upload(f2);
}

// `scale`: pixels per window pixel (screenshots at 2x and 4x keep lines and points their look).
void draw_view(App& a, bool flat, const mat4& vp, const vec3& eye, int px, int py, int pw, int ph, float scale = 1) {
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
  glUniform1i(glGetUniformLocation(sp, "u_use_image"), a.image.get() ? 1 : 0);
  glUniform1i(glGetUniformLocation(sp, "u_image"), 0);
  glUniform2f(glGetUniformLocation(sp, "u_uv_offset"), a.uv_offset.x, a.uv_offset.y);
  glUniform1f(glGetUniformLocation(sp, "u_uv_scale"), a.uv_scale);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, a.image.get());
  (flat ? a.sheet2d : a.sheet3d).draw(GL_TRIANGLES);
  GLuint lp = a.shaders.line.get();
  glUseProgram(lp);
  glUniformMatrix4fv(glGetUniformLocation(lp, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
  glUniform2f(glGetUniformLocation(lp, "u_viewport"), float(pw), float(ph));
  glUniform1f(glGetUniformLocation(lp, "u_width"), kLineWidth * scale);
  if (flat) a.lines2d.draw();
  glUniform1f(glGetUniformLocation(lp, "u_width"), 4.0f * scale);
  (flat ? a.flagged2d : a.flagged3d).draw();
  GLuint pp = a.shaders.point.get();
  glUseProgram(pp);
  glUniformMatrix4fv(glGetUniformLocation(pp, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
  glUniform1f(glGetUniformLocation(pp, "u_size"), 11.0f * scale);
  glEnable(GL_PROGRAM_POINT_SIZE);
  (flat ? a.points2d : a.points3d).draw(GL_POINTS);
  glDisable(GL_DEPTH_TEST);
}

void layout_views(App& a) {
  glfwGetFramebufferSize(a.window, &a.width, &a.height);
  float x0 = kPanelWidth, w = std::max(100.0f, a.width - kPanelWidth);
  a.rect2 = {x0, 0, w * a.split, float(a.height)};
  a.rect3 = {x0 + w * a.split, 0, w * (1 - a.split), float(a.height)};
}

void draw_views(App& a, int scale = 1, const std::function<void(int)>& after_view = {}) {
  auto gl_rect = [&](const Rect& r) { return std::array<int, 4>{int(r.x * scale), int((a.height - r.y - r.h) * scale), int(r.w * scale), int(r.h * scale)}; };
  auto r2 = gl_rect(a.rect2), r3 = gl_rect(a.rect3);
  draw_view(a, true, view_proj2(a, a.rect2.w / a.rect2.h), vec3(a.cam2.center, 5.0f), r2[0], r2[1], r2[2], r2[3]);
  if (after_view) after_view(0);
  draw_view(a, false, view_proj3(a, a.rect3.w / a.rect3.h), eye3(a), r3[0], r3[1], r3[2], r3[3]);
  if (after_view) after_view(1);
}

// ---------- picking and dragging ----------

vec2 project(const mat4& vp, const Rect& r, const vec3& p) {
  vec4 c = vp * vec4(p, 1);
  if (c.w <= 0) return vec2(-1e9f);
  vec2 ndc = vec2(c) / c.w;
  return vec2(r.x + (ndc.x * 0.5f + 0.5f) * r.w, r.y + (0.5f - ndc.y * 0.5f) * r.h);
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
    for (const auto& p : a.scene.contour) {
      vec2 q = project(vp, a.rect3, to_glm(p));
      s.emplace_back(q.x, q.y);
    }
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

void commit_edit(App& a, const Scene& before, const std::string& label) {
  auto cmd = editor::diff_command(label, before, a.scene);
  if (cmd.ids.empty()) return;
  a.history.push(std::move(cmd));
  a.unsaved = true;
}

void handle_mouse(App& a) {
  ImGuiIO& io = ImGui::GetIO();
  double mx, my;
  glfwGetCursorPos(a.window, &mx, &my);
  int ww, wh;
  glfwGetWindowSize(a.window, &ww, &wh);
  const float sx = float(a.width) / std::max(1, ww), sy = float(a.height) / std::max(1, wh);
  vec2 m(float(mx) * sx, float(my) * sy);
  const bool left = glfwGetMouseButton(a.window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  const bool right = glfwGetMouseButton(a.window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  const bool middle = glfwGetMouseButton(a.window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  const bool shift = glfwGetKey(a.window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(a.window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  DragState& d = a.drag;
  const bool press_left = left && !d.was_left, release_left = !left && d.was_left;
  const bool press_other = (right && !d.was_right) || (middle && !d.was_middle);
  d.was_left = left;
  d.was_right = right;
  d.was_middle = middle;
  const vec2 delta = m - a.drag.last_mouse;
  a.drag.last_mouse = m;

  const float splitter_x = a.rect3.x;
  if (!io.WantCaptureMouse) {
    // Splitter between the views.
    if (press_left && std::abs(m.x - splitter_x) < 5) a.splitter_drag = true;
    if (a.splitter_drag) {
      if (!left) a.splitter_drag = false;
      float w = std::max(100.0f, a.width - kPanelWidth);
      a.split = std::clamp((m.x - kPanelWidth) / w, 0.15f, 0.85f);
      layout_views(a);
      return;
    }
  }
  ViewId over = a.rect2.contains(m) ? ViewId::Pattern : a.rect3.contains(m) ? ViewId::Sheet : ViewId::None;
  if (io.WantCaptureMouse && a.drag.view == ViewId::None && !a.drag.orbit && !a.drag.pan) over = ViewId::None;

  // Hover.
  int hover = -1;
  if (over != ViewId::None && a.drag.view == ViewId::None) hover = editor::pick_point(screen_points(a, over), Vec2(m.x, m.y), 9);
  if (hover != a.hovered) a.hovered = hover;

  // Camera: right drag orbits (3D) or pans (2D); middle or shift+right pans; wheel zooms (in scroll callback).
  if (press_other && over != ViewId::None) {
    a.drag.orbit = right && !shift && over == ViewId::Sheet;
    a.drag.pan = !a.drag.orbit;
    a.drag.view = ViewId::None;
  }
  if (a.drag.orbit || a.drag.pan) {
    if (!right && !middle) {
      a.drag.orbit = a.drag.pan = false;
    } else if (a.drag.orbit) {
      a.cam3.yaw -= delta.x * 0.01f;
      a.cam3.pitch = std::clamp(a.cam3.pitch + delta.y * 0.01f, -1.55f, 1.55f);
    } else if (a.rect2.contains(m - delta)) {
      a.cam2.center -= vec2(delta.x, -delta.y) * (2 * a.cam2.half_height / a.rect2.h);
    } else {
      mat4 inv = glm::inverse(view_proj3(a, a.rect3.w / a.rect3.h));
      vec3 right_v = glm::normalize(vec3(inv[0])), up_v = glm::normalize(vec3(inv[1]));
      float k = a.cam3.distance / a.rect3.h;
      a.cam3.target -= (right_v * delta.x - up_v * delta.y) * k;
    }
    return;
  }

  if (press_left && over != ViewId::None) {
    const int hit = hover;
    if (hit >= 0) {
      if (!a.selection.contains(hit) || shift) a.selection.click(hit, shift);
      std::vector<int> grabbed(a.selection.points.begin(), a.selection.points.end());
      if (grabbed.empty()) return;
      a.drag.view = over;
      a.drag.grabbed = grabbed;
      if (over == ViewId::Sheet) {
        a.drag.contour.emplace(a.scene, grabbed, a.drag_mode, a.pinned);
        a.drag.plane_point = to_glm(a.scene.contour[hit]);
        a.drag.plane_normal = glm::normalize(eye3(a) - a.cam3.target);
        vec3 o, d;
        ray3(a, m, o, d);
        float t = glm::dot(a.drag.plane_point - o, a.drag.plane_normal) / glm::dot(d, a.drag.plane_normal);
        a.drag.start_hit = o + t * d;
      } else {
        a.drag.pattern_start = a.scene;
        a.drag.start_pattern = to_pattern(a, m);
      }
    } else {
      a.drag.boxing = true;
      a.drag.view = over;
      a.drag.box_start = a.drag.box_end = m;
      if (!shift) a.selection.clear();
    }
    return;
  }
  if (a.drag.boxing) {
    a.drag.box_end = m;
    if (release_left) {
      for (int i : editor::box_select(screen_points(a, a.drag.view), Vec2(a.drag.box_start.x, a.drag.box_start.y), Vec2(m.x, m.y)))
        a.selection.points.insert(i);
      a.drag.boxing = false;
      a.drag.view = ViewId::None;
    }
    return;
  }
  if (a.drag.view == ViewId::Sheet && a.drag.contour) {
    vec3 o, d;
    ray3(a, m, o, d);
    float den = glm::dot(d, a.drag.plane_normal);
    if (std::abs(den) > 1e-6f) {
      float t = glm::dot(a.drag.plane_point - o, a.drag.plane_normal) / den;
      vec3 off = o + t * d - a.drag.start_hit;
      // Hold X, Y or Z to move along that axis only.
      for (int k = 0; k < 3; ++k) {
        if (glfwGetKey(a.window, GLFW_KEY_X + k) == GLFW_PRESS) {
          vec3 axis(0);
          axis[k] = 1;
          off = axis * glm::dot(off, axis);
        }
      }
      Scene moved = a.drag.contour->moved(Vec3(off.x, off.y, off.z));
      if (moved.contour != a.scene.contour) {
        a.scene.contour = moved.contour;
        request_fold(a, true);
      }
    }
    if (release_left) {
      commit_edit(a, a.drag.contour->start(), "drag contour");
      a.drag.contour.reset();
      a.drag.view = ViewId::None;
      request_fold(a);  // full quality once the drag ends
    }
  } else if (a.drag.view == ViewId::Pattern) {
    vec2 off = to_pattern(a, m) - a.drag.start_pattern;
    Scene moved = editor::move_pattern(a.drag.pattern_start, a.drag.grabbed, Vec2(off.x, off.y));
    if (moved.pattern != a.scene.pattern) {
      a.scene.pattern = moved.pattern;
      request_fold(a, true);
    }
    if (release_left) {
      commit_edit(a, a.drag.pattern_start, "drag pattern");
      a.drag.view = ViewId::None;
      request_fold(a);
    }
  }
}

void on_scroll(GLFWwindow* w, double dx, double dy) {
  ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
  App* a = static_cast<App*>(glfwGetWindowUserPointer(w));
  if (!a || ImGui::GetIO().WantCaptureMouse) return;
  double mx, my;
  glfwGetCursorPos(w, &mx, &my);
  float f = std::pow(0.88f, float(dy));
  if (a->rect2.contains(vec2(float(mx), float(my)))) a->cam2.half_height *= f;
  else a->cam3.distance *= f;
}

// ---------- screenshots ----------

std::string save_png(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba) {
  if (!stbi_write_png(path.c_str(), w, h, 4, rgba.data(), w * 4)) return "cannot write " + path;
  return {};
}

// Whole window (at 1x, from the back buffer) or one view at `scale` through an offscreen framebuffer.
std::string screenshot(App& a, const std::string& path, int target, int scale) {
  if (target == 0 && scale == 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    return save_png(path, a.width, a.height, render::read_pixels(0, 0, a.width, a.height));
  }
  render::OffscreenTarget fb;
  // At 2x and 4x "window" is both views side by side (the panel is not drawn at other scales).
  const Rect both{a.rect2.x, 0, a.rect2.w + a.rect3.w, float(a.height)};
  const Rect r = target == 1 ? a.rect2 : target == 2 ? a.rect3 : both;
  const int w = int(r.w * scale), h = int(r.h * scale);
  if (!fb.create(w, h)) return "could not create a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer";
  fb.bind();
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (target == 1) draw_view(a, true, view_proj2(a, r.w / r.h), vec3(a.cam2.center, 5.0f), 0, 0, w, h, float(scale));
  else if (target == 2) draw_view(a, false, view_proj3(a, r.w / r.h), eye3(a), 0, 0, w, h, float(scale));
  else {
    const Rect r2 = a.rect2, r3 = a.rect3;
    const int x2 = int((r2.x - both.x) * scale), x3 = int((r3.x - both.x) * scale);
    draw_view(a, true, view_proj2(a, r2.w / r2.h), vec3(a.cam2.center, 5.0f), x2, 0, x3 - x2, h, float(scale));
    draw_view(a, false, view_proj3(a, r3.w / r3.h), eye3(a), x3, 0, w - x3, h, float(scale));
  }
  auto px = fb.read_rgba();
  return save_png(path, w, h, px);
}

void take_screenshot(App& a) {
  char name[64];
  std::snprintf(name, sizeof name, "paperfold-%03d.png", ++a.shot_counter);
  std::string path = a.shot_dir + "/" + name;
  std::string err = screenshot(a, path, a.shot_target, a.shot_scale);
  a.last_shot = err.empty() ? "saved " + path : err;
}

// Loads an image onto the sheet; on failure the message, and the current image stays.
std::string load_image(App& a, const std::string& path) {
  io::Image img;
  if (std::string e = io::read_image(path, img); !e.empty()) return e;
  a.image = render::make_texture(img.width, img.height, img.rgba.data());
  a.image_path = path;
  if (path != a.image_buffer) std::snprintf(a.image_buffer, sizeof a.image_buffer, "%s", path.c_str());
  return {};
}

// ---------- panel ----------

void save_scene(App& a) {
  std::string err = io::save_scene_file(a.path_buffer, a.scene);
  a.status = err.empty() ? std::string("saved ") + a.path_buffer : err;
  if (err.empty()) {
    a.scene_path = a.path_buffer;
    a.unsaved = false;
  }
}

void option_widgets(App& a) {
  bool changed = false;
  for (const auto& f : fold_option_fields()) {
    ImGui::PushID(f.name);
    if (f.type == OptionField::Type::Bool) {
      changed |= ImGui::Checkbox(f.name, f.as_bool(a.options));
    } else if (f.type == OptionField::Type::Int) {
      int v = *f.as_int(a.options);
      if (ImGui::InputInt(f.name, &v)) {
        *f.as_int(a.options) = std::clamp(v, int(f.min_value), int(f.max_value));
        changed = true;
      }
    } else {
      double v = *f.as_double(a.options);
      if (ImGui::InputDouble(f.name, &v, 0, 0, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue)) {
        if (v >= f.min_value && v <= f.max_value) {
          *f.as_double(a.options) = v;
          changed = true;
        } else {
          a.messages = {{Message::Severity::Error, "bad_option",
                         std::string(f.name) + " must be in [" + std::to_string(f.min_value) + ", " + std::to_string(f.max_value) + "]", -1}};
        }
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.help);
    ImGui::PopID();
  }
  if (ImGui::Button("Reset to defaults")) {
    a.options = FoldOptions{};
    changed = true;
  }
  if (changed) {
    a.scene.settings = a.options;
    a.unsaved = true;
    request_fold(a);
  }
}

void open_scene(App& a, const std::string& path) {
  io::SceneLoad L = io::load_any_scene(path);  // .json scene, .fold crease pattern, .svg outline
  if (!L.ok()) {
    a.messages = L.errors;  // the current scene stays
    return;
  }
  set_scene(a, *L.scene, save_path_for(path));
  a.messages = L.warnings;
  frame_all(a);
}

void open_example(App& a, const std::string& name) {
  io::SceneLoad L = io::parse_scene_json(std::string(assets::find(name)), name);
  if (!L.ok()) {
    a.messages = L.errors;
    return;
  }
  set_scene(a, *L.scene, name);
  frame_all(a);
}

void do_pending(App& a) {
  switch (a.pending) {
    case App::Pending::Quit: a.quit = true; break;
    case App::Pending::OpenFile: open_scene(a, a.pending_target); break;
    case App::Pending::OpenExample: open_example(a, a.pending_target); break;
    case App::Pending::None: break;
  }
  a.pending = App::Pending::None;
}

// Runs the action now, or first asks about unsaved changes (the modal in unsaved_prompt).
void ask_or_do(App& a, App::Pending action, const std::string& target) {
  a.pending = action;
  a.pending_target = target;
  if (!a.unsaved) do_pending(a);
}

void unsaved_prompt(App& a) {
  if (a.pending == App::Pending::None) return;
  ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", a.scene.name.c_str());
    ImGui::TextDisabled("S: save, D: discard, Esc: cancel");
    // Keys answer too (taken from the queue, so keys() does not also act on them).
    int key = 0;
    for (auto [k, mods] : a.key_presses)
      if (!mods && (k == GLFW_KEY_S || k == GLFW_KEY_D || k == GLFW_KEY_ESCAPE)) key = k;
    if (key) a.key_presses.clear();
    if (ImGui::Button("Save") || key == GLFW_KEY_S) {
      save_scene(a);
      if (!a.unsaved) do_pending(a);
      else a.pending = App::Pending::None;  // the save failed: the message says why; nothing is lost
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard") || key == GLFW_KEY_D) {
      do_pending(a);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || key == GLFW_KEY_ESCAPE) {
      a.pending = App::Pending::None;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void panel(App& a) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(a.height)));
  // The panel's background is a clear of its strip (frame()), not a blended rectangle: on a software
  // renderer that blend is a millisecond a frame.
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
  ImGui::Begin("paperfold", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PopStyleColor();
  ImGui::Text("%s%s", a.scene.name.c_str(), a.unsaved ? " *" : "");
  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputText("path", a.path_buffer, sizeof a.path_buffer);
    if (ImGui::Button("Open")) ask_or_do(a, App::Pending::OpenFile, a.path_buffer);
    ImGui::SameLine();
    if (ImGui::Button("Save")) save_scene(a);
    ImGui::SameLine();
    if (ImGui::BeginCombo("##examples", "Examples")) {
      for (size_t i = 0; i < assets::count(); ++i) {
        if (ImGui::Selectable(assets::name_at(i))) ask_or_do(a, App::Pending::OpenExample, assets::name_at(i));
      }
      ImGui::EndCombo();
    }
    ImGui::InputText("export", a.export_buffer, sizeof a.export_buffer);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("mesh file by extension: %s", io::supported_mesh_extensions());
    ImGui::SameLine();
    if (ImGui::Button("Export") && a.have_result) {
      io::ExportOptions o;
      o.obj_textured = a.export_textured;
      o.texture_image = a.image_path;
      std::string err = io::write_mesh_file(a.export_buffer, shown_mesh(a), a.result.tree, a.scene.name, o);
      a.status = err.empty() ? std::string("exported ") + a.export_buffer : err;
    }
    ImGui::Checkbox("OBJ with texture", &a.export_textured);
    if (ImGui::Button("Undo")) { if (a.history.undo(a.scene)) request_fold(a); }
    ImGui::SameLine();
    if (ImGui::Button("Redo")) { if (a.history.redo(a.scene)) request_fold(a); }
    ImGui::SameLine();
    ImGui::TextDisabled("%zu edits", a.history.size());
  }
  if (ImGui::CollapsingHeader("Edit", ImGuiTreeNodeFlags_DefaultOpen)) {
    int mode = int(a.drag_mode);
    ImGui::RadioButton("length-preserving", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("free", &mode, 1);
    a.drag_mode = editor::DragMode(mode);
    if (ImGui::Button("Pin selected")) for (int p : a.selection.points) a.pinned.insert(p);
    ImGui::SameLine();
    if (ImGui::Button("Unpin all")) a.pinned.clear();
    ImGui::Checkbox("draft while dragging", &a.draft_while_dragging);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Fold with straight folds only during a drag (fast), with every option on release.");
    ImGui::TextDisabled("%zu selected, %zu pinned. Drag points; hold X/Y/Z for an axis.", a.selection.points.size(), a.pinned.size());
  }
  if (ImGui::CollapsingHeader("Levels", ImGuiTreeNodeFlags_DefaultOpen)) {
    int level = a.stepper.level;
    if (ImGui::SliderInt("level", &level, 0, std::max(0, a.stepper.depth))) a.stepper.level = level;
    if (ImGui::Button("< prev")) a.stepper.previous();
    ImGui::SameLine();
    if (ImGui::Button("next >")) a.stepper.next();
    ImGui::SameLine();
    ImGui::Checkbox("play", &a.stepper.playing);
    if (a.stepper.level < a.stepper.depth) ImGui::TextColored(ImVec4(0.8f, 0.6f, 0, 1), "level %d folds in yellow", a.stepper.level);
  }
  if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool ch = false;
    ch |= ImGui::Checkbox("creases", &a.show_creases);
    ImGui::SameLine();
    ch |= ImGui::Checkbox("wireframe", &a.wireframe);
    ImGui::SameLine();
    ch |= ImGui::Checkbox("folds 2D", &a.show_folds2d);
    ch |= ImGui::Checkbox("edge length error", &a.show_error);
    ch |= ImGui::SliderFloat("error range", &a.error_max, 0.001f, 0.2f, "%.3f", ImGuiSliderFlags_Logarithmic);
    // Legend of the error colour map.
    ImDrawList* dl = ImGui::GetWindowDrawList();
    ImVec2 p = ImGui::GetCursorScreenPos();
    for (int i = 0; i < 64; ++i) {
      vec3 c = colormap(i / 63.0f);
      dl->AddRectFilled(ImVec2(p.x + i * 4, p.y), ImVec2(p.x + i * 4 + 4, p.y + 12), ImColor(c.r, c.g, c.b));
    }
    ImGui::Dummy(ImVec2(256, 14));
    ImGui::Text("0%%%*s%.1f%%", 40, "", 100 * a.error_max);
    ImGui::TextColored(ImVec4(0.9f, 0.1f, 0.1f, 1), "mountain");
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.1f, 0.25f, 0.95f, 1), "valley");
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.9f, 0.0f, 0.8f, 1), "stretched contour edge");
    ImGui::SliderFloat("flag contour edges off by", &a.flag_tolerance, 0.001f, 0.2f, "%.3f", ImGuiSliderFlags_Logarithmic);
    ImGui::Checkbox("##grid", &a.show_grid);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("grid lines on the sheet");
    ImGui::SameLine();
    ImGui::SliderFloat("grid", &a.grid_spacing, 0.01f, 1.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    ImGui::SetNextItemWidth(a.image.get() ? 150.0f : 230.0f);
    ImGui::InputText("##image", a.image_buffer, sizeof a.image_buffer);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("an image (PNG, JPEG, ...) over the pattern's bounding square");
    ImGui::SameLine();
    if (ImGui::Button("Load image")) {
      std::string err = load_image(a, a.image_buffer);
      a.status = err.empty() ? "image " + a.image_path : err;
    }
    if (a.image.get()) {
      ImGui::SameLine();
      if (ImGui::Button("No image")) {
        a.image.reset();
        a.image_path.clear();
      }
    }
    if (ImGui::Button("Frame all")) frame_all(a);
    for (const char* v : {"front", "top", "right", "iso"}) {
      ImGui::SameLine();
      if (ImGui::Button(v)) set_camera(a, v);
    }
    if (ch) a.mesh_dirty = true;
  }
  if (ImGui::CollapsingHeader("Fold options")) option_widgets(a);
  if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen) && a.have_result) {
    const MeshStats& s = a.shown_stats;
    ImGui::Text("vertices %d  triangles %d", s.vertices, s.triangles);
    ImGui::Text("folds: %d straight, %d curved, %d kinked; depth %d", a.result.straight_folds, a.result.curved_folds,
                a.result.kinked_folds, a.result.depth);
    ImGui::Text("edge error: mean %.3f%%  max %.3f%%", 100 * s.mean_rel_edge_error, 100 * s.max_rel_edge_error);
    ImGui::Text("area ratio %.4f   fold %.2f ms", s.area_ratio, a.result.time_ms);
  }
  if (a.worker.busy()) ImGui::TextColored(ImVec4(0.2f, 0.5f, 0.9f, 1), "folding... %c", "|/-\\"[int(ImGui::GetTime() * 8) % 4]);
  // Warnings, errors and the last action's result, under the statistics they are about.
  for (const auto& m : a.messages) {  // wrapped: they name the element and can be long
    ImGui::PushStyleColor(ImGuiCol_Text, m.severity == Message::Severity::Error ? ImVec4(0.85f, 0.1f, 0.1f, 1)
                                                                                : ImVec4(0.75f, 0.5f, 0, 1));
    ImGui::TextWrapped("%s", m.text.c_str());
    ImGui::PopStyleColor();
  }
  if (!a.status.empty()) ImGui::TextWrapped("%s", a.status.c_str());
  if (ImGui::CollapsingHeader("Screenshot", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Combo("of", &a.shot_target, "window\0pattern view\0sheet view\0");
    ImGui::Combo("scale", &a.shot_scale, "1x\0" "1x\0" "2x\0" "2x\0" "4x\0");
    if (a.shot_scale == 0) a.shot_scale = 1;
    if (ImGui::Button("Save PNG (F12)")) take_screenshot(a);
    if (!a.last_shot.empty()) ImGui::TextWrapped("%s", a.last_shot.c_str());
  }
  ImGui::End();
  // Box selection rectangle.
  if (a.drag.boxing) {
    ImGui::GetForegroundDrawList()->AddRect(ImVec2(a.drag.box_start.x, a.drag.box_start.y),
                                            ImVec2(a.drag.box_end.x, a.drag.box_end.y), IM_COL32(40, 120, 220, 255));
  }
}

// Shortcut keys come from the GLFW key callback (queued), so a press and release between two frames
// is not lost.
void keys(App& a) {
  std::vector<std::pair<int, int>> pressed;
  pressed.swap(a.key_presses);
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  for (auto [key, mods] : pressed) {
    const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
    if (key == GLFW_KEY_Z && ctrl) {
      if (shift ? a.history.redo(a.scene) : a.history.undo(a.scene)) request_fold(a);
    } else if (key == GLFW_KEY_S && ctrl) {
      save_scene(a);
    } else if (key == GLFW_KEY_Q && ctrl) {
      ask_or_do(a, App::Pending::Quit, "");
    } else if (key == GLFW_KEY_F12) {
      take_screenshot(a);
    } else if (key == GLFW_KEY_F && !ctrl) {
      frame_all(a);
    } else if (key == GLFW_KEY_PAGE_UP) {
      a.stepper.next();
    } else if (key == GLFW_KEY_PAGE_DOWN) {
      a.stepper.previous();
    }
  }
}

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  App* a = static_cast<App*>(glfwGetWindowUserPointer(w));
  if (a && action == GLFW_PRESS) a->key_presses.emplace_back(key, mods);
}

// ---------- window lifetime ----------

std::string no_display_message() {
  return "paperfold: no display found (DISPLAY is not set). Run the studio under a virtual display:\n"
         "  xvfb-run -a paperfold [SCENE]\n"
         "or fold headless without a window:\n"
         "  paperfold fold SCENE -o mesh.obj --report report.json\n";
}

bool open_window(App& a, int w, int h, bool visible, std::string& error) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    error = no_display_message();
    return false;
  }
  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "paperfold: GLFW error %d: %s\n", code, text); });
  if (!glfwInit()) {
    error = "paperfold: could not initialise GLFW (is the display reachable?)\n" + no_display_message();
    return false;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  // Multisampling costs ~10 ms a frame on Mesa's software renderer; opt in with PAPERFOLD_MSAA=4.
  const char* msaa = std::getenv("PAPERFOLD_MSAA");
  glfwWindowHint(GLFW_SAMPLES, msaa ? std::clamp(std::atoi(msaa), 0, 16) : 0);
  a.window = glfwCreateWindow(w, h, "paperfold studio", nullptr, nullptr);
  if (!a.window) {
    glfwTerminate();
    error = "paperfold: could not create an OpenGL 3.3 core window\n";
    return false;
  }
  glfwMakeContextCurrent(a.window);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(a.window, &a);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(a.window, true);
  glfwSetScrollCallback(a.window, on_scroll);
  glfwSetKeyCallback(a.window, on_key);
  // A click shorter than a frame still reaches the polling in handle_mouse.
  glfwSetInputMode(a.window, GLFW_STICKY_MOUSE_BUTTONS, GLFW_TRUE);
  ImGui_ImplOpenGL3_Init("#version 330");
  if (std::string e = render::load_shaders(a.shaders); !e.empty()) {
    error = "paperfold: " + e + "\n";
    return false;
  }
  for (auto* s : {&a.sheet3d, &a.sheet2d}) s->init({3, 2, 3, 3, 4, 4, 4});
  for (auto* s : {&a.points3d, &a.points2d}) s->init({3, 4});
  for (auto* s : {&a.lines2d, &a.flagged3d, &a.flagged2d}) s->init();
  layout_views(a);
  return true;
}

void close_window(App& a) {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  // Every GL object goes while its context is still current.
  a.shaders = {};
  a.image.reset();
  for (auto* v : {&a.sheet3d, &a.sheet2d, &a.points3d, &a.points2d}) *v = {};
  for (auto* l : {&a.lines2d, &a.flagged3d, &a.flagged2d}) *l = {};
  glfwDestroyWindow(a.window);
  glfwTerminate();
}

void frame(App& a) {
  auto t = std::chrono::steady_clock::now();
  glfwPollEvents();
  collect(a);
  layout_views(a);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const int level_before = a.stepper.level;
  double now = glfwGetTime();
  a.stepper.tick(now - a.last_time);
  a.last_time = now;
  panel(a);
  unsaved_prompt(a);
  keys(a);
  handle_mouse(a);
  if (a.stepper.level != level_before) request_fold(a);  // reuses the tree; cuts at the new level
  // A fold asked for in this frame that is done within a few milliseconds (a drag's draft, usually)
  // is shown in this frame: an edit reaches the screen one frame later instead of two. A longer fold
  // keeps running on the worker and the frame goes on with the mesh it has.
  if (a.fold_requested) {
    a.worker.wait_idle_for(kFoldWait);
    collect(a);
    a.fold_requested = false;
  }
  if (a.mesh_dirty && a.have_result) upload_mesh(a);
  upload_points(a);
  ImGui::Render();
  auto stage = [&](int i) {
    if (!a.stage_ms) return;
    glFinish();
    auto now = std::chrono::steady_clock::now();
    (*a.stage_ms)[i] += std::chrono::duration<double, std::milli>(now - t).count();
    t = now;
  };
  stage(0);
  // No clear of the whole window: the views clear their own rectangles, the panel its strip.
  {
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, int(kPanelWidth), a.height);
    glClearColor(bg.x, bg.y, bg.z, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  draw_views(a, 1, [&](int view) { stage(1 + view); });
  glViewport(0, 0, a.width, a.height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  stage(3);
}

void write_layout(const App& a, const std::string& path) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) return;
  int ww, wh;
  glfwGetWindowSize(a.window, &ww, &wh);
  for (const Vec2& p : screen_points(a, ViewId::Sheet))
    std::fprintf(f, "%d %d\n", int(p.x() * ww / a.width), int(p.y() * wh / a.height));
  std::fclose(f);
  std::rename(tmp.c_str(), path.c_str());
}

bool load_initial(App& a, const std::string& path, std::string& error) {
  if (path.empty()) {
    set_scene(a, io::default_scene(), "scene.json");
    return true;
  }
  io::SceneLoad L = io::load_any_scene(path);
  if (!L.ok()) {
    error = L.errors[0].text;
    return false;
  }
  set_scene(a, *L.scene, save_path_for(path));
  a.messages = L.warnings;
  return true;
}

}  // namespace

int run_studio(const std::string& scene_path) {
  App a;
  std::string error;
  if (!load_initial(a, scene_path, error)) {
    std::cerr << "paperfold: " << error << "\n";
    return 2;
  }
  if (!open_window(a, 1400, 820, true, error)) {
    std::cerr << error;
    return 2;
  }
  if (const char* d = std::getenv("PAPERFOLD_SHOT_DIR")) a.shot_dir = d;
  a.worker.wait_idle();
  collect(a);
  frame_all(a);
  // For scripted end-to-end tests (tests/app/drag_e2e.sh): once the first frames are up, the window
  // pixel of each contour point in the 3D view, one "x y" line per point.
  const char* layout_out = std::getenv("PAPERFOLD_LAYOUT_OUT");
  for (int frames = 0; !a.quit; ++frames) {
    if (glfwWindowShouldClose(a.window)) {  // the window's close button or the window manager
      glfwSetWindowShouldClose(a.window, GLFW_FALSE);
      ask_or_do(a, App::Pending::Quit, "");
    }
    frame(a);
    glfwSwapBuffers(a.window);
    if (layout_out && frames == 5) write_layout(a, layout_out);
  }
  close_window(a);
  return 0;
}

// `view --bench-drag N`: a drag as the studio does it. Each frame moves contour point 0 a little
// (length-preserving), refolds, uploads the new mesh, draws both views and the panel and swaps; timed
// to glFinish. Three passes over the same N edits: waiting for each fold (the sum), waiting for each
// draw stage (where the time goes), and the studio's own loop (the fold in the background).
void bench_drag(App& a, int n) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0, Clock::time_point t1) { return std::chrono::duration<double, std::milli>(t1 - t0).count(); };
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  glfwSwapInterval(0);  // the work, not the display's refresh
  std::printf("paperfold: renderer %s, window %dx%d\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
              a.width, a.height);
  const editor::ContourDrag drag(a.scene, {0}, editor::DragMode::LengthPreserving, {});
  const double diag = bounds3(a).diagonal().norm();
  auto edit = [&](int i) {  // the drag's i-th mouse move, folded as a drag does (a draft)
    a.scene.contour = drag.moved(Vec3(0, 0, 0.05 * diag * std::sin(0.2 * (i + 1)))).contour;
    return request_fold(a, true);
  };
  auto present = [&] {
    glfwSwapBuffers(a.window);
    glFinish();
  };

  std::vector<double> frame_ms, fold_ms, wait_ms;
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    edit(i);
    a.worker.wait_idle();
    collect(a);
    const auto t1 = Clock::now();
    frame(a);
    present();
    frame_ms.push_back(ms(t0, Clock::now()));
    wait_ms.push_back(ms(t0, t1));
    fold_ms.push_back(a.result.time_ms);
  }
  std::printf("paperfold: %s, %zu contour points, %s: drag frame median %.2f ms (edit to mesh %.2f ms, of it "
              "folding %.2f ms; upload + draw + swap %.2f ms) over %d frames\n",
              a.scene.name.c_str(), a.scene.contour.size(), a.draft_while_dragging ? "draft folds" : "full folds",
              median(frame_ms), median(wait_ms), median(fold_ms), median(frame_ms) - median(wait_ms), n);

  std::array<double, 4> stages{};
  double swap_ms = 0;
  a.stage_ms = &stages;
  for (int i = 0; i < n; ++i) {
    edit(i);
    a.worker.wait_idle();
    collect(a);
    frame(a);
    const auto t0 = Clock::now();
    present();
    swap_ms += ms(t0, Clock::now());
  }
  a.stage_ms = nullptr;
  std::printf("paperfold: stages (means, each waited for): panel + upload %.2f ms, pattern view %.2f ms, "
              "sheet view %.2f ms, panel draw %.2f ms, swap %.2f ms\n",
              stages[0] / n, stages[1] / n, stages[2] / n, stages[3] / n, swap_ms / n);

  std::vector<double> loop_ms, latency_ms;
  std::unordered_map<std::uint64_t, Clock::time_point> submitted;
  std::uint64_t last_shown = a.shown_job;
  auto prev = Clock::now();
  for (int i = 0; i < n; ++i) {
    submitted[edit(i)] = Clock::now();
    frame(a);
    present();
    const auto now = Clock::now();
    loop_ms.push_back(ms(prev, now));
    prev = now;
    if (a.shown_job != last_shown && submitted.count(a.shown_job)) {
      latency_ms.push_back(ms(submitted[a.shown_job], now));
      last_shown = a.shown_job;
    }
  }
  std::printf("paperfold: studio loop (fold in the background): frame median %.2f ms, edit to screen median "
              "%.2f ms, %zu of %d frames showed a new mesh\n",
              median(loop_ms), median(latency_ms), latency_ms.size(), n);
  // The drag ends: the release folds with every option, as in the studio (the screenshot shows it).
  request_fold(a);
  a.worker.wait_idle();
  collect(a);
  frame(a);
}

int run_view(const ViewArgs& args) {
  App a;
  std::string error;
  int w = 1280, h = 720;
  if (std::sscanf(args.size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192) {
    std::cerr << "paperfold: --size must be WxH between 64 and 8192, not '" << args.size << "'\n";
    return 2;
  }
  if (args.scale != 1 && args.scale != 2 && args.scale != 4) {
    std::cerr << "paperfold: --scale must be 1, 2 or 4\n";
    return 2;
  }
  if (!load_initial(a, args.scene, error)) {
    std::cerr << "paperfold: " << error << "\n";
    return 2;
  }
  if (!set_camera(a, args.camera)) {
    std::cerr << "paperfold: unknown --camera '" << args.camera << "' (front, back, left, right, top, iso, or yaw,pitch in degrees)\n";
    return 2;
  }
  const Camera3D chosen = a.cam3;
  a.show_error = args.show_error;
  a.wireframe = args.wireframe;
  if (!open_window(a, w, h, true, error)) {
    std::cerr << error;
    return 2;
  }
  if (!args.texture.empty()) {
    if (std::string e = load_image(a, args.texture); !e.empty()) {
      std::cerr << "paperfold: error [bad_image]: " << e << "\n";
      close_window(a);
      return 2;
    }
  }
  a.worker.wait_idle();
  collect(a);
  if (!a.have_result) {
    for (const auto& m : a.messages) std::cerr << "paperfold: error: " << m.text << "\n";
    close_window(a);
    return 2;
  }
  if (args.level >= 0) {
    a.stepper.level = std::min(args.level, a.stepper.depth);
    request_fold(a);
    a.worker.wait_idle();
    collect(a);
    a.stepper.level = std::min(args.level, a.stepper.depth);
    a.mesh_dirty = true;
  }
  frame_all(a);
  a.cam3.yaw = chosen.yaw;
  a.cam3.pitch = chosen.pitch;
  for (int i = 0; i < 3; ++i) {
    frame(a);
    if (i < 2) glfwSwapBuffers(a.window);
  }
  a.draft_while_dragging = !args.full_folds;
  if (args.bench_drag > 0) bench_drag(a, args.bench_drag);
  std::string err = screenshot(a, args.screenshot, 0, args.scale);
  close_window(a);
  if (!err.empty()) {
    std::cerr << "paperfold: " << err << "\n";
    return 1;
  }
  std::cout << "paperfold: wrote " << args.screenshot << "\n";
  return 0;
}

}  // namespace paperfold::app
