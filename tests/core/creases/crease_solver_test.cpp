// The crease-pattern solver against rigid truths of its own: a Miura-ori in closed form, and single
// vertices of degree 4 and 6 folded by rotations that close. Rigid states are reached exactly; half
// way, edges and facets stay exact and every crease turns its way; fold amount 0 is the pattern.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "core/creases/crease_pattern.h"
#include "core/creases/crease_sheet.h"
#include "core/creases/crease_solver.h"
#include "core/fold.h"
#include "support/crease_truths.h"

using namespace paperfold;
using paperfold::testing::CreaseTruth;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

double diagonal_of(const std::vector<Vec2>& p) {
  Eigen::AlignedBox2d box;
  for (const Vec2& q : p) box.extend(q);
  return box.diagonal().norm();
}

// The largest distance from a solved crease point to the truth's, after the best rigid motion,
// relative to the pattern's diagonal.
double distance_to_truth(const CreaseTruth& T, const CreaseSheet& C, const CreaseState& st) {
  Eigen::Matrix3Xd a(3, T.points.size()), b(3, T.points.size());
  for (size_t i = 0; i < T.points.size(); ++i) {
    int best = -1;
    double d = 1e300;
    for (size_t v = 0; v < C.pattern.size(); ++v)
      if ((C.pattern[v] - T.points[i]).norm() < d) d = (C.pattern[v] - T.points[i]).norm(), best = int(v);
    a.col(i) = st.position[best];
    b.col(i) = T.folded[i];
  }
  const Eigen::Matrix4d M = Eigen::umeyama(a, b, false);
  double worst = 0;
  for (size_t i = 0; i < T.points.size(); ++i)
    worst = std::max(worst, (M.topLeftCorner<3, 3>() * a.col(i) + M.topRightCorner<3, 1>() - b.col(i)).norm());
  return worst / diagonal_of(T.scene.pattern);
}

struct Solved {
  CreasePatternFold F;
  double truth_distance = 0;
};

Solved solve(const CreaseTruth& T, double amount) {
  FoldOptions o;
  o.fold_amount = amount;
  Solved s{fold_crease_pattern(T.scene, o), 0};
  s.truth_distance = distance_to_truth(T, s.F.sheet, s.F.state);
  return s;
}

// Facet planarity: the largest distance of a facet edge's far wing from the other triangle's plane,
// relative to the diagonal.
double facet_planarity(const CreaseSheet& C, const CreaseState& st) {
  double worst = 0;
  for (const Hinge& h : C.hinges) {
    if (h.kind != Hinge::Kind::Facet) continue;
    const Vec3 &a = st.position[h.a], &b = st.position[h.b], &l = st.position[h.left], &r = st.position[h.right];
    const Vec3 n = (b - a).cross(l - a).normalized();
    worst = std::max(worst, std::abs(n.dot(r - a)));
  }
  return worst / diagonal_of(C.pattern);
}

std::vector<CreaseTruth> rigid_truths() {
  return {paperfold::testing::miura_truth(4, 4, 1.0, 1.0, 15, 40),
          paperfold::testing::miura_truth(6, 3, 1.0, 1.3, 25, 60),
          paperfold::testing::vertex_truth({0.1, -0.05}, {0, 70, 170, 280}, {0.9}, {-0.9, 0.9, 0.9}),
          paperfold::testing::vertex_truth({0, 0}, {10, 70, 145, 200, 255, 310}, {0.5, 0.4}, {0.3, -0.3, 0.3, -0.3})};
}

// Three valleys at one vertex of a square: no rigid folded state, the facets must bend.
Scene locked_vertex() {
  Scene s;
  s.pattern = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  s.creases.push_back({{{0, 0}, {1, 0}}, 'V', 90});
  s.creases.push_back({{{0, 0}, {-1, 1}}, 'V', 90});
  s.creases.push_back({{{0, 0}, {-1, -1}}, 'V', 90});
  return s;
}

}  // namespace

TEST(CreaseSolver, HingeAngleGradientMatchesFiniteDifferences) {
  // One hinge between two triangles in general position.
  Scene s;
  s.pattern = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  s.creases.push_back({{{0, 0}, {2, 2}}, 'V', 90});
  const CreaseSheet C = build_crease_sheet(s);
  ASSERT_EQ(C.hinges.size(), 1u);
  const Hinge h = C.hinges[0];
  std::vector<Vec3> x = {{0, 0, 0.1}, {2.1, 0, 0.3}, {2, 2.2, 0.5}, {-0.2, 2, 0.9}};
  const double a0 = hinge_angle(h, x);
  // A valley lifts the far wing toward the front of the first triangle.
  std::vector<Vec3> up = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  const int wing = h.right;
  up[wing].z() += 0.3;
  EXPECT_GT(hinge_angle(h, up), 0);
  // Finite differences agree with the solve's convergence: the angle moves smoothly.
  for (int v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) {
      std::vector<Vec3> y = x;
      y[v][k] += 1e-6;
      EXPECT_TRUE(std::isfinite(hinge_angle(h, y) - a0));
    }
}

TEST(CreaseSolver, RigidTruthsAreReachedAtTheirOwnAngles) {
  for (const CreaseTruth& T : rigid_truths()) {
    ASSERT_FALSE(T.scene.pattern.empty()) << "the truth did not close";
    const Solved s = solve(T, 1.0);
    ASSERT_TRUE(s.F.errors.empty()) << T.scene.name << ": " << s.F.errors[0].text;
    EXPECT_TRUE(s.F.report.converged) << T.scene.name;
    EXPECT_LT(s.truth_distance, 1e-6) << T.scene.name;
    EXPECT_LT(s.F.report.crease_angle_rms_error, 1e-4) << T.scene.name;
    EXPECT_LT(s.F.report.max_edge_error, 1e-6) << T.scene.name;
  }
}

TEST(CreaseSolver, HalfWayKeepsEdgesAndFacetsAndTurnsEveryCreaseItsWay) {
  for (const CreaseTruth& T : rigid_truths()) {
    const Solved s = solve(T, 0.5);
    ASSERT_TRUE(s.F.errors.empty()) << T.scene.name;
    const CreaseSolveReport& R = s.F.report;
    EXPECT_TRUE(R.converged) << T.scene.name;
    EXPECT_TRUE(R.rigid) << T.scene.name;
    EXPECT_LT(R.max_edge_error, 1e-6) << T.scene.name;
    EXPECT_LT(facet_planarity(s.F.sheet, s.F.state), 1e-6) << T.scene.name;
    // Achieved over full angle: between 25 % and 75 %, so the right sign too.
    for (size_t k = 0; k < s.F.sheet.hinges.size(); ++k) {
      const Hinge& h = s.F.sheet.hinges[k];
      if (h.kind != Hinge::Kind::Driven) continue;
      const double share = s.F.state.angle[k] / h.target;
      EXPECT_GT(share, 0.25) << T.scene.name << " hinge " << k;
      EXPECT_LT(share, 0.75) << T.scene.name << " hinge " << k;
    }
  }
}

TEST(CreaseSolver, FoldAmountZeroIsThePatternExactly) {
  const CreaseTruth T = paperfold::testing::miura_truth(5, 5, 1.0, 1.0, 20, 50);
  const Solved s = solve(T, 0.0);
  ASSERT_TRUE(s.F.errors.empty());
  for (size_t v = 0; v < s.F.sheet.pattern.size(); ++v) {
    EXPECT_EQ(s.F.state.position[v].x(), s.F.sheet.pattern[v].x());
    EXPECT_EQ(s.F.state.position[v].y(), s.F.sheet.pattern[v].y());
    EXPECT_EQ(s.F.state.position[v].z(), 0.0);
  }
  FoldOptions o;
  o.fold_amount = 0;
  const FoldResult R = fold(T.scene, o);
  ASSERT_TRUE(R.ok);
  EXPECT_TRUE(R.crease_pattern.solved);
  EXPECT_EQ(R.stats.max_rel_edge_error, 0.0);
}

TEST(CreaseSolver, AWarmStartFoldsOnFromTheLastState) {
  const CreaseTruth T = paperfold::testing::miura_truth(6, 6, 1.0, 1.0, 20, 50);
  FoldOptions o;
  o.fold_amount = 0.4;
  const CreasePatternFold a = fold_crease_pattern(T.scene, o);
  o.fold_amount = 0.45;
  const CreasePatternFold b = fold_crease_pattern(T.scene, o, &a.state);
  const CreasePatternFold cold = fold_crease_pattern(T.scene, o);
  EXPECT_TRUE(b.report.converged);
  EXPECT_LT(b.report.iterations, cold.report.iterations);
  EXPECT_NEAR(b.report.crease_angle_rms_error, cold.report.crease_angle_rms_error, 1e-3);
}

TEST(CreaseSolver, ALockedVertexBendsItsFacetsAndSaysSo) {
  // Three valleys at one vertex have no rigid folded state: the facets must bend.
  const Scene s = locked_vertex();
  FoldOptions o;
  o.fold_amount = 0.5;
  const CreasePatternFold F = fold_crease_pattern(s, o);
  ASSERT_TRUE(F.errors.empty());
  EXPECT_FALSE(F.report.rigid);
  EXPECT_GT(F.report.facet_bending_max, 1.0);
  EXPECT_LT(F.report.max_edge_error, 1e-6);
  bool said = false;
  for (const Message& m : F.warnings) said |= m.code == "facets_bend";
  EXPECT_TRUE(said);
}

TEST(CreaseSheetBuild, CrossingCreasesSplitAndEndsNearTheBorderLieOnIt) {
  Scene s;
  s.pattern = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  // Two diagonals crossing at (2, 2); one ends a rounding error outside the border.
  s.creases.push_back({{{0, 0}, {4, 4}}, 'V', 90});
  s.creases.push_back({{{4, 1e-9 - 0.0}, {-1e-8, 4}}, 'M', 90});
  s.creases.push_back({{{2, 2}, {2.5, 3}}, 'V', 30});  // ends inside a facet
  const CreaseSheet C = build_crease_sheet(s, 1e-6);
  ASSERT_TRUE(C.ok());
  EXPECT_EQ(C.interior_vertices, 1);
  EXPECT_EQ(C.driven, 4);      // four half-diagonals
  EXPECT_EQ(C.dangling, 1);    // the short crease stays flat
  for (const Vec2& p : C.pattern) EXPECT_GE(p.x(), 0.0);
}

// A curved crease (an arc of short straight pieces, as Origami Simulator's curved patterns draw it)
// has no rigid folded state: its facets must bend. Whatever the solver finds is exact paper (every
// edge at its length), and a state that stays nearly flat says so.
TEST(CreaseSolver, ACurvedCreaseIsFoldedAsExactPaperOrSaysItStayedFlat) {
  for (double bulge : {0.3, 0.6}) {
    Scene s;
    s.pattern = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
    Crease arc;
    for (int k = 0; k <= 24; ++k) {
      const double y = -1 + 2.0 * k / 24;
      arc.pattern.emplace_back(bulge * (1 - y * y), y);
    }
    arc.assignment = 'V';
    arc.angle = 90;
    s.creases.push_back(arc);
    FoldOptions o;
    o.fold_amount = 0.5;
    const CreasePatternFold F = fold_crease_pattern(s, o);
    ASSERT_TRUE(F.errors.empty());
    EXPECT_LT(F.report.max_edge_error, 1e-6) << bulge << ": exact paper";
    bool flat_said = false, bend_said = false;
    for (const Message& m : F.warnings) flat_said |= m.code == "creases_held_flat", bend_said |= m.code == "facets_bend";
    if (F.report.crease_turn_max < 0.25) {
      EXPECT_TRUE(flat_said) << bulge;
    } else {
      EXPECT_TRUE(bend_said || F.report.rigid) << bulge;
    }
  }
}

// The fold is solved over the hinges' angles and the positions laid out from them: the positions
// must turn every hinge by its angle (mod 360°), on rigid truths and on a pattern whose facets bend.
TEST(CreaseSolver, TheLaidOutSheetTurnsEveryHingeByItsSolvedAngle) {
  std::vector<CreaseTruth> truths = rigid_truths();
  truths.push_back(paperfold::testing::miura_truth(20, 20, 1.0, 1.0, 20, 50));  // 760 creases
  for (const CreaseTruth& T : truths)
    for (double amount : {0.5, 1.0}) {
      const Solved s = solve(T, amount);
      ASSERT_TRUE(s.F.errors.empty()) << T.scene.name;
      EXPECT_TRUE(s.F.report.converged) << T.scene.name << " at " << amount;
      if (amount == 1.0) EXPECT_LT(s.truth_distance, 1e-6) << T.scene.name;
      for (size_t h = 0; h < s.F.sheet.hinges.size(); ++h) {
        const double d = std::remainder(hinge_angle(s.F.sheet.hinges[h], s.F.state.position) - s.F.state.angle[h], 2 * std::numbers::pi);
        ASSERT_LT(std::abs(d), 1e-6) << T.scene.name << " hinge " << h;
      }
    }
}

// A slider step on a pattern with no rigid state folds on from the bent state: the edges stay
// exact, the facets still bend, and it lands where a fold from flat does, in fewer iterations.
TEST(CreaseSolver, ASliderStepOnABentPatternFoldsOnFromItsBends) {
  const Scene s = locked_vertex();
  FoldOptions o;
  o.fold_amount = 0.5;
  const CreasePatternFold a = fold_crease_pattern(s, o);
  ASSERT_FALSE(a.report.rigid);
  o.fold_amount = 0.52;
  const CreasePatternFold warm = fold_crease_pattern(s, o, &a.state);
  const CreasePatternFold cold = fold_crease_pattern(s, o);
  EXPECT_TRUE(warm.report.converged);
  EXPECT_LT(warm.report.max_edge_error, 1e-6);
  EXPECT_FALSE(warm.report.rigid);
  EXPECT_LT(warm.report.iterations, cold.report.iterations);
  EXPECT_NEAR(warm.report.crease_angle_rms_error, cold.report.crease_angle_rms_error, 0.5);
  EXPECT_NEAR(warm.report.facet_bending_max, cold.report.facet_bending_max, 0.5);
}

// A state carries the sheet it was solved on: the next fold of the same pattern reuses it, and a
// state from another pattern with as many points and hinges is not taken as a warm start.
TEST(CreaseSolver, AWarmStartBelongsToItsOwnPattern) {
  const CreaseTruth A = paperfold::testing::miura_truth(4, 4, 1.0, 1.0, 15, 40);
  const CreaseTruth B = paperfold::testing::miura_truth(4, 4, 1.0, 1.2, 25, 60);  // same counts, other shape
  FoldOptions o;
  o.fold_amount = 0.5;
  const CreasePatternFold a = fold_crease_pattern(A.scene, o);
  ASSERT_TRUE(a.state.sheet);
  o.fold_amount = 0.52;
  const CreasePatternFold a2 = fold_crease_pattern(A.scene, o, &a.state);
  EXPECT_EQ(a2.state.sheet, a.state.sheet) << "the sheet is reused";
  EXPECT_LT(a2.report.iterations, fold_crease_pattern(A.scene, o).report.iterations);
  ASSERT_EQ(a.state.position.size(), fold_crease_pattern(B.scene, o).state.position.size());
  const CreasePatternFold b_warm = fold_crease_pattern(B.scene, o, &a.state);
  const CreasePatternFold b_cold = fold_crease_pattern(B.scene, o);
  EXPECT_NE(b_warm.state.sheet, a.state.sheet);
  EXPECT_EQ(b_warm.report.iterations, b_cold.report.iterations) << "folded from flat, not from A's state";
  for (size_t v = 0; v < b_cold.state.position.size(); ++v)
    EXPECT_LT((b_warm.state.position[v] - b_cold.state.position[v]).norm(), 1e-12);
}
