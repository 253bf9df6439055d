#include "core/animation/fold_sweep.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/creases/crease_pattern.h"
#include "core/sheet/geometry.h"

namespace paperfold {
namespace {

// Per mesh vertex: the crease-sheet triangle holding its pattern point, and its barycentric weights.
struct Carrier {
  int triangle = -1;
  Vec3 weights = Vec3::Zero();
};

std::vector<Carrier> carriers(const FoldMesh& M, const CreaseSheet& C) {
  std::vector<Carrier> out(M.pattern.size());
  for (size_t v = 0; v < M.pattern.size(); ++v) {
    const Vec2 p = M.pattern[v];
    double best = -1e300;
    for (int t = 0; t < int(C.triangles.size()); ++t) {
      const Tri& T = C.triangles[t];
      const Vec2 &a = C.pattern[T[0]], &b = C.pattern[T[1]], &c = C.pattern[T[2]];
      const double area = cross2(b - a, c - a);
      if (area <= 0) continue;
      const Vec3 w(cross2(b - p, c - p) / area, cross2(c - p, a - p) / area, cross2(a - p, b - p) / area);
      const double inside = w.minCoeff();  // >= 0 inside; the least negative wins for points on edges
      if (inside > best) best = inside, out[v] = {t, w};
      if (inside >= 0) break;
    }
  }
  return out;
}

std::vector<Vec3> carried(const std::vector<Carrier>& K, const CreaseSheet& C, const CreaseState& s) {
  std::vector<Vec3> x(K.size(), Vec3::Zero());
  for (size_t v = 0; v < K.size(); ++v) {
    if (K[v].triangle < 0) continue;
    const Tri& T = C.triangles[K[v].triangle];
    x[v] = K[v].weights[0] * s.position[T[0]] + K[v].weights[1] * s.position[T[1]] + K[v].weights[2] * s.position[T[2]];
  }
  return x;
}

}  // namespace

AnimatedFold sweep_fold_amount(const Scene& scene, const FoldOptions& options, const FoldSweep& sweep) {
  const auto t0 = std::chrono::steady_clock::now();
  AnimatedFold A;
  auto fail = [&](const std::string& code, const std::string& text) {
    A.errors.push_back({Message::Severity::Error, code, text, -1});
    return A;
  };
  if (!(sweep.from >= 0 && sweep.from <= 1 && sweep.to >= 0 && sweep.to <= 1))
    return fail("bad_sweep", "the fold amounts of a sweep must lie in [0, 1]");
  if (!(sweep.duration > 0 && sweep.duration <= 3600)) return fail("bad_sweep", "the sweep's duration must be in (0, 3600] seconds");
  if (!(sweep.fps > 0 && sweep.fps <= 1000)) return fail("bad_sweep", "the sweep's fps must be in (0, 1000]");
  if (options.ignore_creases || !is_unfolded_crease_pattern(scene))
    return fail("not_a_crease_pattern", "a fold-amount sweep needs a flat crease pattern (creases, a flat contour and no anchors)");
  FoldOptions first = options;
  first.fold_amount = sweep.from;
  A.base = fold(scene, first);
  if (!A.base.ok) {
    A.errors = A.base.errors;
    return A;
  }
  A.warnings = A.base.warnings;
  A.scene = A.base.crease_pattern.folded_frame;
  // The sweep's own sheet and states: the mesh is carried by its triangles.
  CreasePatternFold F = fold_crease_pattern(scene, first);
  if (!F.errors.empty()) {
    A.errors = F.errors;
    return A;
  }
  const std::vector<Carrier> K = carriers(A.base.mesh, F.sheet);
  const int frames = std::max(1, int(std::lround(sweep.duration * sweep.fps))) + 1;
  CreaseState state = F.state;
  for (int k = 0; k < frames; ++k) {
    const double s = double(k) / (frames - 1);
    CreaseSolveOptions so;
    so.fold_amount = sweep.from + s * (sweep.to - sweep.from);
    const CreaseSolveReport R = k == 0 ? F.report : solve_crease_sheet(F.sheet, state, so);
    if (!R.converged)
      A.warnings.push_back({Message::Severity::Warning, "crease_solve_not_converged",
                            "frame " + std::to_string(k) + " (fold amount " + std::to_string(so.fold_amount) +
                                "): the crease solver did not meet every edge length and flat facet",
                            -1});
    A.times.push_back(s * sweep.duration);
    A.frames.push_back(carried(K, F.sheet, state));
  }
  // Every frame's edge errors, and how far vertices move from frame to frame.
  Eigen::AlignedBox2d box;
  for (const Vec2& p : A.base.mesh.pattern) box.extend(p);
  const double diag = std::max(box.diagonal().norm(), 1e-300);
  std::vector<double> steps;
  for (size_t k = 0; k < A.frames.size(); ++k) {
    FoldMesh m = A.base.mesh;
    reposition(m, A.frames[k], options.flat_angle_degrees);
    const MeshStats S = compute_stats(m);
    A.max_mean_rel_edge_error = std::max(A.max_mean_rel_edge_error, S.mean_rel_edge_error);
    A.max_max_rel_edge_error = std::max(A.max_max_rel_edge_error, S.max_rel_edge_error);
    if (k > 0) {
      double step = 0;
      for (size_t v = 0; v < A.frames[k].size(); ++v) step = std::max(step, (A.frames[k][v] - A.frames[k - 1][v]).norm());
      steps.push_back(step / diag);
      A.max_vertex_step = std::max(A.max_vertex_step, step / diag);
    }
  }
  if (!steps.empty()) {
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    A.median_vertex_step = steps[steps.size() / 2];
  }
  // Every crease edge is a hinge in some frame: sharp throughout.
  A.hinge_edge.assign(A.base.mesh.edges.size(), 0);
  for (size_t e = 0; e < A.base.mesh.edges.size(); ++e)
    A.hinge_edge[e] = A.base.mesh.edge_assignment[e] != 0 || A.base.mesh.edge_split[e] >= 0;
  for (size_t i = 0; i < A.scene.pattern.size(); ++i) A.contour_vertex.push_back(int(i));
  A.method = "fold_sweep";
  A.ok = true;
  A.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return A;
}

}  // namespace paperfold
