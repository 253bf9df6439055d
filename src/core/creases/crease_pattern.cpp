#include "core/creases/crease_pattern.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <unordered_map>
#include <numbers>

#include "core/mesh/mesh_edges.h"
#include "core/sheet/geometry.h"
#include "core/sheet/holes.h"
#include "core/sheet/polygon.h"  // signed_area

namespace paperfold {

bool is_unfolded_crease_pattern(const Scene& s) { return !s.creases.empty() && lies_flat(s); }

namespace {
// Per vertex: whether it lies on a cut (either lip).
std::vector<char> on_cut(const CreaseSheet& C) {
  std::vector<char> on(C.pattern.size(), 0);
  for (const CutLips& L : C.cuts)
    for (const auto* lip : {&L.left, &L.right})
      for (int v : *lip) on[v] = 1;
  return on;
}

// A hole's loop in the scene hole's own orientation, from the vertex at its first point.
std::vector<int> hole_loop(const Hole& H, const CreaseSheet& C, int k) {
  std::vector<int> loop = k < int(C.holes.size()) ? C.holes[k] : std::vector<int>{};
  if (loop.empty()) return loop;
  if (signed_area(H.pattern) > 0) std::reverse(loop.begin(), loop.end());  // the sheet's loop runs clockwise
  size_t first = 0;
  for (size_t i = 1; i < loop.size(); ++i)
    if ((C.pattern[loop[i]] - H.pattern[0]).squaredNorm() < (C.pattern[loop[first]] - H.pattern[0]).squaredNorm()) first = i;
  std::rotate(loop.begin(), loop.begin() + first, loop.end());
  return loop;
}
}  // namespace

std::vector<int> frame_loop(const Scene& scene, const CreaseSheet& C) {
  // The outer border without the cuts' lips (they are the frame's cuts).
  const std::vector<char> cut = on_cut(C);
  std::vector<int> loop;
  for (int v : C.border)
    if (!cut[v]) loop.push_back(v);
  if (signed_area(scene.pattern) < 0 && !loop.empty()) std::reverse(loop.begin() + 1, loop.end());
  return loop;
}

std::vector<int> frame_points(const Scene& scene, const CreaseSheet& C) {
  std::vector<int> order = frame_loop(scene, C);
  for (size_t k = 0; k < scene.holes.size(); ++k) {
    const std::vector<int> loop = hole_loop(scene.holes[k], C, int(k));
    order.insert(order.end(), loop.begin(), loop.end());
  }
  // Cuts that meet share their points there: each vertex once.
  std::vector<char> seen(C.pattern.size(), 0);
  for (int v : order) seen[v] = 1;
  for (const CutLips& L : C.cuts)
    for (const auto* lip : {&L.left, &L.right})
      for (int v : *lip)
        if (!seen[v]) seen[v] = 1, order.push_back(v);
  return order;
}

Scene folded_frame(const Scene& scene, const CreaseSheet& C, const CreaseState& state) {
  Scene S;
  S.name = scene.name;
  S.settings = scene.settings;
  for (int v : frame_loop(scene, C)) {
    S.pattern.push_back(C.pattern[v]);
    S.contour.push_back(state.position[v]);
  }
  for (size_t k = 0; k < scene.holes.size(); ++k) {
    Hole H;
    for (int v : hole_loop(scene.holes[k], C, int(k))) H.pattern.push_back(C.pattern[v]), H.contour.push_back(state.position[v]);
    S.holes.push_back(std::move(H));
  }
  for (const CutLips& L : C.cuts) {
    Cut K;
    for (size_t i = 0; i < L.left.size(); ++i) {
      K.pattern.push_back(C.pattern[L.left[i]]);
      K.left.push_back(state.position[L.left[i]]);
      K.right.push_back(state.position[L.right[i]]);
    }
    S.cuts.push_back(std::move(K));
  }
  for (size_t v = 0; v < C.pattern.size(); ++v)
    if (!C.on_border[v]) S.anchors.push_back({C.pattern[v], state.position[v]});
  // Each crease with the angle it has in this state, as a two-frame FOLD file's edges_foldAngle are
  // its folded form's (the fold of the frame, and its exports, carry the state's own angles).
  for (size_t h = 0; h < C.hinges.size(); ++h) {
    const Hinge& H = C.hinges[h];
    if (H.assignment == 0) continue;  // a diagonal of a facet
    Crease K;
    K.pattern = {C.pattern[H.a], C.pattern[H.b]};
    K.assignment = H.assignment;
    if (H.kind == Hinge::Kind::Driven) {
      const double a = h < state.angle.size() ? state.angle[h] : hinge_angle(H, state.position);
      K.angle = std::abs(a) * 180 / std::numbers::pi;
    }
    S.creases.push_back(std::move(K));
  }
  return S;
}

bool state_of_frame(const Scene& frame, const CreaseSheet& C, double tolerance, CreaseState& state) {
  state.position.assign(C.pattern.size(), Vec3::Zero());
  state.angle.clear();
  const double tol2 = tolerance * tolerance;
  // The frame's holes and cuts place their points too (a cut's lips told apart by the sheet's own).
  std::vector<char> placed(C.pattern.size(), 0);
  for (size_t k = 0; k < frame.holes.size() && k < C.holes.size(); ++k)
    for (int v : C.holes[k])
      for (size_t i = 0; i < frame.holes[k].pattern.size(); ++i)
        if ((frame.holes[k].pattern[i] - C.pattern[v]).squaredNorm() <= tol2) state.position[v] = frame.holes[k].contour[i], placed[v] = 1;
  for (size_t c = 0; c < frame.cuts.size() && c < C.cuts.size(); ++c)
    for (size_t j = 0; j < C.cuts[c].left.size(); ++j)
      for (size_t i = 0; i < frame.cuts[c].pattern.size(); ++i)
        if ((frame.cuts[c].pattern[i] - C.pattern[C.cuts[c].left[j]]).squaredNorm() <= tol2) {
          state.position[C.cuts[c].left[j]] = frame.cuts[c].left[i], placed[C.cuts[c].left[j]] = 1;
          if (C.cuts[c].right[j] != C.cuts[c].left[j])
            state.position[C.cuts[c].right[j]] = frame.cuts[c].right[i], placed[C.cuts[c].right[j]] = 1;
        }
  for (size_t v = 0; v < C.pattern.size(); ++v) {
    const int p = C.scene_point[v];
    if (p >= 0 && p < int(frame.contour.size())) {
      state.position[v] = frame.contour[p];
      continue;
    }
    if (placed[v]) continue;
    int best = -1;
    double d2 = tol2;
    for (size_t k = 0; k < frame.anchors.size(); ++k) {
      const double d = (frame.anchors[k].pattern - C.pattern[v]).squaredNorm();
      if (d <= d2) d2 = d, best = int(k);
    }
    if (best < 0) return false;
    state.position[v] = frame.anchors[best].position;
  }
  for (const Hinge& H : C.hinges) state.angle.push_back(hinge_angle(H, state.position));
  return true;
}

namespace {
// The fold's outputs from a sheet's state (F.sheet, F.state): the folded frame, the mesh and the tree.
void lay_out_fold(const Scene& scene, const FoldOptions& options, CreasePatternFold& F) {
  const CreaseSheet& C = F.sheet;
  // The folded frame, with the scene's own orientation and its point 0 first.
  F.scene = folded_frame(scene, C, F.state);
  const std::vector<int> loop = frame_loop(scene, C);
  // The mesh: the folded frame's points in its own numbering (the outline, the holes, the cuts' lips:
  // all_pattern_points), then the inside points.
  std::vector<int> vertex_of(C.pattern.size(), -1), order = frame_points(scene, C);
  for (size_t v = 0; v < C.pattern.size(); ++v)
    if (!C.on_border[v]) order.push_back(int(v));
  for (size_t k = 0; k < order.size(); ++k) vertex_of[order[k]] = int(k);
  FoldMesh& M = F.mesh;
  for (int v : order) {
    M.position.push_back(F.state.position[v]);
    M.pattern.push_back(C.pattern[v]);
    M.vertex_point.push_back(vertex_of[v]);
  }
  for (const Tri& t : C.triangles) {
    M.triangles.push_back({vertex_of[t[0]], vertex_of[t[1]], vertex_of[t[2]]});
    M.triangle_region.push_back(0);
  }
  build_edges(M, {}, options.flat_angle_degrees);
  std::unordered_map<long long, char> assignment;
  std::vector<char> used(scene.creases.size(), 0);
  for (const Hinge& H : C.hinges)
    if (H.assignment != 0) {
      assignment[edge_key(vertex_of[H.a], vertex_of[H.b])] = H.assignment;
      if (H.crease >= 0 && H.crease < int(used.size())) used[H.crease] = 1;
    }
  apply_assignments(M, assignment);
  F.creases_used = int(std::count(used.begin(), used.end(), 1));
  // The tree of the one region, over the mesh's points.
  SubdivisionTree& T = F.tree;
  T.pattern = M.pattern;
  T.position = M.position;
  T.point_split.assign(M.pattern.size(), -1);
  T.contour_points = int(loop.size());
  Region root;
  if (C.loops.empty()) {
    for (size_t k = 0; k < loop.size(); ++k) root.boundary.push_back(int(k)), root.on_contour.push_back(1);
  } else {  // holes and cuts inside the sheet joined to the outer border by bridges (core/sheet/holes.h)
    auto ids = [&](const std::vector<int>& l) {
      std::vector<int> out;
      for (int v : l) out.push_back(vertex_of[v]);
      return out;
    };
    std::vector<std::vector<int>> inner;
    for (const std::vector<int>& l : C.loops) inner.push_back(ids(l));
    JoinedBorder J = join_loops(T.pattern, T.position, ids(C.border), inner, std::vector<char>(inner.size(), 0), options.length_tolerance);
    root.boundary = std::move(J.loop);
    root.on_contour = std::move(J.on_contour);
  }
  root.stop = StopReason::NoGain;  // not one rigid piece: the self-intersection check searches it whole
  T.regions.push_back(std::move(root));
  for (const Hinge& H : C.hinges)
    if (H.assignment != 0)
      T.prescribed.push_back({vertex_of[H.a], vertex_of[H.b], H.assignment,
                              H.kind == Hinge::Kind::Driven ? std::abs(H.target) * 180 / std::numbers::pi
                                                            : std::numeric_limits<double>::quiet_NaN(),
                              H.crease});
}
}  // namespace

CreasePatternFold fold_crease_pattern(const Scene& scene, const FoldOptions& options, const CreaseState* warm) {
  CreasePatternFold F;
  Eigen::AlignedBox2d box;
  for (const Vec2& p : scene.pattern) box.extend(p);
  const double snap = options.crease_vertex_tolerance * box.diagonal().norm();
  // A warm start from a fold of the same crease pattern brings its sheet along.
  const bool same_sheet = warm && warm->sheet && warm->sheet->source == crease_sheet_source(scene, snap);
  F.sheet = same_sheet ? *warm->sheet : build_crease_sheet(scene, snap);
  for (const Message& m : F.sheet.messages) (m.severity == Message::Severity::Error ? F.errors : F.warnings).push_back(m);
  if (!F.sheet.ok()) {
    if (F.errors.empty())
      F.errors.push_back({Message::Severity::Error, "crease_arrangement", "the crease pattern has no facets", -1});
    return F;
  }
  const CreaseSheet& C = F.sheet;
  CreaseSolveOptions so;
  so.fold_amount = options.fold_amount;
  const bool fits = warm && warm->position.size() == C.pattern.size() && warm->angle.size() == C.hinges.size();
  if (fits && (same_sheet || !warm->sheet)) F.state = *warm;
  else F.state = flat_state(C);
  F.state.sheet = same_sheet ? warm->sheet : std::make_shared<const CreaseSheet>(C);
  F.report = solve_crease_sheet(C, F.state, so);
  if (!F.report.converged)
    F.warnings.push_back({Message::Severity::Warning, "crease_solve_not_converged",
                          "the crease solver stopped before the edge lengths and flat facets were met (largest edge "
                          "error " + std::to_string(F.report.max_edge_error * 100) + " %)",
                          -1});
  if (options.fold_amount > 0 && C.driven > 0 && F.report.converged && F.report.crease_turn_max < 0.25)
    F.warnings.push_back({Message::Severity::Warning, "creases_held_flat",
                          "no crease turned by a quarter of its goal: the exact folded state found near the targets is "
                          "nearly flat (curved creases and other patterns whose facets must bend far may fold only "
                          "with stretched edges)",
                          -1});
  if (!F.report.rigid)
    F.warnings.push_back({Message::Severity::Warning, "facets_bend",
                          "the crease pattern has no rigid state at this fold amount: facets bend by up to " +
                              std::to_string(F.report.facet_bending_max) + " degrees",
                          -1});
  lay_out_fold(scene, options, F);
  return F;
}

CreasePatternFold fold_placed_crease_pattern(const Scene& scene, const FoldOptions& options) {
  CreasePatternFold F;
  Eigen::AlignedBox2d box;
  for (const Vec2& p : scene.pattern) box.extend(p);
  const double diag = box.diagonal().norm();
  F.sheet = build_crease_sheet(scene, options.crease_vertex_tolerance * diag);
  for (const Message& m : F.sheet.messages) (m.severity == Message::Severity::Error ? F.errors : F.warnings).push_back(m);
  if (!F.sheet.ok()) {
    if (F.errors.empty())
      F.errors.push_back({Message::Severity::Error, "crease_arrangement", "the crease pattern has no facets", -1});
    return F;
  }
  if (!state_of_frame(scene, F.sheet, 1e-9 * diag, F.state)) {
    F.errors.push_back({Message::Severity::Error, "cuts_unsupported",
                        "a cut sheet with placed creases folds only as a whole folded frame: every point where creases "
                        "meet inside the sheet needs an anchor (a crease drag's frame, or a two-frame FOLD file's)",
                        -1});
    return F;
  }
  F.state.sheet = std::make_shared<const CreaseSheet>(F.sheet);
  // The frame as it is: each crease's goal is the angle it has, so the report measures the sheet alone.
  std::vector<double> target = F.state.angle;
  measure_crease_state(F.sheet, F.state, target, 1.0, F.report);
  F.report.converged = F.report.max_edge_error <= 1e-6;
  lay_out_fold(scene, options, F);
  return F;
}

}  // namespace paperfold
