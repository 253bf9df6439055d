#include "core/creases/crease_angles.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"

namespace paperfold {
namespace {

// Border key (edge + t along the contour) of a border point, or -1 when it is not on the border.
double border_key(const std::vector<Vec2>& P, const Vec2& p, double tol) {
  const int n = int(P.size());
  for (int i = 0; i < n; ++i) {
    double t = 0;
    if (segment_distance(p, P[i], P[(i + 1) % n], &t) <= tol) return t >= 1 ? (i + 1) % n : i + t;
  }
  return -1;
}

struct BorderHinge {
  Vec2 a, b;        // its ends in the pattern
  double lo, hi;    // their border keys, lo < hi
  bool root_between;  // contour point 0 (key 0) lies on the arc (lo, hi)
  double angle;     // signed turn of the far side about a -> b, radians
  double far_arc;   // border length (in keys) of the far side
  // Whether border key k is on the far side (its own ends are on the axis: on neither).
  bool far(double k) const {
    if (std::abs(k - lo) < 1e-12 || std::abs(k - hi) < 1e-12) return false;
    return (k > lo && k < hi) != root_between;
  }
};

}  // namespace

namespace {
// The pattern with each crease end that lies inside a border edge inserted as a point of its own:
// a border edge that a crease crosses bends there in 3D.
std::vector<Vec2> with_crease_ends(const Scene& scene, double tol) {
  const auto& P = scene.pattern;
  const int n = int(P.size());
  std::vector<std::vector<std::pair<double, Vec2>>> on(n);
  for (const Crease& K : scene.creases)
    for (const Vec2& e : {K.pattern.front(), K.pattern.back()}) {
      const double k = border_key(P, e, tol);
      if (k < 0) continue;
      const int i = int(std::floor(k));
      const double t = k - i;
      const double len = (P[(i + 1) % n] - P[i]).norm();
      if (t * len > tol && (1 - t) * len > tol) on[i].push_back({t, e});
    }
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(P[i]);
    std::sort(on[i].begin(), on[i].end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (size_t k = 0; k < on[i].size(); ++k)
      if (k == 0 || on[i][k].first - on[i][k - 1].first > 1e-12) out.push_back(on[i][k].second);
  }
  return out;
}
}  // namespace

std::string place_by_crease_angles(Scene& scene) {
  Eigen::AlignedBox2d box;
  for (const Vec2& p : scene.pattern) box.extend(p);
  const double tol = 1e-6 * box.diagonal().norm();
  const std::vector<Vec2> P = with_crease_ends(scene, tol);
  const int n = int(P.size());
  std::vector<BorderHinge> hinges;
  std::vector<double> ka_list;  // per hinge: the border key of its end a
  for (size_t c = 0; c < scene.creases.size(); ++c) {
    const Crease& K = scene.creases[c];
    const std::string at = "creases[" + std::to_string(c) + "]";
    const Vec2 a = K.pattern.front(), b = K.pattern.back();
    for (size_t k = 1; k + 1 < K.pattern.size(); ++k) {
      const Vec2 d = (b - a).normalized();
      if (std::abs(cross2(d, K.pattern[k] - a)) > tol) return at + " is not straight: it cannot turn as a hinge";
    }
    const double ka = border_key(P, a, tol), kb = border_key(P, b, tol);
    if (ka < 0 || kb < 0) return at + " ends inside the sheet at " + point_text(ka < 0 ? a : b);
    const double turn = (K.assignment == 'M' || K.assignment == 'V') && std::isfinite(K.angle) ? K.angle * std::numbers::pi / 180 : 0;
    BorderHinge h{a, b, std::min(ka, kb), std::max(ka, kb), false, 0, 0};
    h.angle = (K.assignment == 'V' ? 1.0 : -1.0) * std::abs(turn);  // sign fixed below, once the root is known
    hinges.push_back(h);
    ka_list.push_back(ka);
  }
  // The root: a border point just after contour point 0, before any crease end.
  double first = n;
  for (const BorderHinge& h : hinges)
    for (double k : {h.lo, h.hi})
      if (k > 0) first = std::min(first, k);
  const double root = 0.5 * first;
  for (BorderHinge& h : hinges) {
    h.root_between = root > h.lo && root < h.hi;
    h.far_arc = h.root_between ? n - (h.hi - h.lo) : h.hi - h.lo;
    // Which side of a -> b the far piece lies on, next to the crease's middle. The far piece: its arc
    // of the border, in border order, closed by the crease.
    const Vec2 at_lo = h.lo == ka_list[&h - hinges.data()] ? h.a : h.b, at_hi = at_lo == h.a ? h.b : h.a;
    std::vector<std::pair<double, Vec2>> arc{{h.lo, at_lo}, {h.hi, at_hi}};
    for (int i = 0; i < n; ++i)
      if (h.far(i)) arc.push_back({double(i), P[i]});
    if (h.root_between)  // the arc runs from hi round through key n to lo
      for (auto& [k, p] : arc)
        if (k <= h.lo) k += n;
    std::sort(arc.begin(), arc.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<Vec2> far_piece;
    for (const auto& [k, p] : arc) far_piece.push_back(p);
    const Vec2 mid = 0.5 * (h.a + h.b), left = Vec2(-(h.b - h.a).y(), (h.b - h.a).x()).normalized();
    // A positive turn about a -> b lifts what lies to its left.
    if (point_in_polygon(far_piece, mid + 1e-6 * (h.b - h.a).norm() * left, 0.0) <= 0) h.angle = -h.angle;
  }
  // Creases that meet or cross inside the sheet are a network with interior vertices.
  for (size_t i = 0; i < hinges.size(); ++i)
    for (size_t j = i + 1; j < hinges.size(); ++j) {
      const BorderHinge &u = hinges[i], &v = hinges[j];
      const double den = cross2(u.b - u.a, v.b - v.a);
      if (std::abs(den) <= 1e-15) continue;
      const double s = cross2(v.a - u.a, v.b - v.a) / den, t = cross2(v.a - u.a, u.b - u.a) / den;
      const double e = 1e-9;
      if (s > e && s < 1 - e && t > -e && t < 1 + e)
        return "creases[" + std::to_string(i) + "] and creases[" + std::to_string(j) + "] meet inside the sheet at " +
               point_text(u.a + s * (u.b - u.a));
    }
  bool any = false;
  for (const BorderHinge& h : hinges) any |= h.angle != 0;
  if (!any) return "";
  // Each contour point: the turns of the hinges between it and the root, the innermost applied first.
  std::vector<Vec3> out(n);
  for (int i = 0; i < n; ++i) {
    std::vector<const BorderHinge*> chain;
    for (const BorderHinge& h : hinges)
      if (h.far(i)) chain.push_back(&h);
    std::sort(chain.begin(), chain.end(), [](const BorderHinge* x, const BorderHinge* y) { return x->far_arc < y->far_arc; });
    Vec3 x(P[i].x(), P[i].y(), 0);
    for (const BorderHinge* h : chain) {
      const Vec3 o(h->a.x(), h->a.y(), 0), axis = Vec3(h->b.x() - h->a.x(), h->b.y() - h->a.y(), 0).normalized();
      x = o + Eigen::AngleAxisd(h->angle, axis) * (x - o);
    }
    out[i] = x;
  }
  scene.pattern = P;
  scene.contour = out;
  return "";
}

}  // namespace paperfold
