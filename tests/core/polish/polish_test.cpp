// The global polish and the creases curved in the pattern.
#include <gtest/gtest.h>

#include <cmath>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/geometry.h"
#include "core/polish/polish.h"
#include "support/truth.h"

using namespace paperfold;

namespace {
FoldOptions quiet() {
  FoldOptions o;
  o.check_self_intersections = false;
  return o;
}
// The paper's greedy fold, without the sharp-crease step: on the curved fold it leaves bent pieces
// with strain for the polish to take (with the step, most pieces of this small sheet are flat).
FoldOptions greedy() {
  FoldOptions o = quiet();
  o.sharp_creases = false;
  return o;
}
}  // namespace

// The polish lowers the rms edge error where the greedy fold leaves some, keeps every contour point
// where the scene puts it, and leaves a valid mesh; the greedy error is kept in the result.
TEST(Polish, LowersTheErrorAndKeepsTheContourExact) {
  for (const char* name : {"curved-fold", "compressed"}) {
    const ExampleScene ex = make_example(name, 48);
    const FoldResult G = fold(ex.scene, greedy());
    FoldOptions o = greedy();
    o.polish = true;
    const FoldResult P = fold(ex.scene, o);
    ASSERT_TRUE(P.ok) << name;
    EXPECT_TRUE(P.polished) << name;
    EXPECT_DOUBLE_EQ(P.greedy_rms_edge_error, G.stats.rms_edge_error) << name;
    EXPECT_LT(P.stats.rms_edge_error, 0.99 * G.stats.rms_edge_error) << name;
    for (size_t i = 0; i < ex.scene.contour.size(); ++i)
      EXPECT_EQ(P.mesh.position[i], ex.scene.contour[i]) << name << " point " << i;
    EXPECT_EQ(test_support::mesh_invariant_problem(P.mesh), "") << name;
    EXPECT_EQ(test_support::fold_edges_problem(P.tree, P.mesh, -1), "") << name;
    EXPECT_GT(P.polish_iterations, 0) << name;
  }
}

// On a strongly compressed contour (the square whose bottom border is pushed to 60 %) the greedy
// fold's pieces stay compressed. The polish's split rounds let the too-short edges bend: the rms edge
// error falls at least 3 times, the sheet gets its area back instead of shrinking by 13-17 %, no edge
// ends worse off than the greedy mesh's worst, and the contour points stay (self-intersections not
// looked for).
TEST(Polish, SplitRoundsLetACompressedSheetBuckle) {
  for (int n : {48, 128}) {
    const ExampleScene ex = make_example("compressed", n);
    const FoldResult G = fold(ex.scene, quiet());
    FoldOptions o = quiet();
    o.polish = true;
    const FoldResult P = fold(ex.scene, o);
    ASSERT_TRUE(P.ok && P.polished) << n;
    EXPECT_GT(P.polish_added_points, 0) << n;
    EXPECT_LT(3 * P.stats.rms_edge_error, G.stats.rms_edge_error) << n;
    EXPECT_LT(std::abs(P.stats.area_ratio - 1), 0.5 * std::abs(G.stats.area_ratio - 1)) << n;
    EXPECT_LE(P.stats.max_rel_edge_error, G.stats.max_rel_edge_error) << n;
    for (size_t i = 0; i < ex.scene.contour.size(); ++i) EXPECT_EQ(P.mesh.position[i], ex.scene.contour[i]) << n;
    EXPECT_EQ(test_support::mesh_invariant_problem(P.mesh), "") << n;
    // Without the split rounds it is the vertex-moving polish alone, which cannot get there.
    o.polish_splits = 0;
    const FoldResult Q = fold(ex.scene, o);
    EXPECT_GT(2 * Q.stats.rms_edge_error, G.stats.rms_edge_error) << n;
    EXPECT_EQ(Q.mesh.position.size(), G.mesh.position.size()) << n;
  }
  // With self-intersections looked for (the default), where a solve makes the sheet pass through
  // itself the vertices around the crossing go back: the buckled sheet is kept with no crossing, at a
  // smaller gain (4.7x at 48 points, 2.4x at 128).
  FoldOptions o;
  o.polish = true;
  for (int n : {48, 128}) {
    const ExampleScene ex = make_example("compressed", n);
    const FoldResult G = fold(ex.scene, FoldOptions{});
    const FoldResult P = fold(ex.scene, o);
    ASSERT_TRUE(P.ok) << n;
    EXPECT_TRUE(P.polished) << n;
    EXPECT_LE(P.self_intersections, G.self_intersections) << n;
    EXPECT_LT((n == 48 ? 3 : 2) * P.stats.rms_edge_error, G.stats.rms_edge_error) << n;
  }
}

// Where the greedy fold is already exact (the ruled isometries) the polish has nothing to gain and
// must not move the sheet away from its truth; without the polish the greedy error is the error.
TEST(Polish, NeverMovesARuledSheetFromItsTruth) {
  for (const char* name : {"oblique-fold", "accordion", "cylinder", "cone", "star-cylinder"}) {
    const ExampleScene ex = make_example(name, 64);
    const FoldResult G = fold(ex.scene, quiet());
    EXPECT_FALSE(G.polished);
    EXPECT_DOUBLE_EQ(G.greedy_rms_edge_error, G.stats.rms_edge_error) << name;
    FoldOptions o = quiet();
    o.polish = true;
    const FoldResult P = fold(ex.scene, o);
    ASSERT_TRUE(P.ok) << name;
    EXPECT_LE(P.stats.rms_edge_error, G.stats.rms_edge_error) << name;
    EXPECT_LE(test_support::truth_distance(P.mesh, ex.truth).max, test_support::truth_distance(G.mesh, ex.truth).max + 1e-9)
        << name;
  }
}

// With refinement, the new points start on the greedy sheet; when the refined mesh ends no better
// than the greedy one, the greedy mesh is kept (the polish has to earn its place).
TEST(Polish, RefinedStartLiesOnTheGreedySheetAndALosingPolishIsDropped) {
  const ExampleScene ex = make_example("curved-fold", 48);
  const FoldResult G = fold(ex.scene, greedy());
  FoldOptions o = greedy();
  o.polish_max_edge = 0.05;
  const FoldMesh refined = refined_mesh(G.tree, G.mesh, 0.05 * 3.77, o);
  EXPECT_GT(refined.position.size(), G.mesh.position.size() + 50);
  EXPECT_EQ(test_support::mesh_invariant_problem(refined), "");
  // Same surface: the refined sheet is the greedy sheet sampled at more points.
  EXPECT_LT(test_support::truth_distance(refined, ex.truth).max, test_support::truth_distance(G.mesh, ex.truth).max + 0.01);
  o.polish = true;
  const FoldResult P = fold(ex.scene, o);
  ASSERT_TRUE(P.ok);
  EXPECT_LE(P.stats.rms_edge_error, G.stats.rms_edge_error);
  if (!P.polished) {
    EXPECT_EQ(P.mesh.position.size(), G.mesh.position.size());
  }
}

// A crease curved in the pattern: on the 34-point curved fold it replaces the kinked folds, its
// pattern samples leave the chord, its polyline is made of mesh edges, and the sheet comes nearer
// its truth (1.9 % against 2.9 % of the diagonal) with the area error from 1.1 % to 0.4 %.
// A crease curved in the pattern: placed by the sharp-crease step (on by default) along the sharpest
// fold of a region's least-error triangulation, or by the recursion's candidate (curved_creases).
// Its pattern path leaves the chord, the mesh stays a valid sheet, and the default's creases bring
// the curved fold nearer its truth than the fold without them.
TEST(CurvedCrease, BendsInThePatternAndBringsTheCurvedFoldNearerItsTruth) {
  const ExampleScene ex = make_example("curved-fold", 34);
  FoldOptions off = quiet();
  off.sharp_creases = false;
  const FoldResult G = fold(ex.scene, off);
  const FoldResult C = fold(ex.scene, quiet());
  FoldOptions both = quiet();
  both.curved_creases = true;
  const FoldResult B = fold(ex.scene, both);
  ASSERT_TRUE(G.ok && C.ok && B.ok);
  EXPECT_EQ(G.curved_creases, 0);
  ASSERT_GE(C.curved_creases, 1);
  ASSERT_GE(B.curved_creases, 1);
  for (const FoldResult* R : {&C, &B}) {
    for (const Split& s : R->tree.splits) {
      if (s.kind != SplitKind::CurvedCrease) continue;
      ASSERT_GE(s.polyline.size(), 3u);
      const Vec2 a = R->tree.pattern[s.polyline.front()], b = R->tree.pattern[s.polyline.back()];
      double off_chord = 0;
      for (size_t k = 1; k + 1 < s.polyline.size(); ++k)
        off_chord = std::max(off_chord, std::abs(cross2(b - a, R->tree.pattern[s.polyline[k]] - a)) / (b - a).norm());
      EXPECT_GT(off_chord, 1e-3 * (b - a).norm()) << "the pattern path leaves the chord";
      EXPECT_NE(s.crease_alpha, 0.0);
    }
    EXPECT_EQ(test_support::mesh_invariant_problem(R->mesh), "");
    EXPECT_EQ(test_support::fold_edges_problem(R->tree, R->mesh, -1), "");
  }
  const double dg = test_support::truth_distance(G.mesh, ex.truth).max, dc = test_support::truth_distance(C.mesh, ex.truth).max;
  EXPECT_LT(dc, 0.5 * dg);
  EXPECT_LT(std::abs(C.stats.area_ratio - 1), 0.005);
}

// Folding is deterministic: the same scene folded again and again in one process gives the same
// sheet, with the bent-fold candidates, the creases curved in the pattern and the polish. (The
// triangulations' edges came in an order that differed between calls; the 48-point compressed
// sheet then had 105 or 106 vertices. They are sorted now.)
TEST(Polish, RepeatedFoldsGiveTheSameSheet) {
  for (const char* name : {"compressed", "curved-fold"}) {
    const ExampleScene ex = make_example(name, 48);
    for (int variant = 0; variant < 3; ++variant) {
      FoldOptions o = quiet();
      o.curved_creases = variant == 1;
      o.polish = variant == 2;
      const FoldResult first = fold(ex.scene, o);
      for (int k = 0; k < 3; ++k) {
        const FoldResult again = fold(ex.scene, o);
        ASSERT_EQ(again.mesh.position.size(), first.mesh.position.size()) << name << " " << variant;
        EXPECT_EQ(again.stats.rms_edge_error, first.stats.rms_edge_error) << name << " " << variant;
        EXPECT_EQ(again.mesh.position, first.mesh.position) << name << " " << variant;
      }
    }
  }
}

// Pinned vertices (the fold pins the scene's anchors) stay where they are; unpinned, the same
// vertex moves.
TEST(Polish, PinnedVerticesStay) {
  const ExampleScene ex = make_example("compressed", 48);
  const FoldResult G = fold(ex.scene, quiet());
  std::vector<char> boundary(G.mesh.position.size(), 0);
  for (size_t e = 0; e < G.mesh.edges.size(); ++e)
    if (G.mesh.edge_class[e] == EdgeClass::Boundary) boundary[G.mesh.edges[e][0]] = boundary[G.mesh.edges[e][1]] = 1;
  FoldMesh free_run = G.mesh;
  polish_mesh(free_run, quiet());
  int moved = -1;  // an inner vertex the polish moves
  for (size_t v = 0; v < G.mesh.position.size() && moved < 0; ++v)
    if (!boundary[v] && (free_run.position[v] - G.mesh.position[v]).norm() > 1e-6) moved = int(v);
  ASSERT_GE(moved, 0);
  FoldMesh pinned_run = G.mesh;
  polish_mesh(pinned_run, quiet(), {moved});
  EXPECT_EQ(pinned_run.position[moved], G.mesh.position[moved]);
}
