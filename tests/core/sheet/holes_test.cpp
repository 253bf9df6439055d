// Sheets with holes: validation against the outline and each other, the loop that joins them, and
// folds of exact isometries with holes. The frame and the annulus here are not among the examples
// (core/examples/holed_examples.cpp), and nothing was tuned on them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/geometry.h"
#include "core/sheet/holes.h"
#include "core/sheet/scene.h"

using namespace paperfold;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec2> circle(const Vec2& c, double r, int n, double turn = 0) {
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k) out.push_back(c + r * Vec2(std::cos(turn + 2 * kPi * k / n), std::sin(turn + 2 * kPi * k / n)));
  return out;
}

Scene with_holes(const std::vector<Vec2>& outline, const std::vector<std::vector<Vec2>>& holes,
                 const std::function<Vec3(const Vec2&)>& g) {
  Scene s;
  s.pattern = outline;
  for (const Vec2& p : outline) s.contour.push_back(g(p));
  for (const auto& h : holes) {
    Hole hole{h, {}};
    for (const Vec2& p : h) hole.contour.push_back(g(p));
    s.holes.push_back(hole);
  }
  return s;
}

// Largest distance from the mesh to the truth at the same pattern point, over the diagonal: at each
// triangle's corners, edge midpoints and centroid (a flat triangle on a curved truth is off it
// inside, though its corners are on it).
double worst_distance(const FoldMesh& M, const std::function<Vec3(const Vec2&)>& g) {
  Eigen::AlignedBox2d box;
  for (const Vec2& p : M.pattern) box.extend(p);
  double worst = 0;
  const double w[7][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}, {1 / 3.0, 1 / 3.0, 1 / 3.0}};
  for (const Tri& t : M.triangles)
    for (const auto& b : w) {
      const Vec2 p = b[0] * M.pattern[t[0]] + b[1] * M.pattern[t[1]] + b[2] * M.pattern[t[2]];
      const Vec3 x = b[0] * M.position[t[0]] + b[1] * M.position[t[1]] + b[2] * M.position[t[2]];
      worst = std::max(worst, (x - g(p)).norm());
    }
  return worst / box.diagonal().norm();
}

std::string code_of(const Validation& v) { return v.errors.empty() ? std::string() : v.errors[0].code; }

const std::vector<Vec2> kUnit{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
const auto kFlat = [](const Vec2& p) { return Vec3(p.x(), p.y(), 0); };

}  // namespace

TEST(Holes, ValidationNamesTheHoleAndWhatIsWrong) {
  const FoldOptions o;
  const auto code = [&](const std::vector<std::vector<Vec2>>& holes) { return code_of(validate_scene(with_holes(kUnit, holes, kFlat), o)); };
  EXPECT_EQ(code({circle({0.5, 0.5}, 0.2, 8)}), "");
  EXPECT_EQ(code({circle({0.9, 0.5}, 0.2, 8)}), "hole_outside");                            // a point beyond the outline
  EXPECT_EQ(code({{{0.2, 0.2}, {0.8, 0.2}}}), "bad_hole");
  EXPECT_EQ(code({circle({0.3, 0.5}, 0.15, 8), circle({0.5, 0.5}, 0.15, 8)}), "holes_cross");
  EXPECT_EQ(code({circle({0.5, 0.5}, 0.3, 8), circle({0.5, 0.5}, 0.1, 8)}), "holes_cross");  // one inside the other
  EXPECT_EQ(code({{{0.2, 0.2}, {0.7, 0.6}, {0.7, 0.2}, {0.2, 0.5}}}), "self_intersecting");
  // An edge across a concave outline, both its ends inside.
  const std::vector<Vec2> u{{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 0.8}, {1, 0.8}, {1, 2}, {0, 2}};
  EXPECT_EQ(code_of(validate_scene(with_holes(u, {{{0.5, 1.5}, {2.5, 1.5}, {1.5, 0.4}}}, kFlat), o)), "hole_outside");
  // Messages name the hole.
  const Validation v = validate_scene(with_holes(kUnit, {circle({0.5, 0.5}, 0.1, 6), circle({0.9, 0.5}, 0.2, 8)}, kFlat), o);
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.errors[0].text.find("holes[1]"), std::string::npos) << v.errors[0].text;
}

TEST(Holes, TheJoinedLoopWalksEveryHoleOnceAndEachBridgeTwice) {
  const Scene s = with_holes({{0, 0}, {4, 0}, {4, 2}, {0, 2}}, {circle({1, 1}, 0.4, 7), circle({3, 1}, 0.4, 5)}, kFlat);
  const std::vector<Vec2> P = all_pattern_points(s);
  const JoinedBorder J = join_holes(P, all_contour_points(s), 4, {7, 5}, 1e-4);
  ASSERT_EQ(J.bridges.size(), 2u);
  EXPECT_EQ(J.loop.size(), 4u + 7 + 5 + 2 * 2);
  std::vector<int> seen(P.size(), 0);
  for (int id : J.loop) ++seen[id];
  for (size_t id = 0; id < P.size(); ++id) {
    const bool bridged = id == size_t(J.bridges[0][0]) || id == size_t(J.bridges[0][1]) || id == size_t(J.bridges[1][0]) ||
                         id == size_t(J.bridges[1][1]);
    EXPECT_EQ(seen[id], bridged ? 2 : 1) << "point " << id;
  }
  int bridge_edges = 0;
  for (char c : J.on_contour) bridge_edges += !c;
  EXPECT_EQ(bridge_edges, 4);
  // The loop's area is the sheet's: the outline's less the holes'.
  std::vector<Vec2> loop;
  for (int id : J.loop) loop.push_back(P[id]);
  EXPECT_NEAR(signed_area(loop), 8 - std::abs(signed_area(s.holes[0].pattern)) - std::abs(signed_area(s.holes[1].pattern)), 1e-12);
}

TEST(Holes, AFrameFoldedAlongALineAcrossItsHoleIsExact) {
  // Held out: a triangle with a pentagonal hole, folded 120 degrees along a line through the hole.
  const Vec2 o(0.2, 0.0), d = Vec2(0.5, 1).normalized();
  const auto g = [o, d](const Vec2& p) {
    const Vec2 r = p - o;
    const double along = r.dot(d), off = cross2(d, r);
    if (off <= 0) return Vec3(p.x(), p.y(), 0);
    const Vec2 foot = o + along * d, n(-d.y(), d.x());
    const double a = 120 * kPi / 180;
    return Vec3(foot.x() + off * std::cos(a) * n.x(), foot.y() + off * std::cos(a) * n.y(), off * std::sin(a));
  };
  const std::vector<Vec2> tri{{-1.5, -0.5}, {2.5, -0.5}, {0.5, 2.6}}, pent = circle({0.55, 0.6}, 0.45, 5, 0.3);
  const auto crossings = [&](const std::vector<Vec2>& poly) {
    std::vector<Vec2> out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
      const double sa = cross2(d, a - o), sb = cross2(d, b - o);
      if ((sa < 0) != (sb < 0)) out.push_back(a + (b - a) * (sa / (sa - sb)));
    }
    return out;
  };
  for (int n : {64, 256}) {
    const Scene s = with_holes(sample_boundary(tri, crossings(tri), n), {sample_boundary(pent, crossings(pent), n / 3)}, g);
    const FoldResult R = fold(s, FoldOptions{});
    ASSERT_TRUE(R.ok) << R.errors[0].text;
    EXPECT_LT(R.stats.max_rel_edge_error, 1e-9) << n;
    EXPECT_LT(worst_distance(R.mesh, g), 1e-9) << n;
    EXPECT_EQ(R.self_intersections, 0);
  }
}

TEST(Holes, AnAnnulusOnACylinderAndOneOnAConeStayNearTheirTruths) {
  // Held out: a disk with an off-centre round hole rolled on a cylinder, and a cone's annular band.
  const double R = 0.9;
  const auto cylinder = [R](const Vec2& p) { return Vec3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); };
  const double s = std::sin(40 * kPi / 180), c = std::cos(40 * kPi / 180);
  const auto cone = [s, c](const Vec2& p) {
    const double r = p.norm(), th = std::atan2(p.y(), p.x()) / s;
    return Vec3(r * s * std::cos(th), r * s * std::sin(th), r * c);
  };
  for (int n : {64, 256}) {
    for (int which = 0; which < 2; ++which) {
      const Scene sc = which == 0 ? with_holes(circle({0, 0}, 1.2, n), {circle({0.3, 0.1}, 0.4, n / 3)}, cylinder)
                                  : with_holes(circle({2.2, 0}, 0.8, n), {circle({2.1, 0.05}, 0.3, n / 3)}, cone);
      const auto& g = which == 0 ? std::function<Vec3(const Vec2&)>(cylinder) : std::function<Vec3(const Vec2&)>(cone);
      const FoldResult Rz = fold(sc, FoldOptions{});
      ASSERT_TRUE(Rz.ok) << Rz.errors[0].text;
      EXPECT_LT(Rz.stats.max_rel_edge_error, n == 64 ? 0.01 : 0.002) << which << " at " << n;
      EXPECT_LT(worst_distance(Rz.mesh, g), n == 64 ? 0.01 : 0.003) << which << " at " << n;
      EXPECT_NEAR(Rz.stats.area_ratio, 1, 0.005) << which << " at " << n;
      EXPECT_EQ(Rz.self_intersections, 0) << which << " at " << n;
    }
  }
}

TEST(Holes, TheExamplesWithHolesFoldNearTheirTruths) {
  for (const std::string& name : holed_example_names()) {
    const ExampleScene ex = make_example(name, 256);
    const FoldResult R = fold(ex.scene, FoldOptions{});
    ASSERT_TRUE(R.ok) << name;
    EXPECT_LT(R.stats.max_rel_edge_error, 1e-3) << name;
    EXPECT_LT(worst_distance(R.mesh, ex.truth), 3e-3) << name;
  }
}

TEST(Holes, TheirPointsCountTowardsMaxPoints) {
  FoldOptions o;
  o.max_points = 10;
  const Scene s = with_holes(kUnit, {circle({0.5, 0.5}, 0.2, 8)}, kFlat);
  const Validation v = validate_scene(s, o);
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.errors[0].code, "too_many_points");
  o.max_points = 12;
  EXPECT_TRUE(validate_scene(s, o).ok());
}
