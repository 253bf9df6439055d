// The root loop of a creased sheet with holes. A hole is joined to the border along a path of the
// crease graph where one reaches it (the sheet folds there anyway, so the bridge is a fold the
// prescribed splits keep), and otherwise by the shortest bridge inside the sheet (core/sheet/holes.h).
// Crossing a crease with a bridge would leave the crease's paths no way from border to border.
#pragma once
#include <array>
#include <utility>
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

struct CreaseBridges {
  std::vector<int> loop;          // the outer loop with every hole spliced in, each bridge walked there and back
  std::vector<char> on_contour;   // per loop edge: on the sheet's border (0 on the bridges)
  std::vector<std::vector<int>> paths;        // the crease bridges: tree points from the loop so far to the hole
  std::vector<std::array<int, 2>> hole_bridges;  // per hole: the bridge's first point and the next one (-1s if none)
};

// `outer` counter-clockwise and `holes` with the sheet on their left, as tree point ids; `creases`
// the crease graph's edges between tree points (points on no loop are inside the sheet). A crease
// path may only run through inside points.
CreaseBridges join_along_creases(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position,
                                 const std::vector<int>& outer, const std::vector<std::vector<int>>& holes,
                                 const std::vector<std::pair<int, int>>& creases, double length_tolerance);

// The index among `loop`'s occurrences of point `id` whose corner holds the direction from it to
// `toward` (the sheet on the loop's left); the first occurrence when none does. -1 when absent.
int corner_toward(const std::vector<Vec2>& pattern, const std::vector<int>& loop, int id, const Vec2& toward);

}  // namespace paperfold
