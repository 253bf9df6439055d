// A sheet folded through itself is found; the isometric examples are not.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/geometry.h"
#include "core/checks/self_intersection.h"

using namespace paperfold;

namespace {
// The strip [0,3] x [0,1] folded at x = 1 and x = 2 by the same turn `degrees` each (a profile in the
// x-z plane): past 180° the second fold's panel comes back up through the first panel.
Scene zigzag(double degrees, int n = 64) {
  const double a = degrees * M_PI / 180;
  auto g = [a](const Vec2& p) {
    const double x = p.x();
    Vec2 q(std::min(x, 1.0), 0);
    if (x > 1) q += (std::min(x, 2.0) - 1) * Vec2(std::cos(a), std::sin(a));
    if (x > 2) q += (x - 2) * Vec2(std::cos(2 * a), std::sin(2 * a));
    return Vec3(q.x(), p.y(), q.y());
  };
  Scene s;
  s.name = "zigzag";
  s.pattern = sample_boundary({{0, 0}, {3, 0}, {3, 1}, {0, 1}}, {{1, 0}, {2, 0}, {1, 1}, {2, 1}}, n);
  for (const Vec2& p : s.pattern) s.contour.push_back(g(p));
  return s;
}
}  // namespace

TEST(SelfIntersection, APanelTurnedPastFlatThroughTheSheetIsFoundAndWarned) {
  // Each fold turns 200°: the second panel lies under the first, the third comes up through it.
  for (double deg : {200.0, 220.0}) {
    const FoldResult R = fold(zigzag(deg), {});
    ASSERT_TRUE(R.ok);
    EXPECT_GT(R.self_intersections, 0) << deg << "°: the flap passes through the sheet";
    EXPECT_FALSE(R.self_intersecting_triangles.empty());
    bool warned = false;
    for (const auto& w : R.warnings) warned |= w.code == "self_intersecting_sheet";
    EXPECT_TRUE(warned) << deg;
  }
  for (double deg : {90.0, 110.0}) {  // folded, the third panel above the first, not through it
    const FoldResult R = fold(zigzag(deg), {});
    ASSERT_TRUE(R.ok);
    EXPECT_EQ(R.self_intersections, 0) << deg << "°: folded, not through itself";
  }
}

// The straight-fold (ruled) isometries. The curved fold is left out: its bent folds' mesh does pass
// through itself near the fold at some sizes (3 to 8 triangle pairs at 48 to 128 points), a real
// defect of the approximation that the check finds (and the report and the studio show).
TEST(SelfIntersection, NoRuledIsometryExampleReportsAny) {
  for (const auto& name : example_names()) {
    for (int n : {48, 300}) {
      ExampleScene ex = make_example(name, n);
      if (!ex.truth || ex.curved) continue;
      const FoldResult R = fold(ex.scene, ex.scene.settings);
      ASSERT_TRUE(R.ok) << name;
      EXPECT_EQ(R.self_intersections, 0) << name << " at " << n;
    }
  }
}

// The fast path (rigid groups left out, containers tested against each other only where one is not
// clearly on one side of the other's plane) finds exactly the pairs the plain all-pairs box search
// finds, on sheets that do pass through themselves and on ones that do not.
TEST(SelfIntersection, GroupedSearchFindsWhatThePlainSearchFinds) {
  struct Case {
    Scene scene;
    int expected_min;
  };
  std::vector<Case> cases{{zigzag(200), 1}, {zigzag(110), 0}, {make_example("curved-fold", 64).scene, 0}, {zigzag(220, 128), 1},
                          {make_example("compressed", 512).scene, 1}, {make_example("cylinder", 256).scene, 0},
                          {make_example("letter-u", 256).scene, 0}};
  for (const Case& c : cases) {
    FoldOptions o;
    o.check_self_intersections = false;
    const FoldResult R = fold(c.scene, o);
    ASSERT_TRUE(R.ok) << c.scene.name;
    const SelfIntersections fast = find_self_intersections(R.mesh, &R.tree);
    const SelfIntersections plain = find_self_intersections(R.mesh, nullptr);
    EXPECT_EQ(fast.pairs, plain.pairs) << c.scene.name;
    EXPECT_EQ(fast.triangles, plain.triangles) << c.scene.name;
    EXPECT_GE(fast.pairs, c.expected_min) << c.scene.name;
  }
}

// Two triangles with no vertex in common, placed by hand: stacked in one plane (a flat fold's layers),
// one resting edge-on on the other (a 90° fold's panel on the sheet), and one through the other.
TEST(SelfIntersection, LayersAndContactsAreToldApartFromCrossings) {
  auto pair = [](const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
    FoldMesh M;
    for (const Vec3& x : a) M.position.push_back(x);
    for (const Vec3& x : b) M.position.push_back(x);
    for (const Vec3& x : M.position) M.pattern.emplace_back(x.x(), x.y());
    M.triangles = {{0, 1, 2}, {3, 4, 5}};
    return find_self_intersections(M);
  };
  const std::array<Vec3, 3> base{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};
  const SelfIntersections layers = pair(base, {Vec3(0.2, 0.2, 1e-12), Vec3(1.2, 0.2, 0), Vec3(0.2, 1.2, -1e-12)});
  EXPECT_EQ(layers.pairs, 0);
  EXPECT_EQ(layers.stacked_layer_pairs, 1);
  const SelfIntersections resting = pair(base, {Vec3(0.2, 0.2, 0), Vec3(1.2, 0.2, 0), Vec3(0.7, 0.2, 1)});
  EXPECT_EQ(resting.pairs, 0);
  EXPECT_EQ(resting.touching_pairs, 1);
  const SelfIntersections corner = pair(base, {Vec3(0.5, 0.5, 0), Vec3(1.5, 3, 1), Vec3(-1, 3, 1)});
  EXPECT_EQ(corner.pairs, 0) << "a corner on the face, the rest above it";
  const SelfIntersections through = pair(base, {Vec3(0.2, 0.2, -0.5), Vec3(1.2, 0.2, -0.5), Vec3(0.7, 0.2, 1)});
  EXPECT_EQ(through.pairs, 1);
  EXPECT_EQ(through.triangles, (std::vector<int>{0, 1}));
  // A flat sheet folded by 180° twice: three layers in one plane, none crossing.
  const FoldResult R = fold(zigzag(180), {});
  ASSERT_TRUE(R.ok);
  EXPECT_EQ(R.self_intersections, 0);
}
