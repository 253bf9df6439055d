// Mesh invariants after every level of every example scene: a manifold disk (with the scene's
// holes), consistently oriented, no degenerate triangles, every fold polyline present as mesh edges.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"
#include "core/sheet/scene.h"
#include "core/sheet/cuts.h"
#include "support/truth.h"

using namespace paperfold;

class EveryScene : public ::testing::TestWithParam<std::string> {};

namespace {
// The inner border loops of a scene (holes, every piece's, and cuts inside the sheet) and its pieces.
int inner_loops(const Scene& s) {
  int n = int(s.holes.size());
  for (const Piece& p : s.pieces) n += int(p.holes.size());
  for (const CutPoints& c : cut_points(s)) n += c.mouth_edge < 0;
  return n;
}
int pieces_of(const Scene& s) { return 1 + int(s.pieces.size()); }
}  // namespace

TEST_P(EveryScene, EveryLevelIsAWellFormedFoldAlignedDisk) {
  ExampleScene ex = make_example(GetParam(), 48);
  FoldOptions o;
  FoldResult R = fold(ex.scene, o);
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  for (int level = 0; level <= R.depth; ++level) {
    FoldMesh M = level == R.depth ? R.mesh : mesh_at_level(R.tree, level, o);
    EXPECT_EQ(test_support::mesh_invariant_problem(M, inner_loops(ex.scene), pieces_of(ex.scene)), "") << GetParam() << " level " << level;
    EXPECT_EQ(test_support::fold_edges_problem(R.tree, M, level), "") << GetParam() << " level " << level;
    for (size_t i = 0; i < ex.scene.contour.size(); ++i) ASSERT_EQ(M.position[i], ex.scene.contour[i]);
  }
  // Level 0 has no fold edges but a cut's first splits (of level 0); the full mesh has every split's fold.
  FoldMesh L0 = mesh_at_level(R.tree, 0, o);
  for (int s : L0.edge_split) EXPECT_TRUE(s == -1 || R.tree.splits[s].level == 0) << GetParam() << " split " << s;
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
  EXPECT_EQ(test_support::mesh_invariant_problem(R.mesh, inner_loops(ex.scene), pieces_of(ex.scene)), "");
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
  // Each piece as a sheet of its own (the scene's outline is the first).
  std::vector<Scene> sheets{ex.scene};
  for (const Piece& p : ex.scene.pieces) sheets.push_back(Scene{"", p.pattern, p.contour, p.holes});
  double area = 0;
  Eigen::AlignedBox2d box;
  for (const Scene& sh : sheets) {
    area += std::abs(signed_area(sh.pattern));
    for (const Hole& h : sh.holes) area -= std::abs(signed_area(h.pattern));
    for (const Vec2& p : sh.pattern) box.extend(p);
  }
  const double tol = 1e-7 * box.diagonal().norm();
  // On the sheet: inside a piece's outline and outside its holes.
  const auto on_sheet = [&](const Vec2& p) {
    for (const Scene& sh : sheets) {
      if (point_in_polygon(sh.pattern, p, 0.0) <= 0) continue;
      bool in_hole = false;
      for (const Hole& h : sh.holes) in_hole |= point_in_polygon(h.pattern, p, 0.0) >= 0;
      if (!in_hole) return true;
    }
    return false;
  };
  for (size_t k = 0; k < T.splits.size(); ++k) {
    const Split& S = T.splits[k];
    std::vector<Vec2> region;
    for (int id : T.regions[S.region].boundary) region.push_back(T.pattern[id]);
    const Vec2 a = T.pattern[S.polyline.front()], b = T.pattern[S.polyline.back()];
    EXPECT_TRUE(segment_inside(region, a, b, tol)) << GetParam() << ": split " << k << " leaves its region";
    bool inside = false;
    for (const Scene& sh : sheets) {
      if (!segment_inside(sh.pattern, a, b, tol)) continue;
      inside = true;
      for (const Hole& h : sh.holes)
        EXPECT_FALSE(segment_meets_border(h.pattern, a, b, tol)) << GetParam() << ": split " << k << " crosses a hole";
    }
    EXPECT_TRUE(inside) << GetParam() << ": split " << k << " leaves the sheet";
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
