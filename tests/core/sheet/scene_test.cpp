// One test per bad-input class: the message names the problem and the index.
#include <gtest/gtest.h>

#include "core/fold.h"
#include "core/sheet/scene.h"

using namespace paperfold;

namespace {
Scene square() {
  Scene s;
  s.pattern = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  s.contour = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  return s;
}
Message first_error(const Scene& s) {
  FoldResult R = fold(s, FoldOptions{});
  EXPECT_FALSE(R.ok);
  EXPECT_TRUE(R.mesh.triangles.empty()) << "no mesh for a rejected scene";
  return R.errors.empty() ? Message{} : R.errors[0];
}
}  // namespace

TEST(BadInput, FewerThanThreePoints) {
  Scene s = square();
  s.pattern.resize(2);
  s.contour.resize(2);
  auto m = first_error(s);
  EXPECT_EQ(m.code, "too_few_points");
  EXPECT_NE(m.text.find("2 points"), std::string::npos) << m.text;
}

TEST(BadInput, CountsDiffer) {
  Scene s = square();
  s.contour.pop_back();
  auto m = first_error(s);
  EXPECT_EQ(m.code, "count_mismatch");
  EXPECT_NE(m.text.find("4 points but the contour has 3"), std::string::npos) << m.text;
}

TEST(BadInput, NonFiniteNumbers) {
  Scene s = square();
  s.contour[2].z() = std::numeric_limits<double>::quiet_NaN();
  auto m = first_error(s);
  EXPECT_EQ(m.code, "non_finite");
  EXPECT_EQ(m.index, 2);
  EXPECT_NE(m.text.find("contour point 2"), std::string::npos) << m.text;
  s = square();
  s.pattern[1].x() = std::numeric_limits<double>::infinity();
  EXPECT_NE(first_error(s).text.find("pattern point 1"), std::string::npos);
}

TEST(BadInput, HugeCoordinates) {
  Scene s = square();
  s.pattern[3].y() = 1e300;
  auto m = first_error(s);
  EXPECT_EQ(m.code, "too_large");
  EXPECT_EQ(m.index, 3);
}

TEST(BadInput, RepeatedConsecutivePoints) {
  Scene s = square();
  s.pattern.insert(s.pattern.begin() + 2, Vec2(1, 0));
  s.contour.insert(s.contour.begin() + 2, Vec3(1, 0, 0));
  auto m = first_error(s);
  EXPECT_EQ(m.code, "repeated_point");
  EXPECT_NE(m.text.find("pattern points 1 and 2"), std::string::npos) << m.text;
}

TEST(BadInput, CollinearPattern) {
  Scene s;
  s.pattern = {{0, 0}, {1, 0}, {2, 0}};
  s.contour = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(first_error(s).code, "zero_area");
}

TEST(BadInput, SelfIntersectingPattern) {
  Scene s = square();
  std::swap(s.pattern[1], s.pattern[2]);  // a bow tie
  auto m = first_error(s);
  EXPECT_EQ(m.code, "self_intersecting");
  EXPECT_NE(m.text.find("crosses edge"), std::string::npos) << m.text;
}

TEST(GoodInput, NonConvexPatternIsAccepted) {
  Scene s;
  s.pattern = {{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}};
  s.contour = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 0.5, 0}, {0, 2, 0}};
  Validation v = validate_scene(s, FoldOptions{});
  EXPECT_TRUE(v.ok()) << v.errors[0].text;
}

TEST(BadInput, AnOutlineDoublingBackOnItselfIsSelfIntersecting) {
  Scene s;
  s.pattern = {{0, 0}, {2, 0}, {1, 0}, {1, 1}};  // 0 -> 2 -> back to 1 along the same line
  s.contour = {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  auto m = first_error(s);
  EXPECT_EQ(m.code, "self_intersecting");
  EXPECT_NE(m.text.find("edge 0-1 doubles back over edge 1-2"), std::string::npos) << m.text;
}

TEST(BadInput, AnOutlineTouchingItselfAtAPointIsSelfIntersecting) {
  Scene s;  // two squares meeting at one corner: not a simple polygon
  s.pattern = {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}};
  s.contour.clear();
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  EXPECT_EQ(first_error(s).code, "self_intersecting");
}

TEST(GoodInput, ANotchFarBelowThePatternsSizeIsNoConcaveCorner) {
  // A square whose bottom edge has a point pushed in by 1e-10 of the diagonal: accepted, and folded
  // like the square (the point counts as on the edge).
  Scene s;
  s.pattern = {{0, 0}, {1, 1e-10}, {2, 0}, {2, 2}, {0, 2}};
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), 0, p.y());
  FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-9);
}

TEST(GoodInput, CollinearNeighboursAndTouchingContourAreAccepted) {
  Scene s;
  s.pattern = {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
  s.contour = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  FoldResult R = fold(s, FoldOptions{});
  EXPECT_TRUE(R.ok) << (R.errors.empty() ? "" : R.errors[0].text);
  Scene t = square();
  t.contour[2] = Vec3(0, 0, 0);  // folded along the diagonal 1-3: corner 2 lands on corner 0
  FoldResult R2 = fold(t, FoldOptions{});
  EXPECT_TRUE(R2.ok) << (R2.errors.empty() ? "" : R2.errors[0].text);
}

TEST(BadInput, StretchedContourEdgeIsAWarningNamingTheWorstEdge) {
  Scene s = square();
  s.contour[2] = Vec3(1.5, 1.2, 0);  // edges 1-2 and 2-3 stretched, 2-3 the most
  FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok);
  ASSERT_FALSE(R.warnings.empty());
  EXPECT_EQ(R.warnings[0].code, "stretched_edge");
  EXPECT_NE(R.warnings[0].text.find("contour edge 2-3"), std::string::npos) << R.warnings[0].text;
}

TEST(BadInput, OptionOutOfRange) {
  FoldOptions o;
  o.length_tolerance = -1;
  FoldResult R = fold(square(), o);
  ASSERT_FALSE(R.ok);
  EXPECT_NE(R.errors[0].text.find("length_tolerance"), std::string::npos);
}
