#include "core/method/min_error_triangulation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>

#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"

namespace paperfold {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kIndexedPolygon = 24;  // non-convex polygons larger than this test their diagonals by an edge index

struct Table {
  int m = 0;
  std::vector<double> cost;  // cost[i * m + j]: least error of the sub-polygon i..j (i < j), its diagonal left out
  std::vector<int> apex;     // the third vertex of the triangle on i-j in that least triangulation
};

// Fills the table; returns false when the polygon cannot be triangulated without degenerate triangles.
bool solve(const std::vector<Vec2>& p2, const std::vector<Vec3>& p3, Table& T) {
  const int m = int(p2.size());
  T.m = m;
  Eigen::AlignedBox2d box;
  for (const Vec2& p : p2) box.extend(p);
  const double diag = box.diagonal().norm();
  const double tol = 1e-9 * diag;
  const bool convex = is_convex_polygon(p2, tol);
  // A non-convex polygon's m² diagonals are each tested against its border: by the edge index (the
  // same answers) once the polygon is large enough for it to pay.
  std::optional<BorderIndex> index;
  if (!convex && m > kIndexedPolygon) index.emplace(p2);
  // Per pair: the diagonal's weight (+inf when it leaves the polygon); border edges weigh nothing.
  std::vector<double> w(size_t(m) * m, kInf);
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      double& wij = w[size_t(i) * m + j];
      if (j == i + 1 || (i == 0 && j == m - 1)) {
        wij = 0;
        continue;
      }
      if (!convex && !(index ? index->segment_inside(p2[i], p2[j], tol) : segment_inside(p2, p2[i], p2[j], tol))) continue;
      const double e = (p3[i] - p3[j]).norm() - (p2[i] - p2[j]).norm();
      // A hair of the pattern length breaks ties (flat parts) toward short diagonals.
      wij = e * e + 1e-14 * (p2[i] - p2[j]).squaredNorm();
    }
  }
  T.cost.assign(size_t(m) * m, kInf);
  T.apex.assign(size_t(m) * m, -1);
  for (int i = 0; i + 1 < m; ++i) T.cost[size_t(i) * m + i + 1] = 0;
  const double min_area2 = 1e-12 * diag * diag;
  for (int gap = 2; gap < m; ++gap) {
    for (int i = 0; i + gap < m; ++i) {
      const int j = i + gap;
      if (w[size_t(i) * m + j] == kInf) continue;
      double best = kInf;
      int arg = -1;
      for (int k = i + 1; k < j; ++k) {
        const double wik = w[size_t(i) * m + k], wkj = w[size_t(k) * m + j];
        if (wik == kInf || wkj == kInf) continue;
        const double c = T.cost[size_t(i) * m + k] + T.cost[size_t(k) * m + j] + (k > i + 1 ? wik : 0) +
                         (j > k + 1 ? wkj : 0);
        if (!(c < best)) continue;
        if (cross2(p2[k] - p2[i], p2[j] - p2[i]) <= min_area2) continue;  // degenerate or clockwise
        best = c;
        arg = k;
      }
      T.cost[size_t(i) * m + j] = best;
      T.apex[size_t(i) * m + j] = arg;
    }
  }
  return T.apex[size_t(m) - 1] >= 0;
}

}  // namespace

std::vector<Tri> min_error_triangulation(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position,
                                         int max_points) {
  const int m = int(pattern.size());
  if (m < 3 || m > max_points) return {};
  Table T;
  if (!solve(pattern, position, T)) return {};
  std::vector<Tri> out;
  std::vector<std::pair<int, int>> stack{{0, m - 1}};
  while (!stack.empty()) {
    auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2) continue;
    const int k = T.apex[size_t(i) * m + j];
    out.push_back({i, k, j});
    stack.emplace_back(i, k);
    stack.emplace_back(k, j);
  }
  return out;
}

}  // namespace paperfold
