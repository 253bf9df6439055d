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
