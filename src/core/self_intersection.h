// Where a folded sheet passes through itself (paper §5: nothing detected it): pairs of mesh triangles
// that intersect other than in a shared edge or vertex, found by CGAL's Polygon Mesh Processing.
#pragma once
#include <vector>

#include "core/fold.h"

namespace paperfold {

struct SelfIntersections {
  int pairs = 0;              // intersecting pairs of triangles with no vertex in common: the sheet
                              // passes through (or lies on) itself
  int neighbour_pairs = 0;    // pairs around a shared vertex whose boxes overlap (not tested)
  std::vector<int> triangles; // every triangle of `pairs`, ascending
};

SelfIntersections find_self_intersections(const FoldMesh& mesh);

}  // namespace paperfold
