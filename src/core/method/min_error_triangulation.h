// The triangulation of a polygon (no interior points) that keeps its 3D edges closest to their
// pattern lengths: the least Σ (|x_i - x_j| - |p_i - p_j|)² over its diagonals, by dynamic programming
// (O(m³)). On a piece of a developable sheet the exact edges are its rulings, so this puts the mesh's
// edges along them, and along a crease the pattern's Delaunay diagonals would cut across.
#pragma once
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

// Triangles of local vertex ids, counter-clockwise in the pattern; empty when the polygon has fewer
// than 3 points, more than `max_points`, or no triangulation without a degenerate triangle.
// `pattern` is counter-clockwise and simple.
std::vector<Tri> min_error_triangulation(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position,
                                         int max_points = 160);

}  // namespace paperfold
