// Scenes of several pieces: validation of each piece and of the pieces against each other, and folds
// of exact isometries, each piece folded on its own into one tree and one mesh.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <numbers>

#include "core/fold.h"
#include "core/sheet/pieces.h"
#include "core/sheet/scene.h"
#include "support/truth.h"

using namespace paperfold;

namespace pieces_test {

using Map = std::function<Vec3(const Vec2&)>;

// A polygon of n points along the border of the rectangle [x0, x1] × [y0, y1], counter-clockwise.
std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1, int n) {
  const Vec2 c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  std::vector<Vec2> out;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < n / 4; ++k) out.push_back(c[side] + (c[(side + 1) % 4] - c[side]) * (double(k) / (n / 4)));
  return out;
}

// Folded along the line x = a (the part beyond it lifted), and rolled onto a cylinder of radius r
// around an axis along y.
Map folded_at(double a, double degrees) {
  const double t = degrees * std::numbers::pi / 180;
  return [=](const Vec2& p) {
    if (p.x() <= a) return Vec3(p.x(), p.y(), 0);
    return Vec3(a + (p.x() - a) * std::cos(t), p.y(), (p.x() - a) * std::sin(t));
  };
}
Map rolled(double x0, double r) {
  return [=](const Vec2& p) {
    const double s = (p.x() - x0) / r;
    return Vec3(x0 + r * std::sin(s), p.y(), r * (1 - std::cos(s)));
  };
}

void place(const std::vector<Vec2>& pattern, const Map& g, std::vector<Vec3>& contour) {
  contour.clear();
  for (const Vec2& p : pattern) contour.push_back(g(p));
}

// A folded square (x in [0, 1]) and beside it a rectangle rolled onto a cylinder (x in [2, 3.5]).
Scene two_sheets(int n) {
  Scene s;
  s.pattern = rectangle(0, 0, 1, 1, n);
  place(s.pattern, folded_at(0.5, 120), s.contour);
  Piece p;
  p.pattern = rectangle(2, 0, 3.5, 1, n);
  place(p.pattern, rolled(2, 0.6), p.contour);
  s.pieces.push_back(p);
  return s;
}
const Map kTwoSheetsTruth = [](const Vec2& p) { return p.x() < 1.5 ? folded_at(0.5, 120)(p) : rolled(2, 0.6)(p); };

std::string code_of(const Validation& v) { return v.errors.empty() ? std::string() : v.errors[0].code; }

}  // namespace pieces_test
using pieces_test::rectangle;
using pieces_test::folded_at;
using pieces_test::place;
using pieces_test::two_sheets;
using pieces_test::kTwoSheetsTruth;


TEST(Pieces, ValidationNamesThePieceAndCountsItsCreasesInTheWholeScene) {
  const FoldOptions o;
  Scene s = two_sheets(16);
  EXPECT_TRUE(validate_scene(s, o).ok());
  // A crease on the first piece, then one that starts on the second and leaves it.
  s.creases.push_back({{{0.5, 0}, {0.5, 1}}, 'V', 120});
  s.creases.push_back({{{2.5, 0}, {2.5, 1.5}}, 'V', 90});
  const Validation v = validate_scene(s, o);
  ASSERT_EQ(pieces_test::code_of(v), "crease_outside");
  EXPECT_EQ(v.errors[0].text.rfind("pieces[0]: creases[1] ", 0), 0u) << v.errors[0].text;
  // Pieces apart: overlapping, or one lying on another, is refused, naming both.
  Scene over = two_sheets(16);
  for (Vec2& p : over.pieces[0].pattern) p.x() -= 1.25;
  const Validation w = validate_scene(over, o);
  ASSERT_EQ(pieces_test::code_of(w), "pieces_overlap");
  EXPECT_NE(w.errors[0].text.find("the first piece and pieces[0]"), std::string::npos) << w.errors[0].text;
  Scene inside = two_sheets(16);
  inside.pieces[0].pattern = {{0.2, 0.2}, {0.3, 0.2}, {0.3, 0.3}};
  inside.pieces[0].contour = {{0.2, 0.2, 0}, {0.3, 0.2, 0}, {0.3, 0.3, 0}};
  EXPECT_EQ(pieces_test::code_of(validate_scene(inside, o)), "pieces_overlap");
  // ... but a piece in another's hole lies apart from it.
  inside.holes.push_back({{{0.1, 0.1}, {0.5, 0.1}, {0.5, 0.5}, {0.1, 0.5}}, {{0.1, 0.1, 0}, {0.5, 0.1, 0}, {0.5, 0.5, 0}, {0.1, 0.5, 0}}});
  EXPECT_TRUE(validate_scene(inside, o).ok()) << validate_scene(inside, o).errors[0].text;
  // A piece's own errors say which piece, and the points count together against max_points.
  Scene bad = two_sheets(16);
  bad.pieces[0].contour.pop_back();
  const Validation b = validate_scene(bad, o);
  ASSERT_EQ(pieces_test::code_of(b), "count_mismatch");
  EXPECT_EQ(b.errors[0].text.rfind("pieces[0]: ", 0), 0u);
  FoldOptions few;
  few.max_points = 24;
  EXPECT_EQ(pieces_test::code_of(validate_scene(two_sheets(16), few)), "too_many_points");
}

TEST(Pieces, TwoSheetsFoldEachOnItsOwnOntoTheirTruths) {
  for (const int n : {64, 256}) {
    const Scene s = two_sheets(n);
    const FoldResult R = fold(s, FoldOptions{});
    ASSERT_TRUE(R.ok) << R.errors[0].text;
    EXPECT_LT(R.stats.max_rel_edge_error, 0.005) << n;
    EXPECT_LT(test_support::truth_distance(R.mesh, kTwoSheetsTruth).max, 0.005) << n;
    EXPECT_NEAR(R.stats.area_pattern, 1 + 1.5, 1e-9);
    // The first piece's contour points are the mesh's first vertices; the second's follow in the tree.
    for (int i = 0; i < n; ++i) EXPECT_EQ(R.mesh.position[i], s.contour[i]);
    ASSERT_EQ(R.tree.pieces.size(), 1u);
    const auto& P = R.tree.pieces[0];
    EXPECT_EQ(P.outline_points, n);
    for (int i = 0; i < n; ++i) EXPECT_EQ(R.tree.position[P.first_point + i], s.pieces[0].contour[i]);
    // Both pieces fold: the square's straight fold and the cylinder's rulings.
    EXPECT_GE(R.straight_folds, 2);
    // Every level of the recursion shows both pieces.
    for (int level = 0; level <= R.depth; ++level)
      EXPECT_NEAR(compute_stats(mesh_at_level(R.tree, level, FoldOptions{})).area_pattern, 2.5, 1e-9) << level;
    EXPECT_EQ(R.self_intersections, 0);
  }
}

TEST(Pieces, CreasesAndAnchorsFoldOnThePieceThatHoldsThem) {
  // The same sheets, each with its fold given as a crease: both become folds of their own piece.
  Scene s;
  s.pattern = rectangle(0, 0, 1, 1, 16);
  place(s.pattern, folded_at(0.5, 120), s.contour);
  Piece p;
  p.pattern = rectangle(2, 0, 3, 1, 16);
  place(p.pattern, [](const Vec2& q) { return folded_at(2.5, 90)(q); }, p.contour);
  s.pieces.push_back(p);
  s.creases.push_back({{{2.5, 0}, {2.5, 1}}, 'V', 90});  // the second piece's first
  s.creases.push_back({{{0.5, 0}, {0.5, 1}}, 'V', 120});
  s.anchors.push_back({{2.75, 0.5}, folded_at(2.5, 90)({2.75, 0.5})});
  const FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_EQ(R.prescribed_creases, 2);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-9);
  EXPECT_LT(R.anchor_error, 1e-9);
  ASSERT_EQ(R.tree.anchor_point.size(), 1u);
  EXPECT_GE(R.tree.anchor_point[0], R.tree.pieces[0].first_point);  // a point of the second piece's tree
  // Each prescribed edge keeps the whole scene's crease index.
  bool first = false, second = false;
  for (const PrescribedEdge& e : R.tree.prescribed) {
    const double x = R.tree.pattern[e.a].x();
    if (e.crease == 0) first = first || std::abs(x - 2.5) < 1e-12;
    if (e.crease == 1) second = second || std::abs(x - 0.5) < 1e-12;
  }
  EXPECT_TRUE(first && second);
}

TEST(Pieces, PiecesThatPassThroughEachOtherAreNamed) {
  // A flat square, and a second one stood up through its middle (its pattern lies beside the first).
  Scene s;
  s.pattern = rectangle(0, 0, 1, 1, 8);
  place(s.pattern, [](const Vec2& p) { return Vec3(p.x(), p.y(), 0); }, s.contour);
  Piece p;
  p.pattern = rectangle(2, 0, 3, 1, 8);
  place(p.pattern, [](const Vec2& q) { return Vec3(0.3, q.y(), q.x() - 2.4); }, p.contour);
  s.pieces.push_back(p);
  const FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_GT(R.self_intersections, 0);
  bool said = false;
  for (const Message& m : R.warnings) said |= m.code == "self_intersecting_sheet";
  EXPECT_TRUE(said);
}

TEST(Pieces, NestedLoopsAreOutlinesAndHolesByDepth) {
  // A frame, its hole, a square inside the hole, and a square beside the frame.
  const std::vector<std::vector<Vec2>> loops = {rectangle(2, 2, 3, 3, 4), rectangle(0, 0, 10, 10, 4), rectangle(20, 0, 21, 1, 4),
                                                rectangle(1, 1, 9, 9, 4)};
  const LoopNesting N = nest_loops(loops);
  ASSERT_EQ(N.outlines.size(), 3u);
  EXPECT_EQ(N.outlines[0], 1);  // the largest first
  ASSERT_EQ(N.holes[0].size(), 1u);
  EXPECT_EQ(N.holes[0][0], 3);
  EXPECT_TRUE(N.holes[1].empty() && N.holes[2].empty());
}
