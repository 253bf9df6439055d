// The crumpled-sheet truths are what they claim: exact folded sheets (no chord stretches, each branch
// an isometry) with every fold they were made with, creased in many places, that do not pass through
// themselves; and their outlines fold into sound meshes.
#include <gtest/gtest.h>

#include "core/checks/self_intersection.h"
#include "core/fold.h"
#include "support/crumpled_truths.h"
#include "support/truth.h"

using namespace paperfold;
using namespace paperfold::testing;

TEST(CrumpledTruths, EachIsAnExactSheetCreasedInManyPlacesThatDoesNotPassThroughItself) {
  const std::vector<CurvedTruth> all = crumpled_truths();
  int held_out = 0;
  for (const CurvedTruth& t : all) {
    SCOPED_TRACE(t.name);
    held_out += t.held_out;
    EXPECT_FALSE(t.nested);
    EXPECT_GE(t.mirrors.size(), 6u);
    const IsometryCheck c = check_isometry(t, 100);
    EXPECT_LT(c.max_stretch, 1e-9);
    // A flat sheet's branches are rigid; a rolled one's chords fall short of their arcs on the grid's step.
    EXPECT_LT(c.max_same_branch_error, t.kind == "crumpled-flat" ? 1e-9 : 2e-3);
    EXPECT_GT(c.branches_seen, int(t.mirrors.size()) + 1) << "a later crease crosses an earlier one";
    EXPECT_EQ(find_self_intersections(truth_grid_mesh(t, 48)).pairs, 0);
    const ExampleScene ex = curved_truth_scene(t, 64);
    for (size_t i = 0; i < ex.scene.pattern.size(); ++i) EXPECT_LT((ex.scene.contour[i] - ex.truth(ex.scene.pattern[i])).norm(), 1e-12);
  }
  EXPECT_GE(held_out, 3);
}

// A crumpled outline folds into a sound sheet: a manifold disk whose folds are mesh edges, on the
// contour, with its mean edge error bounded (a bound on soundness, not the target: the bench's
// crumpled_outlines table gives the figures, 0.3-2.2 % on these at 64 points).
TEST(CrumpledTruths, TheirOutlinesFoldIntoSoundSheets) {
  for (const CurvedTruth& t : crumpled_truths()) {
    if (t.held_out) continue;
    SCOPED_TRACE(t.name);
    const ExampleScene ex = curved_truth_scene(t, 64);
    const FoldResult R = fold(ex.scene, FoldOptions{});
    ASSERT_TRUE(R.ok);
    EXPECT_EQ(test_support::mesh_invariant_problem(R.mesh), "");
    EXPECT_EQ(test_support::fold_edges_problem(R.tree, R.mesh, -1), "");
    for (size_t i = 0; i < ex.scene.contour.size(); ++i) EXPECT_LT((R.mesh.position[i] - ex.scene.contour[i]).norm(), 1e-9);
    EXPECT_LT(R.stats.mean_rel_edge_error, 0.03);
  }
}
