// CGAL's hole filling of a contour (see baselines.h).
#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/Polygon_mesh_processing/refine.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <map>
#include <tuple>

#include "baselines/baselines.h"

namespace paperfold::baselines {
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;  // exact predicates: the Delaunay search meets coplanar contours
using Mesh = CGAL::Surface_mesh<K::Point_3>;

SheetMesh fill_hole(const Scene& scene) {
  std::vector<K::Point_3> polyline;
  for (const Vec3& p : scene.contour) polyline.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::tuple<int, int, int>> patch;
  PMP::triangulate_hole_polyline(polyline, std::back_inserter(patch));
  SheetMesh out;
  if (patch.empty()) return out;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (const auto& p : polyline) v.push_back(mesh.add_vertex(p));
  std::vector<Mesh::Face_index> faces;
  for (const auto& [a, b, c] : patch) {
    Mesh::Face_index f = mesh.add_face(v[a], v[b], v[c]);
    if (f == Mesh::null_face()) f = mesh.add_face(v[a], v[c], v[b]);  // CGAL's patch orientation varies
    if (f != Mesh::null_face()) faces.push_back(f);
  }
  std::vector<Mesh::Face_index> new_faces;
  std::vector<Mesh::Vertex_index> new_vertices;
  PMP::refine(mesh, faces, std::back_inserter(new_faces), std::back_inserter(new_vertices),
              CGAL::parameters::density_control_factor(std::sqrt(2.0)));
  PMP::fair(mesh, new_vertices);
  std::map<Mesh::Vertex_index, int> id;
  for (auto vi : mesh.vertices()) {
    id[vi] = int(out.position.size());
    const auto& p = mesh.point(vi);
    out.position.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : mesh.faces()) {
    Tri t;
    int k = 0;
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) t[std::min(k++, 2)] = id[mesh.target(h)];
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace paperfold::baselines
