// Mesh invariants after every level of every example scene: a manifold disk (with the scene's
// holes), consistently oriented, no degenerate triangles, every fold polyline present as mesh edges.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"
#include "core/sheet/scene.h"
#include "support/truth.h"

using namespace paperfold;

class EveryScene : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScene, EveryLevelIsAWellFormedFoldAlignedDisk) {
  ExampleScene ex = make_example(GetParam(), 48);
  FoldOptions o;
  FoldResult R = fold(ex.scene, o);
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  for (int level = 0; level <= R.depth; ++level) {
    FoldMesh M = level == R.depth ? R.mesh : mesh_at_level(R.tree, level, o);
    EXPECT_EQ(test_support::mesh_invariant_problem(M, int(ex.scene.holes.size())), "") << GetParam() << " level " << level;
    EXPECT_EQ(test_support::fold_edges_problem(R.tree, M, level), "") << GetParam() << " level " << level;
    for (size_t i = 0; i < ex.scene.contour.size(); ++i) ASSERT_EQ(M.position[i], ex.scene.contour[i]);
  }
  // Level 0 has no fold edges; the full mesh has every split's fold.
  FoldMesh L0 = mesh_at_level(R.tree, 0, o);
  for (int s : L0.edge_split) EXPECT_EQ(s, -1);
  std::vector<char> seen(R.tree.splits.size(), 0);
  for (int s : R.mesh.edge_split)
    if (s >= 0) seen[s] = 1;
  for (size_t s = 0; s < seen.size(); ++s) EXPECT_TRUE(seen[s]) << "split " << s << " has no edge in the mesh";
}

TEST_P(EveryScene, UnrefinedMeshesAreWellFormedToo) {
  ExampleScene ex = make_example(GetParam(), 48);
  FoldOptions o;
  o.mesh_shape_bound = 0;
  FoldResult R = fold(ex.scene, o);
  ASSERT_TRUE(R.ok);
  EXPECT_EQ(test_support::mesh_invariant_problem(R.mesh, int(ex.scene.holes.size())), "");
  EXPECT_EQ(test_support::fold_edges_problem(R.tree, R.mesh, -1), "");
}

// Non-convex patterns included: every fold's pattern segment runs inside the region it splits
// (touching its border only at its ends), and every level's mesh covers exactly the pattern.
TEST_P(EveryScene, EverySplitRunsInsideItsRegionAndEveryLevelCoversThePattern) {
  ExampleScene ex = make_example(GetParam(), 48);
  FoldOptions o;
  FoldResult R = fold(ex.scene, o);
  ASSERT_TRUE(R.ok);
  const auto& T = R.tree;
  double area = std::abs(signed_area(ex.scene.pattern));
  for (const Hole& h : ex.scene.holes) area -= std::abs(signed_area(h.pattern));
  Eigen::AlignedBox2d box;
  for (const Vec2& p : ex.scene.pattern) box.extend(p);
  const double tol = 1e-7 * box.diagonal().norm();
  // On the sheet: inside the outline and outside every hole.
  const auto on_sheet = [&](const Vec2& p) {
    if (point_in_polygon(ex.scene.pattern, p, 0.0) <= 0) return false;
    for (const Hole& h : ex.scene.holes)
      if (point_in_polygon(h.pattern, p, 0.0) >= 0) return false;
    return true;
  };
  for (size_t k = 0; k < T.splits.size(); ++k) {
    const Split& S = T.splits[k];
    std::vector<Vec2> region;
    for (int id : T.regions[S.region].boundary) region.push_back(T.pattern[id]);
    const Vec2 a = T.pattern[S.polyline.front()], b = T.pattern[S.polyline.back()];
    EXPECT_TRUE(segment_inside(region, a, b, tol)) << GetParam() << ": split " << k << " leaves its region";
    EXPECT_TRUE(segment_inside(ex.scene.pattern, a, b, tol)) << GetParam() << ": split " << k << " leaves the sheet";
    for (const Hole& h : ex.scene.holes)
      EXPECT_FALSE(segment_meets_border(h.pattern, a, b, tol)) << GetParam() << ": split " << k << " crosses a hole";
    EXPECT_TRUE(on_sheet(0.5 * (a + b))) << GetParam() << ": split " << k << " runs through a hole";
  }
  for (int level = 0; level <= R.depth; ++level) {
    FoldMesh M = mesh_at_level(T, level, o);
    double covered = 0;
    for (const Tri& t : M.triangles) {
      covered += 0.5 * cross2(M.pattern[t[1]] - M.pattern[t[0]], M.pattern[t[2]] - M.pattern[t[0]]);
      const Vec2 c = (M.pattern[t[0]] + M.pattern[t[1]] + M.pattern[t[2]]) / 3.0;
      ASSERT_TRUE(on_sheet(c)) << GetParam() << " level " << level;
    }
    EXPECT_NEAR(covered, area, 1e-9 * area) << GetParam() << " level " << level;
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, EveryScene, ::testing::ValuesIn(example_names()), [](const auto& info) {
  std::string s = info.param;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
});

TEST(Levels, TreeRecordsEverySplit) {
  ExampleScene ex = make_example("accordion", 60);
  FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  for (const auto& s : R.tree.splits) {
    EXPECT_GE(s.level, 1);
    EXPECT_LE(s.level, R.depth);
    EXPECT_GE(s.polyline.size(), 2u);
    EXPECT_EQ(R.tree.regions[s.region].level + 1, s.level);
  }
  EXPECT_EQ(regions_at_level(R.tree, 0), std::vector<int>{0});
}
