// Measures shared by every method of the comparison (see baselines.h): area, edge errors, and the
// two-sided sampled distance to the true sheet through CGAL's AABB tree.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <set>

#include "baselines/baselines.h"

namespace paperfold::baselines {
namespace {
using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>>>;

K::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

constexpr int kDegree = 4;

// Samples of a mesh: each triangle's barycentric grid of degree 4 (vertices, edge and inner points).
std::vector<K::Point_3> samples(const SheetMesh& m) {
  std::vector<K::Point_3> out;
  constexpr int d = kDegree;
  for (const Tri& t : m.triangles)
    for (int i = 0; i <= d; ++i)
      for (int j = 0; i + j <= d; ++j) {
        const double a = double(i) / d, b = double(j) / d;
        out.push_back(point((1 - a - b) * m.position[t[0]] + a * m.position[t[1]] + b * m.position[t[2]]));
      }
  return out;
}

// max and mean distance from the samples of `from` to the surface of `to`; with `g`, the samples of
// `from` are g at the sampled pattern points (the true sheet itself, not its mesh).
std::pair<double, double> one_sided(const SheetMesh& from, const SheetMesh& to,
                                    const std::function<Vec3(const Vec2&)>& g = {}) {
  std::vector<Triangle> tris;
  for (const Tri& t : to.triangles) tris.emplace_back(point(to.position[t[0]]), point(to.position[t[1]]), point(to.position[t[2]]));
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  double mx = 0, sum = 0;
  std::vector<K::Point_3> pts;
  if (g) {  // the true sheet's small triangles: vertices and edge midpoints (degree 2), through g
    for (const Tri& t : from.triangles)
      for (int i = 0; i <= 2; ++i)
        for (int j = 0; i + j <= 2; ++j) {
          const double a = i / 2.0, b = j / 2.0;
          pts.push_back(point(g((1 - a - b) * from.pattern[t[0]] + a * from.pattern[t[1]] + b * from.pattern[t[2]])));
        }
  } else {
    pts = samples(from);
  }
  for (const auto& p : pts) {
    const double d = std::sqrt(tree.squared_distance(p));
    mx = std::max(mx, d);
    sum += d;
  }
  return {mx, pts.empty() ? 0 : sum / double(pts.size())};
}
}  // namespace

SheetMesh truth_mesh(const Scene& scene, const std::function<Vec3(const Vec2&)>& g, double max_edge) {
  Eigen::AlignedBox2d box;
  for (const auto& p : scene.pattern) box.extend(p);
  const PatternMesh P = mesh_pattern(scene.pattern, max_edge * box.diagonal().norm());
  SheetMesh out;
  out.pattern = P.points;
  out.triangles = P.triangles;
  for (const Vec2& u : P.points) out.position.push_back(g(u));
  return out;
}

Measures measure(const SheetMesh& m, const SheetMesh& truth, double pattern_area,
                 const std::function<Vec3(const Vec2&)>& g) {
  Measures r;
  double area = 0;
  for (const Tri& t : m.triangles)
    area += 0.5 * (m.position[t[1]] - m.position[t[0]]).cross(m.position[t[2]] - m.position[t[0]]).norm();
  r.area_ratio = area / pattern_area;
  if (!m.pattern.empty()) {
    std::set<std::pair<int, int>> edges;
    for (const Tri& t : m.triangles)
      for (int k = 0; k < 3; ++k) edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    double sum = 0, mx = 0;
    for (auto [a, b] : edges) {
      const double L = (m.pattern[a] - m.pattern[b]).norm();
      const double e = std::abs((m.position[a] - m.position[b]).norm() - L) / L;
      sum += e;
      mx = std::max(mx, e);
    }
    r.mean_edge_error = sum / double(edges.size());
    r.max_edge_error = mx;
  }
  if (!truth.triangles.empty() && !m.triangles.empty()) {
    Eigen::AlignedBox3d box;
    for (const auto& p : truth.position) box.extend(p);
    const double diag = box.diagonal().norm();
    const auto [a_max, a_mean] = one_sided(m, truth);
    const auto [b_max, b_mean] = one_sided(truth, m, g);
    r.distance_max = std::max(a_max, b_max) / diag;
    r.distance_mean = 0.5 * (a_mean + b_mean) / diag;
  }
  return r;
}

}  // namespace paperfold::baselines
