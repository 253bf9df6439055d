#include "core/method/chord_search.h"

#include <algorithm>
#include <cmath>

#include "core/sheet/geometry.h"

namespace paperfold {

void RegionChords::load(const SubdivisionTree& T, const Region& R) {
  const int m = int(R.boundary.size());
  P2_.resize(m);
  P3_.resize(m);
  for (int i = 0; i < m; ++i) {
    P2_[i] = T.pattern[R.boundary[i]];
    P3_[i] = T.position[R.boundary[i]];
  }
  prefix_.assign(m + 1, 0.0);
  for (int q = 0; q < m; ++q) prefix_[q + 1] = prefix_[q] + cross2(P2_[q], P2_[(q + 1) % m]);
  convex_ = is_convex_polygon(P2_, tol_);
  index_.reset();
  if (!convex_ && m >= kIndexedRegion) index_.emplace(P2_);
  refused_by_.assign(size_t(m) * kRefusers, -1);
}

// Σ cross over boundary edges from vertex i to vertex k walking forward.
double RegionChords::chain(int i, int k) const {
  const int m = int(P2_.size());
  if (k >= i) return prefix_[k] - prefix_[i];
  return prefix_[m] - prefix_[i] + prefix_[k];
}
Vec2 RegionChords::end2(const BorderEnd& e) const {
  const int m = int(P2_.size());
  return e.t == 0 ? P2_[e.edge] : Vec2((1 - e.t) * P2_[e.edge] + e.t * P2_[(e.edge + 1) % m]);
}
Vec3 RegionChords::end3(const BorderEnd& e) const {
  const int m = int(P3_.size());
  return e.t == 0 ? P3_[e.edge] : Vec3((1 - e.t) * P3_[e.edge] + e.t * P3_[(e.edge + 1) % m]);
}
// Twice the area on the side from end a forward to end b.
double RegionChords::side_area2(const BorderEnd& a, const BorderEnd& b) const {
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
bool RegionChords::inside_chord(const BorderEnd& a, const BorderEnd& b, double area2) const {
  if (!convex_) {
    const Vec2 A = end2(a), B = end2(b);
    if (!opens_inward(a, B - A) || !opens_inward(b, A - B)) return false;
    if (!index_) return segment_inside(P2_, A, B, tol_, kClearance);
    // The edge that refused the last chord from either end often refuses this one: one test.
    for (const BorderEnd* e : {&a, &b})
      for (int slot = 0; slot < kRefusers; ++slot) {
        const int k = refused_by_[size_t(e->edge) * kRefusers + slot];
        if (k >= 0 && index_->refuses(k, kRefuserReach, A, B, tol_, kClearance)) return false;
      }
    int k = -1;
    if (index_->segment_inside(A, B, tol_, kClearance, &k)) return true;
    if (k >= 0)
      for (const BorderEnd* e : {&a, &b}) {  // newest first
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
bool RegionChords::opens_inward(const BorderEnd& e, const Vec2& d) const {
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
int RegionChords::side_count(const BorderEnd& a, const BorderEnd& b) const {  // points strictly between a and b
  const int m = int(P2_.size());
  int first = a.t == 0 ? (a.edge + 1) % m : (a.edge + 1) % m;
  int last = b.edge;
  int c = (last - first + m) % m + 1;
  if (b.t == 0) c -= 1;  // b itself is not between
  return std::max(c, 0);
}
int RegionChords::balance(const BorderEnd& a, const BorderEnd& b) const { return std::min(side_count(a, b), side_count(b, a)); }

// Best straight chord within tolerance between two vertices (most balanced, then most exact; ties go
// to the first pair (i, j) in lexicographic order). Balances are tried from the largest down, so a
// region with an exact chord near its middle is searched in O(m), not O(m²). A region of more than
// kFullSearch points is first searched among every s-th vertex (s the least stride that leaves at
// most kFullSearch), then around the chord found; in full only when that finds none that
// balanced (every vertex then pays for each balance below the best one on the sparse search).
std::optional<StraightChord> RegionChords::vertex_chord() const {
  const double area2 = prefix_.back();
  const int m = int(P2_.size());
  if (m <= kFullSearch) return vertex_chord_among(1, area2);
  const int stride = (m + kFullSearch - 1) / kFullSearch;
  const std::optional<StraightChord> sparse = vertex_chord_among(stride, area2);
  if (!sparse || sparse->balance < m / kShaving) return vertex_chord_among(1, area2);
  return around(*sparse, stride, area2);
}

// vertex_chord's search over the vertices 0, stride, 2 stride, ...
std::optional<StraightChord> RegionChords::vertex_chord_among(int stride, double area2) const {
  const int m = int(P2_.size()), M = (m + stride - 1) / stride;
  const double eps = 1e-12 * spacing_;
  // A filter on squared lengths (no square roots for the rejected pairs), a hair wider than the test.
  const double lo2 = std::pow(std::max(0.0, 1 - opt_.length_tolerance), 2) * (1 - 1e-9);
  const double hi2 = std::pow(1 + opt_.length_tolerance, 2) * (1 + 1e-9);
  for (int bal = (M - 2) / 2; bal >= 0; --bal) {
    // The pairs with this balance: w - u = bal + 1 or M - bal - 1 (vertices i = u stride, j = w stride).
    const int g1 = bal + 1, g2 = M - bal - 1;
    std::optional<StraightChord> best;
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
        BorderEnd a{i, 0}, b{j, 0};
        if (!inside_chord(a, b, area2)) continue;
        best = StraightChord{a, b, e, stride == 1 ? bal : balance(a, b)};
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

// The best vertex chord (most balanced, then most exact) with ends within stride - 1 of c's.
std::optional<StraightChord> RegionChords::around(const StraightChord& c, int stride, double area2) const {
  const int m = int(P2_.size());
  StraightChord best = c;
  for (int di = 1 - stride; di < stride; ++di) {
    for (int dj = 1 - stride; dj < stride; ++dj) {
      int i = (c.a.edge + di + m) % m, j = (c.b.edge + dj + m) % m;
      if (i > j) std::swap(i, j);
      if (j - i < 2 || (i == 0 && j == m - 1)) continue;
      const BorderEnd a{i, 0}, b{j, 0};
      const int bal = balance(a, b);
      if (bal < best.balance) continue;
      const double d2 = (P2_[i] - P2_[j]).norm();
      if (d2 <= 1e-12 * spacing_) continue;
      const double e = ((P3_[i] - P3_[j]).norm() - d2) / d2;
      if (std::abs(e) > opt_.length_tolerance) continue;
      if (bal == best.balance && std::abs(e) >= std::abs(best.rel_error)) continue;
      if (!inside_chord(a, b, area2)) continue;
      best = StraightChord{a, b, e, bal};
    }
  }
  return best;
}

// Chords from a vertex to a point inside a contour edge (the paper's t along Γ). For a vertex i and
// an edge k→k+1, g(t) = |Γ(t) - Γ_i|² - |Γ̄(t) - Γ̄_i|² is a quadratic in t whose roots are exactly the
// chord ends that keep their pattern length; without a root, its extremum is the nearest miss.
std::optional<StraightChord> RegionChords::edge_chord(const std::vector<char>& on_contour, int min_balance) const {
  const double area2 = prefix_.back();
  const int m = int(P2_.size());
  std::optional<StraightChord> best;
  const double tiny = 1e-12 * spacing_;
  for (int k = 0; k < m; ++k) {
    if (!on_contour[k]) continue;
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
        BorderEnd b{k, t};
        const double dt = (end2(b) - P2_[i]).norm();
        if (dt <= tiny) continue;
        const double e = ((end3(b) - P3_[i]).norm() - dt) / dt;
        if (std::abs(e) > opt_.length_tolerance) continue;
        BorderEnd a{i, 0};
        if (!inside_chord(a, b, area2)) continue;
        int bal = balance(a, b);
        if (bal < min_balance) continue;
        if (best && (bal < best->balance || (bal == best->balance && std::abs(e) >= std::abs(best->rel_error))))
          continue;
        best = StraightChord{a, b, e, bal};
      }
    }
  }
  return best;
}

// The least compressed vertex chord (never a stretched one) that splits the region into comparable parts.
std::optional<StraightChord> RegionChords::least_compressed() const {
  const double area2 = prefix_.back();
  const int m = int(P2_.size());
  const int min_bal = std::max(1, m / 4);
  std::optional<StraightChord> best;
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
      BorderEnd a{i, 0}, b{j, 0};
      if (!inside_chord(a, b, area2)) continue;
      // An inexact split must not cut off a sliver: its 3D shape would be far from its pattern.
      if (std::min(side_area2(a, b), side_area2(b, a)) < 2 * kSliver * d2 * d2) continue;
      best = StraightChord{a, b, e, bal};
    }
  }
  return best;
}

}  // namespace paperfold
