// Creases that run from border to border fold exactly by their angles alone (the crease solver at
// fold amount 1): valleys turn the far side toward the front, mountains away, and a non-convex
// sheet's arm turns about its crease.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/examples/examples.h"
#include "core/fold.h"

using namespace paperfold;

namespace {
Scene flat(const std::vector<Vec2>& corners, int n) {
  Scene s;
  s.pattern = sample_boundary(corners, {}, n);
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  return s;
}
FoldResult fold_fully(const Scene& s) {
  FoldOptions o;
  o.fold_amount = 1;
  return fold(s, o);
}
// The front normal of the mesh's piece holding pattern points p, q, r (counter-clockwise), and its
// point at p.
std::pair<Vec3, Vec3> plane_at(const FoldMesh& M, const Vec2& p, const Vec2& q, const Vec2& r) {
  auto at = [&](const Vec2& x) {
    for (size_t v = 0; v < M.pattern.size(); ++v)
      if ((M.pattern[v] - x).norm() < 1e-9) return M.position[v];
    ADD_FAILURE() << "no mesh vertex at (" << x.x() << ", " << x.y() << ")";
    return Vec3(Vec3::Zero());
  };
  const Vec3 a = at(p), b = at(q), c = at(r);
  return {(b - a).cross(c - a).normalized(), a};
}
}  // namespace

TEST(CreaseAngles, HingesTurnByTheirAnglesValleysUpMountainsDown) {
  // A 4 x 1 strip: a valley at x = 1 and a mountain at x = 3, both 90 degrees.
  Scene s = flat({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, 40);
  s.creases.push_back({{{1, 0}, {1, 1}}, 'V', 90});
  s.creases.push_back({{{3, 0}, {3, 1}}, 'M', 90});
  const FoldResult R = fold_fully(s);
  ASSERT_TRUE(R.ok);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-12);
  EXPECT_EQ(R.prescribed_creases, 2);
  // Up to the valley, the first panel; the middle one stands up from it toward its front, and the
  // last lies parallel to the first, 2 in front of it.
  const auto [n, o] = plane_at(R.mesh, {0, 0}, {1, 0}, {0, 1});
  for (size_t v = 0; v < R.mesh.pattern.size(); ++v) {
    const Vec2 p = R.mesh.pattern[v];
    const double h = n.dot(R.mesh.position[v] - o);
    const double want = p.x() <= 1 ? 0.0 : p.x() <= 3 ? p.x() - 1 : 2.0;
    EXPECT_NEAR(h, want, 1e-9) << v;
  }
}

TEST(CreaseAngles, ANonConvexSheetTurnsItsArmAndCreasesMeetingInsideFoldToo) {
  Scene u = flat({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 0.8}, {1, 0.8}, {1, 2}, {0, 2}}, 60);
  u.creases.push_back({{{0, 1.4}, {1, 1.4}}, 'M', 60});
  const FoldResult R = fold_fully(u);
  ASSERT_TRUE(R.ok);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-12);
  // The left arm's tip turns away from the front of the rest of the sheet, by 60 degrees.
  const auto [n, o] = plane_at(R.mesh, {0, 0}, {3, 0}, {3, 2});
  for (size_t v = 0; v < R.mesh.pattern.size(); ++v) {
    const Vec2 p = R.mesh.pattern[v];
    const double h = n.dot(R.mesh.position[v] - o);
    if (p.y() > 1.4 + 1e-9 && p.x() < 1.5) {
      EXPECT_NEAR(h, -(p.y() - 1.4) * std::sin(M_PI / 3), 1e-9) << v;
    }
    if (p.x() > 1.5 || p.y() < 1.4 - 1e-9) {
      EXPECT_NEAR(h, 0, 1e-9) << v;
    }
  }
  // Creases that meet inside the sheet fold as well (two straight lines: rigid along one of them
  // at a time, so the solver reports how it met the other).
  Scene x = flat({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 24);
  x.creases.push_back({{{0, 1}, {2, 1}}, 'V', 90});
  x.creases.push_back({{{1, 0}, {1, 2}}, 'M', 90});
  const FoldResult X = fold_fully(x);
  ASSERT_TRUE(X.ok);
  EXPECT_TRUE(X.crease_pattern.solved);
  EXPECT_LT(X.crease_pattern.report.max_edge_error, 1e-6);
}
