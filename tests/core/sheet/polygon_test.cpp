// Simple polygons: segments inside a non-convex outline, and distances measured on the sheet.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sheet/polygon.h"

using namespace paperfold;

namespace {
// A U: the notch between its arms runs from y = 0.8 to the top.
const std::vector<Vec2> kU{{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 0.8}, {1, 0.8}, {1, 2}, {0, 2}};
const std::vector<Vec2> kSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
constexpr double kTol = 1e-9;
}  // namespace

TEST(Polygon, ConvexityAllowsCollinearPointsAndSpotsAConcaveCorner) {
  EXPECT_TRUE(is_convex_polygon(kSquare, kTol));
  EXPECT_TRUE(is_convex_polygon({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}, kTol));
  EXPECT_TRUE(is_convex_polygon({{0, 0}, {0.5, 1e-12}, {1, 0}, {1, 1}, {0, 1}}, kTol));  // a notch under tol
  EXPECT_FALSE(is_convex_polygon(kU, kTol));
}

TEST(Polygon, PointsInsideOnTheBorderAndOutside) {
  EXPECT_EQ(point_in_polygon(kU, {0.5, 1.5}, kTol), 1);
  EXPECT_EQ(point_in_polygon(kU, {1.5, 1.5}, kTol), -1);  // in the notch
  EXPECT_EQ(point_in_polygon(kU, {1.5, 0.8}, kTol), 0);   // on the notch's bottom edge
  EXPECT_EQ(point_in_polygon(kU, {1.5, 0.4}, kTol), 1);
}

TEST(Polygon, ASegmentIsInsideOnlyWhenItTouchesTheBorderAtItsEndsAlone) {
  EXPECT_TRUE(segment_inside(kU, {0, 1.5}, {1, 1.5}, kTol));    // across the left arm
  EXPECT_FALSE(segment_inside(kU, {0, 1.5}, {3, 1.5}, kTol));   // across the notch: leaves the sheet
  EXPECT_FALSE(segment_inside(kU, {1, 2}, {2, 2}, kTol));       // over the notch, outside altogether
  EXPECT_TRUE(segment_inside(kU, {0, 0.4}, {3, 0.4}, kTol));    // under the notch
  EXPECT_FALSE(segment_inside(kU, {0, 0.8}, {3, 0.8}, kTol));   // along the notch's bottom edge
  EXPECT_TRUE(segment_inside(kU, {0, 0}, {2, 0.8}, kTol));     // corner to a concave corner, under the notch
  EXPECT_FALSE(segment_inside(kU, {0, 0}, {3, 0}, kTol));      // along an edge
  EXPECT_TRUE(segment_inside(kU, {0, 2}, {1, 0.8}, kTol));     // corner to the other concave corner
  EXPECT_FALSE(segment_inside(kU, {0, 2}, {2, 0}, kTol));      // crosses the notch's side at (1, 1)
  EXPECT_FALSE(segment_inside(kU, {0, 0}, {2, 1.6}, kTol));    // through the concave corner (1, 0.8)
}

TEST(Polygon, SheetDistanceGoesAroundTheNotch) {
  SheetDistance d(kU);
  EXPECT_FALSE(d.convex());
  EXPECT_NEAR(d({0.5, 1.5}, {0.5, 0.2}), 1.3, 1e-12);        // straight, on the sheet
  EXPECT_NEAR(d.between_vertices(6, 3), 1.2 + 1 + 1.2, 1e-12);  // tip to tip: down, across, up
  EXPECT_NEAR(d({1, 2}, {2, 2}), 3.4, 1e-12);
  // Along the border and through a concave corner count as on the sheet.
  EXPECT_NEAR(d.between_vertices(5, 4), 1.0, 1e-12);
  EXPECT_NEAR(d({0, 2}, {2, 0}), (Vec2(1, 0.8) - Vec2(0, 2)).norm() + (Vec2(2, 0) - Vec2(1, 0.8)).norm(), 1e-12);
  SheetDistance s(kSquare);
  EXPECT_TRUE(s.convex());
  EXPECT_NEAR(s({0, 0}, {1, 1}), std::sqrt(2.0), 1e-15);
}

namespace {
// A star of `arms` points with its edges sampled every `step`: many collinear border points, five
// concave corners, and chords that run inside, cross an arm or leave the sheet.
std::vector<Vec2> sampled_star(int arms, double step) {
  std::vector<Vec2> corners;
  for (int k = 0; k < 2 * arms; ++k) {
    const double r = k % 2 ? 0.45 : 1.5, a = 3.14159265358979 * k / arms;
    corners.push_back({r * std::cos(a), r * std::sin(a)});
  }
  std::vector<Vec2> out;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vec2 a = corners[k], b = corners[(k + 1) % corners.size()];
    const int n = std::max(1, int((b - a).norm() / step));
    for (int j = 0; j < n; ++j) out.push_back(a + (b - a) * (double(j) / n));
  }
  return out;
}
}  // namespace

TEST(Polygon, TheBorderIndexAnswersAsTheLinearTestsDo) {
  const std::vector<Vec2> star = sampled_star(5, 0.01);
  ASSERT_GT(star.size(), 500u);
  const BorderIndex index(star);
  const int n = int(star.size());
  int inside = 0, refused = 0;
  for (int i = 0; i < n; i += 7) {
    for (int j = i + 2; j < n; j += 11) {
      const Vec2 &a = star[i], &b = star[j];
      for (double clearance : {0.0, 0.003}) {
        int by = -1;
        const bool linear = segment_inside(star, a, b, kTol, clearance);
        ASSERT_EQ(index.segment_inside(a, b, kTol, clearance, &by), linear) << i << "-" << j;
        inside += linear;
        if (by >= 0) {  // the edge named refuses the segment again, alone
          EXPECT_FALSE(linear);
          EXPECT_TRUE(index.refuses(by, 0, a, b, kTol, clearance)) << i << "-" << j << " by " << by;
          ++refused;
        }
      }
      const Vec2 mid = 0.5 * (a + b), off = mid + Vec2(0.013, -0.007);
      for (const Vec2& p : {mid, off, a}) ASSERT_EQ(index.point_in_polygon(p, kTol), point_in_polygon(star, p, kTol));
    }
  }
  // Both kinds of answer were asked for.
  EXPECT_GT(inside, 100);
  EXPECT_GT(refused, 100);
}

TEST(Polygon, AChordLeavingAlongAStraightBorderIsNoGrazedCorner) {
  // From (0, 0) to the top edge at a shallow angle to the bottom edge: sampled bottom points lie
  // within the clearance of its middle, but none is a concave corner, so the chord is inside.
  std::vector<Vec2> strip;
  for (int k = 0; k <= 100; ++k) strip.push_back({0.1 * k, 0});
  strip.push_back({10, 1});
  strip.push_back({0, 1});
  EXPECT_TRUE(segment_inside(strip, {0, 0}, {10, 1}, kTol, 0.003));
  // A concave corner as near is still refused.
  const std::vector<Vec2> notched{{0, 0}, {5, 0}, {5.0, 0.49}, {5.2, 0}, {10, 0}, {10, 1}, {0, 1}};
  EXPECT_FALSE(segment_inside(notched, {0, 0}, {10, 1}, kTol, 0.003));
}
