// Ground truths of crumpled sheets: a sheet folded again and again by mirrors, each acting on the whole
// sheet as the folds before left it. Every crease is where a mirror's plane meets the sheet, so later
// creases bend where they cross earlier ones, as on a crumpled and reopened sheet. Each is an exact
// isometry of the pattern (a reflection keeps lengths and fixes its plane), made from a seed, and kept
// only when the sheet does not pass through itself.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "support/curved_truths.h"

namespace paperfold::testing {

// Tuning ones first, then the held-out ones (held_out = true): other seeds, outlines and base surfaces.
std::vector<CurvedTruth> crumpled_truths();

// The truth's sheet on a pattern grid of `cells` by `cells` rectangles, each split in two, kept where
// the triangle's centre lies inside the outline: fine enough to see the sheet pass through itself.
FoldMesh truth_grid_mesh(const CurvedTruth& t, int cells);

}  // namespace paperfold::testing
