// Test support: compare a fold mesh with the exact isometry that generated its scene.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/fold.h"

namespace paperfold::test_support {

struct TruthDistance {
  double max = 0;   // largest |mesh(u) - g(u)| over samples on every triangle, / bounding-box diagonal
  double mean = 0;  // mean of the same
  double vertex_max = 0;  // at vertices only
};

// Samples each triangle (vertices, edge midpoints, interior points) and compares the mesh's 3D point
// with g at the same pattern coordinate. This covers both surfaces: every point of the true sheet is
// g(u) for some u inside a triangle.
TruthDistance truth_distance(const FoldMesh& mesh, const std::function<Vec3(const Vec2&)>& g);

// The largest distance between the mesh and a piecewise-linear sheet (its faces over `flat` pattern
// points, fanned into triangles, at `folded` 3D points) at the same pattern point, sampled over the
// triangles of both, / the folded sheet's bounding-box diagonal. Compares a fold with a FOLD file's
// own folded form.
double form_distance(const FoldMesh& mesh, const std::vector<Vec2>& flat, const std::vector<Vec3>& folded,
                     const std::vector<std::vector<int>>& faces);

// Empty when the mesh is a consistently oriented manifold disk with `holes` holes (a boundary of
// 1 + holes loops, Euler characteristic 1 - holes) and no degenerate triangles; otherwise the first
// problem found.
std::string mesh_invariant_problem(const FoldMesh& mesh, int holes = 0, int pieces = 1);

// Empty when every fold polyline of splits with level <= `level` (all if < 0) is made of mesh edges.
std::string fold_edges_problem(const SubdivisionTree& tree, const FoldMesh& mesh, int level);

}  // namespace paperfold::test_support
