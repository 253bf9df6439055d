// Splitting compressed edges (core/mesh_edges): the polish's way of letting a too-short chord bend.
#include <gtest/gtest.h>

#include <cmath>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/mesh/mesh_edges.h"
#include "support/truth.h"

using namespace paperfold;

// On the compressed square (its bottom border 40 % short) every split edge becomes two halves that
// keep their pattern lengths; the mesh stays a valid disk, its folds stay chains of mesh edges and
// the contour points do not move.
TEST(MeshEdges, SplitHalvesKeepTheirLengthsAndTheFoldsStay) {
  const ExampleScene ex = make_example("compressed", 48);
  FoldOptions o;
  o.check_self_intersections = false;
  const FoldResult R = fold(ex.scene, o);
  FoldMesh M = R.mesh;
  const size_t before = M.position.size();
  EdgeSplitOptions s;
  s.max_edges = 20;
  const int split = split_compressed_edges(M, s, o.flat_angle_degrees);
  EXPECT_EQ(split, 20);
  ASSERT_EQ(M.position.size(), before + 20);
  EXPECT_EQ(test_support::mesh_invariant_problem(M), "");
  EXPECT_EQ(test_support::fold_edges_problem(R.tree, M, -1), "");
  for (size_t i = 0; i < ex.scene.contour.size(); ++i) EXPECT_EQ(M.position[i], ex.scene.contour[i]);
  int halves = 0;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    const int u = M.edges[e][0], v = M.edges[e][1];
    const int w = u >= int(before) ? u : (v >= int(before) ? v : -1);
    if (w < 0) continue;
    const int other = w == u ? v : u;
    // A half: its other end is one of the two ends of the edge that was split (the new point sits
    // at their pattern midpoint).
    const Vec2 mirrored = 2 * M.pattern[w] - M.pattern[other];
    bool half = false;
    for (size_t k = 0; k < before; ++k) half |= (M.pattern[k] - mirrored).norm() < 1e-12;
    if (!half) continue;
    ++halves;
    EXPECT_NEAR(M.edge_length[e], M.edge_pattern_length[e], 1e-12 * M.edge_pattern_length[e]) << e;
  }
  EXPECT_GE(halves, 40);
  // No edge is compressed by 40 % any more on the bottom border's split edges; the rest are untouched.
  EdgeSplitOptions none;
  none.min_strain = 0.99;
  EXPECT_EQ(split_compressed_edges(M, none, o.flat_angle_degrees), 0);
}

// Sub-edges of a prescribed crease keep its assignment, and a split edge on a fold stays on it.
TEST(MeshEdges, SplitEdgesKeepTheirCreaseAndAssignment) {
  ExampleScene ex = make_example("creased-accordion", 48);
  FoldOptions o;
  o.check_self_intersections = false;
  const FoldResult R = fold(ex.scene, o);
  FoldMesh M = R.mesh;
  // Shorten the 3D sheet a little so that every edge is compressed, the creases' edges too.
  std::vector<Vec3> p = M.position;
  for (Vec3& x : p) x *= 0.99;
  reposition(M, p, o.flat_angle_degrees);
  EdgeSplitOptions s;
  s.max_edges = 1000;
  s.boundary = false;
  // No two splits in one triangle per call: the strips' long diagonals go first, the creases later.
  for (int round = 0; round < 4; ++round) ASSERT_GT(split_compressed_edges(M, s, o.flat_angle_degrees), 0);
  int assigned = 0, on_fold = 0;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    if (M.edge_assignment[e]) {
      ++assigned;
      EXPECT_TRUE(M.edge_class[e] == EdgeClass::Mountain || M.edge_class[e] == EdgeClass::Valley) << e;
      EXPECT_GE(M.edge_split[e], 0) << e;
    }
    on_fold += M.edge_split[e] >= 0;
  }
  int assigned_before = 0, on_fold_before = 0;
  for (size_t e = 0; e < R.mesh.edges.size(); ++e) assigned_before += R.mesh.edge_assignment[e] != 0, on_fold_before += R.mesh.edge_split[e] >= 0;
  EXPECT_GT(assigned, assigned_before);
  EXPECT_GT(on_fold, on_fold_before);
  EXPECT_EQ(test_support::mesh_invariant_problem(M), "");
}
