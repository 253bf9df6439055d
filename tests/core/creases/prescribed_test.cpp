// Prescribed creases and anchors: splits taken first, their points placed, contradictions named.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <numbers>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "support/truth.h"

using namespace paperfold;

namespace {

bool warned(const FoldResult& R, const std::string& code) {
  return std::any_of(R.warnings.begin(), R.warnings.end(), [&](const Message& m) { return m.code == code; });
}

Scene flat_square(int n = 24) {
  Scene s;
  s.pattern = sample_boundary({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, {}, n);
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  return s;
}

}  // namespace

TEST(Prescribed, CreasesAreTakenFirstAndKeepTheirAssignmentAndAngle) {
  const ExampleScene ex = make_example("creased-accordion", 48);
  const FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_EQ(R.prescribed_creases, 4);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(R.tree.splits[k].kind, SplitKind::Prescribed) << "split " << k;
  EXPECT_EQ(R.anchor_error, 0);
  EXPECT_LT(test_support::truth_distance(R.mesh, ex.truth).max, 1e-9);
  for (size_t e = 0; e < R.mesh.edges.size(); ++e) {
    if (R.mesh.edge_class[e] != EdgeClass::Mountain && R.mesh.edge_class[e] != EdgeClass::Valley) continue;
    const double x = R.mesh.pattern[R.mesh.edges[e][0]].x();
    const int k = int(std::lround(x / 0.8)) - 1;
    ASSERT_GE(k, 0);
    EXPECT_EQ(R.mesh.edge_class[e], k % 2 == 0 ? EdgeClass::Valley : EdgeClass::Mountain);
    EXPECT_NEAR(std::abs(R.mesh.edge_dihedral[e]), ex.scene.creases[k].angle * std::numbers::pi / 180, 1e-12);
  }
  // Every level is a well-formed disk with the creases as mesh edges.
  for (int level = 0; level <= R.depth; ++level) {
    const FoldMesh M = mesh_at_level(R.tree, level, FoldOptions{});
    EXPECT_EQ(test_support::mesh_invariant_problem(M), "") << level;
    EXPECT_EQ(test_support::fold_edges_problem(R.tree, M, level), "") << level;
  }
}

// reposition() (the polish, animation frames) keeps a prescribed crease's assignment: on the sheet
// laid flat again the accordion's creases are still valleys and mountains, not flat edges.
TEST(Prescribed, AssignmentsSurviveRepositioning) {
  const ExampleScene ex = make_example("creased-accordion", 48);
  const FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  FoldMesh M = R.mesh;
  std::vector<Vec3> flat;
  for (const Vec2& p : M.pattern) flat.emplace_back(p.x(), p.y(), 0);
  reposition(M, flat, 1.0);
  int assigned = 0;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    if (!M.edge_assignment[e]) continue;
    ++assigned;
    const int k = int(std::lround(M.pattern[M.edges[e][0]].x() / 0.8)) - 1;
    ASSERT_GE(k, 0);
    EXPECT_EQ(M.edge_class[e], k % 2 == 0 ? EdgeClass::Valley : EdgeClass::Mountain) << e;
    EXPECT_NEAR(M.edge_dihedral[e], 0, 1e-12);
  }
  EXPECT_GE(assigned, 4);
  // Back at the folded positions, classes and angles are the fold's own again.
  reposition(M, R.mesh.position, 1.0);
  for (size_t e = 0; e < M.edges.size(); ++e) {
    EXPECT_EQ(M.edge_class[e], R.mesh.edge_class[e]) << e;
    EXPECT_NEAR(M.edge_dihedral[e], R.mesh.edge_dihedral[e], 1e-9) << e;
  }
}

TEST(Prescribed, CrossingCreasesMeetAtAPointPlacedOnTheStraighterOne) {
  // The square folded 90 degrees along one diagonal; the other diagonal is a flat facet line that
  // crosses it. The crossing is found, and placed on the folded diagonal (which keeps its length).
  Scene s;
  s.pattern = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const Vec3 axis = Vec3(1, 1, 0).normalized();
  auto g = [&](const Vec2& p) {
    const Vec3 q(p.x(), p.y(), 0);
    return p.x() - p.y() > 0 ? Vec3(Eigen::AngleAxisd(std::numbers::pi / 2, axis) * q) : q;
  };
  for (const Vec2& p : s.pattern) s.contour.push_back(g(p));
  s.creases.push_back({{{-1, -1}, {1, 1}}, 'V', 90});
  s.creases.push_back({{{1, -1}, {-1, 1}}, 'F', 0});
  const FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_EQ(R.prescribed_creases, 2);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-12);
  EXPECT_LT(test_support::truth_distance(R.mesh, g).max, 1e-12);
}

TEST(Prescribed, ASheetHeldAtFourInnerPointsFoldsInBoundedTimeWithItsError) {
  // The cylinder's contour and four interior points of it: anchors, each a mesh vertex exactly.
  ExampleScene ex = make_example("cylinder", 48);
  for (const Vec2& p : {Vec2(0.7, 0.4), Vec2(2.3, 0.4), Vec2(0.7, 0.8), Vec2(2.3, 0.8)})
    ex.scene.anchors.push_back({p, ex.truth(p)});
  const FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_LE(R.anchor_error, 1e-9 * 3.0);
  EXPECT_LT(R.time_ms, 5000);
  EXPECT_LT(R.stats.max_rel_edge_error, 0.01);
  EXPECT_LT(test_support::truth_distance(R.mesh, ex.truth).max, 5e-3);
  int anchored = 0;
  for (const Split& sp : R.tree.splits) anchored += sp.kind == SplitKind::Anchored;
  EXPECT_EQ(anchored, 4);
}

TEST(Prescribed, ContradictionsAreNamedNotHidden) {
  // An anchor lifted off a flat sheet: farther from the border than the sheet allows.
  Scene s = flat_square();
  s.anchors.push_back({Vec2(0, 0), Vec3(0, 0, 1.5)});
  FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_TRUE(warned(R, "stretched_anchor"));
  // A crease whose ends the contour pulls apart.
  s = flat_square();
  s.contour[0].x() -= 0.3;
  s.creases.push_back({{s.pattern[0], s.pattern[12]}, 'V', 30});
  R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_TRUE(warned(R, "contradicted_crease"));
  // A crease that ends inside the sheet, with no way on to the border: on a folded contour it is not
  // used; on the flat sheet (a crease pattern) it stays flat inside its facet. Both say so.
  s = flat_square();
  s.contour[0].z() += 1e-3;
  s.creases.push_back({{{-1, 0}, {0, 0}}, 'M', 90});
  R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_TRUE(warned(R, "creases_not_used"));
  EXPECT_EQ(R.prescribed_creases, 0);
  s.contour[0].z() -= 1e-3;
  R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_TRUE(warned(R, "crease_ends_inside"));
  EXPECT_EQ(R.prescribed_creases, 0);
}

TEST(Prescribed, BadCreasesAndAnchorsAreRefusedWithTheirIndex) {
  Scene s = flat_square();
  s.creases.push_back({{{-1, 0}, {1, 0}}, 'V', 90});
  s.creases.push_back({{{-1, 0}, {3, 0}}, 'V', 90});
  Validation v = validate_scene(s, FoldOptions{});
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.errors[0].code, "crease_outside");
  EXPECT_NE(v.errors[0].text.find("creases[1]"), std::string::npos) << v.errors[0].text;
  s.creases.pop_back();
  s.creases.push_back({{{0, 0}}, 'V', 90});
  EXPECT_EQ(validate_scene(s, FoldOptions{}).errors[0].code, "bad_crease");
  s.creases.back() = {{{0, -1}, {0, 1}}, 'Q', 90};
  EXPECT_EQ(validate_scene(s, FoldOptions{}).errors[0].code, "unknown_assignment");
  s.creases.pop_back();
  s.anchors.push_back({Vec2(2, 0), Vec3::Zero()});
  v = validate_scene(s, FoldOptions{});
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.errors[0].code, "anchor_outside");
  EXPECT_NE(v.errors[0].text.find("anchors[0]"), std::string::npos) << v.errors[0].text;
}

TEST(Prescribed, IgnoreCreasesFoldsFromTheBorderAlone) {
  const ExampleScene ex = make_example("creased-accordion", 48);
  FoldOptions o;
  o.ignore_creases = true;
  const FoldResult R = fold(ex.scene, o);
  ASSERT_TRUE(R.ok);
  EXPECT_EQ(R.prescribed_creases, 0);
  for (const Split& sp : R.tree.splits) EXPECT_NE(sp.kind, SplitKind::Prescribed);
}
