// The sharp-crease step on curved folds beyond the cylinder (tests/support/curved_truths): the
// crease ends read from the outline's kinks, a cone's crease far from its chord, a long crease whose
// bend changes along it, and a folded tab with both ends on one edge, each against its exact sheet;
// and the regions below a crease that are already paper, which seek no further one.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/method/sharp_crease.h"
#include "core/method/subdivision.h"
#include "support/curved_truths.h"
#include "support/truth.h"

using namespace paperfold;

namespace {

paperfold::testing::CurvedTruth truth_named(const std::string& name) {
  for (const paperfold::testing::CurvedTruth& t : paperfold::testing::curved_truths())
    if (t.name == name) return t;
  ADD_FAILURE() << "no truth " << name;
  return {};
}

// The largest distance from the fold to its truth (/ diagonal) and whether the fold has a sharp crease.
std::pair<double, bool> fold_against(const std::string& name, int n) {
  const ExampleScene ex = paperfold::testing::curved_truth_scene(truth_named(name), n);
  const FoldResult R = fold(ex.scene, {});
  EXPECT_TRUE(R.ok);
  bool crease = false;
  for (const Split& s : R.tree.splits) crease |= s.kind == SplitKind::CurvedCrease;
  return {test_support::truth_distance(R.mesh, ex.truth).max, crease};
}

}  // namespace

TEST(SharpCrease, TheOutlinesKinksAreExactlyTheCreasesEnds) {
  for (const char* name : {"cone-far", "catenary", "cylinder-tight", "cone-concentric"}) {
    SCOPED_TRACE(name);
    const paperfold::testing::CurvedTruth t = truth_named(name);
    const ExampleScene ex = paperfold::testing::curved_truth_scene(t, 128);
    const std::vector<double> kink = border_kinks(ex.scene.pattern, ex.scene.contour, 12.0);
    const auto& P = ex.scene.pattern;
    for (size_t i = 0; i < P.size(); ++i) {
      int before = 0, after = 0;  // the branches on the border's two sides of point i
      paperfold::testing::fold_point(t, 0.5 * (P[(i + P.size() - 1) % P.size()] + P[i]), &before);
      paperfold::testing::fold_point(t, 0.5 * (P[i] + P[(i + 1) % P.size()]), &after);
      EXPECT_EQ(kink[i] > 0, before != after) << "point " << i;
    }
  }
}

TEST(SharpCrease, AConesCreaseFarFromItsChordLandsOnTheTrueSheet) {
  // The crease sags a sixth of its chord: from the straight start the fit stayed at 11.8 %.
  for (int n : {64, 256}) {
    const auto [distance, crease] = fold_against("cone-far", n);
    EXPECT_TRUE(crease);
    EXPECT_LT(distance, 0.015) << n;
  }
}

TEST(SharpCrease, ALongCreaseWhoseBendChangesIsFollowedByItsFreedPoints) {
  // No cubic follows this crease (the cubics alone: 2.5 %).
  const auto [distance, crease] = fold_against("cylinder-oblique", 64);
  EXPECT_TRUE(crease);
  EXPECT_LT(distance, 0.015);
}

TEST(SharpCrease, AFoldedTabWithBothEndsOnOneEdgeFolds) {
  for (const char* name : {"cylinder-tight", "catenary"}) {
    const auto [distance, crease] = fold_against(name, 64);
    EXPECT_TRUE(crease) << name;
    EXPECT_LT(distance, 0.015) << name;
  }
}

// A tab deeper than its half-width: from a straight 3D path, the edges of a start that deep pull
// the pattern path back to the chord (a sag of 0.07 chords, 14 % from the truth). From the 3D path
// the start implies, fitted first with the path held, the fit finds the deep one (0.6 chords).
TEST(SharpCrease, AFoldedTabDeeperThanWideIsFittedFromThe3DPathItsStartImplies) {
  const ExampleScene ex = paperfold::testing::curved_truth_scene(truth_named("cylinder-steep-tight"), 64);
  const FoldResult R = fold(ex.scene, {});
  ASSERT_TRUE(R.ok);
  double deepest = 0;
  for (const Split& s : R.tree.splits) {
    if (s.kind != SplitKind::CurvedCrease) continue;
    const Vec2 A = R.tree.pattern[s.polyline.front()], B = R.tree.pattern[s.polyline.back()];
    const Vec2 d = (B - A).normalized(), n(-d.y(), d.x());
    for (int id : s.polyline) deepest = std::max(deepest, std::abs((R.tree.pattern[id] - A).dot(n)) / (B - A).norm());
  }
  EXPECT_GT(deepest, 0.5);
  EXPECT_LT(test_support::truth_distance(R.mesh, ex.truth).max, 0.015);
  EXPECT_EQ(R.self_intersections, 0);
}

// Two near-isometric sheets on one contour, and one passes through itself: the steep curved fold at
// 257 points, shaped by sharp creases, had slivers beside its creases folded back through the sheet.
// Folded again without sharp creases it is paper and does not, so that one is kept. The concentric
// cone's sheet without them would not pass through itself either, but stretches edges by 96 %: it is
// not kept.
TEST(SharpCrease, ASheetThatPassesThroughItselfGivesWayToAPlainerOneThatIsPaperAndDoesNot) {
  const ExampleScene steep = make_example("curved-fold-steep", 257);
  const FoldResult R = fold(steep.scene, {});
  ASSERT_TRUE(R.ok);
  EXPECT_TRUE(R.preferred_intersection_free);
  EXPECT_EQ(R.self_intersections, 0);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-3);
  EXPECT_LT(test_support::truth_distance(R.mesh, steep.truth).max, 0.015);
  FoldOptions keep = {};
  keep.intersection_free_ratio = 1;  // never: the sheet with sharp creases, and its crossings
  EXPECT_GT(fold(steep.scene, keep).self_intersections, 0);

  const ExampleScene cone = paperfold::testing::curved_truth_scene(truth_named("cone-concentric"), 256);
  const FoldResult C = fold(cone.scene, {});
  ASSERT_TRUE(C.ok);
  EXPECT_FALSE(C.preferred_intersection_free);
  EXPECT_LT(C.stats.max_rel_edge_error, 0.5);
}

// Two creases whose four ends are all on one region's border (concentric arcs on a cone): each
// crease is fitted walled off from the other, whose ends are the side's two other kinks. At about
// 256 points both sheets land within 3.5 % of their truths (11 % when the fit read the other crease
// as its own strain), and neither passes through itself. `cone-concentric-oblique` was
// made after the change and measured once.
TEST(SharpCrease, TwoCreasesWithAllFourEndsOnOneBorderAreEachFittedWalledOffFromTheOther) {
  for (const char* name : {"cone-concentric", "cone-concentric-oblique"}) {
    SCOPED_TRACE(name);
    const ExampleScene ex = paperfold::testing::curved_truth_scene(truth_named(name), 256);
    const FoldResult R = fold(ex.scene, {});
    ASSERT_TRUE(R.ok);
    EXPECT_LT(test_support::truth_distance(R.mesh, ex.truth).max, 0.035);
    EXPECT_EQ(R.self_intersections, 0);
    EXPECT_LT(std::abs(R.stats.area_ratio - 1), 0.025);
  }
}

// On the concentric cone at 64 points, chords across the band between the arcs end a hair from the
// outer arc's ends, inside a contour edge (the length test's root beside the vertex). The region
// beyond them holds those chord ends, not the contour points: the chord ends take the kinks, and
// the outer arc is fitted between its own ends. Without, it was not found (10.5 % from the truth).
TEST(SharpCrease, AChordEndBesideACreaseEndTakesItsKinkAndEachArcRunsBetweenItsOwnEnds) {
  const ExampleScene ex = paperfold::testing::curved_truth_scene(truth_named("cone-concentric"), 64);
  const std::vector<double> kink = border_kinks(ex.scene.pattern, ex.scene.contour, FoldOptions{}.sharp_crease_kink_angle);
  std::vector<Vec2> ends;
  for (size_t i = 0; i < kink.size(); ++i)
    if (kink[i] > 0) ends.push_back(ex.scene.pattern[i]);
  ASSERT_EQ(ends.size(), 4u);
  const FoldResult R = fold(ex.scene, {});
  ASSERT_TRUE(R.ok);
  int creases = 0;
  for (const Split& s : R.tree.splits) {
    if (s.kind != SplitKind::CurvedCrease) continue;
    ++creases;
    for (int id : {s.polyline.front(), s.polyline.back()}) {
      double nearest = 1e9;
      for (const Vec2& e : ends) nearest = std::min(nearest, (R.tree.pattern[id] - e).norm());
      EXPECT_LT(nearest, 1e-3) << "a crease end at " << R.tree.pattern[id].transpose();
    }
  }
  EXPECT_EQ(creases, 2);
  EXPECT_LT(test_support::truth_distance(R.mesh, ex.truth).max, 0.06);  // 0.05 at the mesh's points (0.11 before)
}

// Below a sharp crease, a region whose least-error triangulation is already paper (rms strain
// within stretch_tolerance) seeks no further crease. On the near-apex cone the fold then has fewer
// creases than with the tolerance at zero, and lands as near its truth.
TEST(SharpCrease, BelowACreaseARegionAlreadyPaperSeeksNoFurtherCreaseAndTheSheetLandsAsNear) {
  const ExampleScene ex = paperfold::testing::curved_truth_scene(truth_named("cone-near"), 256);
  const auto creases = [](const FoldResult& R) {
    return std::count_if(R.tree.splits.begin(), R.tree.splits.end(), [](const Split& s) { return s.kind == SplitKind::CurvedCrease; });
  };
  FoldOptions o;
  o.check_self_intersections = false;  // the same sheet kept either way, not a plainer one
  FoldOptions every = o;
  every.stretch_tolerance = 0;  // every region seeks its crease
  const FoldResult R = fold(ex.scene, o), E = fold(ex.scene, every);
  ASSERT_TRUE(R.ok && E.ok);
  EXPECT_GE(creases(R), 1);
  EXPECT_LT(creases(R), creases(E));
  const double d = test_support::truth_distance(R.mesh, ex.truth).max, e = test_support::truth_distance(E.mesh, ex.truth).max;
  EXPECT_LT(d, 0.015);
  EXPECT_LT(d, e + 0.0005);
}
