// A flat crease pattern folded by its angles alone: hinges from border to border, valleys up.
#include <gtest/gtest.h>

#include <numbers>

#include "core/creases/crease_angles.h"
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
}  // namespace

TEST(CreaseAngles, HingesTurnByTheirAnglesValleysUpMountainsDown) {
  // A 4 x 1 strip: a valley at x = 1 and a mountain at x = 3, both 90 degrees; point 0 at (0, 0) stays.
  Scene s = flat({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, 40);
  s.creases.push_back({{{1, 0}, {1, 1}}, 'V', 90});
  s.creases.push_back({{{3, 0}, {3, 1}}, 'M', 90});
  ASSERT_EQ(place_by_crease_angles(s), "");
  for (size_t i = 0; i < s.pattern.size(); ++i) {
    const Vec2 p = s.pattern[i];
    const Vec3 x = s.contour[i];
    // Up to the valley it stays; between the creases it is turned up about x = 1 (towards the front,
    // +z); beyond the mountain turned back down, parallel to the first panel and 2 above it.
    Vec3 want(p.x(), p.y(), 0);
    if (p.x() > 1 && p.x() <= 3) want = Vec3(1, p.y(), p.x() - 1);
    if (p.x() > 3) want = Vec3(1 + (p.x() - 3), p.y(), 2);
    EXPECT_NEAR((x - want).norm(), 0, 1e-12) << i;
  }
  // The sheet it gives folds exactly, its creases in their own assignments.
  const FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-12);
  EXPECT_EQ(R.prescribed_creases, 2);
}

TEST(CreaseAngles, ANonConvexSheetTurnsItsArmAndCreasesMeetingInsideAreRefused) {
  Scene u = flat({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 0.8}, {1, 0.8}, {1, 2}, {0, 2}}, 60);
  u.creases.push_back({{{0, 1.4}, {1, 1.4}}, 'M', 60});
  ASSERT_EQ(place_by_crease_angles(u), "");
  for (size_t i = 0; i < u.pattern.size(); ++i) {
    if (u.pattern[i].y() > 1.4 + 1e-9 && u.pattern[i].x() < 1.5) {
      EXPECT_LT(u.contour[i].z(), -1e-9) << "the left arm's tip turns down";
    }
    if (u.pattern[i].x() > 1.5) {
      EXPECT_EQ(u.contour[i].z(), 0);
    }
  }
  Scene x = flat({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 24);
  x.creases.push_back({{{0, 1}, {2, 1}}, 'V', 90});
  x.creases.push_back({{{1, 0}, {1, 2}}, 'M', 90});
  const std::vector<Vec3> before = x.contour;
  const std::string why = place_by_crease_angles(x);
  EXPECT_NE(why.find("meet inside the sheet at (1, 1)"), std::string::npos) << why;
  EXPECT_EQ(x.contour, before) << "left as it was";
}
