// The first splits of a sheet with cuts (core/sheet/cuts.h): each cut's tip split to another point
// of the region that holds it, before the recursion, so that no region holds both lips of a cut
// (they lie at the same pattern places, which one triangulation cannot tell apart).
#pragma once
#include <vector>

#include "core/tree/tree.h"

namespace paperfold {

// Splits, tip by tip, the leaf region holding the tip along a straight fold from it to a point of
// that region's boundary: the shortest that runs inside the region and keeps its 3D length within
// length_tolerance (a ruling through the tip), else the shortest that runs inside. These splits are
// of level 0 (their sides keep the level of the region they divide), so that every level's mesh has
// the cuts open. Returns the leaves the recursion starts from.
std::vector<int> split_cut_tips(SubdivisionTree& T, const std::vector<int>& tips, double length_tolerance);

}  // namespace paperfold
