// Simple polygons: segments inside a non-convex outline, and distances measured on the sheet.
#include <gtest/gtest.h>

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
