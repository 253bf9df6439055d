// The paper drag of a crease pattern moves it as rigid origami. Dragging a Miura-ori's corner to where
// the closed-form Miura-ori at another fold puts it folds (or unfolds) the whole sheet into that state;
// every frame keeps its edges and flat facets, adds no crease, holds its pins, and folds back exactly.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <numbers>

#include "core/creases/crease_pattern.h"
#include "core/creases/crease_sheet.h"
#include "core/fold.h"
#include "editor/crease_drag.h"
#include "editor/drag_run.h"
#include "editor/gesture.h"
#include "support/crease_truths.h"

using namespace paperfold;
using namespace paperfold::editor;
using paperfold::testing::CreaseTruth;

namespace crease_drag_test {

double diagonal(const Scene& s) {
  Eigen::AlignedBox2d b;
  for (const Vec2& p : s.pattern) b.extend(p);
  return b.diagonal().norm();
}

Vec3 folded_at(const CreaseTruth& T, const Vec2& p) {
  int best = 0;
  for (size_t i = 0; i < T.points.size(); ++i)
    if ((T.points[i] - p).norm() < (T.points[best] - p).norm()) best = int(i);
  return T.folded[best];
}

// The truth's folded frame: contour = its folded border, anchors = its folded points inside.
Scene frame_of(const CreaseTruth& T) {
  Scene s = T.scene;
  for (size_t i = 0; i < s.pattern.size(); ++i) s.contour[i] = folded_at(T, s.pattern[i]);
  for (const Vec2& p : T.points) {
    bool on_contour = false;
    for (const Vec2& q : s.pattern) on_contour |= (p - q).norm() < 1e-12;
    if (!on_contour) s.anchors.push_back({p, folded_at(T, p)});
  }
  return s;
}

// Every point of `frame` (contour and anchors) against the truth, after the best rigid motion,
// relative to the diagonal.
double distance_to(const Scene& frame, const CreaseTruth& T) {
  std::vector<Vec3> a, b;
  for (size_t i = 0; i < frame.pattern.size(); ++i) a.push_back(frame.contour[i]), b.push_back(folded_at(T, frame.pattern[i]));
  for (const Anchor& k : frame.anchors) a.push_back(k.position), b.push_back(folded_at(T, k.pattern));
  Eigen::Matrix3Xd A(3, a.size()), B(3, b.size());
  for (size_t i = 0; i < a.size(); ++i) A.col(i) = a[i], B.col(i) = b[i];
  const Eigen::Matrix4d M = Eigen::umeyama(A, B, false);
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, (M.topLeftCorner<3, 3>() * A.col(i) + M.topRightCorner<3, 1>() - B.col(i)).norm());
  return worst / diagonal(frame);
}

int corner(const Scene& s) {
  int c = 0;
  for (size_t i = 0; i < s.pattern.size(); ++i)
    if (s.pattern[i].sum() < s.pattern[c].sum()) c = int(i);
  return c;
}

// Edges and facets of a frame, measured on its own crease sheet.
struct FrameCheck {
  double max_edge_error = 0, facet_bending_max = 0;
};
FrameCheck check(const Scene& frame) {
  const CreaseSheet C = build_crease_sheet(frame, 1e-6 * diagonal(frame));
  CreaseState st;
  EXPECT_TRUE(state_of_frame(frame, C, 1e-9 * diagonal(frame), st));
  FrameCheck f;
  for (size_t e = 0; e < C.edges.size(); ++e) {
    const double L = (st.position[C.edges[e][0]] - st.position[C.edges[e][1]]).norm();
    f.max_edge_error = std::max(f.max_edge_error, std::abs(L - C.rest_length[e]) / C.rest_length[e]);
  }
  for (size_t h = 0; h < C.hinges.size(); ++h)
    if (C.hinges[h].kind == Hinge::Kind::Facet) f.facet_bending_max = std::max(f.facet_bending_max, std::abs(st.angle[h]));
  return f;
}

// The largest difference (radians) between a fold edge's recorded dihedral and the one its two
// triangles make.
double largest_angle_mismatch(const FoldMesh& M) {
  std::map<std::pair<int, int>, std::vector<int>> around;
  for (size_t t = 0; t < M.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = M.triangles[t][k], b = M.triangles[t][(k + 1) % 3];
      around[std::minmax(a, b)].push_back(int(t));
    }
  double worst = 0;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    if (M.edge_class[e] != EdgeClass::Mountain && M.edge_class[e] != EdgeClass::Valley) continue;
    const auto& tri = around[std::minmax(M.edges[e][0], M.edges[e][1])];
    if (tri.size() != 2) continue;
    auto far = [&](int t) {
      for (int v : M.triangles[t])
        if (v != M.edges[e][0] && v != M.edges[e][1]) return v;
      return -1;
    };
    const Vec3 a = M.position[M.edges[e][0]], b = M.position[M.edges[e][1]];
    const Vec3 n1 = (b - a).cross(M.position[far(tri[0])] - a), n2 = (b - a).cross(M.position[far(tri[1])] - a);
    const double open = std::atan2(n1.cross(n2).norm(), n1.dot(n2));  // 0 flat .. pi folded shut
    const double turn = std::numbers::pi - open;
    worst = std::max(worst, std::abs(turn - std::abs(M.edge_dihedral[e])));
  }
  return worst;
}

struct MiuraCase {
  int nx, ny;
  double a, b, delta, psi_from, psi_to;
};

class MiuraCornerDrag : public ::testing::TestWithParam<MiuraCase> {};

TEST_P(MiuraCornerDrag, FoldsTheWholeSheetIntoTheClosedFormStateAtTheCornersTarget) {
  const MiuraCase c = GetParam();
  const CreaseTruth from = paperfold::testing::miura_truth(c.nx, c.ny, c.a, c.b, c.delta, c.psi_from);
  const CreaseTruth to = paperfold::testing::miura_truth(c.nx, c.ny, c.a, c.b, c.delta, c.psi_to);
  const Scene start = frame_of(from);
  const double diag = diagonal(start);
  const int k = corner(start);
  ASSERT_TRUE(is_crease_drag_scene(start));
  DragGesture g = DragGesture::press_sheet(start, nullptr, {k}, k, {}, DragMode::Paper);
  ASSERT_TRUE(g.crease_drag());
  // The target: the corner of the other state, placed so that the facet the drag holds still (the
  // one nearest the centre) coincides in both.
  const CreaseSheet C = build_crease_sheet(start, 1e-6 * diag);
  Vec2 centre = Vec2::Zero();
  for (const Vec2& p : C.pattern) centre += p;
  centre /= double(C.pattern.size());
  int hold = 0;
  for (int t = 0; t < int(C.triangles.size()); ++t) {
    auto mid = [&](int u) { return (C.pattern[C.triangles[u][0]] + C.pattern[C.triangles[u][1]] + C.pattern[C.triangles[u][2]]) / 3.0; };
    if ((mid(t) - centre).norm() < (mid(hold) - centre).norm()) hold = t;
  }
  Eigen::Matrix3d P, Q;
  for (int j = 0; j < 3; ++j) P.col(j) = folded_at(to, C.pattern[C.triangles[hold][j]]), Q.col(j) = folded_at(from, C.pattern[C.triangles[hold][j]]);
  const Eigen::Matrix4d M = Eigen::umeyama(P, Q, false);
  const Vec3 target = M.topLeftCorner<3, 3>() * folded_at(to, start.pattern[k]) + M.topRightCorner<3, 1>();
  const Vec3 offset = target - start.contour[k];
  const size_t creases = start.creases.size();
  for (int f = 1; f <= 10; ++f) {
    g.move_by(offset * (f / 10.0));
    const FrameCheck fc = check(g.scene());
    EXPECT_LT(fc.max_edge_error, 1e-8) << "frame " << f;
    EXPECT_LT(fc.facet_bending_max, 1e-6) << "frame " << f;
    EXPECT_EQ(g.scene().creases.size(), creases) << "no crease is added across a facet";
    EXPECT_EQ(g.scene().pattern, start.pattern);
  }
  g.settle();
  EXPECT_LT(g.reach_error(), 1e-6 * diag);
  EXPECT_LT(distance_to(g.scene(), to), 1e-5) << "the whole sheet is the other fold";
  EXPECT_GT(distance_to(start, to), 0.02) << "the two states differ";
  // The dragged scene folds back exactly, and its creases carry the angles they have in it (what a
  // FOLD export writes as edges_foldAngle, from which other tools refold it).
  const FoldResult F = fold(g.scene(), g.scene().settings);
  ASSERT_TRUE(F.ok);
  EXPECT_LT(F.stats.max_rel_edge_error, 1e-8);
  EXPECT_LT(largest_angle_mismatch(F.mesh), 1e-6);
}

// Tuned on the first; the others are held out (other sizes, shapes and directions).
INSTANTIATE_TEST_SUITE_P(Truths, MiuraCornerDrag,
                         ::testing::Values(MiuraCase{4, 4, 1.0, 1.0, 15, 40, 60}, MiuraCase{6, 3, 1.0, 1.3, 25, 60, 30},
                                           MiuraCase{5, 5, 1.2, 0.8, 20, 50, 65}, MiuraCase{3, 7, 0.7, 1.0, 10, 70, 45}));

TEST(CreaseDrag, AnUnfoldedCreasePatternDragsFromItsSolvedStateAndAPinStays) {
  const CreaseTruth T = paperfold::testing::miura_truth(5, 4, 1.0, 1.0, 20, 50);
  Scene scene = T.scene;
  scene.settings.fold_amount = 0.5;
  const FoldResult base = fold(scene, scene.settings);
  ASSERT_TRUE(base.ok && base.crease_pattern.solved);
  const int k = corner(scene);
  int far = 0;
  for (size_t i = 0; i < scene.pattern.size(); ++i)
    if ((scene.pattern[i] - scene.pattern[k]).norm() > (scene.pattern[far] - scene.pattern[k]).norm()) far = int(i);
  DragGesture g = DragGesture::press_sheet(scene, nullptr, {k}, k, {far}, DragMode::Paper, {}, Vec3::UnitZ(),
                                           &base.crease_pattern.state);
  ASSERT_TRUE(g.crease_drag());
  // The press sees the folded sheet, not the flat pattern.
  EXPECT_GT(std::abs(g.start_positions()[k].z()) + (g.start_positions()[k] - scene.contour[k]).norm(), 1e-3);
  const Vec3 pinned_at = g.start_positions()[far];
  const double diag = diagonal(scene);
  for (int f = 1; f <= 8; ++f) {
    g.move_by(Vec3(0.02, 0.02, 0.1) * diag * (f / 8.0));
    const auto& idx = g.index_of_start();
    const FrameCheck fc = check(g.scene());
    EXPECT_LT(fc.max_edge_error, 1e-8) << "frame " << f;
    EXPECT_LT(fc.facet_bending_max, 1e-6) << "frame " << f;
    EXPECT_LT((g.scene().contour[idx[far]] - pinned_at).norm(), 0.01 * diag) << "the pin holds, frame " << f;
  }
  EXPECT_GT((g.scene().contour[g.index_of_start()[k]] - g.start_positions()[k]).norm(), 0.02 * diag) << "the corner moved";
  // A second drag starts from the first one's frame (its contour and anchors place every point).
  DragGesture h = DragGesture::press_sheet(g.scene(), nullptr, {g.index_of_start()[k]}, g.index_of_start()[k], {}, DragMode::Paper);
  ASSERT_TRUE(h.crease_drag());
  h.move_by(Vec3(0, 0, -0.05 * diag));
  EXPECT_LT(check(h.scene()).max_edge_error, 1e-8);
}

TEST(CreaseDrag, AFlatPatternWithAHingeIsACreaseDragAndAPlacedOneIsTheHingeDrags) {
  Scene s;
  s.pattern = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  Crease c;
  c.pattern = {Vec2(1, 0), Vec2(1, 1)};
  c.assignment = 'V';
  c.angle = 90;
  s.creases.push_back(c);
  EXPECT_TRUE(is_crease_drag_scene(s)) << "the crease solver folds a flat pattern, so its drag moves it";
  const FoldResult base = fold(s, s.settings);
  ASSERT_TRUE(base.ok && base.crease_pattern.solved);
  DragGesture g = DragGesture::press_sheet(s, nullptr, {1}, 1, {}, DragMode::Paper, {}, Vec3::UnitZ(), &base.crease_pattern.state);
  ASSERT_TRUE(g.crease_drag());
  g.move_by(Vec3(0, 0, 0.3));
  g.settle();
  EXPECT_LT(check(g.scene()).max_edge_error, 1e-9);
  EXPECT_EQ(g.scene().creases.size(), 1u) << "no crease is added across the two facets";
  // Placed in 3D (a folded contour, no anchors), its border-to-border crease is a hinge of the hinge drag.
  Scene placed = base.crease_pattern.folded_frame;
  EXPECT_FALSE(is_crease_drag_scene(placed));
  EXPECT_FALSE(DragGesture::press_sheet(placed, nullptr, {1}, 1, {}, DragMode::Paper).crease_drag());
}

// A pop-up card: a 2 × 1 card with a valley spine, two cuts across it and the strip between them
// creased to stand as a step (editor-side twin of tests/core/creases/holes_and_cuts_test.cpp).
Scene popup_card() {
  Scene s;
  s.pattern = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  for (const Vec2& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  for (double y : {0.4, 0.6}) {
    Cut c;
    c.pattern = {{0.7, y}, {1.3, y}};
    for (const Vec2& p : c.pattern) c.left.emplace_back(p.x(), p.y(), 0);
    c.right = c.left;
    s.cuts.push_back(c);
  }
  s.creases = {{{{1, 0}, {1, 0.4}}, 'V', 90}, {{{1, 0.6}, {1, 1}}, 'V', 90}, {{{1, 0.4}, {1, 0.6}}, 'M', 90},
               {{{0.7, 0.4}, {0.7, 0.6}}, 'V', 90}, {{{1.3, 0.4}, {1.3, 0.6}}, 'V', 90}};
  return s;
}

TEST(CreaseDrag, ACutCreasePatternDragsAsRigidOrigamiAndItsFramesRefold) {
  const Scene card = popup_card();
  ASSERT_TRUE(is_crease_drag_scene(card));
  DragRequest r;
  r.points = {2};
  r.by = Vec3(0, 0, 0.3);
  const DragRun first = run_drag(card, r);
  ASSERT_TRUE(first.ok()) << first.errors[0].text;
  EXPECT_TRUE(first.crease_drag);
  EXPECT_LT(first.max_edge_error, 1e-9);
  ASSERT_EQ(first.scene.cuts.size(), 2u);
  // The frame places every point, lips included: it folds as laid out, exactly, and drags on.
  const FoldResult R = fold(first.scene, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-9);
  EXPECT_EQ(R.self_intersections, 0);
  const DragRun again = run_drag(first.scene, r);
  ASSERT_TRUE(again.ok()) << again.errors[0].text;
  EXPECT_TRUE(again.crease_drag);
  EXPECT_LT(again.max_edge_error, 1e-9);
  // The corner went up; the strip's lips parted from the card's.
  EXPECT_GT(again.scene.contour[2].z(), first.scene.contour[2].z() - 1e-9);
  const Cut& c = again.scene.cuts[0];
  double gap = 0;
  for (size_t i = 0; i < c.left.size(); ++i) gap = std::max(gap, (c.left[i] - c.right[i]).norm());
  EXPECT_GT(gap, 0.05);
}

}  // namespace crease_drag_test
