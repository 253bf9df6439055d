// The pattern meshed for the baselines and the true sheet: CGAL's constrained Delaunay triangulation
// of the outline refined by its Delaunay mesher to a longest edge, with no cap on the points (the
// engine's own mesher caps them; a reference mesh must not be capped).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <map>
#include <unordered_map>

#include "baselines/baselines.h"

namespace paperfold::baselines {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
}  // namespace

PatternMesh mesh_pattern(const std::vector<Vec2>& pattern, double max_edge) {
  CDT cdt;
  const int n = int(pattern.size());
  std::vector<CDT::Vertex_handle> vh;
  for (const Vec2& p : pattern) vh.push_back(cdt.insert(K::Point_2(p.x(), p.y())));
  for (int i = 0; i < n; ++i) cdt.insert_constraint(vh[i], vh[(i + 1) % n]);
  CGAL::refine_Delaunay_mesh_2(cdt, Criteria(0.125, max_edge));
  PatternMesh M;
  std::unordered_map<CDT::Vertex_handle, int> id;
  std::map<CDT::Vertex_handle, int> contour;
  for (int i = 0; i < n; ++i) contour[vh[i]] = i;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    id[v] = int(M.points.size());
    M.points.emplace_back(v->point().x(), v->point().y());
    auto c = contour.find(v);
    M.contour_point.push_back(c == contour.end() ? -1 : c->second);
    M.border_edge.push_back(-1);
    M.border_t.push_back(0);
  }
  // Steiner points on the outline: the contour edge they split, and where along it.
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    if (!cdt.is_constrained(*e)) continue;
    for (int k : {1, 2}) {
      const int v = id[e->first->vertex((e->second + k) % 3)];
      if (M.contour_point[v] >= 0 || M.border_edge[v] >= 0) continue;
      double best = 1e300;
      for (int i = 0; i < n; ++i) {
        const Vec2 a = pattern[i], d = pattern[(i + 1) % n] - a;
        const double t = std::clamp((M.points[v] - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        const double dist = (a + t * d - M.points[v]).norm();
        if (dist < best) best = dist, M.border_edge[v] = i, M.border_t[v] = t;
      }
    }
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain()) M.triangles.push_back({id[f->vertex(0)], id[f->vertex(1)], id[f->vertex(2)]});
  return M;
}

}  // namespace paperfold::baselines
