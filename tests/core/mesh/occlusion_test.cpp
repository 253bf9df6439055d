// Ambient visibility against closed-form skies: an open plane sees all of it, a point at the foot of
// a tall wall half of it (the wall hides every direction that leans toward it), a point under a roof
// none of it, and the side of the paper that faces away from the roof all of it.
#include <gtest/gtest.h>

#include "core/mesh/occlusion.h"

namespace paperfold {
namespace {

// Two triangles: the rectangle with corners a, a + u, a + u + v, a + v.
void add_quad(std::vector<Vec3>& x, std::vector<Tri>& t, const Vec3& a, const Vec3& u, const Vec3& v) {
  const int k = int(x.size());
  x.insert(x.end(), {a, a + u, a + u + v, a + v});
  t.push_back({k, k + 1, k + 2});
  t.push_back({k, k + 2, k + 3});
}

TEST(AmbientOcclusion, AnOpenPlaneSeesTheWholeSky) {
  std::vector<Vec3> x;
  std::vector<Tri> t;
  add_quad(x, t, Vec3(-1, -1, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));
  const auto open = ambient_visibility(x, t, {Vec3(0, 0, 0), Vec3(0.9, -0.9, 0)}, {Vec3::UnitZ(), -Vec3::UnitZ()});
  EXPECT_DOUBLE_EQ(open[0], 1.0);
  EXPECT_DOUBLE_EQ(open[1], 1.0);
}

TEST(AmbientOcclusion, AtTheFootOfATallWallHalfTheSkyIsOpen) {
  // A floor and a wall far taller and wider than the reach; the point is near the wall, so every ray
  // that leans toward it hits it: the cosine-weighted half of the hemisphere.
  std::vector<Vec3> x;
  std::vector<Tri> t;
  add_quad(x, t, Vec3(-1, -1, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));
  add_quad(x, t, Vec3(0.01, -50, -1), Vec3(0, 100, 0), Vec3(0, 0, 100));
  OcclusionOptions o;
  o.rays = 512;
  o.radius = 20;  // of a diagonal of ~140: far beyond the point's distance to the wall
  const auto open = ambient_visibility(x, t, {Vec3(0, 0, 0)}, {Vec3::UnitZ()}, o);
  EXPECT_NEAR(open[0], 0.5, 0.03);
}

TEST(AmbientOcclusion, UnderARoofNoSkyIsOpenAndTheRoofsTopSeesItAll) {
  std::vector<Vec3> x;
  std::vector<Tri> t;
  add_quad(x, t, Vec3(-1, -1, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));
  add_quad(x, t, Vec3(-10, -10, 0.05), Vec3(20, 0, 0), Vec3(0, 20, 0));
  const auto open = ambient_visibility(x, t, {Vec3(0, 0, 0), Vec3(0, 0, 0.05)}, {Vec3::UnitZ(), Vec3::UnitZ()});
  EXPECT_LT(open[0], 0.02);
  EXPECT_DOUBLE_EQ(open[1], 1.0);
}

}  // namespace
}  // namespace paperfold
