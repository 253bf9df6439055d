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

constexpr double kSliver = 0.05;     // smallest side area / chord length² for an inexact split
constexpr double kClearance = 0.003;  // least distance / chord length from a chord to a concave corner
constexpr int kShaving = 8;          // a chord with fewer than 1/8 of the region's points on a side shaves it
constexpr int kIndexedRegion = 64;    // non-convex regions this large index their edges (core/sheet/polygon.h)
constexpr int kFullSearch = 256;     // larger regions search their vertex chords sparsely first
constexpr int kRefusers = 2;          // edges remembered per vertex for refusing its chords
constexpr int kRefuserReach = 3;      // ... each tried with this many neighbours on either side

using ChordEnd = BorderEnd;  // one end of a chord on the region's boundary

using Chord = StraightChord;

class Builder {
 public:
  Builder(const Scene& scene, const FoldOptions& o, SubdivisionMemo* memo) : scene_(scene), opt_(o), memo_(memo) {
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
    double perimeter = 0;
    for (int i = 0; i < n; ++i) perimeter += (scene.pattern[i] - scene.pattern[(i + 1) % n]).norm();
    spacing_ = perimeter / n;  // the outline's: holes are often sampled as finely
    Eigen::AlignedBox2d box;
    for (const Vec2& p : scene.pattern) box.extend(p);
    tol_ = 1e-7 * box.diagonal().norm();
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
  double tol_ = 0;  // lengths below this (relative to the pattern's diagonal) are zero in the chord tests
  bool budget_hit_ = false, depth_hit_ = false;
  // Scratch for the current region.
  std::vector<Vec2> P2_;
  std::vector<Vec3> P3_;
  std::vector<double> prefix_;  // prefix_[k] = Σ_{q<k} cross(P2[q], P2[q+1]) (cyclic, prefix_[m] closes)
  bool convex_ = true;          // the region is convex: a chord is inside when both sides have area
  std::optional<BorderIndex> index_;  // a large non-convex region's edges, for the inside tests
  mutable std::vector<int> refused_by_;  // per boundary vertex: the edges that refused its last chords
  std::vector<double> kink_;       // per contour point: where a crease meets the outline (border_kinks)
  std::vector<char> sharp_split_;  // per split: made by sharp_crease (its sides try only the kinks)
  std::vector<int> cut_tips_;      // the cuts' tips, split first (core/method/cut_tips.h)

  void load(const Region& R) {
    const int m = int(R.boundary.size());
    P2_.resize(m);
    P3_.resize(m);
    for (int i = 0; i < m; ++i) {
      P2_[i] = T_.pattern[R.boundary[i]];
      P3_[i] = T_.position[R.boundary[i]];
    }
    prefix_.assign(m + 1, 0.0);
    for (int q = 0; q < m; ++q) prefix_[q + 1] = prefix_[q] + cross2(P2_[q], P2_[(q + 1) % m]);
    convex_ = is_convex_polygon(P2_, tol_);
    index_.reset();
    if (!convex_ && m >= kIndexedRegion) index_.emplace(P2_);
    refused_by_.assign(size_t(m) * kRefusers, -1);
  }

  // Σ cross over boundary edges from vertex i to vertex k walking forward.
  double chain(int i, int k) const {
    const int m = int(P2_.size());
    if (k >= i) return prefix_[k] - prefix_[i];
    return prefix_[m] - prefix_[i] + prefix_[k];
  }
  Vec2 end2(const ChordEnd& e) const {
    const int m = int(P2_.size());
    return e.t == 0 ? P2_[e.edge] : Vec2((1 - e.t) * P2_[e.edge] + e.t * P2_[(e.edge + 1) % m]);
  }
  Vec3 end3(const ChordEnd& e) const {
    const int m = int(P3_.size());
    return e.t == 0 ? P3_[e.edge] : Vec3((1 - e.t) * P3_[e.edge] + e.t * P3_[(e.edge + 1) % m]);
  }
  // Twice the area on the side from end a forward to end b.
  double side_area2(const ChordEnd& a, const ChordEnd& b) const {
    const int m = int(P2_.size());
    Vec2 A = end2(a), B = end2(b);
    int first = a.t == 0 ? a.edge : (a.edge + 1) % m;  // first boundary vertex after a (or a)
    double s = 0;
    if (a.t != 0) s += cross2(A, P2_[first]);
    s += chain(first, b.edge);
    if (b.t != 0) s += cross2(P2_[b.edge], B);
    s += cross2(B, A);
    return s;
  }
  // A chord is a candidate only when its segment runs inside the region, touching the border only at
  // its ends. In a convex region that is: both sides have area.
  bool inside_chord(const ChordEnd& a, const ChordEnd& b, double area2) const {
    if (!convex_) {
      const Vec2 A = end2(a), B = end2(b);
      if (!opens_inward(a, B - A) || !opens_inward(b, A - B)) return false;
      if (!index_) return segment_inside(P2_, A, B, tol_, kClearance);
      // The edge that refused the last chord from either end often refuses this one: one test.
      for (const ChordEnd* e : {&a, &b})
        for (int slot = 0; slot < kRefusers; ++slot) {
          const int k = refused_by_[size_t(e->edge) * kRefusers + slot];
          if (k >= 0 && index_->refuses(k, kRefuserReach, A, B, tol_, kClearance)) return false;
        }
      int k = -1;
      if (index_->segment_inside(A, B, tol_, kClearance, &k)) return true;
      if (k >= 0)
        for (const ChordEnd* e : {&a, &b}) {  // newest first
          int* slots = &refused_by_[size_t(e->edge) * kRefusers];
          std::copy_backward(slots, slots + kRefusers - 1, slots + kRefusers);
          slots[0] = k;
        }
      return false;
    }
    double s1 = side_area2(a, b), s2 = side_area2(b, a);
    double eps = 1e-9 * area2;
    return s1 > eps && s2 > eps;
  }
  // Whether direction d from end e starts into the region: inside the corner's interior angle at a
  // vertex, left of the edge inside one. A cheap test that only refuses what segment_inside would
  // (a hair of slack keeps the borderline cases for it), so it changes no result.
  bool opens_inward(const ChordEnd& e, const Vec2& d) const {
    const int m = int(P2_.size());
    if (e.t != 0) {
      const Vec2 w = P2_[(e.edge + 1) % m] - P2_[e.edge];
      return cross2(w, d) > -1e-9 * w.norm() * d.norm();
    }
    const Vec2 w = P2_[(e.edge + 1) % m] - P2_[e.edge], back = P2_[(e.edge + m - 1) % m] - P2_[e.edge];
    const double turn = cross2(w, back), slack = 1e-9 * d.norm();
    const double from_w = cross2(w, d) / w.norm(), to_back = cross2(d, back) / back.norm();
    if (std::abs(turn) <= 1e-12 * w.norm() * back.norm()) return w.dot(back) > 0 || from_w > -slack;  // straight on
    if (turn > 0) return from_w > -slack && to_back > -slack;  // a convex corner: the wedge from w to back
    return from_w > -slack || to_back > -slack;                 // a concave one: all but the wedge from back to w
  }
  int side_count(const ChordEnd& a, const ChordEnd& b) const {  // points strictly between a and b
    const int m = int(P2_.size());
    int first = a.t == 0 ? (a.edge + 1) % m : (a.edge + 1) % m;
    int last = b.edge;
    int c = (last - first + m) % m + 1;
    if (b.t == 0) c -= 1;  // b itself is not between
    return std::max(c, 0);
  }
  int balance(const ChordEnd& a, const ChordEnd& b) const { return std::min(side_count(a, b), side_count(b, a)); }

  // Best straight chord within tolerance between two vertices (most balanced, then most exact; ties go
  // to the first pair (i, j) in lexicographic order). Balances are tried from the largest down, so a
  // region with an exact chord near its middle is searched in O(m), not O(m²). A region of more than
  // kFullSearch points is first searched among every s-th vertex (s the least stride that leaves at
  // most kFullSearch), then around the chord found; in full only when that finds none that
  // balanced (every vertex then pays for each balance below the best one on the sparse search).
  std::optional<Chord> vertex_chord(double area2) const {
    const int m = int(P2_.size());
    if (m <= kFullSearch) return vertex_chord_among(1, area2);
    const int stride = (m + kFullSearch - 1) / kFullSearch;
    const std::optional<Chord> sparse = vertex_chord_among(stride, area2);
    if (!sparse || sparse->balance < m / kShaving) return vertex_chord_among(1, area2);
    return around(*sparse, stride, area2);
  }

  // vertex_chord's search over the vertices 0, stride, 2 stride, ...
  std::optional<Chord> vertex_chord_among(int stride, double area2) const {
    const int m = int(P2_.size()), M = (m + stride - 1) / stride;
    const double eps = 1e-12 * spacing_;
    // A filter on squared lengths (no square roots for the rejected pairs), a hair wider than the test.
    const double lo2 = std::pow(std::max(0.0, 1 - opt_.length_tolerance), 2) * (1 - 1e-9);
    const double hi2 = std::pow(1 + opt_.length_tolerance, 2) * (1 + 1e-9);
    for (int bal = (M - 2) / 2; bal >= 0; --bal) {
      // The pairs with this balance: w - u = bal + 1 or M - bal - 1 (vertices i = u stride, j = w stride).
      const int g1 = bal + 1, g2 = M - bal - 1;
      std::optional<Chord> best;
      const int gaps[2] = {g1, g2};
      const int ngaps = g1 == g2 ? 1 : 2;
      for (int u = 0; u < M; ++u) {
        for (int q = 0; q < ngaps; ++q) {
          const int g = gaps[q], w = u + g;
          if (g < 2 || w >= M) continue;
          if (u == 0 && w == M - 1) continue;
          const int i = u * stride, j = w * stride;
          const double d2sq = (P2_[i] - P2_[j]).squaredNorm();
          if (d2sq <= eps * eps) continue;
          const double d3sq = (P3_[i] - P3_[j]).squaredNorm();
          if (d3sq < lo2 * d2sq || d3sq > hi2 * d2sq) continue;
          const double d2 = std::sqrt(d2sq);
          const double e = (std::sqrt(d3sq) - d2) / d2;
          if (std::abs(e) > opt_.length_tolerance) continue;
          if (best && std::abs(e) >= std::abs(best->rel_error)) continue;
          ChordEnd a{i, 0}, b{j, 0};
          if (!inside_chord(a, b, area2)) continue;
          best = Chord{a, b, e, stride == 1 ? bal : balance(a, b)};
        }
      }
      if (best) return best;
    }
    return std::nullopt;
  }

  // The best vertex chord (most balanced, then most exact) with ends within stride - 1 of c's.
  std::optional<Chord> around(const Chord& c, int stride, double area2) const {
    const int m = int(P2_.size());
    Chord best = c;
    for (int di = 1 - stride; di < stride; ++di) {
      for (int dj = 1 - stride; dj < stride; ++dj) {
        int i = (c.a.edge + di + m) % m, j = (c.b.edge + dj + m) % m;
        if (i > j) std::swap(i, j);
        if (j - i < 2 || (i == 0 && j == m - 1)) continue;
        const ChordEnd a{i, 0}, b{j, 0};
        const int bal = balance(a, b);
        if (bal < best.balance) continue;
        const double d2 = (P2_[i] - P2_[j]).norm();
        if (d2 <= 1e-12 * spacing_) continue;
        const double e = ((P3_[i] - P3_[j]).norm() - d2) / d2;
        if (std::abs(e) > opt_.length_tolerance) continue;
        if (bal == best.balance && std::abs(e) >= std::abs(best.rel_error)) continue;
        if (!inside_chord(a, b, area2)) continue;
        best = Chord{a, b, e, bal};
      }
    }
    return best;
  }

  // Chords from a vertex to a point inside a contour edge (the paper's t along Γ). For a vertex i and
  // an edge k→k+1, g(t) = |Γ(t) - Γ_i|² - |Γ̄(t) - Γ̄_i|² is a quadratic in t whose roots are exactly the
  // chord ends that keep their pattern length; without a root, its extremum is the nearest miss.
  std::optional<Chord> edge_chord(const Region& R, double area2, int min_balance) const {
    const int m = int(P2_.size());
    std::optional<Chord> best;
    const double tiny = 1e-12 * spacing_;
    for (int k = 0; k < m; ++k) {
      if (!R.on_contour[k]) continue;
      const int k1 = (k + 1) % m;
      const Vec2 e2 = P2_[k1] - P2_[k];
      const Vec3 e3 = P3_[k1] - P3_[k];
      const double qa = e3.squaredNorm() - e2.squaredNorm();
      for (int i = 0; i < m; ++i) {
        if (i == k || i == k1) continue;
        int bal_guess = std::min((k - i + m) % m, (i - k1 + m) % m);
        if (bal_guess < min_balance || (best && bal_guess < best->balance)) continue;
        const Vec2 a2 = P2_[k] - P2_[i];
        const Vec3 a3 = P3_[k] - P3_[i];
        const double qb = 2 * (a3.dot(e3) - a2.dot(e2));
        const double qc = a3.squaredNorm() - a2.squaredNorm();
        // Candidate t: the roots of qa t² + qb t + qc in (0, 1), else the extremum.
        double ts[2];
        int nt = 0;
        const double scale = std::abs(qb) + std::abs(qc);
        if (std::abs(qa) <= 1e-12 * scale) {
          if (qb != 0) ts[nt++] = -qc / qb;
        } else {
          const double disc = qb * qb - 4 * qa * qc;
          if (disc >= 0) {
            const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
            ts[nt++] = q / qa;
            if (q != 0) ts[nt++] = qc / q;
          } else {
            ts[nt++] = -qb / (2 * qa);
          }
        }
        for (int c = 0; c < nt; ++c) {
          const double t = ts[c];
          if (!(t > 1e-6 && t < 1 - 1e-6)) continue;  // outside the edge, or a vertex (already tried)
          ChordEnd b{k, t};
          const double dt = (end2(b) - P2_[i]).norm();
          if (dt <= tiny) continue;
          const double e = ((end3(b) - P3_[i]).norm() - dt) / dt;
          if (std::abs(e) > opt_.length_tolerance) continue;
          ChordEnd a{i, 0};
          if (!inside_chord(a, b, area2)) continue;
          int bal = balance(a, b);
          if (bal < min_balance) continue;
          if (best && (bal < best->balance || (bal == best->balance && std::abs(e) >= std::abs(best->rel_error))))
            continue;
          best = Chord{a, b, e, bal};
        }
      }
    }
    return best;
  }

  // The least compressed vertex chord (never a stretched one) that splits the region into comparable parts.
  std::optional<Chord> least_compressed(double area2) const {
    const int m = int(P2_.size());
    const int min_bal = std::max(1, m / 4);
    std::optional<Chord> best;
    for (int i = 0; i < m; ++i) {
      for (int j = i + 2; j < m; ++j) {
        if (i == 0 && j == m - 1) continue;
        int bal = std::min(j - i - 1, m - (j - i) - 1);
        if (bal < min_bal) continue;
        double d2 = (P2_[i] - P2_[j]).norm();
        if (d2 <= 1e-12 * spacing_) continue;
        double e = ((P3_[i] - P3_[j]).norm() - d2) / d2;
        // A stretched chord cannot lie on an isometric sheet (3D distance <= pattern distance).
        if (e > opt_.length_tolerance) continue;
        if (best && e <= best->rel_error) continue;
        ChordEnd a{i, 0}, b{j, 0};
        if (!inside_chord(a, b, area2)) continue;
        // An inexact split must not cut off a sliver: its 3D shape would be far from its pattern.
        if (std::min(side_area2(a, b), side_area2(b, a)) < 2 * kSliver * d2 * d2) continue;
        best = Chord{a, b, e, bal};
      }
    }
    return best;
  }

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
    const Vec2 A2 = end2(c.a), B2 = end2(c.b);
    std::vector<int> interior;
    for (size_t k = 0; k < samples3.size(); ++k) {
      const double s = sample_s[k];
      T_.pattern.push_back(samples2.empty() ? Vec2((1 - s) * A2 + s * B2) : samples2[k]);
      T_.position.push_back(samples3[k]);
      T_.point_split.push_back(split_index);
      interior.push_back(int(T_.pattern.size()) - 1);
    }
    split_region(T_, r, {c.a.edge, c.a.t}, {c.b.edge, c.b.t}, interior, std::move(S));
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
  std::optional<Chord> straight_chord(const Region& R, double area2) const {
    const FoldOptions asked = chord_search_options(opt_);
    StraightChordQuestion q;
    if (memo_) {
      q = {P2_, P3_, R.on_contour};
      if (const std::optional<Chord>* known = memo_->chords.find(asked, q)) return *known;
    }
    const int m = int(P2_.size());
    std::optional<Chord> chord = vertex_chord(area2);
    if (opt_.edge_search && (!chord || chord->balance < m / kShaving)) {
      std::optional<Chord> along = edge_chord(R, area2, chord ? chord->balance + 1 : 0);
      if (along && (!chord || along->balance > chord->balance)) chord = along;
    }
    if (memo_) memo_->chords.store(asked, std::move(q), chord);
    return chord;
  }

  void process(int r) {
    Region& R0 = T_.regions[r];
    const int m = int(R0.boundary.size());
    if (m <= 3) { R0.stop = StopReason::Triangle; return; }
    load(R0);
    RigidFit fit = fit_rigid(P2_, P3_);
    Vec2 lo = P2_[0], hi = P2_[0];
    for (const auto& p : P2_) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    const double size = (hi - lo).norm();
    R0.planarity = fit.rms_residual / size;
    if (R0.planarity <= opt_.planarity_tolerance) { R0.stop = StopReason::Planar; return; }
    if (R0.level >= opt_.max_depth) { R0.stop = StopReason::DepthLimit; depth_hit_ = true; return; }
    if (int(T_.splits.size()) >= opt_.max_splits) { R0.stop = StopReason::SplitBudget; budget_hit_ = true; return; }
    const double area2 = prefix_[m];
    const std::optional<Chord> chord = straight_chord(R0, area2);
    if (chord) {  // a straight fold that keeps its pattern length
      apply_split(r, *chord, SplitKind::Straight, {}, {}, 0, 0, Vec3::Zero(), Vec3::Zero());
      return;
    }
    if (size < opt_.min_region_size * spacing_) { T_.regions[r].stop = StopReason::Small; return; }
    // No chord keeps its length: first a crease along the sharpest fold of the region's least-error
    // triangulation, then the paper's least compressed chord with its bent candidates.
    if (sharp_crease(r, fit)) return;
    std::optional<Chord> lc = least_compressed(area2);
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
    std::vector<double> kink(R.boundary.size());
    for (size_t i = 0; i < R.boundary.size(); ++i) kink[i] = R.boundary[i] < int(kink_.size()) ? kink_[R.boundary[i]] : 0.0;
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
    const Chord chord{{c->ia, 0}, {c->ib, 0}, ((P3_[c->ia] - P3_[c->ib]).norm() - d2) / d2, balance({c->ia, 0}, {c->ib, 0})};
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
