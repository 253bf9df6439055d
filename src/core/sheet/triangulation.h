// CGAL-backed triangulations in pattern space (the only part of the core that sees CGAL).
#pragma once
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

// Edges of the Delaunay triangulation of points in convex position (a region, no interior points),
// each {low, high}, sorted: CGAL's own order differed between calls on the same points (its handles
// compare by address), and sums over the edges then differed in the last bit, enough to change a
// greedy choice downstream.
std::vector<EdgeIds> delaunay_edges(const std::vector<Vec2>& points);

// Edges of the constrained Delaunay triangulation of a simple polygon (its border and the diagonals
// inside it; no interior points), sorted the same way. The same as delaunay_edges for a convex polygon.
std::vector<EdgeIds> polygon_edges(const std::vector<Vec2>& polygon);

// The constrained Delaunay triangulation of a planar straight-line graph: `points` with `segments`
// between them that meet only at their ends (a crease arrangement with its border). Returns every
// finite triangle, counter-clockwise, in point ids (the caller tells inside from outside). Empty
// when a segment runs through a point or crosses another (CGAL would add a point there).
std::vector<Tri> constrained_triangulation(const std::vector<Vec2>& points, const std::vector<EdgeIds>& segments);

struct PlanarMesh {
  std::vector<Vec2> pattern;     // per vertex
  std::vector<int> source_point; // tree point id, or -1 for a Steiner point
  // For Steiner points on a region boundary: the two tree points of the segment it lies on, and the
  // share t along it; {-1,-1} for interior Steiner points.
  std::vector<EdgeIds> on_segment;
  std::vector<double> segment_t;
  std::vector<int> region_of_vertex;  // a region containing the vertex (for interior points)
  std::vector<Tri> triangles;         // counter-clockwise in pattern space
  std::vector<int> triangle_region;   // index into the `regions` list given
};

// Constrained Delaunay triangulation of the union of the given simple polygons (tree point ids,
// boundaries shared along folds), refined with CGAL's Delaunay mesher when shape_bound > 0 inside
// the polygons whose `refine` flag is set.
PlanarMesh triangulate_regions(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& polygons,
                               const std::vector<char>& refine, double shape_bound, double max_edge);

}  // namespace paperfold
