// The presentation render: the shown mesh refined and baked with ambient occlusion, a ground that
// shows only the sheet's contact shadow, and pictures drawn multisampled off screen.
#include "app/studio.h"
#include "core/mesh/occlusion.h"
#include "core/sheet/pieces.h"

#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <unordered_map>

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;

namespace {

constexpr int kShadowMapSize = 512;
constexpr float kCreaseShade = 0.62f;   // a crease line: the paper's colour times this
constexpr float kOutlineShade = 0.5f;   // the outline's line
constexpr double kPieceEdge = 1.0 / 32;  // refined triangles' longest edge, as a share of the diagonal
// A picture shades smooth across folds that turn by less than this and draws no line on them: the
// rulings of a bend read as one curved surface. The scene's own creases always get their line.
constexpr double kSmoothDegrees = 30;

// A piece of a mesh triangle: its corners as barycentric weights of the triangle's corners, and for
// each of its edges (edge k opposite corner k) the triangle's edge it lies on, or -1 inside.
struct Piece {
  std::array<Vec3, 3> w;
  std::array<int, 3> edge;
};

// Longest-edge bisection until every edge is at most `h` long (pieces of a sliver stay slivers, so
// their number grows with its length, not its area). Neighbours are split independently: the hanging
// points lie on the other triangle's straight edge, so the surface has no gap.
void refine(const std::array<Vec3, 3>& x, double h, std::vector<Piece>& out) {
  std::vector<std::pair<Piece, int>> stack{{Piece{{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}, {0, 1, 2}}, 0}};
  auto at = [&](const Vec3& w) { return Vec3(w.x() * x[0] + w.y() * x[1] + w.z() * x[2]); };
  while (!stack.empty()) {
    auto [p, depth] = stack.back();
    stack.pop_back();
    int k = 0;
    double longest = -1;
    for (int j = 0; j < 3; ++j) {
      const double l = (at(p.w[(j + 1) % 3]) - at(p.w[(j + 2) % 3])).norm();
      if (l > longest) longest = l, k = j;
    }
    if (longest <= h || depth >= 14) {
      out.push_back(p);
      continue;
    }
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const Vec3 m = 0.5 * (p.w[i] + p.w[j]);
    // (k, i, m): its edge opposite k is on the parent's edge k, opposite m the parent's edge j.
    stack.push_back({Piece{{p.w[k], p.w[i], m}, {p.edge[k], -1, p.edge[j]}}, depth + 1});
    // (k, m, j): opposite k on the parent's edge k, opposite m the parent's edge i.
    stack.push_back({Piece{{p.w[k], m, p.w[j]}, {p.edge[k], p.edge[i], -1}}, depth + 1});
  }
}

struct PointKey {
  std::int64_t q[6];
  bool operator==(const PointKey& o) const { return std::equal(q, q + 6, o.q); }
};
struct PointHash {
  size_t operator()(const PointKey& k) const {
    size_t h = 1469598103934665603ull;
    for (auto v : k.q) h = (h ^ size_t(v)) * 1099511628211ull;
    return h;
  }
};

}  // namespace

void upload_presentation(App& a) {
  Presentation& P = a.presentation;
  Presentation::Gpu& G = *P.gpu;
  P.dirty = false;
  const auto t0 = std::chrono::steady_clock::now();
  const FoldMesh& M = shown_mesh(a);
  if (!a.have_result || M.triangles.empty()) {
    G.sheet.upload({});
    G.ground.upload({});
    return;
  }
  std::vector<Vec3> face;
  const std::vector<Vec3> smooth = corner_normals(M, kSmoothDegrees, &face);
  std::vector<char> crease(M.edges.size(), 0);
  for (size_t e = 0; e < M.edges.size(); ++e)
    crease[e] = (M.edge_class[e] == EdgeClass::Mountain || M.edge_class[e] == EdgeClass::Valley) &&
                (M.edge_assignment[e] == 'M' || M.edge_assignment[e] == 'V' ||
                 std::abs(M.edge_dihedral[e]) >= kSmoothDegrees * M_PI / 180);
  const std::vector<std::array<int, 3>> sides = triangle_edges(M);
  Eigen::AlignedBox3d box;
  for (const Vec3& p : M.position) box.extend(p);
  const double diag = std::max(box.diagonal().norm(), 1e-12);
  // Stacked layers (a flat fold's) are lifted by a hair along their normals, as in the working view.
  const std::vector<int>* layers = &M == &a.result.mesh && !a.result.triangle_layer.empty() ? &a.result.triangle_layer : nullptr;
  const double lift = 2e-4 * diag;

  struct Corner {
    Vec3 x, n;
    Vec2 u;
    int front, back;  // occlusion points
  };
  std::vector<Corner> corners;
  std::vector<std::array<float, 4>> piece_edges;  // 3 per piece
  std::vector<int> piece_triangle;
  std::vector<Vec3> points, normals;
  std::unordered_map<PointKey, int, PointHash> point_of;
  const double q = diag * 1e-7;
  auto point_index = [&](const Vec3& x, const Vec3& n) {
    PointKey k{{std::llround(x.x() / q), std::llround(x.y() / q), std::llround(x.z() / q), std::llround(n.x() * 1e3),
                std::llround(n.y() * 1e3), std::llround(n.z() * 1e3)}};
    auto [it, fresh] = point_of.try_emplace(k, int(points.size()));
    if (fresh) {
      points.push_back(x);
      normals.push_back(n);
    }
    return it->second;
  };
  std::vector<Piece> pieces;
  for (size_t t = 0; t < M.triangles.size(); ++t) {
    const Tri& T = M.triangles[t];
    std::array<Vec3, 3> x{M.position[T[0]], M.position[T[1]], M.position[T[2]]};
    const Vec3 up = layers && t < layers->size() && (*layers)[t] > 0 ? Vec3(face[t] * (lift * (*layers)[t])) : Vec3::Zero();
    const std::array<int, 3>& te = sides[t];
    pieces.clear();
    refine(x, kPieceEdge * diag, pieces);
    for (const Piece& p : pieces) {
      for (int c = 0; c < 3; ++c) {
        const Vec3& w = p.w[c];
        Corner C;
        C.x = w.x() * x[0] + w.y() * x[1] + w.z() * x[2];
        C.u = w.x() * M.pattern[T[0]] + w.y() * M.pattern[T[1]] + w.z() * M.pattern[T[2]];
        Vec3 n = w.x() * smooth[3 * t] + w.y() * smooth[3 * t + 1] + w.z() * smooth[3 * t + 2];
        C.n = n.norm() > 1e-12 ? Vec3(n.normalized()) : face[t];
        C.front = point_index(C.x, C.n);
        C.back = point_index(C.x, -C.n);
        C.x += up;
        corners.push_back(C);
        const int e = p.edge[c] >= 0 ? te[p.edge[c]] : -1;
        std::array<float, 4> line{1, 0, 0, 0};
        if (e >= 0 && M.edge_class[e] == EdgeClass::Boundary) line = {kOutlineShade, 0, 0, 2};
        else if (e >= 0 && crease[e]) line = {kCreaseShade, 0, 0, 1};
        piece_edges.push_back(line);
      }
      piece_triangle.push_back(int(t));
    }
  }
  // With the occlusion off there is nothing to bake (its slider turning it on marks the sheet dirty).
  // Nor during a drag: its drafts come every frame, and the release's full fold is baked.
  const bool bake = P.occlusion > 0 && !a.drafting;
  const std::vector<double> open = bake ? ambient_visibility(M.position, M.triangles, points, normals)
                                        : std::vector<double>(points.size(), 1.0);
  std::vector<float> v;
  v.reserve(corners.size() * 25);
  for (size_t i = 0; i < corners.size(); ++i) {
    const Corner& C = corners[i];
    const Vec3& f = face[piece_triangle[i / 3]];
    v.insert(v.end(), {float(C.x.x()), float(C.x.y()), float(C.x.z()), float(C.u.x()), float(C.u.y()), float(open[C.front]),
                       float(open[C.back]), float(C.n.x()), float(C.n.y()), float(C.n.z()), float(f.x()), float(f.y()), float(f.z())});
    const size_t first = i - i % 3;
    for (int k = 0; k < 3; ++k) v.insert(v.end(), piece_edges[first + k].begin(), piece_edges[first + k].end());
  }
  G.sheet.upload(v);
  P.refined_triangles = int(corners.size() / 3);
  P.occlusion_points = int(points.size());
  // The ground just under the lowest point, far wider than the sheet; the shadow map's square covers
  // the sheet's footprint and the blur around it.
  P.ground_z = float(box.min().z() - 2e-3 * diag);
  P.shadow_reach = float(0.3 * diag);
  const float pad = float(0.2 * diag);
  P.shadow_min = vec2(float(box.min().x()) - pad, float(box.min().y()) - pad);
  P.shadow_max = vec2(float(box.max().x()) + pad, float(box.max().y()) + pad);
  // The ground is drawn over the shadow map's square only: elsewhere it is the background's colour,
  // which the clear has already put there (a software renderer pays for every pixel it shades).
  const vec2 lo = P.shadow_min, hi = P.shadow_max;
  G.ground.upload({lo.x, lo.y, hi.x, lo.y, hi.x, hi.y, lo.x, lo.y, hi.x, hi.y, lo.x, hi.y});
  P.shadow_dirty = true;
  P.bake_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void draw_presentation(App& a, const mat4& vp, const vec3& eye, int px, int py, int pw, int ph, float scale, bool markers) {
  Presentation& P = a.presentation;
  Presentation::Gpu& G = *P.gpu;
  if (P.dirty) upload_presentation(a);
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  // On screen (with markers) the background stays: a window has nothing to show through it.
  const bool transparent = P.transparent && !markers;
  // Seen from below the ground, the ground would hide the sheet: it and its shadow are left out.
  const bool above = eye.z > P.ground_z;
  const bool shadow = !transparent && above && P.shadow > 0 && G.sheet.count() > 0;
  // The map depends on the sheet alone: drawn again only when it changed, at half the size while a
  // drag's drafts come every frame.
  const int size = a.drafting ? kShadowMapSize / 2 : kShadowMapSize;
  if (shadow && (P.shadow_dirty || G.shadow_map.width() != size) && G.shadow_map.create(size, size) &&
      G.shadow_blur.create(size, size)) {
    P.shadow_dirty = false;
    // The sheet from straight above, darkest where it is lowest, then blurred twice each way.
    glDisable(GL_DEPTH_TEST);
    G.shadow_map.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendEquation(GL_MAX);
    glBlendFunc(GL_ONE, GL_ONE);
    const GLuint sp = a.shaders.shadow.get();
    glUseProgram(sp);
    const mat4 map = glm::ortho(P.shadow_min.x, P.shadow_max.x, P.shadow_min.y, P.shadow_max.y, -1.0f, 1.0f);
    glUniformMatrix4fv(glGetUniformLocation(sp, "u_map"), 1, GL_FALSE, glm::value_ptr(map));
    glUniform1f(glGetUniformLocation(sp, "u_ground"), P.ground_z);
    glUniform1f(glGetUniformLocation(sp, "u_reach"), P.shadow_reach);
    G.sheet.draw(GL_TRIANGLES);
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);
    const GLuint bp = a.shaders.blur.get();
    glUseProgram(bp);
    glUniform1i(glGetUniformLocation(bp, "u_source"), 0);
    glActiveTexture(GL_TEXTURE0);
    // The blur's taps 2.5 texels of the longer side apart, the same ground distance both ways (the
    // map's square may be a rectangle); three passes each way make it smooth (sigma ~1.7 % of it).
    const vec2 extent = P.shadow_max - P.shadow_min;
    const float spread = 2.5f / kShadowMapSize * std::max(extent.x, extent.y);  // the same on the ground at either size
    for (int pass = 0; pass < 3; ++pass) {
      G.shadow_blur.bind();
      glBindTexture(GL_TEXTURE_2D, G.shadow_map.texture());
      glUniform2f(glGetUniformLocation(bp, "u_step"), spread / extent.x, 0.0f);
      G.fullscreen.draw();
      G.shadow_map.bind();
      glBindTexture(GL_TEXTURE_2D, G.shadow_blur.texture());
      glUniform2f(glGetUniformLocation(bp, "u_step"), 0.0f, spread / extent.y);
      G.fullscreen.draw();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
  }
  glViewport(px, py, pw, ph);
  glEnable(GL_SCISSOR_TEST);
  glScissor(px, py, pw, ph);
  if (transparent) glClearColor(0, 0, 0, 0);
  else glClearColor(P.background.r, P.background.g, P.background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  if (shadow) {
    const GLuint gp = a.shaders.ground.get();
    glUseProgram(gp);
    glUniformMatrix4fv(glGetUniformLocation(gp, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniform1f(glGetUniformLocation(gp, "u_height"), P.ground_z);
    glUniform3f(glGetUniformLocation(gp, "u_color"), P.background.r, P.background.g, P.background.b);
    glUniform1f(glGetUniformLocation(gp, "u_strength"), shadow ? P.shadow : 0.0f);
    glUniform2f(glGetUniformLocation(gp, "u_shadow_min"), P.shadow_min.x, P.shadow_min.y);
    glUniform2f(glGetUniformLocation(gp, "u_shadow_max"), P.shadow_max.x, P.shadow_max.y);
    glUniform1i(glGetUniformLocation(gp, "u_shadow"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, G.shadow_map.texture());
    G.ground.draw(GL_TRIANGLES);
  }
  const GLuint pp = a.shaders.paper.get();
  glUseProgram(pp);
  glUniformMatrix4fv(glGetUniformLocation(pp, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(vp));
  glUniform3f(glGetUniformLocation(pp, "u_eye"), eye.x, eye.y, eye.z);
  // The key light from above, over the viewer's shoulder.
  const vec3 to_eye = glm::normalize(eye - a.cam3.target);
  const vec3 side = glm::length(glm::cross(to_eye, vec3(0, 0, 1))) > 1e-4f ? glm::normalize(glm::cross(to_eye, vec3(0, 0, 1))) : vec3(1, 0, 0);
  const vec3 key = glm::normalize(to_eye + 0.5f * side + vec3(0, 0, 1.2f));
  glUniform3f(glGetUniformLocation(pp, "u_key_dir"), key.x, key.y, key.z);
  glUniform3f(glGetUniformLocation(pp, "u_front"), P.front.r, P.front.g, P.front.b);
  glUniform3f(glGetUniformLocation(pp, "u_back"), P.back.r, P.back.g, P.back.b);
  glUniform1f(glGetUniformLocation(pp, "u_occlusion"), P.occlusion);
  glUniform1f(glGetUniformLocation(pp, "u_line_width"), 1.2f * scale);
  bind_sheet_image(a, pp);
  G.sheet.draw(GL_TRIANGLES);
  if (markers) draw_markers(a, false, vp, ph, scale);
  glDisable(GL_DEPTH_TEST);
}

std::vector<unsigned char> render_presentation(App& a, int w, int h, float scale, bool frame, std::string& error) {
  Presentation& P = a.presentation;
  render::OffscreenTarget fb;
  if (!fb.create(w, h, P.samples) && !fb.create(w, h, 1)) {
    error = "could not create a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer";
    return {};
  }
  fb.bind();
  const int split = P.both_views ? w / 2 : 0;  // the pattern view's width
  const float aspect = float(w - split) / float(h);
  if (frame) frame_sheet(a, aspect, 0.96f);
  if (split > 0) {
    // The pattern view fitted to its half, without markers.
    const Camera2D kept = a.cam2;
    const Eigen::AlignedBox2d b = pattern_box(a.scene);
    const float half_aspect = float(split) / float(h);
    a.cam2.center = vec2(float(b.center().x()), float(b.center().y()));
    a.cam2.half_height = 0.55f * std::max(float(b.sizes().y()), float(b.sizes().x()) / half_aspect);
    draw_view(a, true, view_proj2(a, half_aspect), vec3(a.cam2.center, 5.0f), 0, 0, split, h, scale, false);
    a.cam2 = kept;
  }
  const bool live = P.enabled;
  P.enabled = true;
  draw_presentation(a, view_proj3(a, aspect), eye3(a), split, 0, w - split, h, scale, false);
  P.enabled = live;
  std::vector<unsigned char> px = fb.read_rgba();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (P.transparent)  // the resolve averaged premultiplied samples: back to straight alpha
    for (size_t i = 0; i < px.size(); i += 4)
      if (px[i + 3] > 0 && px[i + 3] < 255)
        for (int c = 0; c < 3; ++c) px[i + c] = (unsigned char)std::min(255, px[i + c] * 255 / px[i + 3]);
  return px;
}

}  // namespace paperfold::app
