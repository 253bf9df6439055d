// Animated contours: keyframed exact isometries fold to frames of one mesh that meet each key's truth,
// keep the pattern's lengths and move without pops.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "core/animation/animation.h"
#include "core/examples/examples.h"
#include "core/sheet/geometry.h"

using namespace paperfold;

namespace {
double diag_of(const std::vector<Vec2>& P) {
  Eigen::AlignedBox2d box;
  for (const auto& p : P) box.extend(p);
  return box.diagonal().norm();
}
}  // namespace

class AnimatedExamples : public ::testing::TestWithParam<std::string> {};

TEST_P(AnimatedExamples, FramesAreExactSheetsOfOneMeshThatMeetEachKeysTruth) {
  AnimatedExample ex = make_animated_example(GetParam(), 64);
  AnimationOptions o;
  o.fps = 24;
  AnimatedFold A = animate(ex.scene, ex.scene.settings, o);
  ASSERT_TRUE(A.ok) << (A.errors.empty() ? "" : A.errors[0].text);
  EXPECT_EQ(A.method, "hinges") << A.fallback_reason;
  const double duration = ex.scene.keyframes.back().time - ex.scene.keyframes.front().time;
  EXPECT_EQ(A.frames.size(), size_t(std::lround(duration * 24) + 1));
  EXPECT_EQ(A.topology_changes, 0);
  EXPECT_GT(A.hinges, 0);
  EXPECT_LE(A.max_max_rel_edge_error, 0.02) << "every frame keeps its lengths";
  // At each key time the frame is the key's truth, at every mesh vertex (within the fold bounds).
  const double diag = diag_of(ex.scene.pattern);
  for (size_t k = 0; k < ex.scene.keyframes.size(); ++k) {
    const auto x = frame_at(A, ex.scene.keyframes[k].time);
    double worst = 0;
    for (size_t v = 0; v < x.size(); ++v) worst = std::max(worst, (x[v] - ex.truths[k](A.base.mesh.pattern[v])).norm());
    EXPECT_LT(worst / diag, 0.005) << "keyframe " << k;
  }
  // No pops: the largest frame-to-frame move is a few times the median one.
  EXPECT_GT(A.median_vertex_step, 0);
  EXPECT_LE(A.max_vertex_step, 4 * A.median_vertex_step);
  for (const auto& f : A.frames) ASSERT_EQ(f.size(), A.base.mesh.position.size());
}

INSTANTIATE_TEST_SUITE_P(All, AnimatedExamples, ::testing::ValuesIn(animated_example_names()));

TEST(Animation, KeyframesThatShareNoHingesFallBackToInterpolatedPoints) {
  // Two keys whose folds cross: the oblique fold, and the square folded along the other diagonal.
  AnimatedExample ex = make_animated_example("opening-fold", 48);
  const ExampleScene other = make_example("oblique-fold", 48);
  ASSERT_EQ(ex.scene.pattern.size(), other.scene.pattern.size());
  Scene s = ex.scene;
  // Mirror keyframe 1's fold line across the square's vertical axis: the folds cross.
  const Vec2 a(1, -0.4), b(-1, 0.5), d = (b - a).normalized();
  for (size_t i = 0; i < s.pattern.size(); ++i) {
    const Vec2 p = s.pattern[i];
    const Vec3 q(p.x(), p.y(), 0);
    s.keyframes[2].contour[i] =
        cross2(d, p - a) <= 0 ? q : Vec3(Vec3(a.x(), a.y(), 0) + Eigen::AngleAxisd(-1.2, Vec3(d.x(), d.y(), 0)) * (q - Vec3(a.x(), a.y(), 0)));
  }
  AnimatedFold A = animate(s, s.settings, {});
  ASSERT_TRUE(A.ok);
  EXPECT_EQ(A.method, "points");
  EXPECT_FALSE(A.fallback_reason.empty());
  EXPECT_TRUE(std::any_of(A.warnings.begin(), A.warnings.end(), [](const Message& m) { return m.code == "interpolated_points"; }));
  EXPECT_EQ(A.topology_changes, 0);
  for (const auto& f : A.frames) ASSERT_EQ(f.size(), A.base.mesh.position.size());
}

TEST(Animation, BadKeyframesAreRefusedWithTheKeyframeNamed) {
  AnimatedExample ex = make_animated_example("opening-fold", 32);
  Scene s = ex.scene;
  s.keyframes[1].time = s.keyframes[0].time;
  AnimatedFold A = animate(s, s.settings, {});
  ASSERT_FALSE(A.ok);
  EXPECT_EQ(A.errors[0].code, "keyframe_order");
  EXPECT_NE(A.errors[0].text.find("keyframes[1]"), std::string::npos);
  s = ex.scene;
  s.keyframes[2].contour.pop_back();
  EXPECT_EQ(animate(s, s.settings, {}).errors[0].code, "count_mismatch");
  s = ex.scene;
  s.keyframes.resize(1);
  EXPECT_EQ(animate(s, s.settings, {}).errors[0].code, "bad_keyframes");
  s = ex.scene;
  s.keyframes[1].contour[3].x() = std::nan("");
  A = animate(s, s.settings, {});
  EXPECT_EQ(A.errors[0].code, "non_finite");
  EXPECT_NE(A.errors[0].text.find("keyframes[1].contour point 3"), std::string::npos);
  s = ex.scene;
  s.keyframes.clear();
  EXPECT_EQ(animate(s, s.settings, {}).errors[0].code, "no_keyframes");
  AnimationOptions bad;
  bad.fps = 0;
  EXPECT_EQ(animate(ex.scene, ex.scene.settings, bad).errors[0].code, "bad_fps");
}

TEST(Animation, KeyframeContoursFollowPointsInsertedIntoTheBorder) {
  const std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vec3> contour = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};  // the square stood up
  const std::vector<Vec2> more = {{0, 0}, {0.25, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0, 1}};
  const auto c = resample_contour(square, contour, more);
  ASSERT_EQ(c.size(), more.size());
  EXPECT_LT((c[1] - Vec3(0.25, 0, 0)).norm(), 1e-12);
  EXPECT_LT((c[3] - Vec3(1, 0, 0.5)).norm(), 1e-12);
  EXPECT_LT((c[5] - contour[3]).norm(), 1e-12);
}
