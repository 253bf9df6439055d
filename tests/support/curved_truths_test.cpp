// The curved-fold truths are what they claim: exact folded sheets (no chord stretches, one branch is
// an isometry), each mirror makes a crease that crosses the sheet (its branch is seen, its two ends
// are on the border), and the scenes hold those ends as contour points.
#include <gtest/gtest.h>

#include "support/curved_truths.h"

using namespace paperfold;
using namespace paperfold::testing;

TEST(CurvedTruths, EveryTruthIsAnExactFoldedSheetWithEachCreaseAcrossIt) {
  const std::vector<CurvedTruth> all = curved_truths();
  int held_out = 0;
  for (const CurvedTruth& t : all) {
    SCOPED_TRACE(t.name);
    held_out += t.held_out;
    const IsometryCheck c = check_isometry(t);
    EXPECT_LT(c.max_stretch, 1e-9);              // a chord across a crease only shortens
    EXPECT_LT(c.max_same_branch_error, 2e-3);    // chord against arc on the grid's step
    EXPECT_EQ(c.branches_seen, int(t.mirrors.size()) + 1);
    const ExampleScene ex = curved_truth_scene(t, 64);
    // Each crease has its two ends on the border, which the contour holds.
    int changes = 0, last = -1;
    const auto& P = ex.scene.pattern;
    for (size_t i = 0; i <= 2 * P.size(); ++i) {  // the contour points and their edges' midpoints
      const Vec2 q = i % 2 ? Vec2(0.5 * (P[i / 2 % P.size()] + P[(i / 2 + 1) % P.size()])) : P[i / 2 % P.size()];
      int b = 0;
      fold_point(t, q, &b);
      changes += last >= 0 && b != last;
      last = b;
    }
    EXPECT_EQ(changes, 2 * int(t.mirrors.size()));
    for (size_t i = 0; i < P.size(); ++i) EXPECT_LT((ex.scene.contour[i] - ex.truth(P[i])).norm(), 1e-12);
  }
  EXPECT_GE(held_out, 5);
}
