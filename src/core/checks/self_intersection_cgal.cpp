// find_self_intersections: CGAL's box intersection finds the triangle pairs whose bounding boxes
// overlap; pairs with no vertex in common are then tested with CGAL's exact triangle-triangle
// predicate. Pairs around a shared vertex are left out (they are the mesh's own neighbours; the
// full Polygon Mesh Processing test of them cost five fold times on a 1,024-point cylinder).
//
// Three things keep it cheap on sheets of long fan triangles (it should cost under 10 % of the fold):
// - rigid regions placed by one and the same rigid motion form one container, and its triangles
//   tile its pieces' images (an isometry of the plane is one-to-one), so pairs inside it are not
//   tested; any other region is a container tested inside;
// - containers are paired by their own boxes first, and a pair is left out when one is rigid and the
//   other lies clearly on one side of its plane but for their shared vertices (neighbours across a fold);
// - a separating-axis test in doubles, with a margin, rejects most of the remaining pairs before the
//   exact predicate (which falls back to exact arithmetic on near-coplanar pairs).
// Splitting long triangles into several boxes was tried and lost: the pieces' own overlaps cost more.
#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/checks/self_intersection.h"

#include "core/sheet/geometry.h"

namespace paperfold {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// The info is the triangle's index; ids are the boxes' own (one triangle may have several boxes).
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int, CGAL::Box_intersection_d::ID_EXPLICIT>;

// The affine map pattern -> 3D of a triangle: x = A p + b.
struct AffineMap {
  Eigen::Matrix<double, 3, 2> A;
  Vec3 b;
};

bool triangle_map(const FoldMesh& M, const Tri& t, AffineMap& out) {
  Eigen::Matrix2d P;
  P.col(0) = M.pattern[t[1]] - M.pattern[t[0]];
  P.col(1) = M.pattern[t[2]] - M.pattern[t[0]];
  const double det = P.determinant();
  if (!(std::abs(det) > 1e-300)) return false;
  Eigen::Matrix<double, 3, 2> X;
  X.col(0) = M.position[t[1]] - M.position[t[0]];
  X.col(1) = M.position[t[2]] - M.position[t[0]];
  out.A = X * P.inverse();
  out.b = M.position[t[0]] - out.A * M.pattern[t[0]];
  return std::isfinite(out.A.sum()) && std::isfinite(out.b.sum());
}

// The triangles in containers: rigid regions with the same map (within `tol` over the pattern's
// box) share one rigid container, whose pairs are not tested; the triangles of any other region
// share one container whose pairs are.
struct Containers {
  std::vector<int> of_triangle;
  std::vector<char> rigid;
};

Containers containers(const FoldMesh& M, const SubdivisionTree* tree) {
  const int nt = int(M.triangles.size());
  if (!tree || M.triangle_region.size() != M.triangles.size()) return {std::vector<int>(nt, 0), {0}};
  Eigen::AlignedBox2d box;
  for (const Vec2& p : M.pattern) box.extend(p);
  const double diag = box.diagonal().norm(), tol = 1e-9 * diag;
  const std::array<Vec2, 4> corners{box.corner(Eigen::AlignedBox2d::BottomLeft), box.corner(Eigen::AlignedBox2d::BottomRight),
                                    box.corner(Eigen::AlignedBox2d::TopLeft), box.corner(Eigen::AlignedBox2d::TopRight)};
  // Each rigid region's map, from its triangle of largest pattern area.
  std::vector<int> best(tree->regions.size(), -1);
  std::vector<double> best_area(tree->regions.size(), 0);
  for (int t = 0; t < nt; ++t) {
    const int r = M.triangle_region[t];
    if (r < 0 || r >= int(tree->regions.size())) continue;
    const StopReason s = tree->regions[r].stop;
    if (s != StopReason::Planar && s != StopReason::Triangle) continue;
    const Tri& T = M.triangles[t];
    const double a = std::abs(cross2(M.pattern[T[1]] - M.pattern[T[0]], M.pattern[T[2]] - M.pattern[T[0]]));
    if (a > best_area[r]) best_area[r] = a, best[r] = t;
  }
  // Groups sorted by where their map sends the pattern box's centre: only maps whose images of it
  // are within tol along x are compared.
  std::vector<int> region_group(tree->regions.size(), -1);
  const Vec2 centre = box.center();
  std::vector<std::pair<double, int>> keyed;  // (key, region)
  std::vector<AffineMap> region_map(tree->regions.size());
  for (size_t r = 0; r < tree->regions.size(); ++r) {
    if (best[r] < 0 || !triangle_map(M, M.triangles[best[r]], region_map[r])) continue;
    keyed.emplace_back((region_map[r].A * centre + region_map[r].b).x(), int(r));
  }
  std::sort(keyed.begin(), keyed.end());
  int next = 0;
  for (size_t i = 0; i < keyed.size(); ++i) {
    const int r = keyed[i].second;
    for (size_t j = i; j-- > 0 && keyed[i].first - keyed[j].first <= tol;) {
      const AffineMap& o = region_map[keyed[j].second];
      double d = 0;
      for (const Vec2& c : corners) d = std::max(d, ((o.A - region_map[r].A) * c + (o.b - region_map[r].b)).norm());
      if (d <= tol) {
        region_group[r] = region_group[keyed[j].second];
        break;
      }
    }
    if (region_group[r] < 0) region_group[r] = next++;
  }
  // Non-rigid triangles: one container per region (or per triangle without one), tested inside.
  Containers out;
  out.of_triangle.assign(nt, -1);
  out.rigid.assign(next, 1);
  std::vector<int> region_container(tree->regions.size(), -1);
  for (int t = 0; t < nt; ++t) {
    const int r = M.triangle_region[t];
    const bool known = r >= 0 && r < int(region_group.size());
    if (known && region_group[r] >= 0) {
      out.of_triangle[t] = region_group[r];
      continue;
    }
    if (known && region_container[r] >= 0) {
      out.of_triangle[t] = region_container[r];
      continue;
    }
    out.of_triangle[t] = int(out.rigid.size());
    out.rigid.push_back(0);
    if (known) region_container[r] = out.of_triangle[t];
  }
  return out;
}
}  // namespace

SelfIntersections find_self_intersections(const FoldMesh& M, const SubdivisionTree* tree) {
  SelfIntersections out;
  const int nt = int(M.triangles.size());
  if (nt < 2) return out;
  const Containers C = containers(M, tree);
  const int nc = int(C.rigid.size());
  Eigen::AlignedBox3d extent;
  for (const Vec3& x : M.position) extent.extend(x);
  const double size = extent.diagonal().norm();
  std::vector<std::vector<Box>> boxes(nc);
  std::vector<Box> container_boxes;
  std::vector<CGAL::Bbox_3> container_bbox(nc);
  for (int t = 0; t < nt; ++t) {
    CGAL::Bbox_3 bb;
    for (int v : M.triangles[t]) bb += CGAL::Bbox_3(M.position[v].x(), M.position[v].y(), M.position[v].z(),
                                                   M.position[v].x(), M.position[v].y(), M.position[v].z());
    boxes[C.of_triangle[t]].emplace_back(bb, t);
    container_bbox[C.of_triangle[t]] += bb;
  }
  for (int c = 0; c < nc; ++c)
    if (!boxes[c].empty()) container_boxes.emplace_back(container_bbox[c], c);

  auto point = [&](int v) { return K::Point_3(M.position[v].x(), M.position[v].y(), M.position[v].z()); };
  // The separating-axis test in doubles, with a margin beyond rounding: the two normals, the nine
  // edge-pair directions and each triangle's in-plane edge normals. A pair that one of them clearly
  // separates cannot intersect; the rest go to CGAL's exact predicate.
  auto separated = [&](const Tri& A, const Tri& B) {
    const Vec3 a[3] = {M.position[A[0]], M.position[A[1]], M.position[A[2]]};
    const Vec3 b[3] = {M.position[B[0]], M.position[B[1]], M.position[B[2]]};
    auto apart = [&](const Vec3& axis) {
      const double len = axis.norm();
      if (!(len > 1e-300)) return false;
      const double margin = 1e-9 * size * len;
      double amin = axis.dot(a[0]), amax = amin, bmin = axis.dot(b[0]), bmax = bmin;
      for (int k = 1; k < 3; ++k) {
        const double p = axis.dot(a[k]), q = axis.dot(b[k]);
        amin = std::min(amin, p), amax = std::max(amax, p), bmin = std::min(bmin, q), bmax = std::max(bmax, q);
      }
      return amax < bmin - margin || bmax < amin - margin;
    };
    const Vec3 ea[3] = {a[1] - a[0], a[2] - a[1], a[0] - a[2]}, eb[3] = {b[1] - b[0], b[2] - b[1], b[0] - b[2]};
    const Vec3 na = ea[0].cross(ea[1]), nb = eb[0].cross(eb[1]);
    if (apart(na) || apart(nb)) return true;
    for (const Vec3& u : ea)
      for (const Vec3& v : eb)
        if (apart(u.cross(v))) return true;
    for (int k = 0; k < 3; ++k)  // in-plane directions, for (nearly) coplanar pairs
      if (apart(na.cross(ea[k])) || apart(nb.cross(eb[k]))) return true;
    return false;
  };
  // Layers: two triangles in one plane (parallel within 1e-7 rad, every vertex within 1e-7 of the
  // sheet's size of the other's plane) overlap without crossing: a flat fold's stacked layers.
  auto stacked = [&](const Tri& A, const Tri& B) {
    const Vec3 a0 = M.position[A[0]], b0 = M.position[B[0]];
    const Vec3 na = (M.position[A[1]] - a0).cross(M.position[A[2]] - a0), nb = (M.position[B[1]] - b0).cross(M.position[B[2]] - b0);
    const double la = na.norm(), lb = nb.norm();
    if (!(la > 0 && lb > 0) || na.cross(nb).norm() > 1e-7 * la * lb) return false;
    const double tol = 1e-7 * size;
    for (int v : B)
      if (std::abs(na.dot(M.position[v] - a0)) > tol * la) return false;
    for (int v : A)
      if (std::abs(nb.dot(M.position[v] - b0)) > tol * lb) return false;
    return true;
  };
  // True when `A` has vertices clearly on both sides of `B`'s plane. Two triangles cross (the sheet
  // passes through itself) only when each straddles the other's plane; otherwise they touch, along
  // a fold line or at a point, from one side.
  auto straddles = [&](const Tri& A, const Tri& B) {
    const Vec3 b0 = M.position[B[0]];
    const Vec3 nb = (M.position[B[1]] - b0).cross(M.position[B[2]] - b0);
    const double tol = 1e-9 * size * nb.norm();
    bool above = false, below = false;
    for (int v : A) {
      const double h = nb.dot(M.position[v] - b0);
      above |= h > tol, below |= h < -tol;
    }
    return above && below;
  };
  std::vector<char> hit(nt, 0);
  std::vector<std::pair<int, int>> stacked_pairs;
  auto report = [&](const Box& x, const Box& y) {
    const int ia = x.info(), ib = y.info();
    const Tri& A = M.triangles[ia];
    const Tri& B = M.triangles[ib];
    for (int v : A)
      if (std::count(B.begin(), B.end(), v)) {
        ++out.neighbour_pairs;  // counted, not tested: neighbours around a shared vertex
        return;
      }
    if (separated(A, B)) return;
    const K::Triangle_3 ta(point(A[0]), point(A[1]), point(A[2])), tb(point(B[0]), point(B[1]), point(B[2]));
    if (ta.is_degenerate() || tb.is_degenerate() || !CGAL::do_intersect(ta, tb)) return;
    if (stacked(A, B)) {
      ++out.stacked_layer_pairs;
      stacked_pairs.emplace_back(ia, ib);
      return;
    }
    if (!straddles(A, B) || !straddles(B, A)) {
      ++out.touching_pairs;
      return;
    }
    ++out.pairs;
    hit[ia] = hit[ib] = 1;
  };
  // Inside each container that is not rigid, then across every pair of containers whose boxes meet.
  for (int c = 0; c < nc; ++c)
    if (!C.rigid[c] && boxes[c].size() > 1) CGAL::box_self_intersection_d(boxes[c].begin(), boxes[c].end(), report);
  // Vertices of each container; a rigid container's plane.
  std::vector<std::vector<int>> verts(nc);
  std::vector<Vec3> normal(nc, Vec3::Zero()), origin(nc, Vec3::Zero());
  {
    std::vector<int> stamp(M.position.size(), -1);
    for (int c = 0; c < nc; ++c)
      for (const Box& b : boxes[c])
        for (int v : M.triangles[b.info()])
          if (stamp[v] != c) stamp[v] = c, verts[c].push_back(v);
    for (int c = 0; c < nc; ++c) {
      if (!C.rigid[c] || boxes[c].empty()) continue;
      double best = 0;  // the plane of the container's largest triangle
      for (const Box& b : boxes[c]) {
        const Tri& T = M.triangles[b.info()];
        const Vec3 n = (M.position[T[1]] - M.position[T[0]]).cross(M.position[T[2]] - M.position[T[0]]);
        if (n.norm() > best) best = n.norm(), normal[c] = n.normalized(), origin[c] = M.position[T[0]];
      }
    }
  }
  // A rigid container's other side: every vertex of container d not shared with c lies clearly on
  // one side of c's plane, so d meets that plane only at their shared vertices (along a shared fold).
  std::vector<int> mark(M.position.size(), -1);
  auto one_side = [&](int c, int d) {
    if (!C.rigid[c] || normal[c].isZero()) return false;
    for (int v : verts[c]) mark[v] = c;
    const double margin = 1e-9 * size;
    int side = 0;
    for (int v : verts[d]) {
      if (mark[v] == c) continue;
      const double h = normal[c].dot(M.position[v] - origin[c]);
      const int s = h > margin ? 1 : h < -margin ? -1 : 0;
      if (s == 0 || (side != 0 && s != side)) return false;
      side = s;
    }
    return true;
  };
  auto across = [&](const Box& x, const Box& y) {
    if (one_side(x.info(), y.info()) || one_side(y.info(), x.info())) return;
    std::vector<Box>& a = boxes[x.info()];
    std::vector<Box>& b = boxes[y.info()];
    CGAL::box_intersection_d(a.begin(), a.end(), b.begin(), b.end(), report, std::ptrdiff_t(10),
                             CGAL::Box_intersection_d::CLOSED, CGAL::Box_intersection_d::BIPARTITE);
  };
  CGAL::box_self_intersection_d(container_boxes.begin(), container_boxes.end(), across);
  for (int t = 0; t < nt; ++t)
    if (hit[t]) out.triangles.push_back(t);
  if (!stacked_pairs.empty()) {
    // Greedy colouring in triangle order: each stacked triangle takes the least layer none of the
    // earlier triangles it overlaps has.
    std::vector<std::vector<int>> over(nt);
    for (const auto& [i, j] : stacked_pairs) over[i].push_back(j), over[j].push_back(i);
    out.layer.assign(nt, -1);
    for (int t = 0; t < nt; ++t) {
      std::vector<char> used(over[t].size() + 1, 0);
      for (int o : over[t])
        if (out.layer[o] >= 0 && out.layer[o] < int(used.size())) used[out.layer[o]] = 1;
      int k = 0;
      while (used[k]) ++k;
      out.layer[t] = k;
    }
  }
  return out;
}

}  // namespace paperfold
