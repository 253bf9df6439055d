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

// Where the border meets the open segment a-b (length L, direction dir): the shares along it (in
// length units) of border vertices on it and of edges crossing it. `proper` is set when an edge
// crosses it strictly (its ends on both sides by more than tol).
// With `first_only`, it stops at the first hit.
void border_hits(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& dir, double L, double tol,
                 std::vector<double>& at, bool& proper, bool first_only = false) {
  const size_t n = poly.size();
  proper = false;
  const Vec2 b = a + L * dir;
  const double lox = std::min(a.x(), b.x()) - tol, hix = std::max(a.x(), b.x()) + tol;
  const double loy = std::min(a.y(), b.y()) - tol, hiy = std::max(a.y(), b.y()) + tol;
  for (size_t i = 0; i < n; ++i) {
    if (first_only && !at.empty()) return;
    const Vec2 &p = poly[i], &q = poly[i + 1 == n ? 0 : i + 1];
    // An edge wholly beside the segment's box can neither touch nor cross it.
    if ((p.x() < lox && q.x() < lox) || (p.x() > hix && q.x() > hix) || (p.y() < loy && q.y() < loy) ||
        (p.y() > hiy && q.y() > hiy))
      continue;
    const double dp = cross2(dir, p - a), dq = cross2(dir, q - a);
    const double sp = dir.dot(p - a), sq = dir.dot(q - a);
    if (std::abs(dp) <= tol && sp > tol && sp < L - tol) at.push_back(sp);
    if ((dp > tol && dq < -tol) || (dp < -tol && dq > tol)) {
      const double s = sp + (sq - sp) * dp / (dp - dq);
      if (s > tol && s < L - tol) {
        at.push_back(s);
        proper = true;
      }
    }
  }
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
  const size_t n = poly.size();
  bool inside = false;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &q = poly[i], &r = poly[(i + 1) % n];
    if (segment_distance(p, q, r) <= tol) return 0;
    if ((q.y() > p.y()) != (r.y() > p.y())) {
      const double x = q.x() + (p.y() - q.y()) * (r.x() - q.x()) / (r.y() - q.y());
      if (x > p.x()) inside = !inside;
    }
  }
  return inside ? 1 : -1;
}

bool segment_inside(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, double tol, double clearance) {
  const double L = (b - a).norm();
  if (L <= tol) return false;
  const Vec2 dir = (b - a) / L;
  std::vector<double> at;
  bool proper = false;
  border_hits(poly, a, dir, L, tol, at, proper, true);
  if (!at.empty()) return false;  // crosses the border or touches it between its ends
  if (clearance > 0) {
    const double c = clearance * L;
    for (const Vec2& p : poly) {
      const double along = dir.dot(p - a);
      if (along > c && along < L - c && std::abs(cross2(dir, p - a)) < c) return false;
    }
  }
  return point_in_polygon(poly, 0.5 * (a + b), tol) > 0;
}

bool segment_on_sheet(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, double tol) {
  const double L = (b - a).norm();
  if (L <= tol) return true;
  const Vec2 dir = (b - a) / L;
  std::vector<double> at;
  bool proper = false;
  border_hits(poly, a, dir, L, tol, at, proper);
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
