// GPU buffers of the studio: the shown mesh (rebuilt only when a new mesh arrives) and the contour
// points (rebuilt when points, selection, pins or hover change).
#include "app/studio.h"
#include "core/sheet/triangulation.h"

#include <cmath>
#include <unordered_map>

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

vec3 colormap(float t) {  // blue -> cyan -> yellow -> red
  t = std::clamp(t, 0.0f, 1.0f);
  const vec3 c[4] = {{0.15f, 0.3f, 0.9f}, {0.1f, 0.85f, 0.9f}, {0.95f, 0.9f, 0.15f}, {0.9f, 0.15f, 0.1f}};
  float s = t * 3;
  int i = std::min(2, int(s));
  return glm::mix(c[i], c[i + 1], s - i);
}

vec3 level_color(int level) {
  // Green, lime, teal, orange, violet: none of them is a crease colour (red, blue), the stretched
  // edges' magenta, the new folds' yellow, the hover's cyan, the crossings' brown or the grey of
  // splits that are no crease.
  static const vec3 palette[5] = {{0.1f, 0.6f, 0.2f}, {0.45f, 0.6f, 0.0f}, {0.0f, 0.45f, 0.45f}, {0.95f, 0.55f, 0.1f},
                                  {0.5f, 0.35f, 0.75f}};
  return palette[((level % 5) + 5) % 5];
}

void push_line(std::vector<float>& v, const vec3& p, const vec3& q, const vec4& c) {
  for (const vec3& x : {p, q}) v.insert(v.end(), {x.x, x.y, x.z, c.r, c.g, c.b, c.a});
}

// A split is a crease when the sheet bends somewhere along it; the others (chords of flat pieces)
// are drawn thin and grey in the pattern view, so they do not read as folds.
// A fold that turns by less than the display's bend angle everywhere along it is drawn as a bend
// (smooth shading, no crease line) in both views; the scene's own creases always show. A level
// above the full depth shows its splits only: its pieces' triangulations are not yet its folds.
std::vector<char> drawn_creases(const App& a, const FoldMesh& M) {
  const auto& splits = shown_tree(a).splits;
  const double bend = a.bend_degrees * 3.14159265358979 / 180;
  const bool cut = a.stepper.level < a.stepper.depth;
  std::vector<char> crease(splits.size(), 0), out(M.edges.size(), 0);
  for (size_t e = 0; e < M.edges.size(); ++e)
    if (M.edge_split[e] >= 0 && M.edge_split[e] < int(splits.size()) &&
        (M.edge_class[e] == EdgeClass::Mountain || M.edge_class[e] == EdgeClass::Valley) &&
        (splits[M.edge_split[e]].kind == SplitKind::Prescribed || std::abs(M.edge_dihedral[e]) >= bend))
      crease[M.edge_split[e]] = 1;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    const EdgeClass c = M.edge_class[e];
    if (c != EdgeClass::Mountain && c != EdgeClass::Valley) continue;
    const int s = M.edge_split[e];
    if (M.edge_assignment[e] || (s >= 0 && s < int(splits.size()) && splits[s].kind == SplitKind::Prescribed)) out[e] = 1;
    else if (s >= 0 && s < int(splits.size())) out[e] = crease[s];
    else out[e] = !cut && std::abs(M.edge_dihedral[e]) >= bend;
  }
  return out;
}

// Shaded smooth across bends: the normal at corner k of triangle t is the area-weighted mean of the
// triangles around the vertex that turn from t by less than the bend angle (a crease stays sharp).
std::vector<Vec3> corner_normals(const FoldMesh& M, double bend_degrees, std::vector<Vec3>* face_normals) {
  std::vector<Vec3> face_normal(M.triangles.size(), Vec3::Zero());
  std::vector<double> face_area(M.triangles.size(), 0);
  std::vector<std::vector<int>> around(M.position.size());
  for (size_t t = 0; t < M.triangles.size(); ++t) {
    const Tri& T = M.triangles[t];
    const Vec3 n3 = (M.position[T[1]] - M.position[T[0]]).cross(M.position[T[2]] - M.position[T[0]]);
    face_area[t] = n3.norm();
    if (face_area[t] > 0) face_normal[t] = n3 / face_area[t];
    for (int k : T) around[k].push_back(int(t));
  }
  const double cos_bend = std::cos(bend_degrees * 3.14159265358979 / 180) - 1e-12;
  std::vector<Vec3> out(M.triangles.size() * 3);
  for (size_t t = 0; t < M.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      Vec3 sum = Vec3::Zero();
      for (int o : around[M.triangles[t][c]])
        if (face_normal[o].dot(face_normal[t]) >= cos_bend) sum += face_area[o] * face_normal[o];
      out[3 * t + c] = sum.norm() > 0 ? Vec3(sum.normalized()) : face_normal[t];
    }
  if (face_normals) *face_normals = std::move(face_normal);
  return out;
}

std::vector<std::array<int, 3>> triangle_edges(const FoldMesh& M) {
  std::unordered_map<long long, int> edge_of;  // edge lookup by vertex pair
  for (size_t e = 0; e < M.edges.size(); ++e) edge_of[(long long)M.edges[e][0] << 32 | M.edges[e][1]] = int(e);
  auto eid = [&](int u, int v) {
    if (u > v) std::swap(u, v);
    auto it = edge_of.find((long long)u << 32 | v);
    return it == edge_of.end() ? -1 : it->second;
  };
  std::vector<std::array<int, 3>> out(M.triangles.size());
  for (size_t t = 0; t < M.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) out[t][k] = eid(M.triangles[t][(k + 1) % 3], M.triangles[t][(k + 2) % 3]);
  return out;
}

// Rebuilds the sheet and line buffers from the shown mesh (only when a new mesh arrived). In the 3D
// view the mesh's edge lines (creases, boundary, the level's new folds, error colours, wireframe) are
// drawn by the sheet shader itself, from three edge colours per triangle: no separate line geometry,
// which a software rasteriser pays for by the length of every thin quad.
void upload_mesh(App& a) {
  const FoldMesh& M = shown_mesh(a);
  const int level = a.stepper.level;
  const auto& splits = shown_tree(a).splits;
  // Per edge: its colour in the 3D view (alpha 0: not drawn, 1: drawn) and its lines in the pattern view.
  std::vector<vec4> edge_color(M.edges.size(), vec4(0.0f));
  std::vector<float> l2, flat2, curved2;
  const std::vector<char> crease_edge = drawn_creases(a, M);
  auto drawn_as_crease = [&](size_t e) { return bool(crease_edge[e]); };
  std::vector<char> crease(splits.size(), 0);  // per split: drawn as a crease somewhere along it
  for (size_t e = 0; e < M.edges.size(); ++e)
    if (crease_edge[e] && M.edge_split[e] >= 0 && M.edge_split[e] < int(splits.size())) crease[M.edge_split[e]] = 1;
  const bool solved = a.have_result && a.result.crease_pattern.solved;  // the crease solver's sheet
  for (size_t e = 0; e < M.edges.size(); ++e) {
    const auto [u, v] = M.edges[e];
    vec3 pu(float(M.pattern[u].x()), float(M.pattern[u].y()), 0), pv(float(M.pattern[v].x()), float(M.pattern[v].y()), 0);
    const int s = M.edge_split[e];
    const EdgeClass c = M.edge_class[e];
    const bool new_fold = s >= 0 && s < int(splits.size()) && splits[s].level == level && level < a.stepper.depth;
    vec4& col = edge_color[e];
    const bool is_crease = drawn_as_crease(e);
    const bool bent = s >= 0 && s < int(splits.size()) && (splits[s].kind == SplitKind::Curved || splits[s].kind == SplitKind::Kinked ||
                                                           splits[s].kind == SplitKind::CurvedCrease);
    if (new_fold) {
      col = vec4(kNewFold, 1);
      push_line(l2, pu, pv, col);
      if (bent) push_line(curved2, pu, pv, vec4(0.97f, 0.97f, 0.97f, 1));
      continue;
    }
    if (a.show_error) {
      // The triangles carry the error colours; creases stay visible as dark lines, and the outline.
      if (is_crease && a.show_creases) {
        col = vec4(0.3f, 0.3f, 0.3f, 1);  // a thin grey line: the colours are the error's
        push_line(flat2, pu, pv, col);  // thin in the pattern view
      } else if (c == EdgeClass::Boundary) {
        col = vec4(0.25f, 0.22f, 0.2f, 1);
        push_line(l2, pu, pv, col);
      }
      continue;
    }
    if (a.show_creases && is_crease) {
      float k = std::clamp(float(std::abs(M.edge_dihedral[e]) / 3.1416f) * 1.5f + 0.35f, 0.35f, 1.0f);
      col = vec4(glm::mix(vec3(0.95f), c == EdgeClass::Mountain ? kMountain : kValley, k), 1);
    } else if (c == EdgeClass::Boundary) {
      col = vec4(0.25f, 0.22f, 0.2f, 1);
      push_line(l2, pu, pv, col);
    } else if (a.wireframe) {
      col = vec4(0.5f, 0.5f, 0.5f, 1);  // neutral: blue is a valley
      push_line(l2, pu, pv, col);
    }
    // A crease pattern's creases (mesh edges with the scene's assignment, on no split of the method),
    // and the creases on no split (a hole's or a cut's bridge that folds) in the first level's colour.
    // A crease pattern's facet diagonals that bend are not folds (its panel says how far they bend).
    if (a.show_folds2d && s < 0 && is_crease && M.edge_assignment[e])
      push_line(l2, pu, pv, vec4(c == EdgeClass::Mountain ? kMountain : kValley, 1));
    else if (a.show_folds2d && s < 0 && is_crease && c != EdgeClass::Boundary && !solved)
      push_line(l2, pu, pv, vec4(level_color(0), 1));
    if (a.show_folds2d && s >= 0 && s < int(splits.size())) {
      // The scene's own creases in their mountain and valley colours; the method's folds by level.
      if (splits[s].kind == SplitKind::Prescribed && is_crease) push_line(l2, pu, pv, vec4(c == EdgeClass::Mountain ? kMountain : kValley, 1));
      else if (crease[s] && splits[s].kind != SplitKind::Prescribed) push_line(l2, pu, pv, vec4(level_color(splits[s].level), 1));
      else push_line(flat2, pu, pv, vec4(0.55f, 0.55f, 0.55f, 1));
      // A curved or kinked fold: a light core along its line, so it reads apart from a straight one.
      if (bent) push_line(curved2, pu, pv, vec4(0.97f, 0.97f, 0.97f, 1));
    }
  }
  const std::vector<std::array<int, 3>> sides = triangle_edges(M);
  Eigen::AlignedBox2d box;
  for (const Vec2& p : M.pattern) box.extend(p);
  a.uv_offset = vec2(float(box.min().x()), float(box.min().y()));
  a.uv_scale = float(std::max(box.sizes().maxCoeff(), 1e-12));
  std::vector<Vec3> face_normal;
  const std::vector<Vec3> smooth = corner_normals(M, a.bend_degrees, &face_normal);
  const std::vector<int>* layers = &M == &a.result.mesh && !a.result.triangle_layer.empty() ? &a.result.triangle_layer : nullptr;
  const float lift = 2e-4f * float(box.diagonal().norm());
  std::vector<float> s3, s2;
  s3.reserve(M.triangles.size() * 3 * 23);
  for (const Tri& t : M.triangles) {
    // Edge k is the one opposite corner k; the triangle's error colour is the worst of its edges.
    const std::array<int, 3>& te = sides[&t - M.triangles.data()];
    double err = 0;
    for (int k = 0; k < 3; ++k)
      if (te[k] >= 0) err = std::max(err, M.edge_rel_error[te[k]]);
    vec3 c = colormap(float(err / std::max(1e-9f, a.error_max)));
    const int ti = int(&t - M.triangles.data());
    for (int corner = 0; corner < 3; ++corner) {
      const int k = t[corner];
      const vec3 n = to_glm(smooth[3 * ti + corner]);
      vec3 p = to_glm(M.position[k]);
      // Stacked layers (a flat fold's): each lifted off the one below by a hair along its normal,
      // so they keep a stable order instead of fighting over depth.
      if (layers && ti < int(layers->size()) && (*layers)[ti] > 0) p += to_glm(face_normal[ti]) * (lift * float((*layers)[ti]));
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
  // (collinear outline points dropped, then the outline's own triangulation: patterns may be
  // non-convex) instead of the mesh, whose long thin triangles are what a software rasteriser is
  // slowest at.
  if (!a.show_error) {
    // The coarsest level's regions: each piece's outline with its holes joined by bridges, and a cut
    // sheet's pieces between its tips' splits (no region holds both lips of a cut).
    const auto& T = shown_tree(a);
    for (const int r : regions_at_level(T, 0)) {
      const std::vector<int>& loop = T.regions[r].boundary;
      const int n = int(loop.size());
      if (n < 3) continue;
      std::vector<Vec2> corner;
      for (int i = 0; i < n; ++i) {
        const Vec2 prev = T.pattern[loop[(i + n - 1) % n]], here = T.pattern[loop[i]], next = T.pattern[loop[(i + 1) % n]];
        const Vec2 d0 = here - prev, d1 = next - here;
        const double c = d0.x() * d1.y() - d0.y() * d1.x();
        // A corner, or the far end of a bridge (the loop turns back there).
        if (std::abs(c) > 1e-9 * d0.norm() * d1.norm() || d0.dot(d1) < 0) corner.push_back(here);
      }
      std::vector<int> outline(corner.size());
      for (size_t i = 0; i < corner.size(); ++i) outline[i] = int(i);
      const PlanarMesh P = corner.size() >= 3 ? triangulate_regions(corner, {outline}, {0}, 0, 0) : PlanarMesh{};
      for (const Tri& t : P.triangles) {
        for (int k : t) {
          const vec2 u(float(P.pattern[k].x()), float(P.pattern[k].y()));
          s2.insert(s2.end(), {u.x, u.y, 0.0f, u.x, u.y, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 1.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
        }
      }
    }
  }
  a.sheet3d.upload(s3);
  a.sheet2d.upload(s2);
  a.lines2d.upload(l2);
  a.flat2d.upload(flat2);
  a.curved2d.upload(curved2);
  a.shown_stats = compute_stats(M);
  a.mesh_dirty = false;
  a.presentation.dirty = true;  // rebuilt when next drawn in the presentation style
}

// Contour points and mismatched contour edges change every drag frame: a small buffer of their own.
void upload_points(App& a) {
  std::vector<Vec3> anchors;
  for (const Anchor& k : a.scene.anchors) anchors.push_back(k.position);
  const std::vector<Vec3> contour = shown_contour(a);
  // Triangles where the sheet passes through itself (the full fold's, when it is the one shown).
  const FoldMesh& shown = shown_mesh(a);
  const bool full = a.have_result && &shown == &a.result.mesh;
  PointsKey key{a.scene.pattern, contour, anchors, a.selection.points, a.pinned, a.hovered, a.hovered_anchor, a.flag_tolerance,
                full ? a.result.self_intersecting_triangles : std::vector<int>{}};
  if (key == a.points_key) return;
  a.points_key = std::move(key);
  std::vector<float> p3, p2;
  for (size_t i = 0; i < a.scene.contour.size(); ++i) {
    vec4 c(kPoint, 1);
    if (a.pinned.count(int(i))) c = vec4(kPinned, 1);
    if (a.selection.contains(int(i))) c = vec4(kSelected, 1);
    if (int(i) == a.hovered) c = vec4(kHovered, 1);
    vec3 x = to_glm(contour[i]);
    p3.insert(p3.end(), {x.x, x.y, x.z, c.r, c.g, c.b, c.a});
    p2.insert(p2.end(), {float(a.scene.pattern[i].x()), float(a.scene.pattern[i].y()), 0.0f, c.r, c.g, c.b, c.a});
  }
  // Anchors (white, cyan under the cursor): interior points of the sheet with a known 3D position.
  for (size_t k = 0; k < a.scene.anchors.size(); ++k) {
    const Anchor& A = a.scene.anchors[k];
    const vec3 x = to_glm(A.position), c = int(k) == a.hovered_anchor ? kHovered : kAnchor;
    p3.insert(p3.end(), {x.x, x.y, x.z, c.r, c.g, c.b, 1.0f});
    p2.insert(p2.end(), {float(A.pattern.x()), float(A.pattern.y()), 0.0f, c.r, c.g, c.b, 1.0f});
  }
  a.points3d.upload(p3);
  a.points2d.upload(p2);
  // Contour edges whose 3D length differs from the pattern length (free drags, stretched input).
  std::vector<float> f3, f2;
  const vec4 magenta(kStretched, 1);
  // (Not on an animation frame or a clip's: its contour is the frame's, not the edited one.)
  const bool other_frame = (a.timeline.showing && a.timeline.animation) || a.recording.showing;
  for (int e : other_frame ? std::vector<int>{} : editor::mismatched_edges(a.scene, a.flag_tolerance)) {
    size_t j = (e + 1) % a.scene.contour.size();
    push_line(f3, to_glm(a.scene.contour[e]), to_glm(a.scene.contour[j]), magenta);
    push_line(f2, vec3(float(a.scene.pattern[e].x()), float(a.scene.pattern[e].y()), 0),
              vec3(float(a.scene.pattern[j].x()), float(a.scene.pattern[j].y()), 0), magenta);
  }
  const vec4 brown(kCrossing, 1);
  for (int t : a.points_key.crossing) {
    if (t < 0 || t >= int(shown.triangles.size())) continue;
    const Tri& T = shown.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int u = T[k], v = T[(k + 1) % 3];
      push_line(f3, to_glm(shown.position[u]), to_glm(shown.position[v]), brown);
      push_line(f2, vec3(float(shown.pattern[u].x()), float(shown.pattern[u].y()), 0),
                vec3(float(shown.pattern[v].x()), float(shown.pattern[v].y()), 0), brown);
    }
  }
  a.flagged3d.upload(f3);
  a.flagged2d.upload(f2);
}

}  // namespace paperfold::app
