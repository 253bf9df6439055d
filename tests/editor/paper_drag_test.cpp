// The paper drag keeps the sheet paper: every frame's contour keeps its edges, stretches no chord, reaches
// its target, holds its pins and folds back to a sheet with small edge error.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "editor/gesture.h"
#include "editor/make_valid.h"
#include "editor/paper_drag.h"

using namespace paperfold;
using namespace paperfold::editor;

namespace {

double diagonal(const Scene& s) {
  Eigen::AlignedBox2d b;
  for (const Vec2& p : s.pattern) b.extend(p);
  return b.diagonal().norm();
}

int farthest_from(const Scene& s, int i) {
  int far = 0;
  for (size_t k = 0; k < s.pattern.size(); ++k)
    if ((s.pattern[k] - s.pattern[i]).norm() > (s.pattern[far] - s.pattern[i]).norm()) far = int(k);
  return far;
}

struct Case {
  const char* scene;
  Vec3 direction;
  double share;  // of the diagonal
  bool pin;
};

class PaperDragBattery : public ::testing::TestWithParam<Case> {};

TEST_P(PaperDragBattery, EveryFrameIsPaperAndTheDraggedSceneFoldsBack) {
  const Case c = GetParam();
  const Scene scene = make_example(c.scene, 48).scene;
  const double diag = diagonal(scene);
  const FoldResult base = fold(scene, scene.settings);
  ASSERT_TRUE(base.ok);
  std::set<int> pins;
  const int far = farthest_from(scene, 0);
  if (c.pin) pins.insert(far);
  const Vec3 offset = c.direction.normalized() * (c.share * diag);
  DragGesture g = DragGesture::press_sheet(scene, &base.tree, {0}, 0, pins, DragMode::Paper);
  Vec3 last = scene.contour[0];
  for (int k = 1; k <= 10; ++k) {
    g.move_by(offset * (k / 10.0));
    const Scene& s = g.scene();
    const auto& idx = g.index_of_start();
    const ContourValidity v = contour_validity(s);
    EXPECT_LT(v.max_chord_stretch, 0.005) << "frame " << k;
    EXPECT_LT(v.max_edge_error, 0.003) << "frame " << k;  // the start contour's own (cone: 0.26 %)
    if (c.pin) {
      EXPECT_EQ(s.contour[idx[far]], scene.contour[far]) << "the pin stays exactly";
    }
    // Inserted points lie on the pattern's edges: existing points keep their order and pattern positions.
    for (size_t i = 0; i < scene.pattern.size(); ++i) EXPECT_EQ(s.pattern[idx[i]], scene.pattern[i]);
    for (size_t i = 1; i < idx.size(); ++i) EXPECT_LT(idx[i - 1], idx[i]);
    // Nothing jumps: the grabbed point moves with the hand.
    EXPECT_LT((s.contour[idx[0]] - last).norm(), 3 * offset.norm() / 10 + 1e-12) << "frame " << k;
    last = s.contour[idx[0]];
  }
  if (!c.pin) {
    EXPECT_LT(g.reach_error(), 0.005 * diag) << "a free sheet reaches any target";
  }
  const FoldResult F = fold(g.scene(), g.scene().settings);
  ASSERT_TRUE(F.ok);
  EXPECT_LT(F.stats.max_rel_edge_error, 0.01);
}

INSTANTIATE_TEST_SUITE_P(
    Drags, PaperDragBattery,
    ::testing::Values(Case{"flat-rigid", {0, 0, 1}, 0.2, false}, Case{"flat-rigid", {0, 0, 1}, 0.1, true},
                      Case{"flat-rigid", {1, 1, 0}, 0.2, true}, Case{"oblique-fold", {0, 0, 1}, 0.2, false},
                      Case{"accordion", {0, 0, 1}, 0.3, false}, Case{"accordion", {1, 0, 1}, 0.2, true},
                      Case{"cylinder", {0, 1, 1}, 0.2, false}, Case{"cone", {1, 0, 0}, 0.1, true},
                      Case{"curved-fold", {0, 0, 1}, 0.1, false}, Case{"l-bracket", {0, 0, 1}, 0.2, false},
                      Case{"l-bracket", {1, 0, 1}, 0.15, true}, Case{"star", {0, 0, 1}, 0.2, false},
                      Case{"letter-u", {0, 0, 1}, 0.2, true}, Case{"creased-accordion", {0, 0, 1}, 0.3, false}),
    [](const auto& info) {
      std::string n = std::string(info.param.scene) + "_" + std::to_string(info.index);
      for (char& ch : n)
        if (ch == '-') ch = '_';
      return n;
    });

TEST(PaperDrag, PullAgainstAPinStopsTautInsteadOfStretching) {
  const Scene scene = make_example("accordion", 48).scene;
  const FoldResult base = fold(scene, scene.settings);
  const int far = farthest_from(scene, 0);
  const double dp = (scene.pattern[0] - scene.pattern[far]).norm();
  // Straight away from the pin, to twice as far as the sheet allows.
  const Vec3 away = (scene.contour[0] - scene.contour[far]).normalized();
  const Vec3 target = scene.contour[far] + away * (2 * dp);
  DragGesture g = DragGesture::press_sheet(scene, &base.tree, {0}, 0, {far}, DragMode::Paper);
  for (int k = 1; k <= 20; ++k) g.move_by((target - scene.contour[0]) * (k / 20.0));
  const Scene& s = g.scene();
  const auto& idx = g.index_of_start();
  EXPECT_LE((s.contour[idx[0]] - s.contour[idx[far]]).norm(), dp * (1 + 1e-9)) << "no longer than the pattern allows";
  EXPECT_GT((s.contour[idx[0]] - s.contour[idx[far]]).norm(), 0.98 * dp) << "pulled taut";
  EXPECT_LT(contour_validity(s).max_chord_stretch, 1e-9);
}

TEST(PaperDrag, ChainModeStretchesChordsWherePaperDoesNot) {
  const Scene scene = make_example("accordion", 48).scene;
  const FoldResult base = fold(scene, scene.settings);
  const Vec3 by(0, 0, 0.3 * diagonal(scene));
  DragGesture paper = DragGesture::press_sheet(scene, &base.tree, {0}, 0, {}, DragMode::Paper);
  DragGesture chain = DragGesture::press_sheet(scene, &base.tree, {0}, 0, {}, DragMode::Chain);
  for (int k = 1; k <= 10; ++k) paper.move_by(by * (k / 10.0)), chain.move_by(by * (k / 10.0));
  EXPECT_LT(fold(paper.scene(), scene.settings).stats.max_rel_edge_error, 0.01);
  EXPECT_GT(fold(chain.scene(), scene.settings).stats.max_rel_edge_error, 0.02);
}

TEST(PaperDrag, InsertedCreaseEndsUndoAsOneCommand) {
  const Scene scene = make_example("flat-rigid", 48).scene;  // no folds: the drag must add a crease
  const double diag = diagonal(scene);
  DragGesture g = DragGesture::press_sheet(scene, nullptr, {0}, 0, {farthest_from(scene, 0)}, DragMode::Paper);
  for (int k = 1; k <= 10; ++k) g.move_by(Vec3(0, 0, 0.1 * diag) * (k / 10.0));
  ASSERT_GT(g.scene().pattern.size(), scene.pattern.size()) << "a new crease meets the border";
  EXPECT_EQ(g.inserted_after().size(), g.scene().pattern.size() - scene.pattern.size());
  EditCommand c = g.release("drag");
  ASSERT_FALSE(c.empty());
  History h;
  h.push(c);
  Scene s = g.scene();
  ASSERT_TRUE(h.undo(s));
  EXPECT_EQ(s.pattern, scene.pattern);
  EXPECT_EQ(s.contour, scene.contour);
  ASSERT_TRUE(h.redo(s));
  EXPECT_EQ(s.contour, g.scene().contour);
}

TEST(DragGesture, RaysOnTheDragPlaneAndAxisLocks) {
  const Scene scene = make_example("flat-rigid", 16).scene;
  // Press on point 0 looking down z: the drag plane is z = z0.
  const Vec3 p0 = scene.contour[0];
  Ray press{p0 + Vec3(0, 0, 5), Vec3(0, 0, -1)};
  DragGesture g = DragGesture::press_sheet(scene, nullptr, {0}, 0, {}, DragMode::Free, press, Vec3(0, 0, 1));
  EXPECT_TRUE(g.move(Ray{p0 + Vec3(0.3, 0.2, 5), Vec3(0, 0, -1)}));
  EXPECT_NEAR((g.scene().contour[0] - (p0 + Vec3(0.3, 0.2, 0))).norm(), 0, 1e-12);
  EXPECT_TRUE(g.move(Ray{p0 + Vec3(0.3, 0.2, 5), Vec3(0, 0, -1)}, 0));  // X held
  EXPECT_NEAR((g.scene().contour[0] - (p0 + Vec3(0.3, 0, 0))).norm(), 0, 1e-12);
  EXPECT_FALSE(g.move(Ray{p0, Vec3(1, 0, 0)})) << "a ray along the plane moves nothing";
  EXPECT_EQ(g.release("drag").ids, std::vector<int>{0});
  // Pattern view: the pattern point follows the mouse.
  DragGesture q = DragGesture::press_pattern(scene, {1}, scene.pattern[1]);
  EXPECT_TRUE(q.move_to(scene.pattern[1] + Vec2(0.1, 0)));
  EXPECT_NEAR((q.scene().pattern[1] - scene.pattern[1] - Vec2(0.1, 0)).norm(), 0, 1e-12);
}

}  // namespace

namespace {

TEST(MakeValid, AValidContourStaysAndAStretchedOneBecomesASheet) {
  for (const char* name : {"accordion", "cylinder", "cone", "curved-fold", "l-bracket", "letter-u"}) {
    const Scene scene = make_example(name, 48).scene;
    const MakeValidResult same = make_valid(scene);
    ASSERT_TRUE(same.ok) << name;
    EXPECT_EQ(same.scene.contour, scene.contour) << name << ": a valid contour is its own nearest";
    EXPECT_EQ(same.max_move, 0) << name;
    // A chain drag leaves a contour no simple sheet has; making it valid gives one that folds exactly.
    DragGesture chain = DragGesture::press_sheet(scene, nullptr, {0}, 0, {}, DragMode::Chain);
    chain.move_by(Vec3(0, 0, 0.2 * diagonal(scene)));
    const Scene bad = chain.scene();
    ASSERT_GT(contour_validity(bad).max_chord_stretch, 0.01) << name;
    const MakeValidResult mv = make_valid(bad);
    ASSERT_TRUE(mv.ok) << name;
    const ContourValidity v = contour_validity(mv.scene);
    EXPECT_LT(v.max_edge_error, 1e-3) << name;
    EXPECT_LT(v.max_chord_stretch, 5e-3) << name;
    EXPECT_GT(mv.max_move, 0) << name;
    EXPECT_LT(mv.max_move, 0.3 * diagonal(scene)) << name << ": near the given contour";
    for (size_t i = 0; i < bad.pattern.size(); ++i) EXPECT_EQ(mv.scene.pattern[mv.index_of_start[i]], bad.pattern[i]);
    const FoldResult F = fold(mv.scene, mv.scene.settings);
    ASSERT_TRUE(F.ok) << name;
    EXPECT_LT(F.stats.max_rel_edge_error, 0.01) << name;
    EXPECT_LT(F.stats.max_rel_edge_error, fold(bad, bad.settings).stats.max_rel_edge_error) << name;
  }
}

TEST(PaperDrag, PrescribedCreasesAreHingesAndAnchorsTurnWithTheirPieces) {
  const Scene scene = make_example("creased-accordion", 48).scene;
  const FoldResult base = fold(scene, scene.settings);
  ASSERT_TRUE(base.ok);
  DragGesture g = DragGesture::press_sheet(scene, &base.tree, {0}, 0, {}, DragMode::Paper);
  g.move_by(Vec3(0, 0, 0.3 * diagonal(scene)));
  const Scene& s = g.scene();
  ASSERT_EQ(s.creases.size(), scene.creases.size());
  ASSERT_EQ(s.anchors.size(), scene.anchors.size());
  EXPECT_NE(s.anchors[0].position, scene.anchors[0].position) << "the anchor on the grabbed panel moved with it";
  // No anchor is farther from a contour point than on the (convex) sheet, and the fold keeps them.
  for (const Anchor& a : s.anchors)
    for (size_t i = 0; i < s.pattern.size(); ++i)
      EXPECT_LE((a.position - s.contour[i]).norm(), (a.pattern - s.pattern[i]).norm() * (1 + 1e-9) + 1e-12);
  const FoldResult F = fold(s, s.settings);
  ASSERT_TRUE(F.ok);
  EXPECT_EQ(F.prescribed_creases, 4);
  EXPECT_EQ(F.anchor_error, 0);
  EXPECT_LT(F.stats.max_rel_edge_error, 0.01);
  for (const Message& m : F.warnings) EXPECT_NE(m.code, "stretched_anchor") << m.text;
}

TEST(ContourValidity, ChordsAcrossANotchAreMeasuredOnTheSheet) {
  // letter-u's arms are folded opposite ways: its tips end 65 % farther apart than straight across
  // the notch, but far closer than the way round it on the sheet. The contour is valid.
  const Scene scene = make_example("letter-u", 48).scene;
  double straight_stretch = 0;
  for (size_t i = 0; i < scene.pattern.size(); ++i)
    for (size_t j = i + 1; j < scene.pattern.size(); ++j) {
      const double l2 = (scene.pattern[i] - scene.pattern[j]).norm();
      straight_stretch = std::max(straight_stretch, ((scene.contour[i] - scene.contour[j]).norm() - l2) / l2);
    }
  EXPECT_GT(straight_stretch, 0.5);
  EXPECT_LT(contour_validity(scene).max_chord_stretch, 1e-12);
  // Pulled apart beyond what the sheet allows, the tips are a stretched chord, and named.
  Scene pulled = scene;
  for (size_t i = 0; i < pulled.pattern.size(); ++i)
    if (pulled.pattern[i].y() > 1.5) pulled.contour[i].z() *= 3;
  const ContourValidity v = contour_validity(pulled);
  EXPECT_GT(v.max_chord_stretch, 0.01);
  ASSERT_GE(v.worst_chord[0], 0);
  EXPECT_GT(scene.pattern[v.worst_chord[0]].y(), 1.5);
}

TEST(MakeValid, RefusesWhatCannotBeFolded) {
  Scene s;
  s.pattern = {{0, 0}, {1, 0}, {2, 0}};
  s.contour = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const MakeValidResult mv = make_valid(s);
  EXPECT_FALSE(mv.ok);
  ASSERT_FALSE(mv.errors.empty());
  EXPECT_EQ(mv.errors[0].code, "zero_area");
}

}  // namespace

TEST(DragGesture, AnAnchorDragsLikeAPointAndUndoesAsOneCommand) {
  const Scene scene = make_example("creased-accordion", 48).scene;
  DragGesture g = DragGesture::press_anchor_sheet(scene, 1, {Vec3(2, 0.75, 5), Vec3(0, 0, -1)}, Vec3::UnitZ());
  EXPECT_EQ(g.anchor(), 1);
  ASSERT_TRUE(g.move_by(Vec3(0, 0, 0.1)));
  EXPECT_EQ(g.scene().anchors[1].position, scene.anchors[1].position + Vec3(0, 0, 0.1));
  EXPECT_EQ(g.scene().contour, scene.contour) << "the contour stays";
  const EditCommand c = g.release("drag anchor");
  ASSERT_FALSE(c.empty());
  History h;
  h.push(c);
  Scene s = g.scene();
  ASSERT_TRUE(h.undo(s));
  EXPECT_EQ(s.anchors[1].position, scene.anchors[1].position);
  ASSERT_TRUE(h.redo(s));
  EXPECT_EQ(s.anchors[1].position, g.scene().anchors[1].position);
  // In the pattern view its pattern position moves.
  DragGesture p = DragGesture::press_anchor_pattern(scene, 0, Vec2(0.4, 0.75));
  ASSERT_TRUE(p.move_to(Vec2(0.5, 0.7)));
  EXPECT_TRUE((p.scene().anchors[0].pattern - Vec2(0.5, 0.7)).norm() < 1e-12);
}

TEST(PaperDrag, AHoleTurnsWithItsPieceAndUndoesWithTheDrag) {
  const Scene scene = make_example("holed-cylinder", 96).scene;
  const FoldResult base = fold(scene, scene.settings);
  ASSERT_TRUE(base.ok);
  DragGesture g = DragGesture::press_sheet(scene, &base.tree, {0}, 0, {}, DragMode::Paper);
  for (int k = 1; k <= 10; ++k) g.move_by(Vec3(0.1, 0, 0.4) * (k / 10.0));
  const Scene& s = g.scene();
  ASSERT_EQ(s.holes.size(), scene.holes.size());
  double moved = 0;
  for (size_t h = 0; h < s.holes.size(); ++h) {
    ASSERT_EQ(s.holes[h].pattern, scene.holes[h].pattern);
    for (size_t i = 0; i < s.holes[h].contour.size(); ++i)
      moved = std::max(moved, (s.holes[h].contour[i] - scene.holes[h].contour[i]).norm());
  }
  EXPECT_GT(moved, 0.01) << "some hole turned with its piece";
  const FoldResult after = fold(s, s.settings);
  ASSERT_TRUE(after.ok) << after.errors[0].text;
  EXPECT_LT(after.stats.max_rel_edge_error, 0.01) << "the dragged sheet with its holes is still paper";
  History history;
  history.push(g.release("drag"));
  Scene back = s;
  ASSERT_TRUE(history.undo(back));
  EXPECT_TRUE(same_holes(back.holes, scene.holes));
  EXPECT_EQ(back.contour, scene.contour);
}
