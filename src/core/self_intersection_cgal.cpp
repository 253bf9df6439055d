// find_self_intersections: CGAL's box intersection finds the triangle pairs whose bounding boxes
// overlap; pairs with no vertex in common are then tested with CGAL's exact triangle-triangle
// predicate. Pairs around a shared vertex are left out (they are the mesh's own neighbours; the
// full Polygon Mesh Processing test of them cost five fold times on a 1,024-point cylinder).
#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <set>

#include "core/self_intersection.h"

namespace paperfold {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, const Tri*, CGAL::Box_intersection_d::ID_FROM_HANDLE>;
}  // namespace

SelfIntersections find_self_intersections(const FoldMesh& M, const SubdivisionTree* tree) {
  SelfIntersections out;
  auto rigid = [&](int t) {
    if (!tree || t >= int(M.triangle_region.size())) return false;
    const int r = M.triangle_region[t];
    if (r < 0 || r >= int(tree->regions.size())) return false;
    return tree->regions[r].stop == StopReason::Planar || tree->regions[r].stop == StopReason::Triangle;
  };
  std::vector<Box> boxes;
  boxes.reserve(M.triangles.size());
  auto point = [&](int v) { return K::Point_3(M.position[v].x(), M.position[v].y(), M.position[v].z()); };
  for (const Tri& t : M.triangles) {
    const CGAL::Bbox_3 b = point(t[0]).bbox() + point(t[1]).bbox() + point(t[2]).bbox();
    boxes.emplace_back(b, &t);
  }
  std::set<int> faces;
  auto report = [&](const Box& a, const Box& b) {
    const Tri& A = *a.handle();
    const Tri& B = *b.handle();
    for (int x : A)
      if (std::count(B.begin(), B.end(), x)) {
        ++out.neighbour_pairs;  // counted, not tested: neighbours around a shared vertex
        return;
      }
    const int ia = int(&A - M.triangles.data()), ib = int(&B - M.triangles.data());
    if (M.triangle_region.size() == M.triangles.size() && M.triangle_region[ia] == M.triangle_region[ib] && rigid(ia))
      return;  // one rigid piece: its triangles tile it
    const K::Triangle_3 ta(point(A[0]), point(A[1]), point(A[2])), tb(point(B[0]), point(B[1]), point(B[2]));
    if (ta.is_degenerate() || tb.is_degenerate() || !CGAL::do_intersect(ta, tb)) return;
    ++out.pairs;
    faces.insert(ia);
    faces.insert(ib);
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report);
  out.triangles.assign(faces.begin(), faces.end());
  return out;
}

}  // namespace paperfold
