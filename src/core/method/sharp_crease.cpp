#include "core/method/sharp_crease.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "core/method/min_error_triangulation.h"

namespace paperfold {

std::optional<SharpCrease> find_sharp_crease(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, double spacing,
                                             const Vec3& normal, const FoldOptions& o,
                                             const CubicProblemOf& cubic_problem) {
  const int m = int(P2.size());
  const std::vector<Tri> tris = min_error_triangulation(P2, P3);
  if (tris.empty()) return std::nullopt;
  std::map<std::pair<int, int>, std::vector<int>> beside;
  for (size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int u = tris[t][k], v = tris[t][(k + 1) % 3];
      beside[{std::min(u, v), std::max(u, v)}].push_back(int(t));
    }
  auto tri_normal = [&](const Tri& t) { return Vec3((P3[t[1]] - P3[t[0]]).cross(P3[t[2]] - P3[t[0]]).normalized()); };
  // The diagonals' strain, and the sharpest folds among them (angle times length).
  double sum2 = 0;
  int count = 0;
  struct Fold {
    double score;
    int i, j;
  };
  std::vector<Fold> folds;
  for (const auto& [edge, ts] : beside) {
    if (ts.size() != 2) continue;
    const auto [i, j] = edge;
    const double d2 = (P2[i] - P2[j]).norm();
    const double strain = std::abs((P3[i] - P3[j]).norm() - d2) / d2;
    sum2 += strain * strain, ++count;
    const Vec3 n1 = tri_normal(tris[ts[0]]), n2 = tri_normal(tris[ts[1]]);
    const double angle = std::atan2(n1.cross(n2).norm(), n1.dot(n2));
    if (!std::isfinite(angle) || angle < o.sharp_crease_angle * std::numbers::pi / 180) continue;
    // Each side keeps two points off the crease: with one, its fan of edges lets the crease swing.
    if (std::min(j - i - 1, m - (j - i) - 1) < 2) continue;
    folds.push_back({angle * d2, i, j});
  }
  if (folds.empty()) return std::nullopt;
  const double rms0 = std::sqrt(sum2 / count);
  // A crease explains strain of the order of a curved crease's sag; a region strained far more has
  // a contour no isometric sheet fits, and a crease fit there costs time and mends nothing.
  if (!(rms0 > o.length_tolerance) || rms0 > o.sharp_crease_max_strain) return std::nullopt;
  std::sort(folds.begin(), folds.end(), [](const Fold& x, const Fold& y) {
    return x.score != y.score ? x.score > y.score : std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
  });
  if (int(folds.size()) > o.sharp_crease_tries) folds.resize(o.sharp_crease_tries);
  // Each is fitted, from the paper's cubic with the path straight; the lowest rms strain wins.
  std::optional<SharpCrease> best;
  double bar = (1 - o.sharp_crease_gain) * rms0;
  for (const Fold& f : folds) {
    const double d2 = (P2[f.i] - P2[f.j]).norm();
    const double d3 = (P3[f.i] - P3[f.j]).norm();
    const int N = std::clamp(int(std::lround(d2 / spacing)), 3, o.sharp_crease_samples);
    std::vector<double> s;
    for (int k = 1; k < N; ++k) s.push_back(double(k) / N);
    const CubicProblem P = cubic_problem(f.i, f.j, s);
    const double bulge = std::sqrt(std::max(0.0, 3.0 * d3 * (d2 - d3) / 8.0));
    const CubicFit cf = fit_cubic(P, normal, bulge, o.curve_solver, o.solver_max_iterations);
    SharpCrease c;
    CreaseProblem CP;
    c.error = fit_region_crease(P2, P3, f.i, f.j, s, cf.a, cf.b, spacing, o.solver_max_iterations, c.fit, &CP, true);
    if (!std::isfinite(c.error)) continue;
    c.rms_strain = crease_rms_strain(CP, c.fit);
    if (!(c.rms_strain < bar)) continue;
    bar = c.rms_strain;
    c.ia = f.i, c.ib = f.j, c.s = s, c.rms_strain_before = rms0;
    for (double t : s) {
      c.position.push_back(cubic_point(P3[f.i], P3[f.j], c.fit.a, c.fit.b, t));
      c.pattern.push_back(crease_pattern_point(P2[f.i], P2[f.j], c.fit.alpha, c.fit.beta, t));
    }
    best = std::move(c);
  }
  return best;
}

}  // namespace paperfold
