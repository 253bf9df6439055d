// The least-error triangulation of a bent piece, and what it does for the curved-fold truths.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/geometry.h"
#include "core/method/min_error_triangulation.h"
#include "support/truth.h"

using namespace paperfold;

namespace {
std::set<std::pair<int, int>> diagonals(const std::vector<Tri>& tris, int m) {
  std::set<std::pair<int, int>> out;
  for (const Tri& t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      if (b - a != 1 && !(a == 0 && b == m - 1)) out.emplace(a, b);
    }
  return out;
}
}  // namespace

// A square folded 90° along its diagonal 1-3 (the other, 0-2, is shortened in 3D): the
// triangulation takes the fold's diagonal, where the pattern's Delaunay rule has no preference.
TEST(MinErrorTriangulation, TakesTheDiagonalThatKeepsItsLength) {
  const std::vector<Vec2> p2{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  // Vertex 0 folded up about the line 1-3.
  const std::vector<Vec3> p3{{0.5, 0.5, std::sqrt(0.5)}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<Tri> tris = min_error_triangulation(p2, p3);
  ASSERT_EQ(tris.size(), 2u);
  EXPECT_EQ(diagonals(tris, 4), (std::set<std::pair<int, int>>{{1, 3}}));
  for (const auto& [i, j] : diagonals(tris, 4))
    EXPECT_NEAR((p3[i] - p3[j]).norm(), (p2[i] - p2[j]).norm(), 1e-13) << "the fold's diagonal keeps its length";
  for (const Tri& t : tris) EXPECT_GT(cross2(p2[t[1]] - p2[t[0]], p2[t[2]] - p2[t[0]]), 0) << "counter-clockwise";
}

// In a non-convex outline every diagonal stays inside, and collinear border points (a contour edge
// split by a chord end) never make a flat triangle.
TEST(MinErrorTriangulation, StaysInsideANonConvexOutlineAndMakesNoFlatTriangle) {
  const std::vector<Vec2> u{{0, 0}, {1.5, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 0.8}, {1, 0.8}, {1, 2}, {0, 2}};
  std::vector<Vec3> flat;
  for (const Vec2& p : u) flat.emplace_back(p.x(), p.y(), 0.1 * p.x() * p.x());  // bent along x
  const std::vector<Tri> tris = min_error_triangulation(u, flat);
  ASSERT_EQ(tris.size(), u.size() - 2);
  double area = 0;
  for (const Tri& t : tris) {
    const double a2 = cross2(u[t[1]] - u[t[0]], u[t[2]] - u[t[0]]);
    EXPECT_GT(a2, 1e-9);
    area += 0.5 * a2;
  }
  EXPECT_NEAR(area, 3 * 2 - 1 * 1.2, 1e-12);  // the triangles tile the U exactly
  EXPECT_TRUE(min_error_triangulation(u, flat, 5).empty()) << "over the size cap";
}

// On the steep mirrored cylinder, thin pieces between rulings hold a long piece of the crease;
// their Delaunay diagonal cuts across it (4.2 % of the diagonal away from the truth at 64 points),
// the least-error one runs along it. Without the sharp-crease step, whose crease would split those
// pieces first, the leaves alone follow it.
TEST(MinErrorTriangulation, BentLeavesFollowTheCreaseOfTheSteepCurvedFold) {
  const ExampleScene ex = make_example("curved-fold-steep", 64);
  FoldOptions least_error;
  least_error.sharp_creases = false;
  FoldOptions delaunay = least_error;
  delaunay.min_error_leaves = false;
  const FoldResult D = fold(ex.scene, delaunay);
  const FoldResult M = fold(ex.scene, least_error);
  ASSERT_TRUE(D.ok && M.ok);
  EXPECT_EQ(test_support::mesh_invariant_problem(M.mesh), "");
  EXPECT_EQ(M.mesh.triangles.size(), D.mesh.triangles.size());
  const double dd = test_support::truth_distance(D.mesh, ex.truth).max, dm = test_support::truth_distance(M.mesh, ex.truth).max;
  EXPECT_LT(dm, 0.25 * dd);
  EXPECT_LE(M.stats.rms_edge_error, D.stats.rms_edge_error);
}
