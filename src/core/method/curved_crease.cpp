#include "core/method/curved_crease.h"

#include <unsupported/Eigen/LevenbergMarquardt>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/method/curved_fold.h"
#include "core/sheet/geometry.h"
#include "core/method/min_error_triangulation.h"
#include "core/sheet/polygon.h"
#include "core/sheet/triangulation.h"

namespace paperfold {

Vec2 crease_pattern_point(const Vec2& q0, const Vec2& q1, double alpha, double beta, double s) {
  const Vec2 d = q1 - q0;
  const double len = d.norm();
  const Vec2 n = len > 0 ? Vec2(-d.y() / len, d.x() / len) : Vec2::Zero();
  return q0 + s * d + s * (1 - s) * (alpha + beta * s) * n;
}

namespace {

// x = (alpha, beta, a, b). Residuals: L - L̄ on the problem's edges, then eight regularization terms.
struct CreaseFunctor : Eigen::DenseFunctor<double> {
  const CreaseProblem& P;
  explicit CreaseFunctor(const CreaseProblem& p) : Eigen::DenseFunctor<double>(8, int(p.edges.size()) + 8), P(p) {}

  int operator()(const InputType& x, ValueType& f) const {
    const Vec3 a = x.segment<3>(2), b = x.segment<3>(5);
    std::vector<Vec2> s2(P.s.size());
    std::vector<Vec3> s3(P.s.size());
    for (size_t k = 0; k < P.s.size(); ++k) {
      s2[k] = crease_pattern_point(P.q0, P.q1, x[0], x[1], P.s[k]);
      s3[k] = cubic_point(P.p0, P.p1, a, b, P.s[k]);
    }
    auto p2 = [&](int id) -> const Vec2& { return id >= 0 ? P.fixed2[id] : s2[-id - 1]; };
    auto p3 = [&](int id) -> const Vec3& { return id >= 0 ? P.fixed3[id] : s3[-id - 1]; };
    f.resize(values());
    for (size_t e = 0; e < P.edges.size(); ++e) {
      const int u = P.edges[e][0], v = P.edges[e][1];
      f[e] = (p3(u) - p3(v)).norm() - (p2(u) - p2(v)).norm();
    }
    f.tail<8>() = std::sqrt(P.regularization) * x;
    return 0;
  }
};

// y = (a, b): the 3D cubic alone, on the pattern path (alpha, beta) held.
struct CreaseSpaceFunctor : Eigen::DenseFunctor<double> {
  CreaseFunctor full;
  double alpha, beta;
  CreaseSpaceFunctor(const CreaseProblem& p, double al, double be)
      : Eigen::DenseFunctor<double>(6, int(p.edges.size()) + 8), full(p), alpha(al), beta(be) {}
  int operator()(const InputType& y, ValueType& f) const {
    Eigen::VectorXd x(8);
    x << alpha, beta, y;
    return full(x, f);
  }
};

double edge_error(const CreaseProblem& P, const Eigen::VectorXd& x) {
  CreaseFunctor F(P);
  Eigen::VectorXd f;
  F(x, f);
  return f.head(P.edges.size()).squaredNorm();
}

}  // namespace

CreaseFit fit_curved_crease(const CreaseProblem& P, const CreaseFit& start, double bulge, int max_iterations) {
  CreaseFit best;
  best.error = std::numeric_limits<double>::infinity();
  CreaseFunctor F(P);
  Eigen::NumericalDiff<CreaseFunctor> diff(F);
  // From the start, and shifted to either side when a bulge is given (without one the three are the same).
  const std::vector<double> shifts = bulge != 0.0 ? std::vector<double>{0.0, bulge, -bulge} : std::vector<double>{0.0};
  for (double shift : shifts) {
    Eigen::VectorXd x(8);
    x << start.alpha + shift, start.beta, start.a, start.b;
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<CreaseFunctor>> lm(diff);
    lm.setMaxfev(max_iterations * 9);  // a forward-difference Jacobian costs eight evaluations
    lm.minimize(x);
    if (!x.allFinite()) continue;
    const double e = edge_error(P, x);
    if (e < best.error) {
      best.error = e;
      best.alpha = x[0];
      best.beta = x[1];
      best.a = x.segment<3>(2);
      best.b = x.segment<3>(5);
    }
  }
  best.error += P.fixed_error;
  return best;
}

CreaseFit fit_crease_space(const CreaseProblem& P, const CreaseFit& start, int max_iterations) {
  CreaseSpaceFunctor F(P, start.alpha, start.beta);
  Eigen::NumericalDiff<CreaseSpaceFunctor> diff(F);
  Eigen::VectorXd y(6);
  y << start.a, start.b;
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<CreaseSpaceFunctor>> lm(diff);
  lm.setMaxfev(max_iterations * 7);  // a forward-difference Jacobian costs six evaluations
  lm.minimize(y);
  CreaseFit fit = start;
  if (y.allFinite()) fit.a = y.head<3>(), fit.b = y.tail<3>();
  Eigen::VectorXd x(8);
  x << fit.alpha, fit.beta, fit.a, fit.b;
  fit.error = edge_error(P, x) + P.fixed_error;
  return fit;
}

std::vector<double> arc_length_shares(const Vec2& q0, const Vec2& q1, double alpha, double beta, int N) {
  constexpr int kSteps = 256;  // the path's length by a polyline this fine
  std::vector<double> length(kSteps + 1, 0.0);
  Vec2 prev = q0;
  for (int k = 1; k <= kSteps; ++k) {
    const Vec2 p = crease_pattern_point(q0, q1, alpha, beta, double(k) / kSteps);
    length[k] = length[k - 1] + (p - prev).norm();
    prev = p;
  }
  std::vector<double> out;
  for (int j = 1, k = 1; j < N; ++j) {
    const double want = length[kSteps] * j / N;
    while (k < kSteps && length[k] < want) ++k;
    const double piece = length[k] - length[k - 1];
    const double t = piece > 0 ? (want - length[k - 1]) / piece : 0.0;
    out.push_back((k - 1 + t) / kSteps);
  }
  return out;
}

bool crease_path_inside(const std::vector<Vec2>& P2, int ia, int ib, const std::vector<Vec2>& inner, double spacing) {
  const int m = int(P2.size());
  std::vector<Vec2> path{P2[ia]};
  path.insert(path.end(), inner.begin(), inner.end());
  path.push_back(P2[ib]);
  const double tol = 1e-9 * spacing;
  for (size_t k = 1; k + 1 < path.size(); ++k)
    if (point_in_polygon(P2, path[k], 1e-3 * spacing) <= 0) return false;
  for (size_t k = 0; k + 1 < path.size(); ++k) {  // no crossing of a border edge away from the ends
    for (int i = 0; i < m; ++i) {
      const int j = (i + 1) % m;
      const bool at_start = k == 0 && (i == ia || j == ia);
      const bool at_end = k + 2 == path.size() && (i == ib || j == ib);
      if (at_start || at_end) continue;
      const Vec2 &a = path[k], &b = path[k + 1], &p = P2[i], &q = P2[j];
      const double d1 = cross2(b - a, p - a), d2 = cross2(b - a, q - a), d3 = cross2(q - p, a - p), d4 = cross2(q - p, b - p);
      if (((d1 > tol && d2 < -tol) || (d1 < -tol && d2 > tol)) && ((d3 > tol && d4 < -tol) || (d3 < -tol && d4 > tol)))
        return false;
    }
  }
  return true;
}

bool region_crease_problem(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, int ia, int ib, const std::vector<double>& s,
                           double alpha, double beta, double spacing, CreaseProblem& P, const Vec3* a3, const Vec3* b3,
                           const std::vector<EdgeIds>& walls) {
  const int m = int(P2.size());
  const int N = int(s.size()) + 1;
  P = CreaseProblem{};
  P.q0 = P2[ia];
  P.q1 = P2[ib];
  P.p0 = P3[ia];
  P.p1 = P3[ib];
  P.s = s;
  P.fixed2 = P2;
  P.fixed3 = P3;
  std::vector<Vec2> inner;
  for (double t : s) inner.push_back(crease_pattern_point(P.q0, P.q1, alpha, beta, t));
  if (!crease_path_inside(P2, ia, ib, inner, spacing)) return false;
  std::vector<Vec2> path{P.q0};
  path.insert(path.end(), inner.begin(), inner.end());
  path.push_back(P.q1);
  // Side polygons in local ids: border point i >= 0, sample k as -(k + 1) (path[k + 1]).
  std::vector<int> sideA, sideB;
  for (int i = ia;; i = (i + 1) % m) { sideA.push_back(i); if (i == ib) break; }
  for (int k = N - 1; k >= 1; --k) sideA.push_back(-k);
  for (int i = ib;; i = (i + 1) % m) { sideB.push_back(i); if (i == ia) break; }
  for (int k = 1; k < N; ++k) sideB.push_back(-k);
  auto pos2 = [&](int id) -> Vec2 { return id >= 0 ? P2[id] : path[-id]; };
  auto pos3 = [&](int id) -> Vec3 { return id >= 0 ? P3[id] : cubic_point(P.p0, P.p1, *a3, *b3, s[-id - 1]); };
  // With a 3D path, a polygon's least-error triangulation (as the leaves will be); else Delaunay.
  // Edges in the polygon's own positions.
  const auto triangulated = [&](const std::vector<int>& ids) {
    std::vector<Vec2> pts;
    for (int id : ids) pts.push_back(pos2(id));
    std::vector<EdgeIds> edges;
    if (a3 && b3) {
      std::vector<Vec3> pts3;
      for (int id : ids) pts3.push_back(pos3(id));
      for (const Tri& t : min_error_triangulation(pts, pts3))
        for (int k = 0; k < 3; ++k) edges.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    }
    if (edges.empty()) edges = polygon_edges(pts);
    return edges;
  };
  std::set<std::pair<int, int>> seen;
  for (const auto* side : {&sideA, &sideB}) {
    std::vector<EdgeIds> side_edges;
    // A side holding both ends of a wall (another crease's ends) whose chord runs inside it is
    // triangulated on either side of the chord: no edge from this crease reaches across the other.
    const int n = int(side->size());
    int pa = -1, pb = -1;
    const auto at = [&](int id) { return int(std::find(side->begin(), side->end(), id) - side->begin()); };
    std::vector<Vec2> pts;
    for (const EdgeIds& w : walls) {
      const int x = at(w[0]), y = at(w[1]);
      if (x >= n || y >= n || w[0] == ia || w[0] == ib || w[1] == ia || w[1] == ib) continue;
      if (pts.empty())
        for (int id : *side) pts.push_back(pos2(id));
      if (!segment_inside(pts, pts[x], pts[y], 1e-9 * spacing)) continue;
      pa = std::min(x, y), pb = std::max(x, y);
      break;
    }
    if (pa < 0) {
      side_edges = triangulated(*side);
    } else {
      for (bool inner : {true, false}) {
        std::vector<int> part, where;
        for (int k = inner ? pa : pb;; k = (k + 1) % n) {
          part.push_back((*side)[k]), where.push_back(k);
          if (k == (inner ? pb : pa)) break;
        }
        for (const EdgeIds& e : triangulated(part)) side_edges.push_back({where[e[0]], where[e[1]]});
      }
    }
    for (const auto& e : side_edges) {
      const int u = (*side)[e[0]], v = (*side)[e[1]];
      if (!seen.emplace(std::min(u, v), std::max(u, v)).second) continue;  // the fold itself, once
      if (u >= 0 && v >= 0) {
        const double l = (P3[u] - P3[v]).norm() - (P2[u] - P2[v]).norm();
        P.fixed_error += l * l;
      } else {
        P.edges.push_back({u, v});
      }
    }
  }
  const double scale = spacing * spacing;
  P.regularization = 1e-8 * scale / (scale + 1.0);
  return true;
}

// A start sagging this share of its chord or more is deep (fit_region_crease).
constexpr double kDeepStart = 0.1;

double fit_region_crease(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, int ia, int ib, const std::vector<double>& s,
                         const Vec3& a, const Vec3& b, double spacing, int max_iterations, CreaseFit& out,
                         CreaseProblem* final_problem, bool least_error_sides, const std::vector<double>& bulges,
                         const std::vector<EdgeIds>& walls) {
  const double inf = std::numeric_limits<double>::infinity();
  const double d2 = (P2[ia] - P2[ib]).norm();
  // One fit of the eight coefficients on the sides' triangulation of `start`'s path, and its rms
  // strain there (infinite when the path leaves the region).
  // `built` says whether the problem on the start's path was built.
  // With `space_first`, the 3D cubic is first fitted to the start's path alone.
  const auto fit_on = [&](const CreaseFit& start, bool least_error, CreaseFit& fit, CreaseProblem& P, bool* built = nullptr,
                          bool space_first = false) {
    const bool ok = region_crease_problem(P2, P3, ia, ib, s, start.alpha, start.beta, spacing, P,
                                          least_error ? &start.a : nullptr, least_error ? &start.b : nullptr, walls);
    if (built) *built = ok;
    if (!ok) return inf;
    fit = fit_curved_crease(P, space_first ? fit_crease_space(P, start, max_iterations) : start, 0.0, max_iterations);
    std::vector<Vec2> inner;
    for (double t : s) inner.push_back(crease_pattern_point(P2[ia], P2[ib], fit.alpha, fit.beta, t));
    if (!crease_path_inside(P2, ia, ib, inner, spacing)) return inf;  // the fit left the region
    return crease_rms_strain(P, fit);
  };
  // The starts: the straight path with the given 3D cubic, and paths bulging to either side of the
  // chord with a straight 3D start. A crease far from its chord (a cone's, cut by an oblique plane,
  // sags a sixth of its chord) is out of reach of the straight start: the sides' triangulation of
  // a straight path pairs points that the true crease keeps apart, and the fit stays near the
  // chord. From a bulge to either side it finds the crease, on the sides' Delaunay triangulations,
  // which do not depend on a 3D path that is still wrong. A deep start (a folded tab's, sagging a
  // tenth of its chord or more) is also fitted from the 3D cubic its path implies, fitted first with
  // the path held: from a straight 3D path, the edges of a path as deep as it is wide pull it back
  // to the chord before the 3D path can follow. Near the chord the straight 3D path is near enough.
  CreaseFit best;
  double best_rms = inf;
  CreaseProblem P;
  std::vector<double> starts{0.0};
  starts.insert(starts.end(), bulges.begin(), bulges.end());
  for (double bulge : starts) {
    CreaseFit start;
    start.alpha = 4 * bulge * d2;  // s (1 - s) α: a sag of bulge × chord at the middle
    if (bulge == 0.0) start.a = a, start.b = b;
    CreaseFit fit;
    double rms = fit_on(start, false, fit, P);
    if (std::abs(bulge) >= kDeepStart) {  // and from the 3D path the deep start implies
      CreaseFit implied;
      const double rms_implied = fit_on(start, false, implied, P, nullptr, true);
      if (rms_implied < rms) fit = implied, rms = rms_implied;
    }
    if (!std::isfinite(rms)) continue;
    // Again on the triangulation of the path found.
    CreaseFit again;
    const double rms2 = fit_on(fit, false, again, P);
    if (rms2 < rms) fit = again, rms = rms2;
    if (rms < best_rms) best_rms = rms, best = fit;
  }
  if (!std::isfinite(best_rms)) return inf;
  // The final problem: the sides' triangulation on the path kept. The least-error round builds it
  // on the path found, and it stands when that round's own fit is not better.
  bool have_final = false;
  if (least_error_sides) {  // the sides as their leaves will be triangulated, on the path found
    CreaseFit fit;
    bool built = false;
    const double rms = fit_on(best, true, fit, P, &built);
    if (rms < best_rms) best = fit;
    else if (!built) return inf;  // the final problem would be this one, and it cannot be built
    else have_final = true;
  }
  if (!have_final && !region_crease_problem(P2, P3, ia, ib, s, best.alpha, best.beta, spacing, P,
                                            least_error_sides ? &best.a : nullptr, least_error_sides ? &best.b : nullptr, walls))
    return inf;
  Eigen::VectorXd x(8);
  x << best.alpha, best.beta, best.a, best.b;
  out = best;
  out.error = edge_error(P, x) + P.fixed_error;
  if (final_problem) *final_problem = std::move(P);
  return out.error;
}

namespace {

// x = (w_k, X_k) per interior point: its offset along the chord's normal, and its 3D position.
struct PointsFunctor : Eigen::DenseFunctor<double> {
  const CreaseProblem& P;
  std::vector<double> w0;  // the cubic's offsets and points: the bends the pull keeps
  std::vector<Vec3> x0;
  double weight;
  Vec2 n;
  PointsFunctor(const CreaseProblem& p, std::vector<double> w, std::vector<Vec3> x, double wt)
      : Eigen::DenseFunctor<double>(4 * int(p.s.size()), int(p.edges.size()) + 4 * int(p.s.size())), P(p), w0(std::move(w)),
        x0(std::move(x)), weight(wt) {
    const Vec2 d = P.q1 - P.q0;
    n = Vec2(-d.y(), d.x()) / d.norm();
  }
  Vec2 point2(const Eigen::VectorXd& x, int k) const { return P.q0 + P.s[k] * (P.q1 - P.q0) + x[4 * k] * n; }
  Vec3 point3(const Eigen::VectorXd& x, int k) const { return x.segment<3>(4 * k + 1); }
  int operator()(const InputType& x, ValueType& f) const {
    const int K = int(P.s.size());
    f.resize(values());
    for (size_t e = 0; e < P.edges.size(); ++e) {
      const int u = P.edges[e][0], v = P.edges[e][1];
      const Vec2 pu = u >= 0 ? P.fixed2[u] : point2(x, -u - 1), pv = v >= 0 ? P.fixed2[v] : point2(x, -v - 1);
      const Vec3 xu = u >= 0 ? P.fixed3[u] : point3(x, -u - 1), xv = v >= 0 ? P.fixed3[v] : point3(x, -v - 1);
      f[e] = (xu - xv).norm() - (pu - pv).norm();
    }
    // The pull: each point's second difference (with the ends) against the cubic's.
    int r = int(P.edges.size());
    auto w_at = [&](int k, bool cubic) { return k < 0 || k >= K ? 0.0 : cubic ? w0[k] : x[4 * k]; };
    auto x_at = [&](int k, bool cubic) -> Vec3 { return k < 0 ? P.p0 : k >= K ? P.p1 : cubic ? x0[k] : point3(x, k); };
    for (int k = 0; k < K; ++k) {
      const double dw = (w_at(k - 1, false) - 2 * w_at(k, false) + w_at(k + 1, false)) -
                        (w_at(k - 1, true) - 2 * w_at(k, true) + w_at(k + 1, true));
      const Vec3 dx = (x_at(k - 1, false) - 2 * x_at(k, false) + x_at(k + 1, false)) -
                      (x_at(k - 1, true) - 2 * x_at(k, true) + x_at(k + 1, true));
      f[r++] = weight * dw;
      for (int c = 0; c < 3; ++c) f[r++] = weight * dx[c];
    }
    return 0;
  }
  // The Jacobian in closed form: an edge moves with its sample ends only, the pull is linear.
  int df(const InputType& x, JacobianType& J) const {
    const int K = int(P.s.size());
    J.setZero(values(), inputs());
    for (size_t e = 0; e < P.edges.size(); ++e) {
      const int u = P.edges[e][0], v = P.edges[e][1];
      const Vec2 pu = u >= 0 ? P.fixed2[u] : point2(x, -u - 1), pv = v >= 0 ? P.fixed2[v] : point2(x, -v - 1);
      const Vec3 xu = u >= 0 ? P.fixed3[u] : point3(x, -u - 1), xv = v >= 0 ? P.fixed3[v] : point3(x, -v - 1);
      const double l3 = (xu - xv).norm(), l2 = (pu - pv).norm();
      const Vec3 g3 = l3 > 1e-300 ? Vec3((xu - xv) / l3) : Vec3::Zero();
      const double gn = l2 > 1e-300 ? (pu - pv).dot(n) / l2 : 0.0;
      for (const auto& [id, sign] : {std::pair<int, double>{u, 1.0}, std::pair<int, double>{v, -1.0}}) {
        if (id >= 0) continue;
        const int k = -id - 1;
        J(e, 4 * k) -= sign * gn;
        J.block<1, 3>(e, 4 * k + 1) += sign * g3.transpose();
      }
    }
    int r = int(P.edges.size());
    for (int k = 0; k < K; ++k, r += 4)
      for (int j : {k - 1, k, k + 1}) {
        if (j < 0 || j >= K) continue;
        const double c = weight * (j == k ? -2.0 : 1.0);
        J(r, 4 * j) = c;
        for (int d = 0; d < 3; ++d) J(r + 1 + d, 4 * j + 1 + d) = c;
      }
    return 0;
  }
};

// The rms relative strain over the problem's edges with the crease's points at (pattern, position).
double points_rms_strain(const CreaseProblem& P, const std::vector<Vec2>& pattern, const std::vector<Vec3>& position) {
  double sum2 = 0;
  int count = 0;
  for (const EdgeIds& e : P.edges) {
    const int u = e[0], v = e[1];
    const Vec2 du = u >= 0 ? P.fixed2[u] : pattern[-u - 1], dv = v >= 0 ? P.fixed2[v] : pattern[-v - 1];
    const Vec3 xu = u >= 0 ? P.fixed3[u] : position[-u - 1], xv = v >= 0 ? P.fixed3[v] : position[-v - 1];
    const double rest = (du - dv).norm();
    if (!(rest > 0)) continue;
    const double strain = ((xu - xv).norm() - rest) / rest;
    sum2 += strain * strain;
    ++count;
  }
  return count ? std::sqrt(sum2 / count) : 0.0;
}

}  // namespace

namespace {
constexpr int kRefineSteps = 30;  // most function evaluations of the points' refit
}  // namespace

double refine_crease_points(const CreaseProblem& P, const CreaseFit& fit, int max_iterations, std::vector<Vec2>& pattern,
                            std::vector<Vec3>& position) {
  const int K = int(P.s.size());
  std::vector<double> w0(K);
  std::vector<Vec3> x0(K);
  Eigen::VectorXd x(4 * K);
  for (int k = 0; k < K; ++k) {
    const double t = P.s[k];
    w0[k] = t * (1 - t) * (fit.alpha + fit.beta * t);
    x0[k] = cubic_point(P.p0, P.p1, fit.a, fit.b, t);
    x[4 * k] = w0[k];
    x.segment<3>(4 * k + 1) = x0[k];
  }
  const double weight = 0.001;
  PointsFunctor F(P, w0, x0, weight);
  Eigen::LevenbergMarquardt<PointsFunctor> lm(F);
  // From the cubics' points, a few steps settle it; each costs a QR of 4K columns.
  lm.setMaxfev(std::min(max_iterations, kRefineSteps));
  lm.minimize(x);
  pattern.resize(K);
  position.resize(K);
  if (!x.allFinite()) return std::numeric_limits<double>::infinity();
  for (int k = 0; k < K; ++k) pattern[k] = F.point2(x, k), position[k] = F.point3(x, k);
  return points_rms_strain(P, pattern, position);
}

double crease_rms_strain(const CreaseProblem& P, const CreaseFit& fit) {
  std::vector<Vec2> s2(P.s.size());
  std::vector<Vec3> s3(P.s.size());
  for (size_t k = 0; k < P.s.size(); ++k) {
    s2[k] = crease_pattern_point(P.q0, P.q1, fit.alpha, fit.beta, P.s[k]);
    s3[k] = cubic_point(P.p0, P.p1, fit.a, fit.b, P.s[k]);
  }
  return points_rms_strain(P, s2, s3);
}

}  // namespace paperfold
