#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <list>
#include <thread>

#include "core/mesh/occlusion.h"

namespace paperfold {
namespace {
using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

// A cosine-weighted hemisphere around +z: Hammersley points mapped by Malley's method (uniform on the
// disc, lifted to the hemisphere).
std::vector<Vec3> hemisphere(int n) {
  std::vector<Vec3> d;
  for (int i = 0; i < n; ++i) {
    unsigned bits = unsigned(i);
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    const double u = (i + 0.5) / n, v = double(bits) * 2.3283064365386963e-10;
    const double r = std::sqrt(u), phi = 2 * M_PI * v;
    d.emplace_back(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - u)));
  }
  return d;
}
}  // namespace

std::vector<double> ambient_visibility(const std::vector<Vec3>& position, const std::vector<Tri>& triangles,
                                       const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                       const OcclusionOptions& options) {
  std::vector<double> open(points.size(), 1.0);
  Eigen::AlignedBox3d box;
  for (const Vec3& p : position) box.extend(p);
  std::vector<Triangle> faces;
  faces.reserve(triangles.size());
  for (const Tri& t : triangles) {
    Triangle f(point(position[t[0]]), point(position[t[1]]), point(position[t[2]]));
    if (!f.is_degenerate()) faces.push_back(f);
  }
  if (faces.empty() || points.empty()) return open;
  Tree tree(faces.begin(), faces.end());
  tree.build();  // before the threads: the tree is built lazily by its first query otherwise
  const double diag = std::max(box.diagonal().norm(), 1e-300);
  const double reach = options.radius * diag, lift = options.offset * diag;
  const std::vector<Vec3> sky = hemisphere(std::max(1, options.rays));
  // Points are independent and the built tree is only read: the machine's cores share them.
  auto shade = [&](size_t i) {
    const Vec3 n = normals[i].normalized();
    if (!n.allFinite()) return;
    // A frame about the normal, turned by a per-point angle so the pattern's gaps do not line up
    // from one point to the next.
    Vec3 t = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    t = (t - n * n.dot(t)).normalized();
    const Vec3 b = n.cross(t);
    const double turn = 2 * M_PI * std::fmod(double(i) * 0.6180339887498949, 1.0);
    const Vec3 e1 = std::cos(turn) * t + std::sin(turn) * b, e2 = n.cross(e1);
    const Vec3 from = points[i] + lift * n;
    int hidden = 0;
    for (const Vec3& s : sky) {
      const Vec3 d = s.x() * e1 + s.y() * e2 + s.z() * n;
      if (tree.do_intersect(K::Segment_3(point(from), point(from + reach * d)))) ++hidden;
    }
    open[i] = 1.0 - double(hidden) / double(sky.size());
  };
  const size_t workers = std::clamp<size_t>(std::thread::hardware_concurrency(), 1, 8);
  if (workers == 1 || points.size() < 256) {
    for (size_t i = 0; i < points.size(); ++i) shade(i);
    return open;
  }
  std::vector<std::thread> pool;
  for (size_t w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      for (size_t i = w; i < points.size(); i += workers) shade(i);
    });
  for (auto& t : pool) t.join();
  return open;
}

}  // namespace paperfold
