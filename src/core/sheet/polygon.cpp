#include "core/sheet/polygon.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sheet/geometry.h"

namespace paperfold {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double diagonal(const std::vector<Vec2>& poly) {
  Eigen::AlignedBox2d box;
  for (const Vec2& p : poly) box.extend(p);
  return poly.empty() ? 0.0 : box.diagonal().norm();
}

double orientation(const std::vector<Vec2>& poly) {
  double a = 0;
  for (size_t i = 0, n = poly.size(); i < n; ++i) a += cross2(poly[i], poly[(i + 1) % n]);
  return a >= 0 ? 1.0 : -1.0;
}

// Where edge p-q meets the open segment a-b (length L, direction dir): the share along it (in
// length units) of its start vertex p when p lies on it (`on`), and of the edge when it crosses it
// strictly, its ends on both sides by more than tol (`cross`). NaN where it does not.
struct EdgeHit {
  double on = std::numeric_limits<double>::quiet_NaN(), cross = std::numeric_limits<double>::quiet_NaN();
  bool any() const { return !std::isnan(on) || !std::isnan(cross); }
};
EdgeHit edge_hit(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& dir, double L, double tol) {
  EdgeHit h;
  const double dp = cross2(dir, p - a), dq = cross2(dir, q - a);
  const double sp = dir.dot(p - a), sq = dir.dot(q - a);
  if (std::abs(dp) <= tol && sp > tol && sp < L - tol) h.on = sp;
  if ((dp > tol && dq < -tol) || (dp < -tol && dq > tol)) {
    const double s = sp + (sq - sp) * dp / (dp - dq);
    if (s > tol && s < L - tol) h.cross = s;
  }
  return h;
}

// The edges of `poly` a query may meet: every edge, each passed to f(i) until f returns false.
struct AllEdges {
  const std::vector<Vec2>& poly;
  template <class F>
  void near_segment(const Vec2&, const Vec2&, double, F&& f) const {
    for (size_t i = 0; i < poly.size(); ++i)
      if (!f(int(i))) return;
  }
  template <class F>
  void on_ray(const Vec2&, double, F&& f) const {
    for (size_t i = 0; i < poly.size(); ++i)
      if (!f(int(i))) return;
  }
};

// Where the border meets the open segment a-b (see edge_hits), over the edges `edges` offers.
// With `first_only`, it stops at the first hit.
template <class Edges>
void border_hits(const std::vector<Vec2>& poly, const Edges& edges, const Vec2& a, const Vec2& dir, double L,
                 double tol, std::vector<double>& at, bool& proper, bool first_only = false) {
  const size_t n = poly.size();
  proper = false;
  const Vec2 b = a + L * dir;
  const double lox = std::min(a.x(), b.x()) - tol, hix = std::max(a.x(), b.x()) + tol;
  const double loy = std::min(a.y(), b.y()) - tol, hiy = std::max(a.y(), b.y()) + tol;
  edges.near_segment(a, b, tol, [&](int i) {
    const Vec2 &p = poly[i], &q = poly[size_t(i) + 1 == n ? 0 : i + 1];
    // An edge wholly beside the segment's box can neither touch nor cross it.
    if ((p.x() < lox && q.x() < lox) || (p.x() > hix && q.x() > hix) || (p.y() < loy && q.y() < loy) ||
        (p.y() > hiy && q.y() > hiy))
      return true;
    const EdgeHit h = edge_hit(p, q, a, dir, L, tol);
    if (!std::isnan(h.on)) at.push_back(h.on);
    if (!std::isnan(h.cross)) {
      at.push_back(h.cross);
      proper = true;
    }
    return !(first_only && !at.empty());
  });
}

template <class Edges>
int point_in(const std::vector<Vec2>& poly, const Edges& edges, const Vec2& p, double tol) {
  const size_t n = poly.size();
  bool inside = false, on_border = false;
  edges.on_ray(p, tol, [&](int i) {
    const Vec2 &q = poly[i], &r = poly[(size_t(i) + 1) % n];
    if (segment_distance(p, q, r) <= tol) {
      on_border = true;
      return false;
    }
    if ((q.y() > p.y()) != (r.y() > p.y())) {
      const double x = q.x() + (p.y() - q.y()) * (r.x() - q.x()) / (r.y() - q.y());
      if (x > p.x()) inside = !inside;
    }
    return true;
  });
  return on_border ? 0 : inside ? 1 : -1;
}

// The first edge `edges` offers that refuses the segment a-b as inside (it crosses or touches it
// between its ends, or the concave corner it starts from is nearer than the clearance), else -1.
template <class Edges>
int refusing_edge(const std::vector<Vec2>& poly, double o, const Edges& edges, const Vec2& a, const Vec2& b,
                  double tol, double clearance) {
  const double L = (b - a).norm();
  const Vec2 dir = (b - a) / L;
  const size_t n = poly.size();
  const double lox = std::min(a.x(), b.x()) - tol, hix = std::max(a.x(), b.x()) + tol;
  const double loy = std::min(a.y(), b.y()) - tol, hiy = std::max(a.y(), b.y()) + tol;
  const double c = clearance * L;
  int refused = -1;
  edges.near_segment(a, b, std::max(tol, c), [&](int i) {
    const Vec2 &p = poly[i], &q = poly[size_t(i) + 1 == n ? 0 : i + 1];
    // An edge wholly beside the segment's box can neither touch nor cross it.
    if (!((p.x() < lox && q.x() < lox) || (p.x() > hix && q.x() > hix) || (p.y() < loy && q.y() < loy) ||
          (p.y() > hiy && q.y() > hiy))) {
      if (edge_hit(p, q, a, dir, L, tol).any()) {
        refused = i;
        return false;
      }
    }
    if (c > 0) {
      const double along = dir.dot(p - a);
      if (!(along > c && along < L - c && std::abs(cross2(dir, p - a)) < c)) return true;
      // Only a concave corner can come this near an inside segment without crossing it, but for a
      // border that leaves an end almost along the segment: its straight run is no corner.
      const Vec2& u = poly[(i + n - 1) % n];
      if (cross2(p - u, q - p) * o < 0 && std::abs(cross2(q - u, p - u)) > tol * (q - u).norm()) {
        refused = i;
        return false;
      }
    }
    return true;
  });
  return refused;
}

// The edges k - reach .. k + reach along the border, offered to the same tests.
struct EdgeRun {
  int k, reach, n;
  template <class F>
  void near_segment(const Vec2&, const Vec2&, double, F&& f) const {
    const auto at = [&](int i) { return ((i % n) + n) % n; };
    for (int d = 0; d <= reach && 2 * d < n; ++d) {  // k first, then outwards
      if (!f(at(k + d))) return;
      if (d > 0 && !f(at(k - d))) return;
    }
  }
};

template <class Edges>
bool inside_segment(const std::vector<Vec2>& poly, double o, const Edges& edges, const Vec2& a, const Vec2& b,
                    double tol, double clearance, int* refused_by = nullptr) {
  if (refused_by) *refused_by = -1;
  if ((b - a).norm() <= tol) return false;
  const int k = refusing_edge(poly, o, edges, a, b, tol, clearance);
  if (refused_by) *refused_by = k;
  return k < 0 && point_in(poly, edges, 0.5 * (a + b), tol) > 0;
}

}  // namespace

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b, double* t_out) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  if (t_out) *t_out = t;
  return (a + t * d - p).norm();
}

bool is_convex_polygon(const std::vector<Vec2>& poly, double tol) {
  const size_t n = poly.size();
  if (n < 3) return false;
  const double o = orientation(poly);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = poly[(i + n - 1) % n], &b = poly[i], &c = poly[(i + 1) % n];
    const double cr = cross2(b - a, c - b) * o;
    if (cr >= 0) continue;
    const double off = std::abs(cross2(c - a, b - a)) / std::max((c - a).norm(), 1e-300);
    if (off > tol) return false;
  }
  return true;
}

int point_in_polygon(const std::vector<Vec2>& poly, const Vec2& p, double tol) {
  return point_in(poly, AllEdges{poly}, p, tol);
}

bool segment_inside(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, double tol, double clearance) {
  return inside_segment(poly, clearance > 0 ? orientation(poly) : 1.0, AllEdges{poly}, a, b, tol, clearance);
}

bool segment_meets_border(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, double tol) {
  const double L = (b - a).norm();
  if (L <= tol) return false;
  std::vector<double> at;
  bool proper = false;
  border_hits(poly, AllEdges{poly}, a, (b - a) / L, L, tol, at, proper, true);
  return !at.empty();
}

bool segment_on_sheet(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, double tol) {
  const double L = (b - a).norm();
  if (L <= tol) return true;
  const Vec2 dir = (b - a) / L;
  std::vector<double> at;
  bool proper = false;
  border_hits(poly, AllEdges{poly}, a, dir, L, tol, at, proper);
  if (proper) return false;
  // Between the border vertices it passes through, each piece is wholly on or off the sheet.
  at.push_back(0);
  at.push_back(L);
  std::sort(at.begin(), at.end());
  for (size_t k = 0; k + 1 < at.size(); ++k) {
    if (at[k + 1] - at[k] <= tol) continue;
    if (point_in_polygon(poly, a + 0.5 * (at[k] + at[k + 1]) * dir, tol) < 0) return false;
  }
  return true;
}

// A bounding-box tree over the edges in border order: consecutive edges lie near each other, so
// leaves of kLeaf consecutive edges under a complete binary tree (heap layout: node 1 the root,
// node k's children 2k and 2k + 1, the last level the leaves) bound the border tightly.
struct BorderIndex::Tree {
  static constexpr int kLeaf = 8;
  int edges = 0, leaves = 1;
  std::vector<Eigen::AlignedBox2d> box;  // per node; empty for leaves past the last edge
  double orientation = 1;                // +1 counter-clockwise, -1 clockwise

  // Calls visit(i) for the edges of every leaf whose box passes `meets`, until visit returns false.
  template <class Meets, class Visit>
  void query(const Meets& meets, Visit&& visit) const {
    int stack[64], top = 0;
    stack[top++] = 1;
    while (top > 0) {
      const int k = stack[--top];
      if (box[k].isEmpty() || !meets(box[k])) continue;
      if (k >= leaves) {
        const int first = (k - leaves) * kLeaf, last = std::min(edges, first + kLeaf);
        for (int i = first; i < last; ++i)
          if (!visit(i)) return;
        continue;
      }
      stack[top++] = 2 * k + 1;
      stack[top++] = 2 * k;
    }
  }
};

namespace {

// Whether the segment a-b meets the box grown by r on every side (slab test).
bool segment_meets_box(const Vec2& a, const Vec2& b, const Eigen::AlignedBox2d& box, double r) {
  double t0 = 0, t1 = 1;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = box.min()[axis] - r, hi = box.max()[axis] + r, d = b[axis] - a[axis];
    if (std::abs(d) < 1e-300) {
      if (a[axis] < lo || a[axis] > hi) return false;
      continue;
    }
    double ta = (lo - a[axis]) / d, tb = (hi - a[axis]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

// The edges of an indexed polygon that a query may meet: those of the leaves whose boxes come near.
struct IndexedEdges {
  const BorderIndex::Tree& tree;
  // Edges within r of the segment a-b (and some more).
  template <class F>
  void near_segment(const Vec2& a, const Vec2& b, double r, F&& f) const {
    r = r * (1 + 1e-9);
    tree.query([&](const Eigen::AlignedBox2d& box) { return segment_meets_box(a, b, box, r); }, f);
  }
  // Edges that may cross the ray from p to the right, or come within tol of p.
  template <class F>
  void on_ray(const Vec2& p, double tol, F&& f) const {
    tree.query(
        [&](const Eigen::AlignedBox2d& box) {
          return box.min().y() - tol <= p.y() && box.max().y() + tol >= p.y() && box.max().x() + tol >= p.x();
        },
        f);
  }
};

BorderIndex::BorderIndex(const std::vector<Vec2>& poly) : poly_(poly), tree_(std::make_unique<Tree>()) {
  Tree& T = *tree_;
  const int n = int(poly.size());
  T.edges = n;
  while (T.leaves * Tree::kLeaf < n) T.leaves *= 2;
  T.box.assign(size_t(2 * T.leaves), Eigen::AlignedBox2d());
  for (int i = 0; i < n; ++i) {
    Eigen::AlignedBox2d& leaf = T.box[size_t(T.leaves + i / Tree::kLeaf)];
    leaf.extend(poly[i]);
    leaf.extend(poly[(i + 1) % n]);
  }
  for (int k = T.leaves - 1; k >= 1; --k) T.box[k] = T.box[2 * k].merged(T.box[2 * k + 1]);
  T.orientation = orientation(poly);
}
BorderIndex::~BorderIndex() = default;
BorderIndex::BorderIndex(BorderIndex&&) noexcept = default;
BorderIndex& BorderIndex::operator=(BorderIndex&&) noexcept = default;

int BorderIndex::point_in_polygon(const Vec2& p, double tol) const {
  return point_in(poly_, IndexedEdges{*tree_}, p, tol);
}

bool BorderIndex::segment_inside(const Vec2& a, const Vec2& b, double tol, double clearance, int* refused_by) const {
  return inside_segment(poly_, tree_->orientation, IndexedEdges{*tree_}, a, b, tol, clearance, refused_by);
}

bool BorderIndex::meets_border(const Vec2& a, const Vec2& b, double tol) const {
  return (b - a).norm() > tol && refusing_edge(poly_, tree_->orientation, IndexedEdges{*tree_}, a, b, tol, 0.0) >= 0;
}

bool BorderIndex::refuses(int edge, int reach, const Vec2& a, const Vec2& b, double tol, double clearance) const {
  const EdgeRun run{edge, reach, int(poly_.size())};
  return (b - a).norm() > tol && refusing_edge(poly_, tree_->orientation, run, a, b, tol, clearance) >= 0;
}

SheetDistance::SheetDistance(const std::vector<Vec2>& poly) : poly_(poly) {
  const int n = int(poly.size());
  tol_ = 1e-9 * diagonal(poly);
  const double o = orientation(poly);
  for (int i = 0; i < n; ++i) {
    const Vec2 &a = poly[(i + n - 1) % n], &b = poly[i], &c = poly[(i + 1) % n];
    const double off = std::abs(cross2(c - a, b - a)) / std::max((c - a).norm(), 1e-300);
    if (cross2(b - a, c - b) * o < 0 && off > tol_) reflex_.push_back(i);
  }
  const int r = int(reflex_.size());
  if (r == 0) return;
  corner_dist_.assign(size_t(r) * r, kInf);
  for (int u = 0; u < r; ++u) {
    corner_dist_[size_t(u) * r + u] = 0;
    for (int w = u + 1; w < r; ++w) {
      const Vec2 &p = poly[reflex_[u]], &q = poly[reflex_[w]];
      if (segment_on_sheet(poly, p, q, tol_)) corner_dist_[size_t(u) * r + w] = corner_dist_[size_t(w) * r + u] = (p - q).norm();
    }
  }
  for (int k = 0; k < r; ++k)  // Floyd–Warshall over the corners
    for (int u = 0; u < r; ++u)
      for (int w = 0; w < r; ++w) {
        const double d = corner_dist_[size_t(u) * r + k] + corner_dist_[size_t(k) * r + w];
        if (d < corner_dist_[size_t(u) * r + w]) corner_dist_[size_t(u) * r + w] = d;
      }
  vertex_to_corner_.resize(n);
}

std::vector<double> SheetDistance::to_corners(const Vec2& p) const {
  std::vector<double> d(reflex_.size(), kInf);
  for (size_t k = 0; k < reflex_.size(); ++k) {
    const Vec2& c = poly_[reflex_[k]];
    if (segment_on_sheet(poly_, p, c, tol_)) d[k] = (p - c).norm();
  }
  return d;
}

double SheetDistance::via_corners(const std::vector<double>& da, const std::vector<double>& db) const {
  const size_t r = reflex_.size();
  double best = kInf;
  for (size_t u = 0; u < r; ++u) {
    if (da[u] == kInf) continue;
    for (size_t w = 0; w < r; ++w)
      if (db[w] != kInf) best = std::min(best, da[u] + corner_dist_[u * r + w] + db[w]);
  }
  return best;
}

double SheetDistance::operator()(const Vec2& a, const Vec2& b) const {
  const double straight = (a - b).norm();
  if (convex() || segment_on_sheet(poly_, a, b, tol_)) return straight;
  const double d = via_corners(to_corners(a), to_corners(b));
  return d == kInf ? straight : d;
}

double SheetDistance::between_vertices(int i, int j) const {
  const Vec2 &a = poly_[i], &b = poly_[j];
  const double straight = (a - b).norm();
  if (convex() || segment_on_sheet(poly_, a, b, tol_)) return straight;
  for (int k : {i, j})
    if (vertex_to_corner_[k].empty()) vertex_to_corner_[k] = to_corners(poly_[k]);
  const double d = via_corners(vertex_to_corner_[i], vertex_to_corner_[j]);
  return d == kInf ? straight : d;
}

}  // namespace paperfold
