// What paperfold is compared with (tests/bench/compare_methods): two ways a user would otherwise
// get a sheet through a contour, and the measures all methods share.
#pragma once
#include <functional>
#include <vector>

#include "core/sheet/scene.h"
#include "core/sheet/types.h"

namespace paperfold::baselines {

// A triangle mesh; `pattern` is empty for a method without pattern coordinates (hole filling).
struct SheetMesh {
  std::vector<Vec3> position;
  std::vector<Vec2> pattern;
  std::vector<Tri> triangles;
};

// CGAL hole filling of the contour: triangulate_hole_polyline, then refine and fair, the steps
// triangulate_refine_and_fair_hole runs on a hole of a mesh (here the contour has no mesh around it).
// Empty when CGAL finds no triangulation.
SheetMesh fill_hole(const Scene& scene);

// A stiff mass-spring sheet: the pattern meshed with CGAL (about `spacing` times the mean contour
// spacing between vertices), stretch springs on the edges, bending springs across them (rest length
// flat), the border pinned to the contour, relaxed by Newton's method with Eigen's sparse LDLT from a
// harmonic start until the gradient vanishes.
struct SpringOptions {
  double spacing = 2.0;  // two contour spacings: about 600 vertices at 128 contour points
  double bending = 1e-3;  // bending stiffness / stretch stiffness (both per squared rest length)
  int max_iterations = 500;
};
struct SpringStats {
  int iterations = 0;
  bool converged = false;
};
SheetMesh spring_sheet(const Scene& scene, const SpringOptions& options = {}, SpringStats* stats = nullptr);

// The pattern's outline meshed by CGAL's Delaunay mesher to a longest edge `max_edge` (no cap on the
// points). Per point: the contour point it is (-1 for a Steiner point), and for Steiner points on the
// outline the contour edge (i, i+1) they split and where along it.
struct PatternMesh {
  std::vector<Vec2> points;
  std::vector<Tri> triangles;
  std::vector<int> contour_point, border_edge;
  std::vector<double> border_t;
};
PatternMesh mesh_pattern(const std::vector<Vec2>& pattern, double max_edge);

// The true sheet: the pattern meshed finely (longest edge `max_edge` of the diagonal) and mapped by g.
SheetMesh truth_mesh(const Scene& scene, const std::function<Vec3(const Vec2&)>& g, double max_edge = 0.0025);

struct Measures {
  double area_ratio = 0;                         // 3D area / pattern area
  double mean_edge_error = -1, max_edge_error = -1;  // relative, -1 without pattern coordinates
  double distance_max = -1, distance_mean = -1;  // two-sided, sampled, / the truth's bounding-box diagonal
};
// Measures `mesh` against `truth` (may be empty: no distances) for a pattern of area `pattern_area`.
// With the isometry `g`, the samples of the true sheet are exact (g at pattern points); the other
// way, from the mesh, they go to the truth's mesh, whose chords cut a crease's corner by about half
// its longest edge: that is the measure's resolution.
Measures measure(const SheetMesh& mesh, const SheetMesh& truth, double pattern_area,
                 const std::function<Vec3(const Vec2&)>& g = {});

}  // namespace paperfold::baselines
