#include <gtest/gtest.h>

#include "core/examples/examples.h"
#include "editor/editor.h"

using namespace paperfold;
using namespace paperfold::editor;

TEST(Picking, NearestWithinRadius) {
  std::vector<Vec2> s{{0, 0}, {10, 0}, {12, 0}};
  EXPECT_EQ(pick_point(s, {11.5, 1}, 5), 2);
  EXPECT_EQ(pick_point(s, {50, 50}, 5), -1);
  EXPECT_EQ(box_select(s, {9, -1}, {13, 1}), (std::vector<int>{1, 2}));
}

TEST(Selection, ShiftTogglesPlainReplaces) {
  Selection sel;
  sel.click(3, false);
  sel.click(5, true);
  EXPECT_EQ(sel.points, (std::set<int>{3, 5}));
  sel.click(3, true);
  EXPECT_EQ(sel.points, (std::set<int>{5}));
  sel.click(7, false);
  EXPECT_EQ(sel.points, (std::set<int>{7}));
  sel.click(-1, false);
  EXPECT_TRUE(sel.points.empty());
}

TEST(DragSolver, LengthPreservingKeepsEveryEdgeAndMovesTheGrabbedPoint) {
  ExampleScene ex = make_example("cylinder", 256);
  ContourDrag drag(ex.scene, {10}, DragMode::Chain, {100, 200});
  Scene s = drag.moved(Vec3(0, 0, 0.3));
  EXPECT_EQ(s.contour[10], ex.scene.contour[10] + Vec3(0, 0, 0.3));
  EXPECT_EQ(s.contour[100], ex.scene.contour[100]) << "pinned";
  auto rest = pattern_edge_lengths(ex.scene);
  double worst = 0;
  for (size_t i = 0; i < s.contour.size(); ++i) {
    double l = (s.contour[(i + 1) % s.contour.size()] - s.contour[i]).norm();
    double own = (ex.scene.contour[(i + 1) % s.contour.size()] - ex.scene.contour[i]).norm();
    worst = std::max(worst, std::abs(l - own) / rest[i]);
  }
  EXPECT_LT(worst, 1e-3) << "edges keep their length (up to the contour's own chord error)";
  EXPECT_NE(s.contour[11], ex.scene.contour[11]) << "neighbours follow";
}

TEST(DragSolver, FreeModeMovesOnlyTheGrabbedPointsAndFlagsStretch) {
  ExampleScene ex = make_example("flat-rigid", 24);
  ContourDrag drag(ex.scene, {3, 4}, DragMode::Free, {});
  Scene s = drag.moved(Vec3(0, 0, 1));
  for (size_t i = 0; i < s.contour.size(); ++i)
    if (i != 3 && i != 4) {
      EXPECT_EQ(s.contour[i], ex.scene.contour[i]);
    }
  EXPECT_EQ(mismatched_edges(s, 1e-3), (std::vector<int>{2, 4}));
}

TEST(History, OneStepPerDragUndoRedo) {
  ExampleScene ex = make_example("flat-rigid", 24);
  Scene scene = ex.scene;
  History h;
  ContourDrag drag(scene, {0}, DragMode::Chain, {});
  Scene after = drag.moved(Vec3(0.1, 0, 0));
  h.push(diff_command("drag", scene, after));
  Scene cur = after;
  ASSERT_TRUE(h.undo(cur));
  EXPECT_EQ(cur.contour, scene.contour);
  ASSERT_TRUE(h.redo(cur));
  EXPECT_EQ(cur.contour, after.contour);
  EXPECT_FALSE(h.redo(cur));
  h.push(diff_command("noop", cur, cur));
  EXPECT_EQ(h.size(), 1u) << "an edit that changes nothing is not recorded";
}

TEST(LevelStepper, StepsClampsAndPlays) {
  LevelStepper L;
  L.set_depth(3);
  EXPECT_EQ(L.level, 3);
  L.next();
  EXPECT_EQ(L.level, 3);
  L.previous();
  L.previous();
  EXPECT_EQ(L.level, 1);
  L.playing = true;
  L.tick(1.3, 0.6);
  EXPECT_EQ(L.level, 3);
  L.tick(0.6, 0.6);
  EXPECT_EQ(L.level, 0);
  L.set_depth(1);
  EXPECT_EQ(L.level, 0);
}

TEST(History, AFoldAmountMoveIsAnEditThatUndoes) {
  Scene s;
  s.pattern = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  Scene after = s;
  after.settings.fold_amount = 0.9;
  editor::EditCommand c = editor::diff_command("fold amount", s, after);
  ASSERT_FALSE(c.empty());
  EXPECT_TRUE(c.ids.empty());
  editor::History h;
  h.push(c);
  Scene now = after;
  ASSERT_TRUE(h.undo(now));
  EXPECT_EQ(now.settings.fold_amount, s.settings.fold_amount);
  ASSERT_TRUE(h.redo(now));
  EXPECT_EQ(now.settings.fold_amount, 0.9);
}
