// The bent candidates for a chord that no straight fold can keep (paper §3.2): where every chord of
// a region is compressed, the subdivision compares no split, the straight split along the least
// compressed chord, and the folds bent out of that chord made here: a kinked fold (two straight
// pieces meeting at a free point: the exact image of a straight pattern segment crossing one sharp
// crease), the paper's cubic and, with `curved_creases`, a crease curved in the pattern too.
// Pure geometry on one region's polygon; the subdivision applies the winner.
#pragma once
#include <vector>

#include "core/sheet/options.h"
#include "core/method/sharp_crease.h"  // CubicProblemOf
#include "core/method/subdivision.h"   // SplitKind
#include "core/sheet/types.h"

namespace paperfold {

struct BentFold {
  SplitKind kind = SplitKind::Straight;  // Straight: no bent candidate beat the straight split's bar
  double error = 0;                      // its E over both sides
  std::vector<double> s;                 // shares of its interior samples along the chord
  std::vector<Vec3> samples;             // the samples in space
  std::vector<Vec2> samples2;            // and in the pattern (a curved crease only; else on the chord)
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // the cubic's (or crease's) tangent coefficients
  double alpha = 0, beta = 0;            // a curved crease's pattern bulge
};

// The region is the polygon (pattern P2 counter-clockwise, 3D P3) with the chord from vertex ia to
// vertex ib; `Es` is E of the straight split along it, `spacing` the contour spacing and `normal`
// the region's best-fit plane's normal. A candidate has to lower E to (1 - curved_min_gain) Es; the
// curved crease has to beat the best so far by curved_crease_min_gain too.
BentFold best_bent_fold(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, int ia, int ib, double Es, double spacing,
                        const Vec3& normal, const FoldOptions& options, const CubicProblemOf& cubic_problem);

}  // namespace paperfold
