// Where a folded sheet passes through itself (paper §5: nothing detected it): pairs of mesh triangles
// that intersect other than in a shared edge or vertex, found by CGAL's Polygon Mesh Processing.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "core/tree/tree.h"

namespace paperfold {

struct SelfIntersections {
  int pairs = 0;              // intersecting pairs of triangles with no vertex in common that are not
                              // stacked layers: the sheet passes through itself
  int stacked_layer_pairs = 0;  // overlapping pairs in one plane (a flat fold's layers): touching,
                                // not crossing
  int touching_pairs = 0;     // pairs that meet from one side (an edge or a corner on the other's
                              // face, as where folded layers rest on each other): not crossing
  int neighbour_pairs = 0;    // pairs around a shared vertex whose boxes overlap (not tested)
  std::vector<int> triangles; // every triangle of `pairs`, ascending
  // Per triangle: its layer among the stacked triangles it overlaps (0 for most; a stable order, by
  // a greedy colouring of the stacked pairs, so a renderer can lift each layer a little off the
  // others instead of letting them fight over depth). Empty when there are no stacked pairs.
  std::vector<int> layer;
};

// With `tree` (the mesh's subdivision), pairs inside one rigid region (stopped as planar or a
// triangle: its triangulation mapped by a rigid motion cannot overlap itself) are not tested, which
// keeps the check cheap on sheets of long, coplanar triangles.
SelfIntersections find_self_intersections(const FoldMesh& mesh, const SubdivisionTree* tree = nullptr);

}  // namespace paperfold
