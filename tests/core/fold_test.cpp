// Analytic ground truths: scenes made from exact isometries g, folded and compared with g.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "support/truth.h"

using namespace paperfold;

namespace {

struct Case {
  const char* name;
  int points;
};

class ExactScenes : public ::testing::TestWithParam<Case> {};

TEST_P(ExactScenes, InterpolatesContourAndMatchesTruth) {
  const Case c = GetParam();
  ExampleScene ex = make_example(c.name, c.points);
  FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  // The contour is interpolated exactly: vertex i is contour point i.
  for (size_t i = 0; i < ex.scene.contour.size(); ++i) {
    EXPECT_EQ(R.mesh.position[i], ex.scene.contour[i]) << "contour point " << i;
    EXPECT_EQ(R.mesh.pattern[i], ex.scene.pattern[i]) << "pattern point " << i;
  }
  // The straight-fold scenes' targets.
  EXPECT_LT(R.stats.mean_rel_edge_error, 1e-3) << c.name;
  EXPECT_NEAR(R.stats.area_ratio, 1.0, 4e-3) << c.name;
  auto d = test_support::truth_distance(R.mesh, ex.truth);
  EXPECT_LT(d.max, 5e-3) << c.name << ": surface distance / diagonal";
  EXPECT_GT(R.straight_folds + R.prescribed_creases + (std::string(c.name) == "flat-rigid" ? 1 : 0), 0) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Isometries, ExactScenes,
                         ::testing::Values(Case{"flat-rigid", 24}, Case{"oblique-fold", 40}, Case{"accordion", 60},
                                           Case{"cylinder", 48}, Case{"cylinder", 200}, Case{"cone", 48},
                                           Case{"cone", 160}, Case{"l-bracket", 48}, Case{"l-bracket", 300},
                                           Case{"star", 48}, Case{"star", 300}, Case{"letter-u", 48},
                                           Case{"letter-u", 300}, Case{"star-cylinder", 300},
                                           Case{"star-cylinder", 1000}, Case{"creased-accordion", 48}),
                         [](const auto& info) {
                           std::string s = std::string(info.param.name) + "_" + std::to_string(info.param.points);
                           for (char& ch : s)
                             if (ch == '-') ch = '_';
                           return s;
                         });

TEST(Fold, RandomRigidMotionsGiveZeroError) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    // One draw per element, in order: a call's arguments are evaluated in the compiler's order.
    double draw[7];
    for (double& x : draw) x = U(rng);
    Eigen::Quaterniond q(draw[0], draw[1], draw[2], draw[3]);
    q.normalize();
    Vec3 t(draw[4], draw[5], draw[6]);
    // A random convex polygon: points on an ellipse at sorted random angles.
    std::vector<double> ang;
    int n = 5 + trial * 3;
    for (int i = 0; i < n; ++i) ang.push_back(std::uniform_real_distribution<double>(0, 2 * M_PI)(rng));
    std::sort(ang.begin(), ang.end());
    Scene s;
    for (double a : ang) {
      Vec2 p(2 * std::cos(a), std::sin(a));
      if (!s.pattern.empty() && (s.pattern.back() - p).norm() < 1e-3) continue;
      s.pattern.push_back(p);
      s.contour.push_back(q * Vec3(p.x(), p.y(), 0) + t);
    }
    FoldResult R = fold(s, FoldOptions{});
    ASSERT_TRUE(R.ok) << R.errors[0].text;
    EXPECT_LT(R.stats.max_rel_edge_error, 1e-9) << "trial " << trial;
    auto d = test_support::truth_distance(R.mesh, [&](const Vec2& p) { return Vec3(q * Vec3(p.x(), p.y(), 0) + t); });
    EXPECT_LT(d.max, 1e-9) << "trial " << trial;
    EXPECT_EQ(R.straight_folds + R.curved_folds, 0) << "a rigid sheet needs no fold";
  }
}

TEST(Fold, FoldLinesAreFoundWhereTheTruthFolds) {
  ExampleScene ex = make_example("accordion", 60);
  FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  int mountain = 0, valley = 0;
  for (size_t e = 0; e < R.mesh.edges.size(); ++e) {
    const EdgeClass c = R.mesh.edge_class[e];
    if (c == EdgeClass::Mountain) ++mountain;
    if (c == EdgeClass::Valley) ++valley;
    if (c == EdgeClass::Mountain || c == EdgeClass::Valley) {
      EXPECT_GE(R.mesh.edge_split[e], 0) << "a bent edge of a piecewise-flat sheet lies on a fold";
    }
  }
  EXPECT_GT(mountain, 0);
  EXPECT_GT(valley, 0);
}

TEST(Fold, IsDeterministic) {
  ExampleScene ex = make_example("curved-fold", 48);
  FoldResult a = fold(ex.scene, FoldOptions{}), b = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.mesh.position, b.mesh.position);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
}

TEST(Fold, EitherPatternOrientationGivesTheSameSheet) {
  ExampleScene ex = make_example("oblique-fold", 40);
  Scene rev = ex.scene;
  std::reverse(rev.pattern.begin(), rev.pattern.end());
  std::reverse(rev.contour.begin(), rev.contour.end());
  FoldResult a = fold(ex.scene, FoldOptions{}), b = fold(rev, FoldOptions{});
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_NEAR(a.stats.area_ratio, b.stats.area_ratio, 1e-9);
  EXPECT_LT(test_support::truth_distance(b.mesh, ex.truth).max, 5e-3);
}

TEST(Fold, EdgeSearchFindsRulingsBetweenUnmatchedSamples) {
  // The cylinder's top and bottom samples are not at matching x, so the rulings end inside edges.
  ExampleScene ex = make_example("cylinder", 40);
  FoldOptions with, without;
  without.edge_search = false;
  without.curved_folds = false;
  FoldResult a = fold(ex.scene, with), b = fold(ex.scene, without);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_GT(int(a.tree.pattern.size()), a.tree.contour_points) << "chord ends were inserted on contour edges";
  EXPECT_LT(test_support::truth_distance(a.mesh, ex.truth).max, 5e-3);
  // The mesh is no worse than the contour's own chords of the curved edges (coarse sampling here).
  double own = 0;
  const auto& P = ex.scene.pattern;
  const auto& C = ex.scene.contour;
  for (size_t i = 0; i < P.size(); ++i) {
    size_t j = (i + 1) % P.size();
    own = std::max(own, 1 - (C[i] - C[j]).norm() / (P[i] - P[j]).norm());
  }
  EXPECT_LE(a.stats.mean_rel_edge_error, own * 1.01);
}

TEST(Fold, CurvedFoldSceneMeetsTheCurvedTargetsAndIsComparedWithStraightOnly) {
  for (int n : {48, 96}) {
    ExampleScene ex = make_example("curved-fold", n);
    FoldOptions bent, straight;
    straight.curved_folds = false;
    straight.kinked_folds = false;
    straight.sharp_creases = false;
    FoldResult a = fold(ex.scene, bent), b = fold(ex.scene, straight);
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_GT(a.curved_folds + a.kinked_folds + a.curved_creases, 0) << n;
    EXPECT_EQ(b.curved_folds + b.kinked_folds + b.curved_creases, 0) << n;
    // The curved-fold targets, for the default run.
    EXPECT_LT(a.stats.mean_rel_edge_error, 0.01) << n;
    EXPECT_LT(a.stats.max_rel_edge_error, 0.08) << n;
    EXPECT_NEAR(a.stats.area_ratio, 1.0, 0.01) << n;
    const double da = test_support::truth_distance(a.mesh, ex.truth).max;
    const double db = test_support::truth_distance(b.mesh, ex.truth).max;
    EXPECT_LT(da, 0.03) << n;
    // Folds bent out of the chord put vertices on the crease: closer to the truth than straight only.
    EXPECT_LT(da, db) << n;
  }
}

TEST(Fold, StronglyCompressedContourEndsWithAUsableMesh) {
  for (const char* name : {"pinched-base", "compressed"}) {
    ExampleScene ex = make_example(name, 64);
    FoldResult R = fold(ex.scene, FoldOptions{});
    ASSERT_TRUE(R.ok) << name;
    EXPECT_LT(int(R.tree.splits.size()), 400) << name << ": no explosion of splits";
    EXPECT_EQ(test_support::mesh_invariant_problem(R.mesh), "") << name;
  }
}

TEST(Fold, AContourWithNoIsometricSheetIsWarnedAboutWithItsPlace) {
  // The compressed square's bottom edge is 40 % short: no sheet keeps its lengths.
  ExampleScene ex = make_example("compressed", 48);
  FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  const Message* w = nullptr;
  for (const auto& m : R.warnings)
    if (m.code == "distorted") w = &m;
  ASSERT_NE(w, nullptr);
  EXPECT_NE(w->text.find("40% shorter"), std::string::npos) << w->text;
  EXPECT_NE(w->text.find("contour edge"), std::string::npos) << "the short contour edge is named: " << w->text;
  ASSERT_GE(w->index, 0);
  ASSERT_LT(w->index, int(ex.scene.pattern.size()));
  // Named near the short bottom edge (y = 0 in the pattern).
  EXPECT_LT(ex.scene.pattern[w->index].y(), 0.25 * (ex.scene.pattern[0] - ex.scene.pattern[ex.scene.pattern.size() / 2]).norm());
  FoldOptions off;
  off.distortion_warning = 0;
  for (const auto& m : fold(ex.scene, off).warnings) EXPECT_NE(m.code, "distorted");
  // An isometric scene folds without it.
  for (const auto& m : fold(make_example("curved-fold", 48).scene, FoldOptions{}).warnings) EXPECT_NE(m.code, "distorted");
}

TEST(Fold, SplitBudgetBoundsTheRecursionAndSaysSo) {
  ExampleScene ex = make_example("cylinder", 200);
  FoldOptions o;
  o.max_splits = 5;
  FoldResult R = fold(ex.scene, o);
  ASSERT_TRUE(R.ok);
  EXPECT_LE(int(R.tree.splits.size()), 5);
  bool said = false;
  for (const auto& w : R.warnings) said |= w.code == "split_budget";
  EXPECT_TRUE(said);
  EXPECT_EQ(test_support::mesh_invariant_problem(R.mesh), "");
}

}  // namespace

// A contour a little off an isometric sheet (every chord 0.5 % long: the sheet scaled up) folds with
// about that error, not with the large errors of a contour no sheet is near.
TEST(Fold, AContourHalfAPercentOffFoldsWithAboutThatError) {
  for (const char* name : {"flat-rigid", "oblique-fold", "accordion", "cylinder", "cone", "curved-fold"}) {
    Scene s = make_example(name, 48).scene;
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : s.contour) c += p;
    c /= double(s.contour.size());
    for (Vec3& p : s.contour) p = c + (p - c) * 1.005;
    const FoldResult R = fold(s, s.settings);
    ASSERT_TRUE(R.ok) << name;
    EXPECT_LT(R.stats.max_rel_edge_error, 0.01) << name;
    EXPECT_LT(R.stats.rms_edge_error, 0.006) << name;
  }
}
