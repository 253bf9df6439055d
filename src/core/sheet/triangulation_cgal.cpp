// The one CGAL translation unit of the core: Delaunay triangulations in pattern space (paper §3.3).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"
#include "core/sheet/triangulation.h"

namespace paperfold {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VInfo {
  int id = -1;
};
struct FInfo {
  int region = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VInfo, K, CGAL::Delaunay_mesh_vertex_base_2<K>>;
using Fb = CGAL::Delaunay_mesh_face_base_2<
    K, CGAL::Triangulation_face_base_with_info_2<FInfo, K, CGAL::Constrained_triangulation_face_base_2<K>>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Mesher = CGAL::Delaunay_mesher_2<CDT, Criteria>;

using DVb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using DTds = CGAL::Triangulation_data_structure_2<DVb>;
using DT = CGAL::Delaunay_triangulation_2<K, DTds>;

// How far p is outside a simple polygon (< 0 inside): the distance to its border, signed.
double outside_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) d = std::min(d, segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  return point_in_polygon(poly, p, 0.0) > 0 ? -d : d;
}

// Labels each face of a triangulation constrained along the polygon `poly`: `inside` on the faces
// inside it, -3 elsewhere. Outside are the faces reachable from the infinite ones without crossing
// a constraint, and each piece the constraints close off takes the side of its first face's
// centroid (a hole joined to the loop by a bridge is closed off, and outside by the loop's parity).
// One centroid test per piece, not per face: every face of a piece lies on one side.
void label_faces(CDT& cdt, const std::vector<Vec2>& poly, int inside) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().region = -1;
  std::vector<CDT::Face_handle> stack;
  const auto spread = [&](int value) {
    while (!stack.empty()) {
      auto g = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        auto h = g->neighbor(k);
        if (g->is_constrained(k) || h->info().region != -1) continue;
        h->info().region = value;
        stack.push_back(h);
      }
    }
  };
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    if (cdt.is_infinite(f)) f->info().region = -3, stack.push_back(f);
  spread(-3);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().region != -1) continue;
    Vec2 c = Vec2::Zero();
    for (int k = 0; k < 3; ++k) c += Vec2(f->vertex(k)->point().x(), f->vertex(k)->point().y());
    f->info().region = point_in_polygon(poly, c / 3.0, 0.0) > 0 ? inside : -3;
    stack.push_back(f);
    spread(f->info().region);
  }
}

}  // namespace

std::vector<EdgeIds> delaunay_edges(const std::vector<Vec2>& points) {
  std::vector<std::pair<K::Point_2, int>> pts;
  pts.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) pts.emplace_back(K::Point_2(points[i].x(), points[i].y()), int(i));
  DT dt;
  dt.insert(pts.begin(), pts.end());
  std::vector<EdgeIds> out;
  out.reserve(3 * points.size());
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    auto f = e->first;
    int i = e->second;
    const int u = f->vertex(f->cw(i))->info(), v = f->vertex(f->ccw(i))->info();
    out.push_back({std::min(u, v), std::max(u, v)});
  }
  std::sort(out.begin(), out.end());  // canonical: CGAL's own order differs between calls
  return out;
}

std::vector<EdgeIds> polygon_edges(const std::vector<Vec2>& polygon) {
  const size_t n = polygon.size();
  Eigen::AlignedBox2d box;
  for (const Vec2& p : polygon) box.extend(p);
  if (n <= 3 || is_convex_polygon(polygon, 1e-9 * box.diagonal().norm())) return delaunay_edges(polygon);
  CDT cdt;
  std::vector<CDT::Vertex_handle> h(n);
  for (size_t i = 0; i < n; ++i) {
    h[i] = cdt.insert(K::Point_2(polygon[i].x(), polygon[i].y()), i > 0 ? h[i - 1]->face() : CDT::Face_handle());
    h[i]->info().id = int(i);
  }
  for (size_t i = 0; i < n; ++i)
    if (h[i] != h[(i + 1) % n]) cdt.insert_constraint(h[i], h[(i + 1) % n]);
  label_faces(cdt, polygon, 0);
  std::vector<EdgeIds> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().region < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = f->vertex(f->cw(k))->info().id, v = f->vertex(f->ccw(k))->info().id;
      if (u >= 0 && v >= 0) out.push_back({std::min(u, v), std::max(u, v)});
    }
  }
  std::sort(out.begin(), out.end());  // canonical, as above
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Tri> constrained_triangulation(const std::vector<Vec2>& points, const std::vector<EdgeIds>& segments) {
  CDT cdt;
  std::vector<std::pair<K::Point_2, VInfo>> pts;
  pts.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) pts.push_back({K::Point_2(points[i].x(), points[i].y()), VInfo{int(i)}});
  std::vector<CDT::Vertex_handle> h(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    h[i] = cdt.insert(pts[i].first, i > 0 ? h[i - 1]->face() : CDT::Face_handle());
    if (h[i]->info().id >= 0 && h[i]->info().id != int(i)) return {};  // two points at one place
    h[i]->info().id = int(i);
  }
  try {
    for (const EdgeIds& s : segments) cdt.insert_constraint(h[s[0]], h[s[1]]);
  } catch (const std::exception&) {  // CGAL refuses crossing constraints under Exact_predicates_tag
    return {};
  }
  if (int(cdt.number_of_vertices()) != int(points.size())) return {};
  std::vector<Tri> out;
  out.reserve(2 * points.size());
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const Tri t{f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id};
    out.push_back(t);  // CGAL's faces are counter-clockwise
  }
  std::sort(out.begin(), out.end());  // canonical: CGAL's own order depends on addresses
  return out;
}

namespace {

// Each polygon in a triangulation of its own: its faces are those of the joint one (a constrained
// Delaunay triangulation does not see past its constraints), but no constraint crosses the edges
// that points beyond it would make, so the cost grows with the points, not with the sheet's
// extent. Empty when the polygons are not a clean subdivision (two points at one place, or
// borders that cross, where CGAL would add a point): the joint triangulation handles those.
std::optional<PlanarMesh> triangulate_each(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& polygons) {
  PlanarMesh M;
  std::vector<int> vertex_of(points.size(), -1);
  for (size_t r = 0; r < polygons.size(); ++r) {
    const auto& poly = polygons[r];
    CDT cdt;
    std::unordered_map<int, CDT::Vertex_handle> handle;
    CDT::Face_handle hint;
    for (int id : poly) {
      if (handle.count(id)) continue;
      auto v = cdt.insert(K::Point_2(points[id].x(), points[id].y()), hint);
      if (v->info().id >= 0) return std::nullopt;  // two points at one place
      v->info().id = id;
      handle[id] = v;
      hint = v->face();
    }
    try {
      for (size_t i = 0; i < poly.size(); ++i)
        if (poly[i] != poly[(i + 1) % poly.size()]) cdt.insert_constraint(handle[poly[i]], handle[poly[(i + 1) % poly.size()]]);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (cdt.number_of_vertices() != handle.size()) return std::nullopt;  // a point added where borders cross
    std::vector<Vec2> poly2;
    for (int id : poly) poly2.push_back(points[id]);
    label_faces(cdt, poly2, int(r));
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info().region == -3) continue;
      Tri t;
      for (int k = 0; k < 3; ++k) {
        const int id = f->vertex(k)->info().id;
        if (vertex_of[id] < 0) {
          vertex_of[id] = int(M.pattern.size());
          M.pattern.push_back(points[id]);
          M.source_point.push_back(id);
          M.on_segment.push_back({-1, -1});
          M.segment_t.push_back(0);
          M.region_of_vertex.push_back(int(r));
        }
        t[k] = vertex_of[id];
      }
      M.triangles.push_back(t);
      M.triangle_region.push_back(int(r));
    }
  }
  return M;
}

}  // namespace

PlanarMesh triangulate_regions(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& polygons,
                               const std::vector<char>& refine, double shape_bound, double max_edge) {
  bool refining = false;
  for (char f : refine) refining |= f != 0;
  if (shape_bound <= 0 || !refining)
    if (std::optional<PlanarMesh> each = triangulate_each(points, polygons)) return *std::move(each);
  PlanarMesh M;

  CDT cdt;
  std::unordered_map<int, CDT::Vertex_handle> handle;
  // Each point's search starts at the one inserted before (its neighbour along a border), so
  // locating it is a short walk rather than one across the whole sheet.
  CDT::Face_handle hint;  // each point's search starts at the one before it (its neighbour on a border)
  for (const auto& poly : polygons) {
    for (int id : poly) {
      if (handle.count(id)) continue;
      auto v = cdt.insert(K::Point_2(points[id].x(), points[id].y()), hint);
      v->info().id = id;
      handle[id] = v;
      hint = v->face();
    }
  }
  std::map<std::pair<int, int>, bool> inserted;
  for (const auto& poly : polygons) {
    for (size_t i = 0; i < poly.size(); ++i) {
      int u = poly[i], v = poly[(i + 1) % poly.size()];
      auto key = std::minmax(u, v);
      if (inserted.emplace(key, true).second) cdt.insert_constraint(handle[u], handle[v]);
    }
  }
  // Label faces by region: flood fill across unconstrained edges, then name each component.
  std::vector<std::vector<Vec2>> poly2(polygons.size());
  std::vector<Eigen::AlignedBox2d> boxes(polygons.size());
  for (size_t r = 0; r < polygons.size(); ++r) {
    for (int id : polygons[r]) {
      poly2[r].push_back(points[id]);
      boxes[r].extend(points[id]);
    }
  }
  Eigen::AlignedBox2d all;
  for (const auto& b : boxes) all.extend(b);
  const double extent = all.isEmpty() ? 0.0 : all.diagonal().norm();
  // Spreads `value` from the faces on `stack` to unlabelled finite faces not across a constraint.
  auto flood = [&](std::vector<CDT::Face_handle>& stack, int value) {
    while (!stack.empty()) {
      auto g = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        auto h = g->neighbor(k);
        if (cdt.is_infinite(h) || g->is_constrained(k) || h->info().region != -1) continue;
        h->info().region = value;
        stack.push_back(h);
      }
    }
  };
  auto label = [&] {
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) f->info().region = -1;
    std::vector<CDT::Face_handle> stack;
    // Faces reachable from outside without crossing a constraint are outside the pattern (the hull
    // pockets that rounding leaves along straight pattern edges).
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
      if (cdt.is_infinite(f)) stack.push_back(f);
    flood(stack, -3);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info().region != -1) continue;
      Vec2 c = Vec2::Zero();
      for (int k = 0; k < 3; ++k) c += Vec2(f->vertex(k)->point().x(), f->vertex(k)->point().y());
      c /= 3.0;
      // The region containing the centroid; if rounding puts it outside all, the nearest one.
      int region = -1;
      for (size_t r = 0; r < polygons.size() && region < 0; ++r)
        if (boxes[r].contains(c) && point_in_polygon(poly2[r], c, 0.0) > 0) region = int(r);
      // A pocket that rounding leaves is within a hair of its region; a hole is farther from all.
      double best = std::numeric_limits<double>::infinity();
      int nearest = -1;
      for (size_t r = 0; r < polygons.size() && region < 0; ++r) {
        double d = outside_polygon(poly2[r], c);
        if (d < best) { best = d; nearest = int(r); }
      }
      if (region < 0) region = best <= 1e-6 * extent ? nearest : -2;
      f->info().region = region;
      stack.push_back(f);
      flood(stack, region);
    }
  };
  label();
  if (shape_bound > 0) {
    // Refine only the regions flagged (planar ones: their Steiner points are exact); the others keep
    // the triangulation of their own points. Then label again.
    bool any = false;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      bool in = f->info().region >= 0 && refine[f->info().region];
      f->set_in_domain(in);
      any |= in;
    }
    if (any) {
      Mesher mesher(cdt, Criteria(shape_bound, max_edge));
      mesher.init(true);
      // Bounded refinement: a cap keeps near-coincident input points from costing more than this.
      const size_t cap = 2 * cdt.number_of_vertices() + 200;
      size_t steps = 0;
      while (!mesher.is_refinement_done() && steps++ < cap) mesher.step_by_step_refine_mesh();
      label();
    }
  }
  // Vertices: tree points keep their id; Steiner points record the segment they lie on.
  std::unordered_map<CDT::Vertex_handle, int> index;
  for (auto vit = cdt.finite_vertices_begin(); vit != cdt.finite_vertices_end(); ++vit) {
    CDT::Vertex_handle v = vit;
    int i = int(M.pattern.size());
    index[v] = i;
    M.pattern.emplace_back(v->point().x(), v->point().y());
    M.source_point.push_back(v->info().id);
    M.on_segment.push_back({-1, -1});
    M.segment_t.push_back(0);
    M.region_of_vertex.push_back(-1);
  }
  for (auto vit = cdt.finite_vertices_begin(); vit != cdt.finite_vertices_end(); ++vit) {
    CDT::Vertex_handle v = vit;
    if (v->info().id >= 0) continue;
    // Constrained neighbours: a Steiner point on a constraint has exactly two, along one segment.
    std::vector<CDT::Vertex_handle> along;
    auto e = cdt.incident_edges(v), done = e;
    if (e != nullptr) {
      do {
        if (!cdt.is_infinite(e) && cdt.is_constrained(*e)) {
          auto f = e->first;
          int k = e->second;
          auto a = f->vertex(f->cw(k)), b = f->vertex(f->ccw(k));
          along.push_back(a == v ? b : a);
        }
      } while (++e != done);
    }
    if (along.size() == 2) {
      // Walk each way to a tree point.
      int ends[2];
      for (int s = 0; s < 2; ++s) {
        CDT::Vertex_handle prev = v, cur = along[s];
        while (cur->info().id < 0) {
          CDT::Vertex_handle next = prev;
          auto e2 = cdt.incident_edges(cur), done2 = e2;
          do {
            if (!cdt.is_infinite(e2) && cdt.is_constrained(*e2)) {
              auto f = e2->first;
              int k = e2->second;
              auto a = f->vertex(f->cw(k)), b = f->vertex(f->ccw(k));
              auto w = a == cur ? b : a;
              if (w != prev) next = w;
            }
          } while (++e2 != done2);
          if (next == prev) break;
          prev = cur;
          cur = next;
        }
        ends[s] = cur->info().id;
      }
      int i = index[v];
      M.on_segment[i] = {ends[0], ends[1]};
      const Vec2 &A = points[ends[0]], &B = points[ends[1]];
      double len2 = (B - A).squaredNorm();
      M.segment_t[i] = len2 > 0 ? std::clamp((M.pattern[i] - A).dot(B - A) / len2, 0.0, 1.0) : 0.0;
    }
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().region < 0) continue;
    Tri t{index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]};
    M.triangles.push_back(t);
    M.triangle_region.push_back(f->info().region);
    for (int k : t)
      if (M.region_of_vertex[k] < 0) M.region_of_vertex[k] = f->info().region;
  }
  return M;
}

}  // namespace paperfold
