#include "core/method/subdivision.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "core/method/bent_fold.h"
#include "core/method/chord_search.h"
#include "core/method/curved_crease.h"
#include "core/method/curved_fold.h"
#include "core/method/cut_tips.h"
#include "core/sheet/cuts.h"
#include "core/sheet/geometry.h"
#include "core/sheet/holes.h"
#include "core/sheet/polygon.h"
#include "core/creases/prescribed.h"
#include "core/method/sharp_crease.h"
#include "core/sheet/triangulation.h"

namespace paperfold {

namespace {

using ChordEnd = BorderEnd;  // one end of a chord on the region's boundary

using Chord = StraightChord;

constexpr double kKinkReach = 0.02;  // a chord end this share of its edge from a kink takes it (kink_beside)

// The outline's mean point spacing (holes are often sampled as finely).
double outline_spacing(const Scene& scene) {
  const int n = int(scene.pattern.size());
  double perimeter = 0;
  for (int i = 0; i < n; ++i) perimeter += (scene.pattern[i] - scene.pattern[(i + 1) % n]).norm();
  return perimeter / n;
}

// Lengths below this are zero in the chord tests: a ten-millionth of the pattern's diagonal.
double zero_length(const Scene& scene) {
  Eigen::AlignedBox2d box;
  for (const Vec2& p : scene.pattern) box.extend(p);
  return 1e-7 * box.diagonal().norm();
}

class Builder {
 public:
  Builder(const Scene& scene, const FoldOptions& o, SubdivisionMemo* memo)
      : scene_(scene), opt_(o), memo_(memo), spacing_(outline_spacing(scene)), region_(o, spacing_, zero_length(scene)) {
    const int n = int(scene.pattern.size());
    T_.pattern = all_pattern_points(scene);
    T_.position = all_contour_points(scene);
    T_.point_split.assign(T_.pattern.size(), -1);
    T_.contour_points = n;
    if (o.sharp_creases) kink_ = border_kinks(scene.pattern, scene.contour, o.sharp_crease_kink_angle);
    Region root;
    if (!scene.cuts.empty()) {  // the cuts walked into the outline or joined as holes (core/sheet/cuts.h)
      const CutLoops C = cut_loops(scene);
      std::vector<std::vector<int>> inner;
      for (int k = 0, first = n; k < int(scene.holes.size()); first += int(scene.holes[k].pattern.size()), ++k) {
        std::vector<int> ids(scene.holes[k].pattern.size());
        for (size_t i = 0; i < ids.size(); ++i) ids[i] = first + int(i);
        if (signed_area(scene.holes[k].pattern) > 0) std::reverse(ids.begin(), ids.end());
        inner.push_back(std::move(ids));
      }
      std::vector<char> at_tip(inner.size(), 0);
      inner.insert(inner.end(), C.inner.begin(), C.inner.end());
      at_tip.resize(inner.size(), 1);
      JoinedBorder J = join_loops(T_.pattern, T_.position, C.outline, inner, at_tip, o.length_tolerance);
      root.boundary = std::move(J.loop);
      root.on_contour = std::move(J.on_contour);
      J.bridges.resize(scene.holes.size());
      T_.hole_bridges = std::move(J.bridges);
      cut_tips_ = C.tips;
    } else if (scene.holes.empty()) {
      root.boundary.resize(n);
      for (int i = 0; i < n; ++i) root.boundary[i] = i;
      if (signed_area(scene.pattern) < 0) std::reverse(root.boundary.begin(), root.boundary.end());
      root.on_contour.assign(n, 1);
    } else {  // one loop, each hole joined to it by a bridge (core/sheet/holes.h)
      std::vector<int> sizes;
      for (const Hole& h : scene.holes) sizes.push_back(int(h.pattern.size()));
      JoinedBorder J = join_holes(T_.pattern, T_.position, n, sizes, o.length_tolerance);
      root.boundary = std::move(J.loop);
      root.on_contour = std::move(J.on_contour);
      T_.hole_bridges = std::move(J.bridges);
    }
    T_.regions.push_back(std::move(root));
  }

  SubdivisionTree run() {
    // Prescribed creases and anchors first; the recursion goes on from the regions they leave.
    const std::vector<int> start = !cut_tips_.empty()     ? split_cut_tips(T_, cut_tips_, opt_.length_tolerance)
                                   : opt_.ignore_creases ? std::vector<int>{0}
                                                         : apply_prescribed(T_, scene_, opt_);
    std::deque<int> queue(start.begin(), start.end());  // breadth first: the split budget is spent level by level
    while (!queue.empty()) {
      int r = queue.front();
      queue.pop_front();
      process(r);
      if (T_.regions[r].split >= 0) {
        queue.push_back(T_.regions[r].children[0]);
        queue.push_back(T_.regions[r].children[1]);
      }
    }
    for (const auto& R : T_.regions) T_.depth = std::max(T_.depth, R.level);
    if (budget_hit_) {
      T_.messages.push_back({Message::Severity::Warning, "split_budget",
                             "the split budget (max_splits = " + std::to_string(opt_.max_splits) +
                                 ") was spent; some regions were left unsplit"});
    }
    if (depth_hit_) {
      T_.messages.push_back({Message::Severity::Warning, "depth_limit",
                             "the depth limit (max_depth = " + std::to_string(opt_.max_depth) +
                                 ") was reached; some regions were left unsplit"});
    }
    return std::move(T_);
  }

 private:
  const Scene& scene_;
  const FoldOptions& opt_;
  SubdivisionMemo* memo_;          // what an earlier run on the scene found (may be null)
  SubdivisionTree T_;
  double spacing_ = 1;
  RegionChords region_;  // the region being split, and its chord searches (core/method/chord_search.h)
  const std::vector<Vec2>& P2_ = region_.P2();
  const std::vector<Vec3>& P3_ = region_.P3();
  bool budget_hit_ = false, depth_hit_ = false;
  std::vector<double> kink_;       // per contour point: where a crease meets the outline (border_kinks)
  std::vector<char> sharp_split_;  // per split: made by sharp_crease (its sides try only the kinks)
  std::vector<int> cut_tips_;      // the cuts' tips, split first (core/method/cut_tips.h)

  // E over the edges of a polygon's constrained Delaunay triangulation (pattern and 3D points).
  static double polygon_error(const std::vector<Vec2>& p2, const std::vector<Vec3>& p3) {
    double e = 0;
    for (const auto& ed : polygon_edges(p2)) {
      double l = (p3[ed[0]] - p3[ed[1]]).norm() - (p2[ed[0]] - p2[ed[1]]).norm();
      e += l * l;
    }
    return e;
  }

  // Splits region r along chord c with interior samples (3D) of the fold at shares sample_s along it.
  // Pattern samples lie on the chord unless `samples2` gives them (a crease curved in the pattern).
  void apply_split(int r, const Chord& c, SplitKind kind, const std::vector<double>& sample_s,
                   const std::vector<Vec3>& samples3, double before, double after, const Vec3& ca, const Vec3& cb,
                   const std::vector<Vec2>& samples2 = {}, double alpha = 0, double beta = 0) {
    const int split_index = int(T_.splits.size());
    Split S;
    S.kind = kind;
    S.chord_error = c.rel_error;
    S.error_before = before;
    S.error_after = after;
    S.cubic_a = ca;
    S.cubic_b = cb;
    S.crease_alpha = alpha;
    S.crease_beta = beta;
    const Vec2 A2 = region_.end2(c.a), B2 = region_.end2(c.b);
    std::vector<int> interior;
    for (size_t k = 0; k < samples3.size(); ++k) {
      const double s = sample_s[k];
      T_.pattern.push_back(samples2.empty() ? Vec2((1 - s) * A2 + s * B2) : samples2[k]);
      T_.position.push_back(samples3[k]);
      T_.point_split.push_back(split_index);
      interior.push_back(int(T_.pattern.size()) - 1);
    }
    const int kink_a = kink_beside(T_.regions[r], c.a), kink_b = kink_beside(T_.regions[r], c.b);
    split_region(T_, r, {c.a.edge, c.a.t}, {c.b.edge, c.b.t}, interior, std::move(S));
    take_kink(kink_a, T_.splits.back().polyline.front());
    take_kink(kink_b, T_.splits.back().polyline.back());
  }

  // A chord end inside a contour edge, a hair from a crease end (a kink), is that crease end for the
  // sharp-crease step: the chord's length test found the root beside the vertex, and the region
  // beyond the chord holds the new point but not the vertex. The kinked vertex beside end e, or -1.
  int kink_beside(const Region& R, const ChordEnd& e) const {
    if (e.t == 0 || !R.on_contour[e.edge]) return -1;
    const int m = int(R.boundary.size());
    const int near = e.t < kKinkReach ? R.boundary[e.edge] : e.t > 1 - kKinkReach ? R.boundary[(e.edge + 1) % m] : -1;
    return near >= 0 && near < int(kink_.size()) && kink_[near] > 0 ? near : -1;
  }
  void take_kink(int from, int id) {
    if (from < 0) return;
    if (int(kink_.size()) <= id) kink_.resize(id + 1, 0.0);
    kink_[id] = kink_[from];
  }

  // Builds the curved-fold least-squares problem for chord c (vertex ends) with N-1 samples.
  // The least-squares problem of a fold along chord c with interior samples at shares `s` (increasing).
  CubicProblem cubic_problem(const Chord& c, const std::vector<double>& s) const {
    const int m = int(P2_.size());
    const int N = int(s.size()) + 1;
    CubicProblem P;
    P.p0 = P3_[c.a.edge];
    P.p1 = P3_[c.b.edge];
    P.s = s;
    P.fixed = P3_;
    // Side polygons in local ids: boundary i in [0, m), sample k as -(k+1).
    std::vector<int> sideA, sideB;
    for (int i = c.a.edge;; i = (i + 1) % m) { sideA.push_back(i); if (i == c.b.edge) break; }
    for (int k = N - 1; k >= 1; --k) sideA.push_back(-k);
    for (int i = c.b.edge;; i = (i + 1) % m) { sideB.push_back(i); if (i == c.a.edge) break; }
    for (int k = 1; k < N; ++k) sideB.push_back(-k);
    const Vec2 A2 = P2_[c.a.edge], B2 = P2_[c.b.edge];
    auto pos2 = [&](int id) -> Vec2 { return id >= 0 ? P2_[id] : Vec2(A2 + P.s[-id - 1] * (B2 - A2)); };
    std::set<std::pair<int, int>> seen;
    for (const auto* side : {&sideA, &sideB}) {
      std::vector<Vec2> pts;
      for (int id : *side) pts.push_back(pos2(id));
      for (const auto& e : polygon_edges(pts)) {
        int u = (*side)[e[0]], v = (*side)[e[1]];
        if (!seen.emplace(std::min(u, v), std::max(u, v)).second) continue;  // the fold itself, once
        double rest = (pos2(u) - pos2(v)).norm();
        if (u >= 0 && v >= 0) {
          double l = (P3_[u] - P3_[v]).norm() - rest;
          P.fixed_error += l * l;
        } else {
          P.edges.push_back({u, v});
          P.rest.push_back(rest);
        }
      }
    }
    double scale = spacing_ * spacing_;
    P.regularization = 1e-8 * scale / (scale + 1.0);
    return P;
  }

  // The chord that keeps its pattern length, or none: a vertex chord, or one ending inside an edge
  // when the vertex chords only shave off a corner (a ruling ends inside an edge, not at a vertex).
  // An earlier run's answer for the same region is taken from the memo.
  std::optional<Chord> straight_chord(const Region& R) const {
    const FoldOptions asked = chord_search_options(opt_);
    StraightChordQuestion q;
    if (memo_) {
      q = {P2_, P3_, R.on_contour};
      if (const std::optional<Chord>* known = memo_->chords.find(asked, q)) return *known;
    }
    const int m = int(P2_.size());
    std::optional<Chord> chord = region_.vertex_chord();
    if (opt_.edge_search && (!chord || chord->balance < m / RegionChords::kShaving)) {
      std::optional<Chord> along = region_.edge_chord(R.on_contour, chord ? chord->balance + 1 : 0);
      if (along && (!chord || along->balance > chord->balance)) chord = along;
    }
    if (memo_) memo_->chords.store(asked, std::move(q), chord);
    return chord;
  }

  void process(int r) {
    Region& R0 = T_.regions[r];
    const int m = int(R0.boundary.size());
    if (m <= 3) { R0.stop = StopReason::Triangle; return; }
    region_.load(T_, R0);
    RigidFit fit = fit_rigid(P2_, P3_);
    Vec2 lo = P2_[0], hi = P2_[0];
    for (const auto& p : P2_) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    const double size = (hi - lo).norm();
    R0.planarity = fit.rms_residual / size;
    if (R0.planarity <= opt_.planarity_tolerance) { R0.stop = StopReason::Planar; return; }
    if (R0.level >= opt_.max_depth) { R0.stop = StopReason::DepthLimit; depth_hit_ = true; return; }
    if (int(T_.splits.size()) >= opt_.max_splits) { R0.stop = StopReason::SplitBudget; budget_hit_ = true; return; }
    const std::optional<Chord> chord = straight_chord(R0);
    if (chord) {  // a straight fold that keeps its pattern length
      apply_split(r, *chord, SplitKind::Straight, {}, {}, 0, 0, Vec3::Zero(), Vec3::Zero());
      return;
    }
    if (size < opt_.min_region_size * spacing_) { T_.regions[r].stop = StopReason::Small; return; }
    // No chord keeps its length: first a crease along the sharpest fold of the region's least-error
    // triangulation, then the paper's least compressed chord with its bent candidates.
    if (sharp_crease(r, fit)) return;
    std::optional<Chord> lc = region_.least_compressed();
    if (!lc) { T_.regions[r].stop = StopReason::NoChord; return; }
    // Compressed everywhere: compare no split, a straight split and a fitted cubic (paper §3.2).
    const double E0 = polygon_error(P2_, P3_);
    const Chord& c = *lc;
    std::vector<Vec2> a2, b2;
    std::vector<Vec3> a3, b3;
    for (int i = c.a.edge;; i = (i + 1) % m) { a2.push_back(P2_[i]); a3.push_back(P3_[i]); if (i == c.b.edge) break; }
    for (int i = c.b.edge;; i = (i + 1) % m) { b2.push_back(P2_[i]); b3.push_back(P3_[i]); if (i == c.a.edge) break; }
    const double Es = polygon_error(a2, a3) + polygon_error(b2, b3);
    // Candidates bent out of the chord (core/bent_fold): a kinked fold, the paper's cubic and, with
    // curved_creases, a crease curved in the pattern.
    const auto cubic_of = [&](int ia, int ib, const std::vector<double>& s) {
      return cubic_problem(Chord{{ia, 0}, {ib, 0}, 0, 0}, s);
    };
    const BentFold bent = best_bent_fold(P2_, P3_, c.a.edge, c.b.edge, Es, spacing_, fit.rotation.col(2), opt_, cubic_of);
    if (bent.kind != SplitKind::Straight && bent.error <= (1 - opt_.split_min_gain) * E0) {
      apply_split(r, c, bent.kind, bent.s, bent.samples, E0, bent.error, bent.a, bent.b, bent.samples2, bent.alpha, bent.beta);
      return;
    }
    if (Es <= (1 - opt_.split_min_gain) * E0) {
      apply_split(r, c, SplitKind::Straight, {}, {}, E0, Es, Vec3::Zero(), Vec3::Zero());
      return;
    }
    T_.regions[r].stop = StopReason::NoGain;
  }

  // The sharp-crease step (core/sharp_crease): a crease curved in the pattern along the sharpest fold
  // of the region's least-error triangulation, or between two kinks of its border. The sides of a
  // sharp crease try only the kinks.
  bool sharp_crease(int r, const RigidFit& fit) {
    if (!opt_.sharp_creases) return false;
    const Region& R = T_.regions[r];
    const auto sharp = [&](int region) {
      const size_t ps = size_t(T_.regions[region].split);
      return ps < sharp_split_.size() && sharp_split_[ps] != 0;
    };
    // A side of a sharp crease looks only for another crease's ends; below one, a region that is
    // already paper looks for none (find_sharp_crease).
    const bool kinks_only = R.parent >= 0 && sharp(R.parent);
    bool below_crease = false;
    for (int q = R.parent; q >= 0 && !below_crease; q = T_.regions[q].parent) below_crease = sharp(q);
    if (int(T_.splits.size()) >= opt_.max_splits) return false;
    const auto cubic_of = [&](int ia, int ib, const std::vector<double>& s) {
      return cubic_problem(Chord{{ia, 0}, {ib, 0}, 0, 0}, s);
    };
    const int m = int(R.boundary.size());
    std::vector<double> kink(m);
    for (int i = 0; i < m; ++i) kink[i] = R.boundary[i] < int(kink_.size()) ? kink_[R.boundary[i]] : 0.0;
    for (int i = 0; i < m; ++i) {  // a crease end and the chord end beside it that took its kink: one end
      const int j = (i + 1) % m;
      if (kink[i] > 0 && kink[j] > 0 && std::max(R.boundary[i], R.boundary[j]) >= T_.contour_points &&
          (P2_[i] - P2_[j]).norm() < kKinkReach * spacing_)
        kink[R.boundary[i] >= T_.contour_points ? i : j] = 0;
    }
    const FoldOptions asked = sharp_crease_options(opt_);
    SharpCreaseQuestion q;
    const std::optional<SharpCrease>* known = nullptr;
    if (memo_) {
      q = {P2_, P3_, kinks_only, kink, below_crease};
      known = memo_->sharp.find(asked, q);
    }
    const std::optional<SharpCrease> c =
        known ? *known
              : find_sharp_crease(P2_, P3_, spacing_, fit.rotation.col(2), opt_, cubic_of, kinks_only, kink, below_crease);
    if (memo_ && !known) memo_->sharp.store(asked, std::move(q), c);
    if (!c) return false;
    const double d2 = (P2_[c->ia] - P2_[c->ib]).norm();
    const Chord chord{{c->ia, 0}, {c->ib, 0}, ((P3_[c->ia] - P3_[c->ib]).norm() - d2) / d2, region_.balance({c->ia, 0}, {c->ib, 0})};
    apply_split(r, chord, SplitKind::CurvedCrease, c->s, c->position, polygon_error(P2_, P3_), c->error, c->fit.a,
                c->fit.b, c->pattern, c->fit.alpha, c->fit.beta);
    sharp_split_.resize(T_.splits.size(), 0);
    sharp_split_.back() = 1;
    return true;
  }
};

}  // namespace

SubdivisionTree build_subdivision(const Scene& scene, const FoldOptions& options, SubdivisionMemo* memo) {
  return Builder(scene, options, memo).run();
}

}  // namespace paperfold
