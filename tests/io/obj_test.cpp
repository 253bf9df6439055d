#include <gtest/gtest.h>

#include <sstream>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "io/obj.h"

using namespace paperfold;

TEST(Obj, WritesPositionsPatternUvsAndFaces) {
  ExampleScene ex = make_example("oblique-fold", 24);
  FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  std::istringstream in(io::mesh_to_obj(R.mesh, "x"));
  std::vector<Vec3> v;
  std::vector<Vec2> vt;
  int faces = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "v") { Vec3 p; l >> p.x() >> p.y() >> p.z(); v.push_back(p); }
    if (tag == "vt") { Vec2 p; l >> p.x() >> p.y(); vt.push_back(p); }
    if (tag == "f") {
      ++faces;
      for (int k = 0; k < 3; ++k) {
        std::string ref;
        l >> ref;
        auto slash = ref.find('/');
        ASSERT_NE(slash, std::string::npos);
        EXPECT_EQ(ref.substr(0, slash), ref.substr(slash + 1)) << "f a/a: same index for v and vt";
      }
    }
  }
  ASSERT_EQ(v.size(), R.mesh.position.size());
  ASSERT_EQ(vt.size(), R.mesh.pattern.size());
  EXPECT_EQ(faces, int(R.mesh.triangles.size()));
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_LT((v[i] - R.mesh.position[i]).norm(), 1e-9);
    EXPECT_LT((vt[i] - R.mesh.pattern[i]).norm(), 1e-9) << "vt in scene units, not normalised";
  }
}
