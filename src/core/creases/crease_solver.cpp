// The drag of a folded crease sheet over its vertex positions (drag_crease_sheet), and what every
// crease solve reports (measure_crease_state). A fold is solved over fold angles instead:
// core/creases/fold_angle_solver.cpp.
#include "core/creases/crease_solver.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/creases/levenberg_marquardt.h"

namespace paperfold {
namespace {

// The residual weights of one phase. Lengths are relative (dimensionless), angles in radians.
struct SolveWeights {
  double length = 1, facet = 1, crease = 0.1;
  double goal = 0, stay = 0;  // a drag: its goals (per diagonal), every free vertex's move (per diagonal)
};

// What a drag adds to the residuals: goals for some vertices, and the move of every free vertex
// from where the frame started (the least motion that fixes the sheet's free directions).
struct DragTerms {
  std::vector<CreaseGoal> goals;
  std::vector<Vec3> stay;  // per vertex, the frame's start
};

// One hinge's angle and its gradient with respect to its four points (a, b, left, right).
struct HingeGeometry {
  double angle = 0;
  Vec3 g[4];
  bool ok = false;
};

HingeGeometry hinge_geometry(const Hinge& h, const std::vector<Vec3>& x) {
  HingeGeometry G;
  const Vec3 &p0 = x[h.a], &p1 = x[h.b], &p2 = x[h.left], &p3 = x[h.right];
  const Vec3 e = p1 - p0;
  const double e2 = e.squaredNorm();
  const Vec3 n1 = e.cross(p2 - p0), n2 = (p3 - p0).cross(e);
  const double m1 = n1.squaredNorm(), m2 = n2.squaredNorm();
  if (e2 <= 0 || m1 <= 1e-30 * e2 * e2 || m2 <= 1e-30 * e2 * e2) return G;
  const double el = std::sqrt(e2);
  G.angle = std::atan2(e.dot(n2.cross(n1)) / el, n1.dot(n2));
  const Vec3 g2 = el / m1 * n1, g3 = el / m2 * n2;
  const double a2 = (p2 - p0).dot(e) / e2, a3 = (p3 - p0).dot(e) / e2;
  G.g[0] = -((1 - a2) * g2 + (1 - a3) * g3);
  G.g[1] = -(a2 * g2 + a3 * g3);
  G.g[2] = g2;
  G.g[3] = g3;
  G.ok = true;
  return G;
}

double wrap_near(double raw, double reference) {
  return reference + std::remainder(raw - reference, 2 * std::numbers::pi);
}

class CreaseSolver {
 public:
  // `pin`: the triangle that stays where the start has it (fixing the rigid motion); -1 holds none
  // (a drag's stay term fixes it).
  CreaseSolver(const CreaseSheet& S, CreaseState& state, const CreaseSolveOptions& o, int pin,
               const DragTerms* drag = nullptr, LmWorkspace* workspace = nullptr)
      : S_(S), st_(state), o_(o), drag_(drag), factor_(workspace ? *workspace : own_factor_) {
    const int n = int(S.pattern.size());
    col_.assign(n, -1);
    std::vector<char> pinned(n, 0);
    if (pin >= 0 && pin < int(S.triangles.size()))
      for (int v : S.triangles[pin]) pinned[v] = 1;
    for (int v = 0; v < n; ++v)
      if (!pinned[v]) col_[v] = unknowns_, unknowns_ += 3;
    for (int h = 0; h < int(S.hinges.size()); ++h)
      if (S.hinges[h].kind != Hinge::Kind::Free) rows_hinge_.push_back(h);
    m_ = int(S.edges.size()) + int(rows_hinge_.size());
    if (drag_) {
      double diag = 0;
      for (const Vec2& p : S.pattern) diag = std::max(diag, (p - S.pattern[0]).norm());
      inv_scale_ = 1 / std::max(diag, 1e-300);
      rows_goal_ = m_, m_ += 3 * int(drag_->goals.size());
      rows_stay_ = m_, m_ += unknowns_;
    }
    if (int(st_.angle.size()) != int(S.hinges.size())) {
      st_.angle.assign(S.hinges.size(), 0.0);
      for (size_t h = 0; h < S.hinges.size(); ++h) st_.angle[h] = hinge_angle(S.hinges[h], st_.position);
    }
  }

  // A drag's soft solve: no crease targets (creases turn freely from their current angles).
  CreaseSolveReport drag(const CreaseDragOptions& o) {
    CreaseSolveReport R;
    const std::vector<double> zero(S_.hinges.size(), 0.0);
    R.iterations = minimise(zero, SolveWeights{o.stiffness, o.stiffness, 0, 1, o.stay_weight}, o.max_iterations, 1e-28, 1e-4);
    return R;
  }

  // The hard constraints of a drag: lengths, and with `facets` flat facets.
  CreaseSolveReport project_drag(bool facets, const std::vector<double>& start_angles, int iterations_before) {
    CreaseSolveReport R;
    R.iterations = iterations_before;
    project(facets, R);
    measure(start_angles, R);
    if (!facets) R.converged = R.max_edge_error <= 1e-6;
    return R;
  }

 private:
  const CreaseSheet& S_;
  CreaseState& st_;
  const CreaseSolveOptions& o_;
  std::vector<int> col_;
  int unknowns_ = 0;  // 3 per free vertex
  std::vector<int> rows_hinge_;
  int m_ = 0;
  const DragTerms* drag_ = nullptr;
  double inv_scale_ = 1;          // goals and moves are measured in units of the sheet's size
  int rows_goal_ = 0, rows_stay_ = 0;
  LmWorkspace own_factor_;
  LmWorkspace& factor_;  // analysed once: the Jacobian's pattern is the same in every phase (and frame)

  // Residuals r and Jacobian J (m × unknowns) at positions x with hinge angles near `ref`; `target`
  // per hinge. Returns the angles found.
  void evaluate(const std::vector<Vec3>& x, const std::vector<double>& ref, const std::vector<double>& target,
                const SolveWeights& w, Eigen::VectorXd& r, std::vector<Eigen::Triplet<double>>* J,
                std::vector<double>* angles) const {
    r.setZero(m_);
    if (J) J->clear();
    if (angles) *angles = ref;
    auto put = [&](int row, int v, const Vec3& g, double s) {
      if (!J || col_[v] < 0) return;
      for (int k = 0; k < 3; ++k) J->emplace_back(row, col_[v] + k, s * g[k]);
    };
    for (int e = 0; e < int(S_.edges.size()); ++e) {
      const int a = S_.edges[e][0], b = S_.edges[e][1];
      const double L = S_.rest_length[e];
      const Vec3 d = x[a] - x[b];
      const double len = d.norm();
      r[e] = w.length * (len - L) / L;
      if (len > 0) {
        const Vec3 u = d / len;
        put(e, a, u, w.length / L);
        put(e, b, u, -w.length / L);
      }
    }
    for (int k = 0; k < int(rows_hinge_.size()); ++k) {
      const int h = rows_hinge_[k];
      const Hinge& H = S_.hinges[h];
      const int row = int(S_.edges.size()) + k;
      const HingeGeometry G = hinge_geometry(H, x);
      if (!G.ok) continue;
      const double theta = wrap_near(G.angle, ref[h]);
      if (angles) (*angles)[h] = theta;
      // A zero weight keeps its (zero) entries: the sparsity pattern, and so the ordering the
      // Cholesky factor was analysed with, stays the same through every phase.
      const double wk = H.kind == Hinge::Kind::Facet ? w.facet : w.crease;
      r[row] = wk * (theta - target[h]);
      const int ids[4] = {H.a, H.b, H.left, H.right};
      for (int q = 0; q < 4; ++q) put(row, ids[q], G.g[q], wk);
    }
    if (!drag_) return;
    for (size_t k = 0; k < drag_->goals.size(); ++k) {
      const CreaseGoal& g = drag_->goals[k];
      const double wg = w.goal * g.weight * inv_scale_;
      for (int c = 0; c < 3; ++c) {
        const int row = rows_goal_ + 3 * int(k) + c;
        r[row] = wg * (x[g.vertex][c] - g.target[c]);
        put(row, g.vertex, Vec3::Unit(c), wg);
      }
    }
    const double ws = w.stay * inv_scale_;
    for (size_t v = 0; v < x.size(); ++v) {
      if (col_[v] < 0) continue;
      for (int c = 0; c < 3; ++c) {
        const int row = rows_stay_ + col_[v] + c;
        r[row] = ws * (x[v][c] - drag_->stay[v][c]);
        if (J) J->emplace_back(row, col_[v] + c, ws);
      }
    }
  }

  std::vector<Vec3> step(const std::vector<Vec3>& x, const Eigen::VectorXd& dx) const {
    std::vector<Vec3> y = x;
    for (size_t v = 0; v < x.size(); ++v)
      if (col_[v] >= 0) y[v] += dx.segment<3>(col_[v]);
    return y;
  }

  // The drag as a least-squares problem over the free vertices' positions (levenberg_marquardt.h),
  // at fixed targets and weights.
  struct PositionProblem {
    const CreaseSolver& s;
    CreaseState& st;
    const std::vector<double>& target;
    SolveWeights w;
    int unknowns() const { return s.unknowns_; }
    void evaluate(Eigen::VectorXd& r, std::vector<Eigen::Triplet<double>>* J) {
      std::vector<double> angles;
      s.evaluate(st.position, st.angle, target, w, r, J, &angles);
      st.angle = angles;
    }
    double trial_cost(const Eigen::VectorXd& dx) const {
      Eigen::VectorXd r;
      s.evaluate(s.step(st.position, dx), st.angle, target, w, r, nullptr, nullptr);
      return r.squaredNorm();
    }
    void take(const Eigen::VectorXd& dx) { st.position = s.step(st.position, dx); }
  };

  // Levenberg–Marquardt at fixed targets, until the cost is below `tolerance`, a step gains less than
  // `rest` of the cost, or the budget ends. Returns the iterations taken.
  int minimise(const std::vector<double>& target, const SolveWeights& w, int max_iterations, double tolerance,
               double rest) {
    PositionProblem p{*this, st_, target, w};
    return levenberg_marquardt(p, LmStop{max_iterations, tolerance, rest}, factor_);
  }

  // The hard constraints alone, from where the soft solve ended: lengths, and with `facets` the flat
  // facet edges, to the tolerance.
  void project(bool facets, CreaseSolveReport& R) {
    const std::vector<double> zero(S_.hinges.size(), 0.0);
    const int budget = std::max(10, o_.max_iterations - R.iterations);
    R.iterations += minimise(zero, SolveWeights{1, facets ? 1.0 : 0.0, 0}, std::min(budget, 200), o_.tolerance, 1e-12);
  }

  void measure(const std::vector<double>& target, CreaseSolveReport& R) const {
    measure_crease_state(S_, st_, target, o_.fold_amount, R);
  }
};

}  // namespace

struct CreaseDragWorkspace {
  LmWorkspace soft, hard, bend;
};

std::shared_ptr<CreaseDragWorkspace> make_crease_drag_workspace() { return std::make_shared<CreaseDragWorkspace>(); }

void measure_crease_state(const CreaseSheet& sheet, const CreaseState& state, const std::vector<double>& target,
                        double fold_amount, CreaseSolveReport& R) {
  double s = 0;
  int k = 0;
  R.crease_turn_min = 1e300, R.crease_turn_max = -1e300;
  R.facet_bending_max = 0;
  for (size_t h = 0; h < sheet.hinges.size(); ++h) {
    const Hinge& H = sheet.hinges[h];
    // Angles are tracked continuously, so a solve that fails can wind one past a full turn: the
    // sheet has it modulo 2π, and so do the misses measured here.
    if (H.kind == Hinge::Kind::Facet)
      R.facet_bending_max = std::max(R.facet_bending_max, std::abs(std::remainder(state.angle[h], 2 * std::numbers::pi)));
    if (H.kind != Hinge::Kind::Driven) continue;
    const double miss = std::remainder(state.angle[h] - target[h], 2 * std::numbers::pi);
    s += miss * miss, ++k;
    if (H.target != 0) {
      const double turn = state.angle[h] / (fold_amount > 0 ? target[h] : H.target);
      R.crease_turn_min = std::min(R.crease_turn_min, turn);
      R.crease_turn_max = std::max(R.crease_turn_max, turn);
    }
  }
  if (R.crease_turn_min > R.crease_turn_max) R.crease_turn_min = R.crease_turn_max = 1;
  R.crease_angle_rms_error = k ? std::sqrt(s / k) * 180 / std::numbers::pi : 0.0;
  R.facet_bending_max *= 180 / std::numbers::pi;
  R.rigid = R.facet_bending_max < 1e-4;
  R.max_edge_error = 0;
  for (size_t e = 0; e < sheet.edges.size(); ++e)
    R.max_edge_error = std::max(R.max_edge_error, std::abs((state.position[sheet.edges[e][0]] - state.position[sheet.edges[e][1]]).norm() -
                                                           sheet.rest_length[e]) / sheet.rest_length[e]);
  // Met: every edge keeps its length, and facets are flat or plainly bent (not caught between).
  R.converged = R.max_edge_error <= 1e-6 && (R.rigid || R.facet_bending_max > 0.01);
}

int centre_triangle(const CreaseSheet& S, const std::vector<char>& avoid) {
  Vec2 centre = Vec2::Zero();
  for (const Vec2& p : S.pattern) centre += p;
  centre /= std::max<size_t>(1, S.pattern.size());
  int pin = -1;
  double best = 1e300;
  for (int t = 0; t < int(S.triangles.size()); ++t) {
    const Tri& T = S.triangles[t];
    if (!avoid.empty() && (avoid[T[0]] || avoid[T[1]] || avoid[T[2]])) continue;
    const double d = ((S.pattern[T[0]] + S.pattern[T[1]] + S.pattern[T[2]]) / 3.0 - centre).squaredNorm();
    if (d < best) best = d, pin = t;
  }
  return pin;
}

double hinge_angle(const Hinge& h, const std::vector<Vec3>& position) { return hinge_geometry(h, position).angle; }

CreaseState flat_state(const CreaseSheet& sheet) {
  CreaseState s;
  for (const Vec2& p : sheet.pattern) s.position.emplace_back(p.x(), p.y(), 0.0);
  s.angle.assign(sheet.hinges.size(), 0.0);
  return s;
}

CreaseSolveReport drag_crease_sheet(const CreaseSheet& sheet, CreaseState& state, const std::vector<CreaseGoal>& goals,
                                    const CreaseDragOptions& options, CreaseDragWorkspace* workspace) {
  const auto t0 = std::chrono::steady_clock::now();
  if (state.position.size() != sheet.pattern.size()) state = flat_state(sheet);
  DragTerms terms{goals, state.position};
  const std::vector<double> start_angles = state.angle;
  CreaseSolveOptions so;
  so.max_iterations = options.max_iterations;
  so.tolerance = 1e-20;  // lengths to ~1e-10: a drag's frames build on one another
  // The soft solve: lengths and flat facets stiff, the goals pulling, every vertex held back a little.
  CreaseDragWorkspace local;
  CreaseDragWorkspace& w = workspace ? *workspace : local;
  CreaseSolver soft(sheet, state, so, options.hold_triangle, &terms, &w.soft);
  CreaseSolveReport R = soft.drag(options);
  // The hard constraints from there, holding the triangle the soft solve held. (Any other would keep
  // the soft solve's small length errors in its own edges; without one, the damping fixes the rigid
  // motion.)
  const int hold = options.hold_triangle;
  const CreaseState after_soft = state;
  CreaseSolver hard(sheet, state, so, hold, nullptr, &w.hard);
  R = hard.project_drag(true, start_angles, R.iterations);
  double diag = 0, moved = 0;
  for (const Vec2& p : sheet.pattern) diag = std::max(diag, (p - sheet.pattern[0]).norm());
  for (size_t v = 0; v < state.position.size(); ++v) moved = std::max(moved, (state.position[v] - after_soft.position[v]).norm());
  if (!R.converged || moved > options.rigid_reach * diag) {
    // No rigid state near (the sheet bent already, or the rigid state lies far from where the drag
    // led): the facets keep the soft solve's bends, and only the lengths are met.
    state = after_soft;
    CreaseSolver bend(sheet, state, so, hold, nullptr, &w.bend);
    R = bend.project_drag(false, start_angles, R.iterations);
  }
  R.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return R;
}

}  // namespace paperfold
