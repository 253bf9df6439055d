// Sheets with cuts: validation of the cuts against the sheet and each other, and folds of exact
// isometries whose cut lips part: a flap cut from the border, an oblique slit, and a pop-up card
// with two parallel cuts inside the sheet. Nothing was tuned on these sheets.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "core/fold.h"
#include "core/sheet/cuts.h"
#include "core/sheet/scene.h"

using namespace paperfold;

namespace cuts_test {

// A map of the folded sheet, told which side of the cuts a pattern point is on by the triangle's
// centroid that holds it.
using SideMap = std::function<Vec3(const Vec2& p, const Vec2& centroid)>;

std::vector<Vec2> polyline(const std::vector<Vec2>& corners, int per_unit, bool closed) {
  std::vector<Vec2> out;
  const size_t m = closed ? corners.size() : corners.size() - 1;
  for (size_t i = 0; i < m; ++i) {
    const Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    const int steps = std::max(1, int(std::lround((b - a).norm() * per_unit)));
    for (int k = 0; k < steps; ++k) out.push_back(a + (b - a) * (double(k) / steps));
  }
  if (!closed) out.push_back(corners.back());
  return out;
}

// Largest distance from the mesh to the truth over the pattern's diagonal, at every triangle's
// corners, edge midpoints and centroid.
double worst_distance(const FoldMesh& M, const SideMap& g) {
  Eigen::AlignedBox2d box;
  for (const Vec2& p : M.pattern) box.extend(p);
  double worst = 0;
  const double w[7][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}, {1 / 3.0, 1 / 3.0, 1 / 3.0}};
  for (const Tri& t : M.triangles) {
    const Vec2 c = (M.pattern[t[0]] + M.pattern[t[1]] + M.pattern[t[2]]) / 3.0;
    for (const auto& b : w) {
      const Vec2 p = b[0] * M.pattern[t[0]] + b[1] * M.pattern[t[1]] + b[2] * M.pattern[t[2]];
      const Vec3 x = b[0] * M.position[t[0]] + b[1] * M.position[t[1]] + b[2] * M.position[t[2]];
      worst = std::max(worst, (x - g(p, c)).norm());
    }
  }
  return worst / box.diagonal().norm();
}

// The scene of an outline and cuts placed by a truth; `left_of(cut)` is a point just left of it.
Scene placed(const std::vector<Vec2>& outline, const std::vector<std::vector<Vec2>>& cuts, const SideMap& g) {
  Scene s;
  s.pattern = outline;
  for (const Vec2& p : outline) s.contour.push_back(g(p, p));
  for (const auto& c : cuts) {
    Cut cut{c, {}, {}};
    for (size_t k = 0; k < c.size(); ++k) {
      const Vec2 d = (c[std::min(k + 1, c.size() - 1)] - c[k == c.size() - 1 ? k - 1 : k]).normalized();
      const Vec2 n(-d.y(), d.x());
      cut.left.push_back(g(c[k], c[k] + 1e-6 * n));
      cut.right.push_back(g(c[k], c[k] - 1e-6 * n));
    }
    s.cuts.push_back(cut);
  }
  return s;
}

// A flap cut from the left edge along y = 0.5 to x = 0.6, turned up 70° about the line x = 0.6.
Vec3 flap(const Vec2& p, const Vec2& side) {
  const double t = 70 * std::numbers::pi / 180;
  if (side.x() < 0.6 && side.y() > 0.5) return Vec3(0.6 - (0.6 - p.x()) * std::cos(t), p.y(), (0.6 - p.x()) * std::sin(t));
  return Vec3(p.x(), p.y(), 0);
}
Scene flap_scene(int per_unit) {
  // The outline's points skip the mouth (0, 0.5): a cut opens inside an edge.
  std::vector<Vec2> outline = polyline({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0.55}}, per_unit, false);
  outline.push_back({0, 0.45});
  return placed(outline, {polyline({{0, 0.5}, {0.6, 0.5}}, per_unit, false)}, flap);
}

// A pop-up card: opened at 90° along x = 1, the strip between two cuts (y = 0.35 and 0.65, x from
// 0.7 to 1.3) folded out into a step.
Vec3 popup(const Vec2& p, const Vec2& side) {
  const bool strip = side.y() > 0.35 && side.y() < 0.65 && side.x() > 0.7 && side.x() < 1.3;
  if (strip) return p.x() <= 1 ? Vec3(0.7, p.y(), p.x() - 0.7) : Vec3(0.7 + (p.x() - 1), p.y(), 0.3);
  return p.x() <= 1 ? Vec3(p.x(), p.y(), 0) : Vec3(1, p.y(), p.x() - 1);
}
Scene popup_scene(int per_unit) {
  const std::vector<Vec2> outline = polyline({{0, 0}, {2, 0}, {2, 1}, {0, 1}}, per_unit, true);
  std::vector<std::vector<Vec2>> cuts;
  for (const double y : {0.35, 0.65}) cuts.push_back({{0.7, y}, {0.85, y}, {1.0, y}, {1.15, y}, {1.3, y}});
  return placed(outline, cuts, popup);
}

std::string code_of(const Validation& v) { return v.errors.empty() ? std::string() : v.errors[0].code; }

}  // namespace cuts_test

TEST(Cuts, ValidationNamesTheCutAndWhatIsWrong) {
  using namespace cuts_test;
  const FoldOptions o;
  EXPECT_TRUE(validate_scene(flap_scene(10), o).ok());
  EXPECT_TRUE(validate_scene(popup_scene(10), o).ok());
  auto with = [](const std::vector<Vec2>& cut) {
    Scene s = flap_scene(10);
    s.cuts = {{cut, std::vector<Vec3>(cut.size(), Vec3::Zero()), std::vector<Vec3>(cut.size(), Vec3::Zero())}};
    for (size_t k = 0; k < cut.size(); ++k) s.cuts[0].left[k] = s.cuts[0].right[k] = Vec3(cut[k].x(), cut[k].y(), 0);
    return s;
  };
  EXPECT_EQ(cuts_test::code_of(validate_scene(with({{0.2, 0.2}}), o)), "bad_cut");
  EXPECT_EQ(cuts_test::code_of(validate_scene(with({{0, 0.2}, {0.4, 0.2}}), o)), "");
  EXPECT_EQ(cuts_test::code_of(validate_scene(with({{0, 0}, {0.4, 0.2}}), o)), "cut_at_corner");
  EXPECT_EQ(cuts_test::code_of(validate_scene(with({{0.2, 0.2}, {1.4, 0.2}}), o)), "cut_outside");
  EXPECT_EQ(cuts_test::code_of(validate_scene(with({{0.2, 0.2}, {0.5, 0.2}, {0.5, 0.5}, {0.3, 0.1}}), o)), "cuts_cross");
  Scene two = popup_scene(10);
  two.cuts[1].pattern = {{0.8, 0.2}, {0.8, 0.5}};
  two.cuts[1].left.resize(2), two.cuts[1].right.resize(2);
  const Validation v = validate_scene(two, o);
  ASSERT_EQ(cuts_test::code_of(v), "cuts_cross");
  EXPECT_NE(v.errors[0].text.find("cuts[0] and cuts[1]"), std::string::npos) << v.errors[0].text;
  Scene lips = flap_scene(10);
  lips.cuts[0].right.pop_back();
  EXPECT_EQ(cuts_test::code_of(validate_scene(lips, o)), "count_mismatch");
  Scene creased = flap_scene(10);
  creased.creases.push_back({{{0.8, 0}, {0.8, 1}}, 'V', 90});
  // Placed creases on a cut sheet fold as a crease sheet laid out where the scene places its points
  // (a folded frame's): this crease runs between two contour points, so every point is placed.
  EXPECT_EQ(cuts_test::code_of(validate_scene(creased, o)), "");
  FoldResult R = fold(creased, o);
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  for (size_t i = 0; i < creased.contour.size(); ++i) EXPECT_EQ(R.mesh.position[i], creased.contour[i]) << i;
  // A crease point inside the sheet with no anchor is placed nowhere: refused.
  creased.creases.back().pattern = {{0.8, 0}, {0.8, 0.4}};
  R = fold(creased, o);
  ASSERT_FALSE(R.ok);
  EXPECT_EQ(R.errors[0].code, "cuts_unsupported");
}

TEST(Cuts, AFlapCutFromTheBorderTurnsUpAndItsLipsPart) {
  using namespace cuts_test;
  for (const int per_unit : {10, 40}) {
    const Scene s = flap_scene(per_unit);
    const FoldResult R = fold(s, FoldOptions{});
    ASSERT_TRUE(R.ok) << R.errors[0].text;
    EXPECT_TRUE(R.warnings.empty()) << R.warnings[0].text;
    EXPECT_LT(R.stats.max_rel_edge_error, 1e-9) << per_unit;
    EXPECT_LT(cuts_test::worst_distance(R.mesh, flap), 1e-9) << per_unit;
    EXPECT_NEAR(R.stats.area_pattern, 1, 1e-12);
    // Each lip point is a vertex of its own, where its lip is (the tip where they meet).
    const Cut& c = s.cuts[0];
    for (size_t k = 0; k < c.pattern.size(); ++k)
      for (const Vec3& x : {c.left[k], c.right[k]}) {
        bool found = false;
        for (size_t v = 0; v < R.mesh.position.size(); ++v)
          found |= (R.mesh.pattern[v] - c.pattern[k]).norm() < 1e-12 && (R.mesh.position[v] - x).norm() < 1e-12;
        EXPECT_TRUE(found) << per_unit << " point " << k;
      }
    EXPECT_GT((c.left[0] - c.right[0]).norm(), 0.4);  // the lips part at the mouth
    EXPECT_EQ(R.self_intersections, 0);
  }
}

TEST(Cuts, AnObliqueSlitsFlapTurnsDownAboutTheLineThroughItsTip) {
  using namespace cuts_test;
  // A slit from the left edge at y = 0.3 rising to its tip at (0.5, 0.55); the part above it and
  // left of x = 0.5 turns 110° down about x = 0.5.
  const auto g = [](const Vec2& p, const Vec2& side) -> Vec3 {
    const double t = 110 * std::numbers::pi / 180;
    const bool above = side.x() < 0.5 && side.y() > 0.3 + 0.5 * side.x();
    if (above) return Vec3(0.5 - (0.5 - p.x()) * std::cos(t), p.y(), -(0.5 - p.x()) * std::sin(t));
    return Vec3(p.x(), p.y(), 0);
  };
  for (const int per_unit : {8, 32}) {
    std::vector<Vec2> outline = polyline({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0.375}}, per_unit, false);
    outline.push_back({0, 0.25});
    const Scene s = placed(outline, {polyline({{0, 0.3}, {0.5, 0.55}}, per_unit, false)}, g);
    const FoldResult R = fold(s, FoldOptions{});
    ASSERT_TRUE(R.ok) << R.errors[0].text;
    EXPECT_LT(R.stats.max_rel_edge_error, 1e-9) << per_unit;
    EXPECT_LT(cuts_test::worst_distance(R.mesh, g), 1e-9) << per_unit;
  }
}

TEST(Cuts, APopUpCardsStripBetweenTwoCutsFoldsOutIntoAStep) {
  using namespace cuts_test;
  for (const int per_unit : {10, 40}) {
    const Scene s = popup_scene(per_unit);
    const FoldResult R = fold(s, FoldOptions{});
    ASSERT_TRUE(R.ok) << R.errors[0].text;
    EXPECT_LT(R.stats.max_rel_edge_error, 1e-9) << per_unit;
    EXPECT_LT(cuts_test::worst_distance(R.mesh, popup), 1e-9) << per_unit;
    EXPECT_NEAR(R.stats.area_pattern, 2, 1e-12);
    EXPECT_NEAR(R.stats.area_3d, 2, 1e-9);
    EXPECT_EQ(R.self_intersections, 0);
    // The lips of the cut at y = 0.35 part between its tips: the strip stands, the card lies.
    EXPECT_NEAR((s.cuts[0].left[2] - s.cuts[0].right[2]).norm(), 0.3 * std::sqrt(2.0), 1e-12);
  }
}

TEST(Cuts, TabsBetweenTwoCutsFromTheBorderTurnOutExactly) {
  using namespace cuts_test;
  // Held out: a tab between two parallel cuts from the left edge of a 2 x 1 sheet, turned about the
  // line through both tips; heights, depth and angle drawn at random (seeded), each at two samplings.
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    const double h1 = 0.15 + 0.3 * u(rng), h2 = h1 + 0.15 + 0.3 * u(rng), a = 0.4 + 1.2 * u(rng);
    const double t = (40 + 130 * u(rng)) * std::numbers::pi / 180 * (trial % 2 ? 1 : -1);
    const auto g = [=](const Vec2& p, const Vec2& side) -> Vec3 {
      if (side.x() < a && side.y() > h1 && side.y() < h2) return Vec3(a - (a - p.x()) * std::cos(t), p.y(), (a - p.x()) * std::sin(t));
      return Vec3(p.x(), p.y(), 0);
    };
    for (const int per_unit : {6, 24}) {
      // The outline: the corners, the hinge's ends on no edge (it runs between the tips), and the
      // left edge's samples without the mouths.
      std::vector<Vec2> outline = polyline({{0, 0}, {2, 0}, {2, 1}, {0, 1}}, per_unit, true);
      std::erase_if(outline, [&](const Vec2& p) { return p.x() == 0 && (std::abs(p.y() - h1) < 1e-6 || std::abs(p.y() - h2) < 1e-6); });
      const Scene s = placed(outline, {polyline({{0, h1}, {a, h1}}, per_unit, false), polyline({{0, h2}, {a, h2}}, per_unit, false)}, g);
      const FoldResult R = fold(s, FoldOptions{});
      ASSERT_TRUE(R.ok) << trial << ": " << R.errors[0].text;
      EXPECT_LT(R.stats.max_rel_edge_error, 1e-9) << trial << " at " << per_unit;
      EXPECT_LT(cuts_test::worst_distance(R.mesh, g), 1e-9) << trial << " at " << per_unit;
      EXPECT_EQ(R.self_intersections, 0) << trial << " at " << per_unit;
    }
  }
}
