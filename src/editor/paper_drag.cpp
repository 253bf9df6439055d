#include "editor/paper_drag.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/fold.h"
#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"

namespace paperfold::editor {
namespace {

constexpr double kKeyEps = 1e-9;  // border keys (edge + t) closer than this are one point


double diagonal(const std::vector<Vec2>& P) {
  Eigen::AlignedBox2d b;
  for (const Vec2& p : P) b.extend(p);
  return std::max(b.diagonal().norm(), 1e-300);
}

// True when the open arc (lo, hi) of the cycle separates key a from key b (the chords cross).
bool crosses(double lo, double hi, double a, double b) {
  auto inside = [&](double k) { return k > lo + kKeyEps && k < hi - kKeyEps; };
  auto on = [&](double k) { return std::abs(k - lo) <= kKeyEps || std::abs(k - hi) <= kKeyEps; };
  if (on(a) || on(b)) return false;
  return inside(a) != inside(b);
}

}  // namespace

PaperDrag::PaperDrag(const Scene& start, const SubdivisionTree* tree, std::vector<int> grabbed, std::set<int> pinned,
                     PaperDragOptions options)
    : start_(start), opt_(options), grabbed_(std::move(grabbed)), pinned_(std::move(pinned)) {
  const int n = int(start_.pattern.size());
  diag_ = diagonal(start_.pattern);
  for (int g : grabbed_) pinned_.erase(g);
  SubdivisionTree own;
  if (!tree) {
    FoldOptions o = straight_folds_only(start_.settings);
    o.check_self_intersections = false;  // only the tree is used
    FoldResult r = fold(start_, o);
    if (r.ok) own = std::move(r.tree);
    tree = &own;
  }
  // The border key (edge + t) of a tree point, or -1 when it is inside the sheet.
  auto key_of = [&](int id) -> double {
    if (id < n) return id;
    const Vec2& p = tree->pattern[id];
    int best = -1;
    double bd = std::numeric_limits<double>::infinity(), bt = 0;
    for (int i = 0; i < n; ++i) {
      double t;
      const double d = segment_distance(p, start_.pattern[i], start_.pattern[(i + 1) % n], &t);
      if (d < bd) bd = d, best = i, bt = t;
    }
    if (best < 0 || bd > 1e-9 * diag_) return -1;
    if (bt < kKeyEps) return best;
    if (bt > 1 - kKeyEps) return (best + 1) % n;
    return best + bt;
  };
  if (int(tree->pattern.size()) >= n && tree->contour_points == n) {
    for (const Split& s : tree->splits) {
      // Straight folds and straight prescribed creases are hinges.
      if ((s.kind != SplitKind::Straight && s.kind != SplitKind::Prescribed) || s.polyline.size() != 2) continue;
      const double ka = key_of(s.polyline.front()), kb = key_of(s.polyline.back());
      if (ka < 0 || kb < 0) continue;
      add_hinge(ka, kb);
    }
  }
  // A hole's points are points of the sheet as anchors are: each turns with the piece that holds it.
  scene_anchors_ = int(start_.anchors.size());
  for (const Hole& h : start_.holes)
    for (size_t k = 0; k < h.pattern.size(); ++k) start_.anchors.push_back({h.pattern[k], h.contour[k]});
  // So are a cut's lips (each lip point just off the cut on its own side, so that it turns with the
  // piece on that side).
  for (const Cut& c : start_.cuts)
    for (const auto* lip : {&c.left, &c.right})
      for (size_t k = 0; k < c.pattern.size(); ++k) {
        const size_t a = k + 1 < c.pattern.size() ? k : k - 1;
        const Vec2 d = (c.pattern[a + 1] - c.pattern[a]).normalized();
        const Vec2 off = (lip == &c.left ? 1e-6 : -1e-6) * diag_ * Vec2(-d.y(), d.x());
        start_.anchors.push_back({c.pattern[k] + off, (*lip)[k]});
      }
  rebuild();
}

PaperDrag::BorderPoint PaperDrag::point_at(double key) const {
  const int n = int(start_.pattern.size());
  BorderPoint b;
  b.edge = int(std::floor(key)) % n;
  b.t = key - std::floor(key);
  b.pattern = (1 - b.t) * start_.pattern[b.edge] + b.t * start_.pattern[(b.edge + 1) % n];
  b.position = (1 - b.t) * start_.contour[b.edge] + b.t * start_.contour[(b.edge + 1) % n];
  return b;
}

void PaperDrag::add_hinge(double ka, double kb) {
  const int n = int(start_.pattern.size());
  if (ka > kb) std::swap(ka, kb);
  if (kb - ka < kKeyEps) return;
  const BorderPoint A = point_at(ka), B = point_at(kb);
  const Vec2 &a2 = A.pattern, &b2 = B.pattern;
  const Vec3 &a3 = A.position, &b3 = B.position;
  if ((b3 - a3).norm() < 1e-12 * diag_) return;
  // A chord along the border (both ends on one edge, or adjacent points of a straight run) is no hinge.
  const Vec2 mid = 0.5 * (a2 + b2);
  for (int i = 0; i < n; ++i) {
    double t;
    if (segment_distance(mid, start_.pattern[i], start_.pattern[(i + 1) % n], &t) < 1e-9 * diag_) return;
  }
  for (const Hinge& h : hinges_)
    if (std::abs(h.key[0] - ka) < kKeyEps && std::abs(h.key[1] - kb) < kKeyEps) return;
  Hinge h;
  h.key[0] = ka;
  h.key[1] = kb;
  h.q = a3;
  h.w = (b3 - a3).normalized();
  hinges_.push_back(std::move(h));
}

int PaperDrag::border_position(double key) const {
  auto it = std::lower_bound(border_.begin(), border_.end(), key - kKeyEps,
                             [](const BorderPoint& b, double k) { return b.edge + b.t < k; });
  return int(it - border_.begin());
}

void PaperDrag::rebuild() {
  const int n = int(start_.pattern.size());
  // Border points: the start points and every hinge end inside an edge, in cyclic order.
  std::vector<double> keys;
  for (int i = 0; i < n; ++i) keys.push_back(i);
  for (const Hinge& h : hinges_)
    for (double k : h.key)
      if (k - std::floor(k) > kKeyEps) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  border_.clear();
  for (double k : keys) {
    if (!border_.empty() && k - (border_.back().edge + border_.back().t) < kKeyEps) continue;
    border_.push_back(point_at(k));
  }
  const int N = int(border_.size());
  border_of_start_.assign(n, 0);
  for (int i = 0; i < n; ++i) border_of_start_[i] = border_position(i);
  // The piece that stays: the first pin's, else the one holding the start point farthest from the grab.
  int root_start = 0;
  if (!pinned_.empty()) {
    root_start = *pinned_.begin();
  } else if (!grabbed_.empty()) {
    double far = -1;
    for (int i = 0; i < n; ++i) {
      const double d = (start_.pattern[i] - start_.pattern[grabbed_[0]]).norm();
      if (d > far) far = d, root_start = i;
    }
  }
  root_ = border_of_start_[root_start];
  for (Hinge& h : hinges_) {
    h.end[0] = border_position(h.key[0]);
    h.end[1] = border_position(h.key[1]);
    const int a = h.end[0], b = h.end[1];
    const bool root_inside = a <= root_ && root_ < b;  // the root's edge root_ -> root_ + 1
    h.far.assign(N, 0);
    h.far_size = 0;
    for (int p = 0; p < N; ++p) {
      const bool in = p >= a && p <= b;
      const bool f = root_inside ? (p >= b || p <= a) : in;
      h.far[p] = f;
      h.far_size += f;
    }
  }
  order_.resize(hinges_.size());
  for (size_t i = 0; i < hinges_.size(); ++i) order_[i] = int(i);
  std::stable_sort(order_.begin(), order_.end(), [&](int x, int y) { return hinges_[x].far_size > hinges_[y].far_size; });
  for (size_t k = 0; k < order_.size(); ++k) {
    Hinge& h = hinges_[order_[k]];
    h.parent = -1;
    for (size_t j = k; j-- > 0;) {
      const Hinge& o = hinges_[order_[j]];
      if (o.far_size > h.far_size && o.far[h.end[0]] && o.far[h.end[1]]) {
        h.parent = order_[j];
        break;
      }
    }
  }
  chain_.assign(N, {});
  for (int hi : order_)
    for (int p = 0; p < N; ++p)
      if (hinges_[hi].far[p]) chain_[p].push_back(hi);
  // Anchors are points of the sheet: each turns with the innermost hinge whose far side holds it.
  anchor_hinge_.assign(start_.anchors.size(), -1);
  for (int hi : order_) {
    const Hinge& h = hinges_[hi];
    std::vector<Vec2> side;
    for (int p = 0; p < N; ++p)
      if (h.far[p]) side.push_back(border_[p].pattern);
    for (size_t k = 0; k < start_.anchors.size(); ++k)
      if (point_in_polygon(side, start_.anchors[k].pattern, 1e-12 * diag_) > 0) anchor_hinge_[k] = hi;  // outermost first: the last wins
  }
  // Pins hold every hinge between them and the root piece.
  for (Hinge& h : hinges_) h.frozen = false;
  for (int pin : pinned_) {
    if (pin < 0 || pin >= n) continue;
    const int pp = border_of_start_[pin];
    for (int hi : chain_[pp])
      if (hinges_[hi].end[0] != pp && hinges_[hi].end[1] != pp) hinges_[hi].frozen = true;
  }
  for (Hinge& h : hinges_)
    if (h.frozen) h.theta = 0;
  // The solver turns the hinges between the root piece and the grabbed points: all of them when few,
  // else the nearest half of the cap and the rest spread over the remaining chain.
  std::vector<int> candidates;
  for (Hinge& h : hinges_) h.active = false;
  for (int g : grabbed_) {
    if (g < 0 || g >= n) continue;
    const auto& c = chain_[border_of_start_[g]];
    for (auto it = c.rbegin(); it != c.rend(); ++it)
      if (!hinges_[*it].frozen && std::find(candidates.begin(), candidates.end(), *it) == candidates.end())
        candidates.push_back(*it);
  }
  const int cap = std::max(1, opt_.max_active_hinges);
  if (int(candidates.size()) <= cap) {
    for (int h : candidates) hinges_[h].active = true;
  } else {
    const int near = cap / 2, spread = cap - near;
    for (int k = 0; k < near; ++k) hinges_[candidates[k]].active = true;
    const int rest = int(candidates.size()) - near;
    for (int k = 0; k < spread; ++k) hinges_[candidates[near + (k * rest) / spread]].active = true;
  }
  motion_points_.clear();
  const int mcap = std::max(3, opt_.max_motion_points);
  for (int k = 0; k < std::min(n, mcap); ++k) {
    const int i = n <= mcap ? k : int((long long)k * n / mcap);
    if (std::find(grabbed_.begin(), grabbed_.end(), i) == grabbed_.end()) motion_points_.push_back(i);
  }
  rigid_dofs_ = pinned_.empty() ? 6 : pinned_.size() == 1 ? 3 : 0;
  rigid_center_ = Vec3::Zero();
  if (pinned_.empty()) {
    for (const Vec3& c : start_.contour) rigid_center_ += c;
    rigid_center_ /= std::max<size_t>(1, start_.contour.size());
  } else if (pinned_.size() == 1) {
    rigid_center_ = start_.contour[*pinned_.begin()];
  }
}

// New creases across the grabbed piece: lines of the sheet perpendicular to the drag's in-plane
// direction (where "fold p toward t" puts its crease), or, for a drag off the piece's plane, lines
// facing the grabbed point from the piece's middle. Only lines that keep their length in 3D (the
// piece is flat along them) and cross no hinge are kept.
void PaperDrag::add_crease_family(const Vec3& offset) {
  const int n = int(start_.pattern.size());
  const int g = grabbed_[0], pg = border_of_start_[g];
  const int piece = chain_[pg].empty() ? -1 : chain_[pg].back();
  std::vector<Vec2> p2;
  std::vector<Vec3> p3;
  for (int p = 0; p < int(border_.size()); ++p) {
    if ((chain_[p].empty() ? -1 : chain_[p].back()) != piece) continue;
    p2.push_back(border_[p].pattern);
    p3.push_back(border_[p].position);
  }
  if (piece >= 0)
    for (int e : hinges_[piece].end) p2.push_back(border_[e].pattern), p3.push_back(border_[e].position);
  if (p2.size() < 3) return;
  const RigidFit fit = fit_rigid(p2, p3);
  Vec2 centroid = Vec2::Zero();
  for (const Vec2& q : p2) centroid += q;
  centroid /= double(p2.size());
  const Vec2 P = start_.pattern[g];
  const Vec3 in3 = fit.rotation.transpose() * offset;
  Vec2 u(in3.x(), in3.y());
  if (u.norm() < 0.3 * offset.norm()) u = centroid - P;
  if (u.norm() < 1e-12) return;
  u.normalize();
  if (u.dot(centroid - P) < 0) u = -u;
  double ext = 0;
  for (const Vec2& q : start_.pattern) ext = std::max(ext, (q - P).dot(u));
  const int K = opt_.new_creases;
  for (int k = 1; k <= K; ++k) {
    const double s = ext * k / (K + 1);
    std::vector<double> cut;
    for (int i = 0; i < n; ++i) {
      const double f0 = (start_.pattern[i] - P).dot(u) - s, f1 = (start_.pattern[(i + 1) % n] - P).dot(u) - s;
      if (f0 == 0) cut.push_back(i);
      else if ((f0 < 0) != (f1 < 0) && f1 != 0) {
        const double t = f0 / (f0 - f1);
        cut.push_back(t < kKeyEps ? i : t > 1 - kKeyEps ? (i + 1) % n : i + t);
      }
    }
    // Along the line, the border cuts alternate in and out of the sheet: on a non-convex one the line
    // may cross it in several pieces, each a crease of its own.
    if (cut.size() % 2 != 0) continue;
    const Vec2 w(-u.y(), u.x());
    std::sort(cut.begin(), cut.end(), [&](double a, double b) { return point_at(a).pattern.dot(w) < point_at(b).pattern.dot(w); });
    for (size_t c = 0; c + 1 < cut.size(); c += 2) {
      const BorderPoint A = point_at(cut[c]), B = point_at(cut[c + 1]);
      const double l2 = (A.pattern - B.pattern).norm(), l3 = (A.position - B.position).norm();
      if (l2 <= 0 || std::abs(l3 - l2) > opt_.straight_tolerance * l2) continue;
      if (point_in_polygon(start_.pattern, 0.5 * (A.pattern + B.pattern), 1e-9 * diag_) <= 0) continue;
      const double lo = std::min(cut[c], cut[c + 1]), hi = std::max(cut[c], cut[c + 1]);
      bool ok = true;
      for (const Hinge& h : hinges_) ok = ok && !crosses(h.key[0], h.key[1], lo, hi);
      if (ok) add_hinge(lo, hi);
    }
  }
  rebuild();
}

PaperFrame PaperDrag::solve(const Vec3& offset) {
  PaperFrame F;
  const int n = int(start_.pattern.size());
  if (grabbed_.empty() || n < 3) {
    F.scene = start_;
    for (int i = 0; i < n; ++i) F.index_of_start.push_back(i);
    return F;
  }
  if (!family_added_ && offset.norm() > 1e-3 * diag_ && opt_.new_creases > 0) {
    family_added_ = true;
    add_crease_family(offset);
  }
  std::vector<Vec3> targets;
  for (int g : grabbed_) targets.push_back(start_.contour[g] + offset);
  return solve_targets(targets);
}

void PaperDrag::set_rigid(const Eigen::Matrix3d& R, const Vec3& translation) {
  // G(x) = Rg (x - c) + c + tg = R x + translation
  Rg_ = R;
  tg_ = translation - rigid_center_ + R * rigid_center_;
}

PaperFrame PaperDrag::solve_targets(const std::vector<Vec3>& targets) {
  PaperFrame F;
  const int n = int(start_.pattern.size());
  if (grabbed_.empty() || n < 3 || targets.size() != grabbed_.size()) {
    F.scene = start_;
    for (int i = 0; i < n; ++i) F.index_of_start.push_back(i);
    return F;
  }
  const int H = int(hinges_.size());
  std::vector<double> prev(H);
  for (int h = 0; h < H; ++h) prev[h] = hinges_[h].theta;
  auto reach = [&](const std::vector<double>& th, const Eigen::Matrix3d& R, const Vec3& t) {
    std::vector<Vec3> x, wq, ww;
    forward(th, R, t, x, wq, ww);
    return (x[border_of_start_[grabbed_[0]]] - targets[0]).norm();
  };
  std::vector<double> best = prev;
  Eigen::Matrix3d bestR = Rg_;
  Vec3 bestT = tg_;
  int it = 0;
  double bestc = run(best, bestR, bestT, targets, prev, it, opt_.max_iterations);
  // A turn through a flat state starts with no gradient toward an in-plane target: when the warm
  // start leaves the grabbed point off its target and every hinge on its chain is still flat, try
  // kicked starts on the hinges nearest it (both ways) and keep the best.
  const auto& chain = chain_[border_of_start_[grabbed_[0]]];
  bool flat = true;
  for (int h : chain) flat = flat && std::abs(prev[h]) < 1e-6;
  if (!flat) kicked_ = false;
  if (opt_.kicks && flat && !kicked_ && reach(best, bestR, bestT) > 1e-3 * diag_) {
    kicked_ = true;  // once per flat state: a taut sheet held by a pin stays flat and need not pay again
    int tried = 0;
    bool improved = false;
    for (auto h = chain.rbegin(); h != chain.rend() && tried < 4; ++h) {
      if (!hinges_[*h].active) continue;
      ++tried;
      for (double kick : {0.5, -0.5}) {
        std::vector<double> th = prev;
        th[*h] += kick;
        Eigen::Matrix3d R = Rg_;
        Vec3 t = tg_;
        const double c = run(th, R, t, targets, prev, it, opt_.max_iterations / 4);  // a basin, not its bottom
        if (c < bestc) bestc = c, best = th, bestR = R, bestT = t, improved = true;
      }
    }
    if (improved) {
      bestc = run(best, bestR, bestT, targets, prev, it, opt_.max_iterations);
    }
  }
  // Nothing jumps: where the solution moves some point by more than max_frame_move times the hand's
  // move this frame (a pull going taut against a pin, a flat sheet starting to buckle), go only that far
  // toward it; later frames (and settle()) catch up.
  double hand = 0;
  for (size_t k = 0; k < targets.size(); ++k)
    hand = std::max(hand, (targets[k] - (last_targets_.size() == targets.size() ? last_targets_[k] : start_.contour[grabbed_[k]])).norm());
  if (hand > 1e-9 * diag_) hand_step_ = hand;
  last_targets_ = targets;
  std::vector<Vec3> x, wq, ww;
  if (opt_.max_frame_move > 0 && hand_step_ > 0) {
    std::vector<Vec3> x0;
    forward(prev, Rg_, tg_, x0, wq, ww);
    const Eigen::AngleAxisd turn(bestR * Rg_.transpose());
    auto blend = [&](double a, std::vector<double>& th, Eigen::Matrix3d& R, Vec3& T) {
      th.resize(H);
      for (int h = 0; h < H; ++h) th[h] = prev[h] + a * (best[h] - prev[h]);
      R = Eigen::AngleAxisd(a * turn.angle(), turn.axis()).toRotationMatrix() * Rg_;
      T = tg_ + a * (bestT - tg_);
    };
    auto largest_move = [&](double a) {
      std::vector<double> th;
      Eigen::Matrix3d R;
      Vec3 T;
      blend(a, th, R, T);
      forward(th, R, T, x, wq, ww);
      double m = 0;
      for (int i = 0; i < n; ++i) m = std::max(m, (x[border_of_start_[i]] - x0[border_of_start_[i]]).norm());
      return m;
    };
    const double limit = opt_.max_frame_move * hand_step_;
    if (largest_move(1) > limit) {
      double lo = 0, hi = 1;
      for (int k = 0; k < 12; ++k) (largest_move(0.5 * (lo + hi)) > limit ? hi : lo) = 0.5 * (lo + hi);
      blend(lo, best, bestR, bestT);
      F.limited = true;
    }
  }
  for (int h = 0; h < H; ++h) hinges_[h].theta = best[h];
  Rg_ = bestR;
  tg_ = bestT;
  std::vector<Vec3> anchors;
  forward(best, Rg_, tg_, x, wq, ww, &anchors);
  F.reach_error = (x[border_of_start_[grabbed_[0]]] - targets[0]).norm();
  // The border of the new sheet: the start points and the ends of turned hinges inside edges.
  std::vector<char> keep(border_.size(), 0);
  for (int i = 0; i < n; ++i) keep[border_of_start_[i]] = 1;
  // A hinge turned by less than kTurned changes the border edges across it by under 1e-9 of their
  // length: its ends are not worth new contour points.
  constexpr double kTurned = 1e-4;
  for (const Hinge& h : hinges_) {
    if (std::abs(h.theta) <= kTurned) continue;
    keep[h.end[0]] = keep[h.end[1]] = 1;
  }
  F.scene.name = start_.name;
  F.scene.settings = start_.settings;
  F.scene.creases = start_.creases;  // the pattern's creases stay; the anchors turn with their pieces
  F.scene.anchors.assign(start_.anchors.begin(), start_.anchors.begin() + scene_anchors_);
  for (int k = 0; k < scene_anchors_; ++k) F.scene.anchors[k].position = anchors[k];
  F.scene.holes = start_.holes;
  F.scene.pieces = start_.pieces;  // further pieces stay where they are: the drag moves the first
  size_t next = size_t(scene_anchors_);
  for (size_t h = 0; h < F.scene.holes.size(); ++h)
    for (Vec3& x : F.scene.holes[h].contour) x = anchors[next++];
  F.scene.cuts = start_.cuts;
  for (Cut& c : F.scene.cuts)
    for (auto* lip : {&c.left, &c.right})
      for (Vec3& x : *lip) x = anchors[next++];
  F.index_of_start.assign(n, -1);
  for (size_t p = 0; p < border_.size(); ++p) {
    if (!keep[p]) continue;
    if (border_[p].t == 0) F.index_of_start[border_[p].edge] = int(F.scene.pattern.size());
    else F.inserted_after.push_back(border_[p].edge);
    F.scene.pattern.push_back(border_[p].pattern);
    F.scene.contour.push_back(x[p]);
  }
  return F;
}

}  // namespace paperfold::editor
