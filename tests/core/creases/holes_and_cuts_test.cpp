// Creases on sheets with holes and cuts: crease patterns folded by the crease solver, and placed
// creases folded by their splits (a hole joined to the border along them), against rigid folded
// states in closed form: a frame folded across its hole, pop-up cards whose strips stand between the card's
// halves (a rhombus in section, and a kite where the strip's sides differ), and a flap cut from the
// border. Each truth maps every part of the sheet rigidly; the fold's mesh is compared triangle by
// triangle, each vertex by the map of the part that holds the triangle (so a cut's two lips are each
// measured on their own side), after the best rigid motion.
//
// The frame with one hole and the symmetric pop-up were the cases looked at while the solver learnt
// its inner-border closure, and the placed frame while the prescribed splits learnt their bridges;
// the frame with two holes, the kite pop-ups, the random flaps and the placed frames' refolds were
// written afterwards and changed nothing.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "core/fold.h"
#include "core/sheet/geometry.h"

namespace paperfold::holes_and_cuts_truths {

using Map = std::function<Vec3(const Vec2&, double side)>;  // side ±1 mirrors z (either handedness)

struct Truth {
  Scene scene;
  double fold_amount = 1;
  std::function<int(const Vec2&)> part;  // the part that holds a pattern point
  std::vector<Map> maps;                 // per part
};

std::vector<Vec3> flat(const std::vector<Vec2>& P) {
  std::vector<Vec3> out;
  for (const Vec2& p : P) out.emplace_back(p.x(), p.y(), 0.0);
  return out;
}

Crease crease(const Vec2& a, const Vec2& b, double turn_radians) {
  return {{a, b}, turn_radians > 0 ? 'V' : 'M', std::abs(turn_radians) * 180 / std::numbers::pi};
}

Cut flat_cut(const std::vector<Vec2>& P) { return {P, flat(P), flat(P)}; }

// The rotation of the plane z = 0 about the line through `a` along `d` (unit, in the plane) by
// `angle`, the side left of d rising toward +z for a positive angle.
Vec3 turn_about(const Vec2& p, const Vec2& a, const Vec2& d, double angle, double side) {
  const Vec2 n(-d.y(), d.x());  // left of d
  const double along = (p - a).dot(d), off = (p - a).dot(n);
  const Vec2 foot = a + along * d;
  return Vec3(foot.x(), foot.y(), 0) + off * std::cos(angle) * Vec3(n.x(), n.y(), 0) + Vec3(0, 0, side * off * std::sin(angle));
}

// A rectangle [0, W] × [0, H] with holes (axis-aligned boxes lo-hi) folded by `angle` along the line
// through `a` and `b` (crossing the sheet and every hole), the side left of a→b turned.
Truth frame_truth(double W, double H, const std::vector<std::pair<Vec2, Vec2>>& boxes, const Vec2& a, const Vec2& b,
                  double angle) {
  Truth T;
  T.scene.pattern = {{0, 0}, {W, 0}, {W, H}, {0, H}};
  T.scene.contour = flat(T.scene.pattern);
  const Vec2 d = (b - a).normalized();
  // The crease pieces between the holes: the line cut where it enters and leaves each box.
  std::vector<double> stops{0};
  const double len = (b - a).norm();
  for (const auto& [lo, hi] : boxes) {
    Hole h;
    h.pattern = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    h.contour = flat(h.pattern);
    T.scene.holes.push_back(h);
    double t0 = (lo.x() - a.x()) / d.x(), t1 = (hi.x() - a.x()) / d.x();  // the line crosses each box's sides x = lo, hi
    stops.push_back(std::min(t0, t1)), stops.push_back(std::max(t0, t1));
  }
  stops.push_back(len);
  std::sort(stops.begin(), stops.end());
  for (size_t k = 0; k + 1 < stops.size(); k += 2) T.scene.creases.push_back(crease(a + stops[k] * d, a + stops[k + 1] * d, angle));
  T.part = [=](const Vec2& p) { return cross2(d, p - a) > 0 ? 1 : 0; };
  T.maps = {[](const Vec2& p, double) { return Vec3(p.x(), p.y(), 0); },
            [=](const Vec2& p, double side) { return turn_about(p, a, d, angle, side); }};
  return T;
}

// A card [0, 2] × [0, 1] folded by `theta` along its spine x = 1, with strips [1 - d1, 1 + d2] ×
// [y0, y1] cut free along their long sides: each strip stands between the halves, its section the
// kite O A B C (O the spine, A = 1 - d1 on the left half, C at d2 along the turned right half, B the
// mirror of O across AC), its own spine at x = 1.
struct Strip {
  double d1, d2, y0, y1;
};

Truth popup_truth(const std::vector<Strip>& strips, double theta) {
  Truth T;
  T.scene.pattern = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  T.scene.contour = flat(T.scene.pattern);
  const Eigen::Vector2d O(1, 0);  // sections in (x, z)
  std::vector<double> spine{0};
  struct Section {
    Eigen::Vector2d A, B, C;
  };
  std::vector<Section> sections;
  for (const Strip& s : strips) {
    const Eigen::Vector2d A(1 - s.d1, 0), C(1 + s.d2 * std::cos(theta), s.d2 * std::sin(theta));
    const Eigen::Vector2d u = (C - A).normalized(), foot = A + (O - A).dot(u) * u;
    const Eigen::Vector2d B = 2 * foot - O;
    sections.push_back({A, B, C});
    auto turn = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) { return std::atan2(p.x() * q.y() - p.y() * q.x(), p.dot(q)); };
    const Eigen::Vector2d left(1, 0), right(std::cos(theta), std::sin(theta)), w1 = (B - A).normalized(), w2 = (C - B).normalized();
    T.scene.creases.push_back(crease({1 - s.d1, s.y0}, {1 - s.d1, s.y1}, turn(left, w1)));
    T.scene.creases.push_back(crease({1, s.y0}, {1, s.y1}, turn(w1, w2)));
    T.scene.creases.push_back(crease({1 + s.d2, s.y0}, {1 + s.d2, s.y1}, turn(w2, right)));
    T.scene.cuts.push_back(flat_cut({{1 - s.d1, s.y0}, {1 + s.d2, s.y0}}));
    T.scene.cuts.push_back(flat_cut({{1 - s.d1, s.y1}, {1 + s.d2, s.y1}}));
    spine.push_back(s.y0), spine.push_back(s.y1);
  }
  spine.push_back(1);
  std::sort(spine.begin(), spine.end());
  for (size_t k = 0; k + 1 < spine.size(); k += 2) T.scene.creases.push_back(crease({1, spine[k]}, {1, spine[k + 1]}, theta));
  T.part = [=](const Vec2& p) {
    for (size_t k = 0; k < strips.size(); ++k)
      if (p.y() > strips[k].y0 && p.y() < strips[k].y1 && p.x() > 1 - strips[k].d1 && p.x() < 1 + strips[k].d2)
        return 2 + 2 * int(k) + (p.x() > 1 ? 1 : 0);
    return p.x() > 1 ? 1 : 0;
  };
  auto at = [](const Eigen::Vector2d& s, double y, double side) { return Vec3(s.x(), y, side * s.y()); };
  T.maps = {[=](const Vec2& p, double) { return Vec3(p.x(), p.y(), 0); },
            [=](const Vec2& p, double side) {
              return at(O + (p.x() - 1) * Eigen::Vector2d(std::cos(theta), std::sin(theta)), p.y(), side);
            }};
  for (size_t k = 0; k < strips.size(); ++k) {
    const Section S = sections[k];
    const double d1 = strips[k].d1, d2 = strips[k].d2;
    T.maps.push_back([=](const Vec2& p, double side) { return at(S.A + (p.x() - (1 - d1)) / d1 * (S.B - S.A), p.y(), side); });
    T.maps.push_back([=](const Vec2& p, double side) { return at(S.B + (p.x() - 1) / d2 * (S.C - S.B), p.y(), side); });
  }
  return T;
}

// A square [0, 2]² with a cut from the left edge at height h to depth w, and a crease from the cut's
// tip up to the top edge: the flap above the cut turns about x = w by `angle`.
Truth flap_truth(double h, double w, double angle) {
  Truth T;
  T.scene.pattern = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  T.scene.contour = flat(T.scene.pattern);
  T.scene.cuts.push_back(flat_cut({{0, h}, {w, h}}));
  const Vec2 a(w, h), d(0, 1);  // the flap lies left of the crease's walk up
  T.scene.creases.push_back(crease({w, h}, {w, 2}, angle));
  T.part = [=](const Vec2& p) { return p.x() < w && p.y() > h ? 1 : 0; };
  T.maps = {[](const Vec2& p, double) { return Vec3(p.x(), p.y(), 0); },
            [=](const Vec2& p, double side) { return turn_about(p, a, d, angle, side); }};
  return T;
}

// The fold of the truth's scene against the truth: the largest distance of a mesh vertex from where
// its triangle's part puts it, after the best rigid motion (either handedness of the truth), over
// the pattern's diagonal.
double distance_to_truth(const Truth& T, const FoldResult& R) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::AlignedBox2d box;
  for (const Vec2& p : T.scene.pattern) box.extend(p);
  for (double side : {1.0, -1.0}) {
    std::vector<Vec3> X, Y;
    for (const Tri& t : R.mesh.triangles) {
      const Vec2 c = (R.mesh.pattern[t[0]] + R.mesh.pattern[t[1]] + R.mesh.pattern[t[2]]) / 3.0;
      const Map& m = T.maps[T.part(c)];
      for (int v : t) X.push_back(R.mesh.position[v]), Y.push_back(m(R.mesh.pattern[v], side));
    }
    Eigen::Matrix3Xd A(3, X.size()), B(3, Y.size());
    for (size_t i = 0; i < X.size(); ++i) A.col(i) = X[i], B.col(i) = Y[i];
    const Eigen::Matrix4d M = Eigen::umeyama(A, B, false);
    double worst = 0;
    for (size_t i = 0; i < X.size(); ++i)
      worst = std::max(worst, (M.topLeftCorner<3, 3>() * X[i] + M.topRightCorner<3, 1>() - Y[i]).norm());
    best = std::min(best, worst / box.diagonal().norm());
  }
  return best;
}

FoldResult fold_truth(const Truth& T) {
  FoldOptions o;
  o.fold_amount = T.fold_amount;
  return fold(T.scene, o);
}

void expect_exact(const Truth& T, const char* what) {
  const FoldResult R = fold_truth(T);
  ASSERT_TRUE(R.ok) << what << ": " << R.errors[0].text;
  EXPECT_TRUE(R.crease_pattern.report.converged) << what;
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-9) << what;
  EXPECT_LT(R.crease_pattern.report.crease_angle_rms_error, 1e-6) << what;
  EXPECT_LT(distance_to_truth(T, R), 1e-8) << what;
  EXPECT_NEAR(R.stats.area_ratio, 1.0, 1e-9) << what;
  EXPECT_EQ(R.self_intersections, 0) << what;
}

TEST(HolesAndCuts, AFrameFoldsAcrossItsHole) {
  for (double deg : {60.0, 120.0, 175.0}) {
    Truth T = frame_truth(3, 3, {{{1, 1}, {2, 2}}}, {0, 1.5}, {3, 1.5}, deg * std::numbers::pi / 180);
    expect_exact(T, "frame");
    // The folded frame carries the hole, solved: its far corners turned with the flap.
    const FoldResult R = fold_truth(T);
    ASSERT_EQ(R.crease_pattern.folded_frame.holes.size(), 1u);
    const Hole& H = R.crease_pattern.folded_frame.holes[0];
    ASSERT_EQ(H.pattern.size(), 6u);  // its corners and the crease's two ends on it
    EXPECT_NEAR((H.contour[0] - H.contour[2]).norm(), (H.pattern[0] - H.pattern[2]).norm(), 1e-9);
  }
}

TEST(HolesAndCuts, AFrameWithTwoHolesFoldsAlongAnObliqueLine) {  // held out
  Truth T = frame_truth(4, 2, {{{0.7, 0.6}, {1.3, 1.4}}, {{2.6, 0.6}, {3.4, 1.4}}}, {0, 0.8}, {4, 1.3}, 1.9);
  expect_exact(T, "two holes");
}

TEST(HolesAndCuts, APopUpCardStandsItsStripBetweenTheHalves) {
  for (double amount : {0.25, 0.5, 1.0}) {
    Truth T = popup_truth({{0.3, 0.3, 0.4, 0.6}}, std::numbers::pi / 2);
    // A rhombus in section: every crease turns by the same share, so every fold amount is rigid.
    T.fold_amount = amount;
    Truth at = popup_truth({{0.3, 0.3, 0.4, 0.6}}, amount * std::numbers::pi / 2);
    at.scene = T.scene;  // the creases' full angles, folded to a share of them
    at.fold_amount = amount;
    expect_exact(at, "pop-up");
    const FoldResult R = fold_truth(at);
    ASSERT_EQ(R.crease_pattern.folded_frame.cuts.size(), 2u);
    const Cut& c = R.crease_pattern.folded_frame.cuts[0];
    ASSERT_EQ(c.pattern.size(), 3u);  // its tips and where the spine crosses it
    EXPECT_EQ(c.left[0], c.right[0]);  // the tips hold the lips together
    // At the spine the lips part: the strip's edge stands off the card's.
    EXPECT_NEAR((c.left[1] - c.right[1]).norm(), 2 * 0.3 * std::sin(amount * std::numbers::pi / 4), 1e-9) << amount;
  }
}

TEST(HolesAndCuts, KitePopUpsOfUnequalSidesFoldExactly) {  // held out
  expect_exact(popup_truth({{0.35, 0.2, 0.15, 0.35}, {0.25, 0.4, 0.55, 0.85}}, 1.7), "two kites");
  expect_exact(popup_truth({{0.5, 0.3, 0.3, 0.7}}, 1.2), "one kite");
}

TEST(HolesAndCuts, RandomFlapsCutFromTheBorderTurnAboutTheirCrease) {  // held out
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> height(0.5, 1.5), depth(0.5, 1.5), angle(0.5, 2.8);
  for (int k = 0; k < 6; ++k) {
    const double h = height(rng);  // one draw per statement: the same flaps whichever compiler
    const double d = depth(rng);
    const double a = angle(rng);
    const Truth T = flap_truth(h, d, a);
    expect_exact(T, ("flap " + std::to_string(k)).c_str());
  }
}

TEST(HolesAndCuts, CutsThatPartTheSheetAreNamed) {
  Truth T = flap_truth(1, 1, 1.0);
  T.scene.cuts[0].pattern[1] = {2, 1};  // the cut runs on to the far edge
  T.scene.cuts[0].left = T.scene.cuts[0].right = flat(T.scene.cuts[0].pattern);
  const FoldResult R = fold_truth(T);
  ASSERT_FALSE(R.ok);
  EXPECT_EQ(R.errors[0].code, "cuts_part_sheet");
}

// The truth's scene placed as its truth has it (contour, holes, creases on the fold line): folded by
// prescribed splits, not by the solver.
Scene placed(const Truth& T, const Scene& frame) {
  Scene s = frame;
  s.anchors.clear();
  auto at = [&](const Vec2& p) { return T.maps[T.part(p)](p, 1.0); };
  for (size_t i = 0; i < s.pattern.size(); ++i) s.contour[i] = at(s.pattern[i]);
  for (Hole& h : s.holes)
    for (size_t i = 0; i < h.pattern.size(); ++i) h.contour[i] = at(h.pattern[i]);
  return s;
}

TEST(HolesAndCuts, PlacedCreasesFoldAFrameAcrossItsHole) {
  const Truth T = frame_truth(3, 3, {{{1, 1}, {2, 2}}}, {0, 1.5}, {3, 1.5}, 1.7);
  // The frame with the crease's ends on the borders, placed by the truth (a two-frame FOLD file's
  // folded frame, or a crease drag's). A point on the crease belongs to either side: both agree.
  const FoldResult solved = fold_truth(T);
  ASSERT_TRUE(solved.ok);
  const Scene s = placed(T, solved.crease_pattern.folded_frame);
  ASSERT_FALSE(s.holes.empty());
  const FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-9);
  EXPECT_LT(distance_to_truth(T, R), 1e-9);
  EXPECT_EQ(R.self_intersections, 0);
  // Both pieces of the crease are valley folds of the mesh: the one the hole is bridged along too.
  int valleys[2] = {0, 0};
  for (size_t e = 0; e < R.mesh.edges.size(); ++e) {
    const Vec2 a = R.mesh.pattern[R.mesh.edges[e][0]], b = R.mesh.pattern[R.mesh.edges[e][1]];
    if (std::abs(a.y() - 1.5) > 1e-12 || std::abs(b.y() - 1.5) > 1e-12) continue;
    EXPECT_EQ(R.mesh.edge_class[e], EdgeClass::Valley) << a.transpose() << " - " << b.transpose();
    ++valleys[a.x() + b.x() < 3 ? 0 : 1];
  }
  EXPECT_GT(valleys[0], 0);
  EXPECT_GT(valleys[1], 0);
}

TEST(HolesAndCuts, SolvedHoledFramesRefoldFromTheirFoldedFrames) {  // held out
  const std::vector<Truth> truths = {
      frame_truth(4, 2, {{{0.7, 0.6}, {1.3, 1.4}}, {{2.6, 0.6}, {3.4, 1.4}}}, {0, 0.8}, {4, 1.3}, 1.9),
      frame_truth(4, 2, {{{0.5, 0.3}, {1.1, 1.6}}}, {0, 1.1}, {4, 0.7}, -2.4),
  };
  for (const Truth& T : truths) {
    const FoldResult solved = fold_truth(T);
    ASSERT_TRUE(solved.ok);
    const Scene& frame = solved.crease_pattern.folded_frame;
    const FoldResult R = fold(frame, FoldOptions{});
    ASSERT_TRUE(R.ok) << R.errors[0].text;
    EXPECT_LT(R.stats.max_rel_edge_error, 1e-9);
    // Every point lands where the solver put it.
    for (size_t v = 0; v < R.mesh.pattern.size(); ++v) {
      double nearest = std::numeric_limits<double>::infinity();
      for (size_t w = 0; w < solved.mesh.pattern.size(); ++w)
        if ((solved.mesh.pattern[w] - R.mesh.pattern[v]).norm() < 1e-9)
          nearest = std::min(nearest, (solved.mesh.position[w] - R.mesh.position[v]).norm());
      if (std::isfinite(nearest)) EXPECT_LT(nearest, 1e-9) << v;
    }
    EXPECT_EQ(R.self_intersections, 0);
  }
}

TEST(HolesAndCuts, AHoleNoCreaseReachesIsBridgedInsideTheSheet) {  // held out
  // A crease across the top half only: the hole below is joined by the shortest bridge.
  Truth T = frame_truth(3, 3, {}, {0, 2.2}, {3, 2.2}, 1.2);
  Hole h;
  h.pattern = {{1, 0.5}, {2, 0.5}, {2, 1.3}, {1, 1.3}};
  h.contour = flat(h.pattern);
  T.scene.holes.push_back(h);
  const FoldResult solved = fold_truth(T);
  ASSERT_TRUE(solved.ok) << solved.errors[0].text;
  EXPECT_LT(distance_to_truth(T, solved), 1e-8);
  const FoldResult R = fold(placed(T, solved.crease_pattern.folded_frame), FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-9);
  EXPECT_LT(distance_to_truth(T, R), 1e-9);
}

}  // namespace paperfold::holes_and_cuts_truths
