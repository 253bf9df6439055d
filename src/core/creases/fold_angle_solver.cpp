// solve_crease_sheet (declared in core/creases/crease_solver.h): a crease sheet folded over its fold
// angles. Every triangle is rigid, so every edge keeps its pattern length by construction; the
// unknowns are the hinges' angles, and the hard constraint is that the sheet closes up around every
// interior vertex: the rotations about its hinges, taken in turn around it, compose to the identity.
// (Around a vertex every hinge passes through it, so the rotations alone close the loop. Around a
// hole, or a cut inside the sheet, the hinges pass through different points: there the rigid
// motions, rotation and translation, compose to the identity. The loops around the interior
// vertices and around the inner borders are all the loops there are.) Facet hinges
// stay flat where a rigid state lies near that does not hold the creases flat; otherwise they bend,
// as little as they must or, where that still holds the creases flat, as freely as Origami
// Simulator lets them (FacetMode). Driven creases turn toward their share of their angles (soft),
// free creases as they like. The positions follow from the angles by laying the triangles out from
// the held one across a spanning tree.
//
// Against the same model over vertex positions (lengths and flat facets as residuals), this has
// fewer unknowns and a much sparser normal matrix: one hinge meets the hinges around its two ends,
// where a vertex meets every vertex of its hinges' wings.
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "core/creases/crease_solver.h"
#include "core/creases/levenberg_marquardt.h"
#include "core/sheet/geometry.h"

namespace paperfold {
namespace {

using Mat3 = Eigen::Matrix3d;

// Paper stretches far less than it bends: where facets must bend, an opening of the sheet around a
// vertex (radians) costs this many times a facet bend of the same size.
constexpr double kClosureStiffness = 30;

// A facet bending by more than this (degrees) is bent: a rigid projection that leaves more has not
// found a rigid state.
constexpr double kFlatDegrees = 0.01;

// A state whose creases are still this share of their goals away (rms) holds them flat.
constexpr double kHeldFlatShare = 0.75;

// Where facets must bend, a facet's bend costs this against a crease's miss of its goal (0.1):
// stiff, so that they bend as little as they must, or compliant, as Origami Simulator weighs them
// (its panels and creases are equally stiff, 0.7 each).
constexpr double kStiffFacetWeight = 1;
constexpr double kCompliantFacetWeight = 0.1;
// The compliant sheet is taken where its creases come this share of their goals (rms) closer.
constexpr double kCompliantGain = 0.1;

// A rigid state near a slightly bent one is met in a few Gauss–Newton steps; past this many there is none.
constexpr int kNearRigidIterations = 20;

// Crossing a hinge from its left triangle (a, b, left) to its right one, the right one turns about
// the edge a→b by kRightTurn × the hinge's angle (valley positive: the wings rise toward +z).
constexpr double kRightTurn = -1;

// The hinges around an interior vertex, counter-clockwise, each with the turn's sign when crossed
// that way and its axis in the flat sheet.
struct VertexLoop {
  std::vector<int> hinge;
  std::vector<double> sign;
  std::vector<Vec3> axis;
};

// The hinges crossed going once around an inner border loop (a hole, a cut inside the sheet), through
// the triangles along it, each with the turn's sign, its axis and a point of it in the flat sheet.
struct BorderCycle {
  std::vector<int> hinge;
  std::vector<double> sign;
  std::vector<Vec3> axis, point;
};

// The sheet's layout: loops around the interior vertices and the inner borders, and a spanning tree of its triangles
// from the held one (per triangle in tree order: its parent, the hinge crossed, and the sign).
struct SheetLayout {
  std::vector<VertexLoop> loops;
  std::vector<BorderCycle> cycles;
  std::vector<int> order;         // triangles, the held one first
  std::vector<int> parent, via;   // per triangle: the one it is laid out from, and the hinge between
  std::vector<double> sign;       // per triangle: the turn's sign crossing from its parent
  std::vector<int> placed_by;     // per vertex: the triangle whose layout places it
  std::vector<Vec3> hinge_axis;   // per hinge: the unit direction a→b in the flat sheet
};

SheetLayout layout_of(const CreaseSheet& S, int held) {
  SheetLayout L;
  const int nt = int(S.triangles.size()), nh = int(S.hinges.size());
  std::unordered_map<long long, int> hinge_of;
  for (int h = 0; h < nh; ++h) {
    hinge_of[edge_key(S.hinges[h].a, S.hinges[h].b)] = h;
    const Vec2 d = (S.pattern[S.hinges[h].b] - S.pattern[S.hinges[h].a]).normalized();
    L.hinge_axis.emplace_back(d.x(), d.y(), 0.0);
  }
  auto has = [&](int t, int v) { return S.triangles[t][0] == v || S.triangles[t][1] == v || S.triangles[t][2] == v; };
  // The sign of the turn of triangle `to` against triangle `from` across hinge h.
  auto turn_sign = [&](int h, int to) { return has(to, S.hinges[h].right) ? kRightTurn : -kRightTurn; };
  auto shared_hinge = [&](int s, int t) {
    for (int k = 0; k < 3; ++k) {
      const int u = S.triangles[s][k], v = S.triangles[s][(k + 1) % 3];
      if (has(t, u) && has(t, v)) {
        const auto it = hinge_of.find(edge_key(u, v));
        return it == hinge_of.end() ? -1 : it->second;
      }
    }
    return -1;
  };
  // Loops: the triangles around each interior vertex by angle.
  std::vector<std::vector<int>> around(S.pattern.size());
  for (int t = 0; t < nt; ++t)
    for (int v : S.triangles[t]) around[v].push_back(t);
  for (size_t v = 0; v < S.pattern.size(); ++v) {
    if (S.on_border[v] || around[v].size() < 3) continue;
    std::vector<std::pair<double, int>> fan;
    for (int t : around[v]) {
      const Tri& T = S.triangles[t];
      const Vec2 c = (S.pattern[T[0]] + S.pattern[T[1]] + S.pattern[T[2]]) / 3.0 - S.pattern[v];
      fan.push_back({std::atan2(c.y(), c.x()), t});
    }
    std::sort(fan.begin(), fan.end());
    VertexLoop loop;
    bool ok = true;
    for (size_t i = 0; i < fan.size() && ok; ++i) {
      const int from = fan[i].second, to = fan[(i + 1) % fan.size()].second;
      const int h = shared_hinge(from, to);
      ok = h >= 0;
      if (!ok) break;
      loop.hinge.push_back(h);
      loop.sign.push_back(turn_sign(h, to));
      loop.axis.push_back(L.hinge_axis[h]);
    }
    if (ok) L.loops.push_back(std::move(loop));
  }
  // Around each inner border loop (the sheet on its left): at each of its vertices, the fan from the
  // triangle on the edge that comes in to the one on the edge that goes on.
  std::unordered_map<long long, int> running;  // directed edge u -> v: the triangle that runs from u to v
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) running[(static_cast<long long>(S.triangles[t][k]) << 32) | S.triangles[t][(k + 1) % 3]] = t;
  auto triangle_of = [&](int u, int v) {
    const auto it = running.find((static_cast<long long>(u) << 32) | v);
    return it == running.end() ? -1 : it->second;
  };
  for (const std::vector<int>& loop : S.loops) {
    BorderCycle C;
    bool ok = loop.size() >= 2;
    const int m = int(loop.size());
    for (int i = 0; i < m && ok; ++i) {
      const int u = loop[(i + m - 1) % m], v = loop[i], w = loop[(i + 1) % m];
      int t = triangle_of(u, v), p = u;
      const int end = triangle_of(v, w);
      ok = t >= 0 && end >= 0;
      for (int steps = 0; ok && t != end; ++steps) {
        int q = -1;
        for (int x : S.triangles[t])
          if (x != v && x != p) q = x;
        const auto it = hinge_of.find(edge_key(v, q));
        ok = q >= 0 && it != hinge_of.end() && steps <= int(around[v].size());
        if (!ok) break;
        const int h = it->second;
        int to = -1;
        for (int s : around[v])
          if (s != t && has(s, q)) to = s;
        ok = to >= 0;
        if (!ok) break;
        C.hinge.push_back(h);
        C.sign.push_back(turn_sign(h, to));
        C.axis.push_back(L.hinge_axis[h]);
        const Vec2& a = S.pattern[S.hinges[h].a];
        C.point.emplace_back(a.x(), a.y(), 0.0);
        t = to, p = q;
      }
    }
    if (ok && !C.hinge.empty()) L.cycles.push_back(std::move(C));
  }
  // The spanning tree, breadth first across hinges.
  std::vector<std::vector<std::pair<int, int>>> next(nt);  // per triangle: (hinge, neighbour)
  for (int h = 0; h < nh; ++h) {
    const Hinge& H = S.hinges[h];
    int l = -1, r = -1;
    for (int t : around[H.a])
      if (has(t, H.b)) (has(t, H.left) ? l : r) = t;
    if (l >= 0 && r >= 0) next[l].push_back({h, r}), next[r].push_back({h, l});
  }
  L.parent.assign(nt, -2), L.via.assign(nt, -1), L.sign.assign(nt, 0);
  L.placed_by.assign(S.pattern.size(), -1);
  L.parent[held] = -1;
  L.order.push_back(held);
  for (size_t i = 0; i < L.order.size(); ++i) {
    const int t = L.order[i];
    for (int v : S.triangles[t])
      if (L.placed_by[v] < 0) L.placed_by[v] = t;
    for (const auto& [h, u] : next[t])
      if (L.parent[u] == -2) L.parent[u] = t, L.via[u] = h, L.sign[u] = turn_sign(h, u), L.order.push_back(u);
  }
  return L;
}

// The residual weights of one phase: closure around vertices (radians), flat facets (radians),
// driven creases toward their targets (radians).
struct AngleWeights {
  double closure = 1, facet = 1, crease = 0.1;
};

// The fold as a least-squares problem over the hinges' angles (levenberg_marquardt.h).
class AngleProblem {
 public:
  AngleProblem(const CreaseSheet& S, const SheetLayout& L, std::vector<double>& angle)
      : S_(S), L_(L), rho_(angle) {
    Eigen::AlignedBox2d box;
    for (const Vec2& p : S.pattern) box.extend(p);
    length_ = std::max(1e-300, box.diagonal().norm());
    for (int h = 0; h < int(S.hinges.size()); ++h)
      if (S.hinges[h].kind != Hinge::Kind::Free) rows_hinge_.push_back(h);
  }
  void set(const std::vector<double>& target, const AngleWeights& w) { target_ = &target, w_ = w; }

  int unknowns() const { return int(rho_.size()); }
  void evaluate(Eigen::VectorXd& r, std::vector<Eigen::Triplet<double>>* J) const { residuals(rho_, r, J); }
  double trial_cost(const Eigen::VectorXd& dx) const {
    std::vector<double> y = rho_;
    for (size_t h = 0; h < y.size(); ++h) y[h] += dx[h];
    Eigen::VectorXd r;
    residuals(y, r, nullptr);
    return r.squaredNorm();
  }
  void take(const Eigen::VectorXd& dx) {
    for (size_t h = 0; h < rho_.size(); ++h) rho_[h] += dx[h];
  }

 private:
  const CreaseSheet& S_;
  const SheetLayout& L_;
  std::vector<double>& rho_;
  std::vector<int> rows_hinge_;
  const std::vector<double>* target_ = nullptr;
  AngleWeights w_;
  double length_ = 1;  // the sheet's diagonal: an inner border's opening in it counts as radians do
  mutable std::vector<Mat3> rotation_, turn_, prefix_;  // scratch of residuals()
  mutable std::vector<Eigen::Matrix4d> motion_, motion_prefix_;

  // Nine rows per loop (the composed rotation minus the identity), twelve per inner border (the
  // composed motion's rotation and translation, against the identity), then one per non-free hinge. A
  // zero weight keeps its entries, so the sparsity pattern stays the same through every phase.
  void residuals(const std::vector<double>& rho, Eigen::VectorXd& r, std::vector<Eigen::Triplet<double>>* J) const {
    r.setZero(9 * int(L_.loops.size()) + 12 * int(L_.cycles.size()) + int(rows_hinge_.size()));
    if (J) J->clear();
    // Each hinge's turn, once (a loop crossing it the other way takes the transpose).
    rotation_.resize(rho.size());
    for (size_t h = 0; h < rho.size(); ++h) rotation_[h] = Eigen::AngleAxisd(rho[h], L_.hinge_axis[h]).toRotationMatrix();
    std::vector<Mat3>& turn = turn_;
    std::vector<Mat3>& prefix = prefix_;
    for (size_t l = 0; l < L_.loops.size(); ++l) {
      const VertexLoop& V = L_.loops[l];
      const int k = int(V.hinge.size());
      turn.resize(k), prefix.resize(k + 1);
      prefix[0].setIdentity();
      for (int i = 0; i < k; ++i) {
        const Mat3& R = rotation_[V.hinge[i]];
        turn[i] = V.sign[i] > 0 ? R : Mat3(R.transpose());
        prefix[i + 1] = prefix[i] * turn[i];
      }
      const Mat3 F = prefix[k] - Mat3::Identity();
      for (int e = 0; e < 9; ++e) r[9 * l + e] = w_.closure * F(e % 3, e / 3);
      if (!J) continue;
      Mat3 suffix = Mat3::Identity();  // turn[i] ... turn[k-1]
      for (int i = k - 1; i >= 0; --i) {
        suffix = turn[i] * suffix;
        Mat3 axis_cross;
        axis_cross << 0, -V.axis[i].z(), V.axis[i].y(), V.axis[i].z(), 0, -V.axis[i].x(), -V.axis[i].y(), V.axis[i].x(), 0;
        const Mat3 d = V.sign[i] * prefix[i] * axis_cross * suffix;
        for (int e = 0; e < 9; ++e) J->emplace_back(9 * int(l) + e, V.hinge[i], w_.closure * d(e % 3, e / 3));
      }
    }
    cycle_residuals(r, J);
    const int base = 9 * int(L_.loops.size()) + 12 * int(L_.cycles.size());
    for (size_t k = 0; k < rows_hinge_.size(); ++k) {
      const int h = rows_hinge_[k];
      const bool facet = S_.hinges[h].kind == Hinge::Kind::Facet;
      const double wk = facet ? w_.facet : w_.crease;
      r[base + int(k)] = wk * (rho[h] - (*target_)[h]);
      if (J) J->emplace_back(base + int(k), h, wk);
    }
  }

  // Around an inner border: each crossing a rotation about its hinge's line, x -> R (x - A) + A, as
  // a 4×4 motion T; their product minus the identity, its translation over the sheet's diagonal.
  // The derivative of T by its angle is sign · G T, G the line's twist [Ω, -Ω A; 0, 0].
  void cycle_residuals(Eigen::VectorXd& r, std::vector<Eigen::Triplet<double>>* J) const {
    const int base = 9 * int(L_.loops.size());
    for (size_t l = 0; l < L_.cycles.size(); ++l) {
      const BorderCycle& C = L_.cycles[l];
      const int k = int(C.hinge.size());
      motion_.resize(k), motion_prefix_.resize(k + 1);
      motion_prefix_[0].setIdentity();
      for (int i = 0; i < k; ++i) {
        const Mat3& R0 = rotation_[C.hinge[i]];
        const Mat3 R = C.sign[i] > 0 ? R0 : Mat3(R0.transpose());
        Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
        T.topLeftCorner<3, 3>() = R;
        T.topRightCorner<3, 1>() = C.point[i] - R * C.point[i];
        motion_[i] = T;
        motion_prefix_[i + 1] = motion_prefix_[i] * T;
      }
      const Eigen::Matrix4d F = motion_prefix_[k] - Eigen::Matrix4d::Identity();
      const int row = base + 12 * int(l);
      // Rows: the rotation's nine entries, then the translation's three over the diagonal.
      auto entry = [&](const Eigen::Matrix4d& D, int e) { return e < 9 ? D(e % 3, e / 3) : D(e - 9, 3) / length_; };
      for (int e = 0; e < 12; ++e) r[row + e] = w_.closure * entry(F, e);
      if (!J) continue;
      Eigen::Matrix4d suffix = Eigen::Matrix4d::Identity();  // T[i] ... T[k-1]
      for (int i = k - 1; i >= 0; --i) {
        suffix = motion_[i] * suffix;
        const Vec3& a = C.axis[i];
        Mat3 omega;
        omega << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
        Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
        G.topLeftCorner<3, 3>() = omega;
        G.topRightCorner<3, 1>() = -omega * C.point[i];
        const Eigen::Matrix4d D = C.sign[i] * motion_prefix_[i] * G * suffix;
        for (int e = 0; e < 12; ++e) J->emplace_back(row + e, C.hinge[i], w_.closure * entry(D, e));
      }
    }
  }
};

// The rigid motion of triangle t at `position` against the flat sheet: X = R q + c.
// (AngleProblem::cycle_residuals is defined below it.)
void triangle_motion(const CreaseSheet& S, int t, const std::vector<Vec3>& position, Mat3& R, Vec3& c) {
  const Tri& T = S.triangles[t];
  auto frame = [](const Vec3& a, const Vec3& b, const Vec3& d) {
    const Vec3 e1 = (b - a).normalized();
    const Vec3 e3 = e1.cross(d - a).normalized();
    Mat3 F;
    F << e1, e3.cross(e1), e3;
    return F;
  };
  auto flat = [&](int v) { return Vec3(S.pattern[v].x(), S.pattern[v].y(), 0.0); };
  const Mat3 F0 = frame(flat(T[0]), flat(T[1]), flat(T[2]));
  const Mat3 F1 = frame(position[T[0]], position[T[1]], position[T[2]]);
  R = F1 * F0.transpose();
  c = position[T[0]] - R * flat(T[0]);
}

class FoldAngleSolver {
 public:
  FoldAngleSolver(const CreaseSheet& S, CreaseState& st, const CreaseSolveOptions& o, int held)
      : S_(S), st_(st), o_(o), held_(held), L_(layout_of(S, held)), problem_(S, L_, st.angle) {
    if (int(st_.angle.size()) != int(S.hinges.size())) {
      st_.angle.assign(S.hinges.size(), 0.0);
      for (size_t h = 0; h < S.hinges.size(); ++h) st_.angle[h] = hinge_angle(S.hinges[h], st_.position);
    }
    triangle_motion(S_, held_, st_.position, held_R_, held_c_);
  }

  CreaseSolveReport run() {
    const auto t0 = std::chrono::steady_clock::now();
    CreaseSolveReport R;
    std::vector<double> final_target(S_.hinges.size(), 0.0);
    for (size_t h = 0; h < S_.hinges.size(); ++h)
      if (S_.hinges[h].kind == Hinge::Kind::Driven) final_target[h] = o_.fold_amount * S_.hinges[h].target;
    const auto done = [&](CreaseSolveReport& report) {
      lay_out();
      report.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      return report;
    };
    // A warm start whose facets bend already (a pattern with no rigid state near, a slider step on)
    // folds on the same way.
    if (facets_bend() && fold_on(final_target, R)) return done(R);
    // The soft solve: stiff facets and closure, creases pulled toward their targets.
    solve_toward(final_target, AngleWeights{}, R);
    const std::vector<double> soft = st_.angle;
    CreaseSolveReport S = R;
    measure(final_target, S);
    // Rigid: the hard constraints alone (closure, flat facets) from there. Kept when a rigid state
    // lies near (the creases stay about where the soft solve had them) and it folds (it does not
    // hold the creases flat).
    project(true, R);
    measure(final_target, R);
    st_.facets = FacetMode::Flat;
    const bool near = R.crease_angle_rms_error <= S.crease_angle_rms_error + std::max(2.0, 0.25 * S.crease_angle_rms_error);
    if (R.max_edge_error <= 1e-6 && R.facet_bending_max <= kFlatDegrees && near && !held_flat(R, final_target))
      return done(R);
    // Otherwise the facets bend, from the soft solve's state on: as little as they must (stiff), or
    // as Origami Simulator lets them (as stiff as the creases). The stiff sheet is taken over the
    // rigid one where that is not near or holds the creases flat; the compliant one where it folds
    // further by a tenth of the goals (rms), with no facet turned through itself (past 180°).
    std::vector<double> best = st_.angle;
    FacetMode mode = FacetMode::Flat;
    bool have = R.max_edge_error <= 1e-6;
    const CreaseSolveReport B = bend_from(soft, final_target, FacetMode::Stiff, S);
    if (B.converged && (!have || !near || held_flat(R, final_target) || B.crease_angle_rms_error < R.crease_angle_rms_error - 2.0))
      R = B, best = st_.angle, mode = FacetMode::Stiff, have = true;
    const CreaseSolveReport C = bend_from(soft, final_target, FacetMode::Compliant, S);
    if (C.converged && C.facet_bending_max < 180 &&
        (!have || C.crease_angle_rms_error < R.crease_angle_rms_error - kCompliantGain * target_rms(final_target)))
      R = C, best = st_.angle, mode = FacetMode::Compliant;
    st_.angle = best;
    st_.facets = mode;
    return done(R);
  }

 private:
  const CreaseSheet& S_;
  CreaseState& st_;
  const CreaseSolveOptions& o_;
  int held_;
  SheetLayout L_;
  AngleProblem problem_;
  LmWorkspace factor_;
  Mat3 held_R_;
  Vec3 held_c_;
  std::vector<double> zero_ = std::vector<double>(S_.hinges.size(), 0.0);

  // Continuation: the targets move from the current angles to `target` by at most max_step_degrees
  // per stage, each stage solved loosely but the last.
  void solve_toward(const std::vector<double>& target, const AngleWeights& w, CreaseSolveReport& R) {
    const std::vector<double> from = st_.angle;
    double span = 0;
    for (size_t h = 0; h < target.size(); ++h)
      if (S_.hinges[h].kind == Hinge::Kind::Driven) span = std::max(span, std::abs(target[h] - from[h]));
    const int stages = std::max(1, int(std::ceil(span * 180 / std::numbers::pi / std::max(1.0, o_.max_step_degrees))));
    std::vector<double> t(target.size());
    for (int k = 1; k <= stages; ++k) {
      const double s = double(k) / stages;
      for (size_t h = 0; h < target.size(); ++h)
        t[h] = S_.hinges[h].kind == Hinge::Kind::Driven ? from[h] + s * (target[h] - from[h]) : 0.0;
      problem_.set(t, w);
      const int budget = std::max(1, o_.max_iterations - R.iterations);
      R.iterations += k == stages ? levenberg_marquardt(problem_, LmStop{std::min(budget, 200), 1e-28, 1e-3}, factor_)
                                  : levenberg_marquardt(problem_, LmStop{std::min(budget, 5), 1e-16, 1e-2}, factor_);
    }
  }

  // The hard constraints alone: closure, and with `facets` the flat facet hinges.
  void project(bool facets, CreaseSolveReport& R, int max_iterations = 200) {
    problem_.set(zero_, AngleWeights{1, facets ? 1.0 : 0.0, 0});
    const int budget = std::max(10, o_.max_iterations - R.iterations);
    R.iterations += levenberg_marquardt(problem_, LmStop{std::min(budget, max_iterations), o_.tolerance, 1e-12}, factor_);
  }

  // Facets that bend, from `start`: with the closure stiff (paper stretches far less than it
  // bends) and the facets weighted against the creases as `mode` says, on toward the targets; then
  // the closure alone, exactly. `before` carries the iterations so far.
  CreaseSolveReport bend_from(const std::vector<double>& start, const std::vector<double>& target, FacetMode mode,
                              const CreaseSolveReport& before) {
    st_.angle = start;
    CreaseSolveReport B = before;
    const double facet = mode == FacetMode::Compliant ? kCompliantFacetWeight : kStiffFacetWeight;
    solve_toward(target, AngleWeights{kClosureStiffness, facet, 0.1}, B);
    project(false, B);
    measure(target, B);
    B.converged = B.max_edge_error <= 1e-6;  // the closure met; the facets bend as they must
    return B;
  }

  // A warm start whose facets bend, folded on in its own mode; where it ends bending little, a
  // rigid state is tried for (a few steps). False (and the start kept) when it does not converge.
  bool fold_on(const std::vector<double>& target, CreaseSolveReport& R) {
    const std::vector<double> start = st_.angle;
    const FacetMode mode = st_.facets == FacetMode::Compliant ? FacetMode::Compliant : FacetMode::Stiff;
    CreaseSolveReport B = bend_from(start, target, mode, R);
    if (!B.converged) {
      st_.angle = start;
      return false;
    }
    st_.facets = mode;
    R = B;
    if (B.facet_bending_max > 10 * kFlatDegrees) return true;
    const std::vector<double> bent = st_.angle;
    project(true, B, kNearRigidIterations);
    measure(target, B);
    if (B.converged && B.rigid && B.crease_angle_rms_error <= R.crease_angle_rms_error + 2.0) {
      R = B;
      st_.facets = FacetMode::Flat;
    } else {
      st_.angle = bent;
    }
    return true;
  }

  // Whether a state's creases are still most of the way from their goals (rms): held flat.
  bool held_flat(const CreaseSolveReport& R, const std::vector<double>& target) const {
    return R.crease_angle_rms_error > kHeldFlatShare * target_rms(target);
  }

  // The rms of the driven creases' targets (degrees): the crease error of the flat sheet.
  double target_rms(const std::vector<double>& target) const {
    double s = 0;
    int k = 0;
    for (size_t h = 0; h < target.size(); ++h)
      if (S_.hinges[h].kind == Hinge::Kind::Driven) s += target[h] * target[h], ++k;
    return k ? std::sqrt(s / k) * 180 / std::numbers::pi : 0.0;
  }

  // Whether the state's facets bend by more than a flat facet may.
  bool facets_bend() const {
    for (size_t h = 0; h < S_.hinges.size(); ++h)
      if (S_.hinges[h].kind == Hinge::Kind::Facet && std::abs(st_.angle[h]) * 180 / std::numbers::pi > kFlatDegrees) return true;
    return false;
  }

  // Positions from the angles: each triangle laid out from its parent in the spanning tree.
  void lay_out() {
    const int nt = int(S_.triangles.size());
    std::vector<Mat3> R(nt);
    std::vector<Vec3> c(nt);
    R[held_] = held_R_, c[held_] = held_c_;
    for (size_t i = 1; i < L_.order.size(); ++i) {
      const int t = L_.order[i], p = L_.parent[t], h = L_.via[t];
      const Vec2& a = S_.pattern[S_.hinges[h].a];
      const Vec3 A(a.x(), a.y(), 0.0);
      const Mat3 turn = Eigen::AngleAxisd(L_.sign[t] * st_.angle[h], L_.hinge_axis[h]).toRotationMatrix();
      R[t] = R[p] * turn;
      c[t] = R[p] * (A - turn * A) + c[p];
    }
    for (size_t v = 0; v < S_.pattern.size(); ++v) {
      const int t = L_.placed_by[v];
      if (t < 0) continue;
      st_.position[v] = R[t] * Vec3(S_.pattern[v].x(), S_.pattern[v].y(), 0.0) + c[t];
    }
  }

  void measure(const std::vector<double>& target, CreaseSolveReport& R) {
    lay_out();
    measure_crease_state(S_, st_, target, o_.fold_amount, R);
  }
};

}  // namespace

CreaseSolveReport solve_crease_sheet(const CreaseSheet& sheet, CreaseState& state, const CreaseSolveOptions& options) {
  if (state.position.size() != sheet.pattern.size()) state = flat_state(sheet);
  return FoldAngleSolver(sheet, state, options, std::max(0, centre_triangle(sheet))).run();
}

}  // namespace paperfold
