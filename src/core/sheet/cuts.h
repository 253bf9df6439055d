// Cuts in the sheet (slits along pattern polylines): their validation, their points as the tree
// numbers them, and the loops they add to the border. A cut that opens on the border is walked into
// the outline at its mouth (along its left lip to the tip and back along the right); a cut inside the
// sheet is a loop of its own, joined to the border as a hole is (core/sheet/holes.h), at its first
// tip. Either way the two lips lie on one loop at the same pattern places: the recursion splits each
// tip first (core/method/cut_tips.h), so that no region holds both lips. Pure geometry, no CGAL.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold {

// Appends to v the first error of the scene's cuts (the cut and point named): `bad_cut` (fewer than 2
// points), `count_mismatch` (lips of another count), `non_finite`, `repeated_point`, `cut_at_corner`
// (a mouth on an outline corner), `cut_outside` (a point off the sheet or in a hole, or a piece of it
// leaving the sheet), `cuts_cross` (two cuts that meet, or one that meets itself), and
// `cuts_unsupported` (keyframes, or anchors without creases). With creases the sheet is the crease
// solver's (core/creases/crease_sheet.h): its cuts need only lie on the paper, and may meet. Lip edges
// longer in 3D than in the pattern go to `stretched`. `diag` is the outline's diagonal.
void validate_cuts(const Scene& scene, double diag, double stretch_tolerance, Validation& v,
                   std::vector<std::pair<double, std::string>>& stretched);

// Per cut, the tree point of each lip point (a tip's right point is its left one), where its mouth
// opens (the outline edge, -1 for a cut inside the sheet, and the share along it), numbered after
// the outline's and the holes' points, cut by cut, its left lip then the rest of its right.
struct CutPoints {
  std::vector<int> left, right;
  int mouth_edge = -1;
  double mouth_t = 0;
};
std::vector<CutPoints> cut_points(const Scene& scene);

// The outline's loop, counter-clockwise, with each cut that opens on it walked in at its mouth; the
// cuts inside the sheet as loops with the sheet on their left, starting at their first tip (where a
// bridge must end); and every tip the recursion must split first.
struct CutLoops {
  std::vector<int> outline;
  std::vector<std::vector<int>> inner;
  std::vector<int> tips;
};
CutLoops cut_loops(const Scene& scene);

}  // namespace paperfold
