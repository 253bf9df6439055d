// The studio's fold worker, without a window: the newest job wins, ids name what was folded, a
// bounded wait says whether the worker caught up, an unchanged scene is not folded twice.
#include <gtest/gtest.h>

#include <chrono>

#include "app/worker.h"
#include "core/examples/examples.h"

using namespace paperfold;
using namespace paperfold::app;

namespace {
FoldJob job(const char* example, int points, int level = -1) {
  ExampleScene ex = make_example(example, points);
  return FoldJob{ex.scene, FoldOptions{}, level};
}
}  // namespace

TEST(FoldWorker, TheNewestJobWinsAndItsIdComesBack) {
  FoldWorker w;
  const auto a = w.submit(job("compressed", 256));
  const auto b = w.submit(job("cylinder", 64));
  const auto c = w.submit(job("accordion", 52));
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  w.wait_idle();
  auto out = w.take();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->id, c) << "the last submitted job is the one on screen";
  EXPECT_TRUE(out->result.ok);
  EXPECT_FALSE(w.take().has_value()) << "taken once";
}

TEST(FoldWorker, ABoundedWaitSaysWhetherTheWorkerCaughtUp) {
  FoldWorker w;
  w.submit(job("compressed", 256));  // several milliseconds of folding
  EXPECT_FALSE(w.wait_idle_for(std::chrono::microseconds(1)));
  EXPECT_TRUE(w.wait_idle_for(std::chrono::seconds(60)));
  EXPECT_FALSE(w.busy());
  EXPECT_TRUE(w.take().has_value());
}

TEST(FoldWorker, AnUnchangedSceneIsNotFoldedAgainAndALevelIsCut) {
  FoldWorker w;
  w.submit(job("curved-fold", 48));
  w.wait_idle();
  auto first = w.take();
  ASSERT_TRUE(first && first->result.ok);
  w.submit(job("curved-fold", 48, 1));  // the same scene, shown at level 1
  w.wait_idle();
  auto second = w.take();
  ASSERT_TRUE(second && second->result.ok);
  EXPECT_EQ(second->result.time_ms, first->result.time_ms) << "the tree is reused, not refolded";
  EXPECT_EQ(second->level, 1);
  EXPECT_LT(second->level_mesh.triangles.size(), first->result.mesh.triangles.size());
}

TEST(FoldWorker, TheFoldAmountSliderRefoldsACreasePatternFromItsLastState) {
  // A flat 3 x 3 grid of mountains and valleys: a crease pattern the solver folds.
  Scene s;
  s.pattern = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  for (int k = 1; k < 3; ++k) {
    s.creases.push_back({{{double(k), 0}, {double(k), 3}}, k == 1 ? 'V' : 'M', 90});
  }
  FoldWorker w;
  FoldOptions o;
  o.fold_amount = 0.4;
  w.submit(FoldJob{s, o, -1});
  w.wait_idle();
  const auto first = w.take();
  ASSERT_TRUE(first && first->result.ok && first->result.crease_pattern.solved);
  o.fold_amount = 0.42;
  w.submit(FoldJob{s, o, -1});
  w.wait_idle();
  const auto warm = w.take();
  ASSERT_TRUE(warm && warm->result.ok);
  const FoldResult cold = fold(s, o);
  EXPECT_LE(warm->result.crease_pattern.report.iterations, cold.crease_pattern.report.iterations);
  EXPECT_NEAR(warm->result.crease_pattern.report.crease_angle_rms_error, cold.crease_pattern.report.crease_angle_rms_error, 1e-6);
  EXPECT_LT(warm->result.stats.max_rel_edge_error, 1e-9);
  // Another scene is not warm-started from this one's state.
  w.submit(job("accordion", 52));
  w.wait_idle();
  EXPECT_TRUE(w.take()->result.ok);
}
