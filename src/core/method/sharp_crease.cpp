#include "core/method/sharp_crease.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "core/method/min_error_triangulation.h"
#include "core/sheet/polygon.h"
#include "core/sheet/triangulation.h"

namespace paperfold {

namespace {

// How many pairs of kinks are fitted, the likeliest first; a region with the four ends of two
// creases fits all four of its pairs that cross no other (two right, two tabs between ends on one
// edge).
constexpr size_t kKinkPairs = 3;

// The border's turn at vertex i in space against the pattern's: an isometry keeps the angle between
// two curves on one piece of sheet, so a vertex whose angle changes by much more than its
// neighbours' is where a crease meets the border.
double kink_deficit(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, int i) {
  const int m = int(P2.size()), h = (i + m - 1) % m, k = (i + 1) % m;
  const Vec2 u2 = P2[h] - P2[i], v2 = P2[k] - P2[i];
  const Vec3 u3 = P3[h] - P3[i], v3 = P3[k] - P3[i];
  const double a2 = std::atan2(std::abs(u2.x() * v2.y() - u2.y() * v2.x()), u2.dot(v2));
  const double a3 = std::atan2(u3.cross(v3).norm(), u3.dot(v3));
  return std::abs(a2 - a3);
}

}  // namespace

std::vector<double> border_kinks(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, double min_degrees) {
  const int m = int(P2.size());
  std::vector<double> out(m, 0.0);
  if (m < 6) return out;
  std::vector<double> d(m);
  for (int i = 0; i < m; ++i) d[i] = kink_deficit(P2, P3, i);
  const double bar = min_degrees * std::numbers::pi / 180;
  for (int i = 0; i < m; ++i) {
    if (d[i] < bar) continue;
    // A smooth bend turns every vertex alike; a crease end stands out from its four neighbours.
    double near[4] = {d[(i + m - 2) % m], d[(i + m - 1) % m], d[(i + 1) % m], d[(i + 2) % m]};
    std::sort(near, near + 4);
    if (d[i] >= 3 * 0.5 * (near[1] + near[2])) out[i] = d[i];
  }
  return out;
}

std::optional<SharpCrease> find_sharp_crease(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, double spacing,
                                             const Vec3& normal, const FoldOptions& o,
                                             const CubicProblemOf& cubic_problem, bool kinks_only, const std::vector<double>& kink,
                                             bool below_crease) {
  const int m = int(P2.size());
  // With the kinks only, a region holding fewer than two of them has no candidate: skip its O(m³)
  // triangulation.
  if (kinks_only && std::count_if(kink.begin(), kink.end(), [](double k) { return k > 0; }) < 2) return std::nullopt;
  std::vector<Tri> tris = min_error_triangulation(P2, P3);
  if (tris.empty()) {  // too many points for the least-error triangulation: the kinks on Delaunay's
    std::vector<EdgeIds> loop;
    for (int i = 0; i < m; ++i) loop.push_back({i, (i + 1) % m});
    for (const Tri& t : constrained_triangulation(P2, loop))
      if (point_in_polygon(P2, (P2[t[0]] + P2[t[1]] + P2[t[2]]) / 3.0, 0.0) > 0) tris.push_back(t);
    kinks_only = true;
  }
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
  const double rms0 = count ? std::sqrt(sum2 / count) : 0;
  if (!(rms0 > o.length_tolerance) || (below_crease && rms0 <= o.stretch_tolerance)) return std::nullopt;
  // The sharpest diagonals and the pairs of the border's kinks, each the likeliest first. A region
  // strained far more than a curved crease's sag explains has a contour no isometric sheet fits,
  // and a fit along a diagonal there costs time and mends nothing; the kinks may still be creases.
  std::sort(folds.begin(), folds.end(), [](const Fold& x, const Fold& y) {
    return x.score != y.score ? x.score > y.score : std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
  });
  if (kinks_only || rms0 > o.sharp_crease_max_strain) folds.clear();
  if (int(folds.size()) > o.sharp_crease_tries) folds.resize(o.sharp_crease_tries);
  std::vector<Fold> pairs;
  std::vector<int> kinks;
  for (int i = 0; i < m; ++i)
    if (kink[i] > 0) kinks.push_back(i);
  for (size_t x = 0; x < kinks.size(); ++x)
    for (size_t y = x + 1; y < kinks.size(); ++y) {
      const int i = kinks[x], j = kinks[y];
      // Its ends are read from the outline, so one border point on a side is enough: the side of
      // a crease whose ends earlier chords joined to one point between them is that point alone.
      if (std::min(j - i - 1, m - (j - i) - 1) < 1) continue;
      // Creases do not cross: each side of one holds an even number of the others' ends.
      if (std::count_if(kinks.begin(), kinks.end(), [&](int k) { return k > i && k < j; }) % 2) continue;
      // The chord may run along the border: a crease with both ends on one edge (a folded tab)
      // bulges into the sheet, and the fit finds its path inside.
      if (point_in_polygon(P2, 0.5 * (P2[i] + P2[j]), 1e-3 * spacing) < 0) continue;
      pairs.push_back({kink[i] + kink[j], i, j});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Fold& x, const Fold& y) { return x.score > y.score; });
  const bool two_creases = kinks.size() == 4;
  if (pairs.size() > kKinkPairs && !two_creases) pairs.resize(kKinkPairs);
  // The kinks' pairs first: a crease's ends read from the outline are the likeliest.
  for (const Fold& f : folds)
    if (std::none_of(pairs.begin(), pairs.end(), [&](const Fold& p) { return f.i == p.i && f.j == p.j; })) pairs.push_back(f);
  folds = std::move(pairs);
  if (folds.empty()) return std::nullopt;
  // With two creases' ends, the side that holds the other two holds the other crease: the fit is
  // walled off from it.
  const auto walls_of = [&](int i, int j) {
    std::vector<EdgeIds> walls;
    if (!two_creases) return walls;
    std::vector<int> other;
    for (int k : kinks)
      if (k != i && k != j) other.push_back(k);
    if (other.size() == 2 && (other[0] > i && other[0] < j) == (other[1] > i && other[1] < j)) walls.push_back({other[0], other[1]});
    return walls;
  };
  // Each is fitted, from the paper's cubic with the path straight; the lowest rms strain wins, and a
  // crease whose sides keep their lengths within length_tolerance ends the search.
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
    // A chord along the border (a crease with both ends on one edge) needs the path to sag far into
    // the sheet from the start: a folded tab is about as deep as it is wide.
    const bool along_border = point_in_polygon(P2, 0.5 * (P2[f.i] + P2[f.j]), 1e-3 * spacing) == 0;
    const std::vector<double> bulges = along_border ? std::vector<double>{0.1, -0.1, 0.4, -0.4} : std::vector<double>{0.025, -0.025};
    const std::vector<EdgeIds> walls = walls_of(f.i, f.j);
    c.error = fit_region_crease(P2, P3, f.i, f.j, s, cf.a, cf.b, spacing, o.solver_max_iterations, c.fit, &CP, true, bulges, walls);
    if (!std::isfinite(c.error)) continue;
    c.rms_strain = crease_rms_strain(CP, c.fit);
    if (!(c.rms_strain < bar)) continue;
    bar = c.rms_strain;
    c.ia = f.i, c.ib = f.j, c.s = s, c.rms_strain_before = rms0;
    for (double t : s) {
      c.position.push_back(cubic_point(P3[f.i], P3[f.j], c.fit.a, c.fit.b, t));
      c.pattern.push_back(crease_pattern_point(P2[f.i], P2[f.j], c.fit.alpha, c.fit.beta, t));
    }
    c.problem = std::move(CP);
    best = std::move(c);
    if (bar <= o.length_tolerance) break;
  }
  if (best) {  // the winner's samples spread evenly along its path, when they fit the sides better
    SharpCrease& c = *best;
    const int N = int(c.s.size()) + 1;
    const std::vector<double> even = arc_length_shares(P2[c.ia], P2[c.ib], c.fit.alpha, c.fit.beta, N);
    double moved = 0;
    for (int k = 0; k + 1 < N; ++k) moved = std::max(moved, std::abs(even[k] - c.s[k]));
    CreaseProblem EP;
    if (moved > 0.25 / N && region_crease_problem(P2, P3, c.ia, c.ib, even, c.fit.alpha, c.fit.beta, spacing, EP, &c.fit.a,
                                                  &c.fit.b, walls_of(c.ia, c.ib))) {
      const CreaseFit fit = fit_curved_crease(EP, c.fit, 0.0, o.solver_max_iterations);
      std::vector<Vec2> q;
      for (double t : even) q.push_back(crease_pattern_point(P2[c.ia], P2[c.ib], fit.alpha, fit.beta, t));
      const double rms = crease_rms_strain(EP, fit);
      if (rms < c.rms_strain && crease_path_inside(P2, c.ia, c.ib, q, spacing)) {
        c.s = even, c.fit = fit, c.error = fit.error, c.rms_strain = rms, c.pattern = std::move(q);
        c.position.clear();
        for (double t : even) c.position.push_back(cubic_point(P3[c.ia], P3[c.ib], fit.a, fit.b, t));
        c.problem = std::move(EP);
      }
    }
  }
  if (best) {  // the winner's points, freed from the cubics, when they fit the sides better
    std::vector<Vec2> q;
    std::vector<Vec3> x;
    const double rms = refine_crease_points(best->problem, best->fit, o.solver_max_iterations, q, x);
    if (rms < best->rms_strain && crease_path_inside(P2, best->ia, best->ib, q, spacing)) {
      best->rms_strain = rms;
      best->pattern = std::move(q);
      best->position = std::move(x);
    }
  }
  return best;
}

}  // namespace paperfold
