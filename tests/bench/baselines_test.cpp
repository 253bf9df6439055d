// The comparison's baselines and measures do what they say, so the published table can be trusted.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "baselines/baselines.h"
#include "core/examples/examples.h"

using namespace paperfold;
using namespace paperfold::baselines;

namespace {
double area_of(const Scene& s) { return std::abs(signed_area(s.pattern)); }
}  // namespace

TEST(Measures, AMeshAgainstItselfIsAtDistanceZeroAndAShiftIsSeen) {
  ExampleScene ex = make_example("cylinder", 48);
  const SheetMesh truth = truth_mesh(ex.scene, ex.truth, 0.02);
  const Measures same = measure(truth, truth, area_of(ex.scene));
  EXPECT_NEAR(same.distance_max, 0, 1e-12);
  EXPECT_LT(same.mean_edge_error, 1e-3) << "the truth's edges are chords of a bent isometry: a little short";
  EXPECT_GT(same.area_ratio, 0.99);
  EXPECT_LE(same.area_ratio, 1 + 1e-9);
  SheetMesh shifted = truth;
  Eigen::AlignedBox3d box;
  for (const auto& p : truth.position) box.extend(p);
  for (auto& p : shifted.position) p += Vec3(0, 0, 0.01 * box.diagonal().norm());
  const Measures m = measure(shifted, truth, area_of(ex.scene));
  EXPECT_GT(m.distance_max, 0.005);  // a 1 % lift, partly along the surface
  EXPECT_LE(m.distance_max, 0.01 + 1e-9);
}

TEST(SpringSheet, AFlatContourRelaxesToTheFlatSheetAndABentOneTowardsTheTruth) {
  ExampleScene flat = make_example("flat-rigid", 32);
  SpringStats st;
  const SheetMesh m = spring_sheet(flat.scene, {}, &st);
  ASSERT_FALSE(m.triangles.empty());
  EXPECT_TRUE(st.converged);
  EXPECT_GT(m.position.size(), flat.scene.pattern.size()) << "interior vertices";
  const Measures mf = measure(m, truth_mesh(flat.scene, flat.truth, 0.02), area_of(flat.scene), flat.truth);
  EXPECT_LT(mf.max_edge_error, 1e-6);
  EXPECT_LT(mf.distance_max, 1e-6);
  ExampleScene cyl = make_example("cylinder", 64);
  const SheetMesh c = spring_sheet(cyl.scene, {}, &st);
  const Measures mc = measure(c, truth_mesh(cyl.scene, cyl.truth, 0.02), area_of(cyl.scene), cyl.truth);
  EXPECT_LT(mc.mean_edge_error, 0.05) << "springs near rest";
  EXPECT_LT(mc.distance_max, 0.2);
}

TEST(HoleFilling, APlanarContourIsFilledFlatWithInteriorPoints) {
  ExampleScene flat = make_example("flat-rigid", 32);
  const SheetMesh m = fill_hole(flat.scene);
  ASSERT_FALSE(m.triangles.empty());
  EXPECT_TRUE(m.pattern.empty()) << "hole filling has no pattern coordinates";
  EXPECT_GT(m.position.size(), flat.scene.pattern.size()) << "refined";
  const Measures r = measure(m, truth_mesh(flat.scene, flat.truth, 0.02), area_of(flat.scene), flat.truth);
  EXPECT_NEAR(r.area_ratio, 1, 1e-6);
  EXPECT_LT(r.distance_max, 1e-6);
}
