// Holes in the sheet: their validation against the outline and each other, and the bridges that
// join them to the outer border, so that the recursion folds one loop. Pure geometry, no CGAL.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/sheet/scene.h"
#include "core/sheet/types.h"

namespace paperfold {

// Appends to v the errors of the scene's holes (the first one found, the hole and point or edge
// named) and the stretched hole edges (to `stretched`, as (ratio, text) for validate_scene's one
// warning). `diag` is the outline's diagonal.
void validate_holes(const Scene& scene, double diag, double stretch_tolerance, Validation& v,
                    std::vector<std::pair<double, std::string>>& stretched);

// The sheet's border as one loop of point ids: the outer border counter-clockwise with each hole
// spliced in clockwise by a bridge, a segment inside the sheet from a point of the loop so far to a
// point of the hole, walked there and back. Points are numbered as the tree numbers them: the
// outline's first, then each hole's in order. A bridge is the shortest segment that keeps its
// length in 3D within length_tolerance (a straight fold of the sheet, as a ruling through the hole
// is), else the shortest of all. `on_contour[i]` tells whether edge i of the loop is border (0 on
// the bridges' two walks).
struct JoinedBorder {
  std::vector<int> loop;
  std::vector<char> on_contour;
  std::vector<std::array<int, 2>> bridges;  // per hole: (point on the loop so far, point of the hole); -1s if none
  std::vector<double> bridge_error;         // per hole: the bridge's (|3D| - |2D|) / |2D|
};
JoinedBorder join_holes(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position, int outline_points,
                        const std::vector<int>& hole_points, double length_tolerance);
// The same from loops of point ids: the outer one counter-clockwise, the holes with the sheet on
// their left; a hole with `first_only` set is bridged at its first point (a cut's tip).
JoinedBorder join_loops(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position, const std::vector<int>& outer,
                        const std::vector<std::vector<int>>& holes, const std::vector<char>& first_only,
                        double length_tolerance);

// The scene's points as the tree numbers them: the outline's, then each hole's, then each cut's
// (core/sheet/cuts.h).
std::vector<Vec2> all_pattern_points(const Scene& scene);
std::vector<Vec3> all_contour_points(const Scene& scene);

}  // namespace paperfold
