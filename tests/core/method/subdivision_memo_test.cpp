// The memo of one run of the recursion (core/method/subdivision_memo.h): fold()'s refolds, with
// straight folds only and without sharp creases, are answered with the chords and creases the first
// run found, and fold the trees they would fold alone.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/method/subdivision.h"
#include "core/method/subdivision_memo.h"
#include "support/curved_truths.h"

using namespace paperfold;

namespace {

paperfold::testing::CurvedTruth cone_far() {
  for (const paperfold::testing::CurvedTruth& t : paperfold::testing::curved_truths())
    if (t.name == "cone-far") return t;
  ADD_FAILURE() << "no truth cone-far";
  return {};
}

// Whether two runs of the recursion made the same sheet: the same points and the same folds.
void expect_same_tree(const SubdivisionTree& a, const SubdivisionTree& b) {
  EXPECT_EQ(a.pattern, b.pattern);
  EXPECT_EQ(a.position, b.position);
  ASSERT_EQ(a.splits.size(), b.splits.size());
  for (size_t k = 0; k < a.splits.size(); ++k) {
    EXPECT_EQ(a.splits[k].kind, b.splits[k].kind);
    EXPECT_EQ(a.splits[k].polyline, b.splits[k].polyline);
  }
}

}  // namespace

// fold() refolds with straight folds only, and without sharp creases: until their trees part from
// the first run's, those runs ask the chord search and the sharp-crease step what the first run
// asked, and the memo answers. Each tree is the one the run folds on its own. Under other
// sharp-crease options the memo stays silent, and the step is asked again.
TEST(SubdivisionMemo, TheRefoldsReuseWhatTheFirstRunFoundAndFoldTheTreesTheyWouldAlone) {
  const ExampleScene ex = paperfold::testing::curved_truth_scene(cone_far(), 128);
  FoldOptions straight, plain;
  straight.curved_folds = straight.kinked_folds = false;
  plain.sharp_creases = false;
  SubdivisionMemo memo;
  const SubdivisionTree bent = build_subdivision(ex.scene, {}, &memo);
  ASSERT_TRUE(std::any_of(bent.splits.begin(), bent.splits.end(), [](const Split& s) { return s.kind == SplitKind::CurvedCrease; }));
  expect_same_tree(build_subdivision(ex.scene, straight, &memo), build_subdivision(ex.scene, straight));
  expect_same_tree(build_subdivision(ex.scene, plain, &memo), build_subdivision(ex.scene, plain));
  FoldOptions other = straight;
  other.sharp_crease_gain = 0.9;  // only a crease that removes nine tenths of the strain is kept
  const SubdivisionTree asked = build_subdivision(ex.scene, other);
  expect_same_tree(build_subdivision(ex.scene, other, &memo), asked);
  EXPECT_TRUE(std::none_of(asked.splits.begin(), asked.splits.end(), [](const Split& s) { return s.kind == SplitKind::CurvedCrease; }));
}
