#include "core/sheet/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <cstring>
#include <sstream>

#include "core/sheet/geometry.h"
#include "core/sheet/cuts.h"
#include "core/sheet/holes.h"
#include "core/sheet/pieces.h"
#include "core/sheet/polygon.h"

namespace paperfold {
namespace {

constexpr double kMaxCoordinate = 1e9;  // beyond this, squared lengths lose all precision

Message error(std::string code, std::string text, int index = -1) {
  return {Message::Severity::Error, std::move(code), std::move(text), index};
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

bool same_creases(const std::vector<Crease>& a, const std::vector<Crease>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Crease& x, const Crease& y) {
    return x.pattern == y.pattern && x.assignment == y.assignment &&
           (x.angle == y.angle || (std::isnan(x.angle) && std::isnan(y.angle)));
  });
}

bool same_anchors(const std::vector<Anchor>& a, const std::vector<Anchor>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const Anchor& x, const Anchor& y) { return x.pattern == y.pattern && x.position == y.position; });
}

bool same_keyframes(const std::vector<Keyframe>& a, const std::vector<Keyframe>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const Keyframe& x, const Keyframe& y) { return x.time == y.time && x.contour == y.contour; });
}

bool same_holes(const std::vector<Hole>& a, const std::vector<Hole>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const Hole& x, const Hole& y) { return x.pattern == y.pattern && x.contour == y.contour; });
}

bool same_pieces(const std::vector<Piece>& a, const std::vector<Piece>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Piece& x, const Piece& y) {
    return x.pattern == y.pattern && x.contour == y.contour && same_holes(x.holes, y.holes);
  });
}

bool same_cuts(const std::vector<Cut>& a, const std::vector<Cut>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Cut& x, const Cut& y) {
    return x.pattern == y.pattern && x.left == y.left && x.right == y.right;
  });
}

bool same_geometry(const Scene& a, const Scene& b) {
  return a.pattern == b.pattern && a.contour == b.contour && same_holes(a.holes, b.holes) && same_pieces(a.pieces, b.pieces) &&
         same_cuts(a.cuts, b.cuts) &&
         same_creases(a.creases, b.creases) && same_anchors(a.anchors, b.anchors);
}

bool lies_flat(const Scene& s) {
  if (!s.anchors.empty() || s.pattern.size() < 3 || s.contour.size() != s.pattern.size()) return false;
  Eigen::AlignedBox2d box;
  for (const Vec2& p : s.pattern) box.extend(p);
  const double tol = 1e-9 * box.diagonal().norm();
  auto flat = [&](const std::vector<Vec2>& P, const std::vector<Vec3>& X) {
    if (P.size() != X.size()) return false;
    for (size_t i = 0; i < P.size(); ++i)
      if (!((X[i] - Vec3(P[i].x(), P[i].y(), 0)).norm() <= tol)) return false;
    return true;
  };
  if (!flat(s.pattern, s.contour)) return false;
  for (const Hole& h : s.holes)
    if (!flat(h.pattern, h.contour)) return false;
  for (const Cut& c : s.cuts)
    if (!flat(c.pattern, c.left) || !flat(c.pattern, c.right)) return false;
  return true;
}

double signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0, n = p.size(); i < n; ++i) a += cross(p[i], p[(i + 1) % n]);
  return 0.5 * a;
}

Validation validate_scene(const Scene& scene, const FoldOptions& options) {
  if (!scene.pieces.empty()) return validate_pieces(scene, options);
  Validation v;
  const auto& P = scene.pattern;
  const auto& C = scene.contour;
  const int n = static_cast<int>(P.size());
  if (n < 3) {
    v.errors.push_back(error("too_few_points", "the pattern has " + std::to_string(n) +
                                                   " points; at least 3 are needed"));
    return v;
  }
  size_t total = P.size();  // the holes' and the cuts' points count as the outline's do
  for (const Hole& h : scene.holes) total += h.pattern.size();
  for (const Cut& c : scene.cuts) total += 2 * c.pattern.size();
  if (total > size_t(options.max_points)) {
    v.errors.push_back(error("too_many_points", (scene.holes.empty() ? "the pattern has " : "the outline and holes have ") +
                                                    std::to_string(total) + " points; at most " +
                                                    std::to_string(options.max_points) +
                                                    " are accepted (option max_points)"));
    return v;
  }
  if (C.size() != P.size()) {
    v.errors.push_back(error("count_mismatch", "the pattern has " + std::to_string(P.size()) +
                                                   " points but the contour has " +
                                                   std::to_string(C.size())));
    return v;
  }
  for (int i = 0; i < n; ++i) {
    if (!P[i].allFinite()) {
      v.errors.push_back(error("non_finite", "pattern point " + std::to_string(i) + " is not a finite number", i));
      return v;
    }
    if (!C[i].allFinite()) {
      v.errors.push_back(error("non_finite", "contour point " + std::to_string(i) + " is not a finite number", i));
      return v;
    }
    if (P[i].cwiseAbs().maxCoeff() > kMaxCoordinate || C[i].cwiseAbs().maxCoeff() > kMaxCoordinate) {
      v.errors.push_back(error("too_large", "point " + std::to_string(i) + " has a coordinate beyond 1e9", i));
      return v;
    }
  }
  double diag = 0;
  {
    Vec2 lo = P[0], hi = P[0];
    for (const auto& p : P) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    diag = (hi - lo).norm();
  }
  const double eps_len = 1e-12 * std::max(diag, 1e-300);
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    if ((P[i] - P[j]).norm() <= eps_len) {
      v.errors.push_back(error("repeated_point", "pattern points " + std::to_string(i) + " and " +
                                                     std::to_string(j) + " are the same point", i));
      return v;
    }
  }
  const double area = signed_area(P);
  double spread = 0;  // largest distance of a point from the line through P[0] and the farthest point
  {
    int far = 0;
    for (int i = 1; i < n; ++i)
      if ((P[i] - P[0]).squaredNorm() > (P[far] - P[0]).squaredNorm()) far = i;
    Vec2 d = (P[far] - P[0]).normalized();
    for (int i = 0; i < n; ++i) spread = std::max(spread, std::abs(cross(d, P[i] - P[0])));
  }
  if (spread <= 1e-12 * diag || diag == 0) {
    v.errors.push_back(error("zero_area", "the pattern has zero area (all points on one line)"));
    return v;
  }
  // The outline must be simple: no edge doubling back over the one before it, no two edges meeting
  // except neighbours at their shared point. Convex outlines (all turns one way, one full turn) are
  // simple; others are checked pair by pair (quadratic; n is bounded by max_points).
  const double orient = area > 0 ? 1.0 : -1.0;
  bool convex = true;
  double turning = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2& a = P[(i + n - 1) % n];
    const Vec2& b = P[i];
    const Vec2& c = P[(i + 1) % n];
    Vec2 e1 = b - a, e2 = c - b;
    turning += std::atan2(cross(e1, e2), e1.dot(e2));
    // A turn is reflex only when the point is off the line through its neighbours by more than 1e-6
    // of the pattern's diagonal: collinear points written with limited precision (or a crease end
    // inserted on an edge) are collinear, whatever their tiny cross product's sign.
    const double off_line = std::abs(cross(e1, e2)) / std::max((c - a).norm(), 1e-300);
    if (cross(e1, e2) * orient < 0 && off_line > 1e-6 * diag) convex = false;
    if (off_line <= 1e-12 * diag && e1.dot(e2) < 0) {  // the outline goes back along itself
      std::ostringstream s;
      s << "the pattern intersects itself: edge " << (i + n - 1) % n << "-" << i << " doubles back over edge " << i
        << "-" << (i + 1) % n << " at point " << i;
      v.errors.push_back(error("self_intersecting", s.str(), i));
      return v;
    }
  }
  convex = convex && std::abs(std::abs(turning) - 2 * std::numbers::pi) < 1e-6;
  if (!convex) {
    // Edge pairs whose x ranges overlap, found by sorting the edges by their left end (a sweep
    // along x; quadratic only when every edge spans the pattern).
    std::vector<int> order(n);
    std::vector<double> lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
      order[i] = i;
      lo[i] = std::min(P[i].x(), P[(i + 1) % n].x());
      hi[i] = std::max(P[i].x(), P[(i + 1) % n].x());
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return lo[a] < lo[b]; });
    int first_i = -1, first_j = -1;
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n && lo[order[b]] <= hi[order[a]]; ++b) {
        const int i = std::min(order[a], order[b]), j = std::max(order[a], order[b]);
        if (j - i < 2 || (i == 0 && j == n - 1)) continue;  // neighbours share a point
        if (!segments_intersect(P[i], P[(i + 1) % n], P[j], P[(j + 1) % n], 0.0)) continue;
        if (first_i < 0 || i < first_i || (i == first_i && j < first_j)) first_i = i, first_j = j;
      }
    }
    if (first_i >= 0) {
      std::ostringstream s;
      s << "the pattern intersects itself: edge " << first_i << "-" << (first_i + 1) % n << " crosses edge " << first_j
        << "-" << (first_j + 1) % n;
      v.errors.push_back(error("self_intersecting", s.str(), first_i));
      return v;
    }
  }
  // Prescribed creases and anchors: on the sheet, finite, with known assignments.
  const double on_tol = 1e-6 * diag;
  for (size_t c = 0; c < scene.creases.size(); ++c) {
    const Crease& K = scene.creases[c];
    const std::string at = "creases[" + std::to_string(c) + "]";
    if (K.pattern.size() < 2) {
      v.errors.push_back(error("bad_crease", at + " has " + std::to_string(K.pattern.size()) + " points; a crease needs 2 or more"));
      return v;
    }
    if (!std::strchr("MVFU", K.assignment) || K.assignment == 0) {
      v.errors.push_back(error("unknown_assignment", at + ": assignment '" + std::string(1, K.assignment) + "' is not M, V, F or U"));
      return v;
    }
    // NaN is "no angle" (a mountain or valley then folds toward 180°); anything else is degrees.
    if (!std::isnan(K.angle) && (!std::isfinite(K.angle) || std::abs(K.angle) > 360)) {
      std::ostringstream s;
      s << at << ": angle " << K.angle << " is not a fold angle in degrees (at most 360 either way)";
      v.errors.push_back(error("bad_crease_angle", s.str()));
      return v;
    }
    for (size_t k = 0; k < K.pattern.size(); ++k) {
      const Vec2& p = K.pattern[k];
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
        v.errors.push_back(error("non_finite", at + " point " + std::to_string(k) + " is not a finite number"));
        return v;
      }
      if (point_in_polygon(P, p, on_tol) < 0 ||
          (k > 0 && !segment_on_sheet(P, K.pattern[k - 1], p, on_tol))) {
        std::ostringstream s;
        s << at << " leaves the sheet at point " << k << " (" << p.x() << ", " << p.y() << ")";
        v.errors.push_back(error("crease_outside", s.str()));
        return v;
      }
    }
  }
  for (size_t a = 0; a < scene.anchors.size(); ++a) {
    const Anchor& A = scene.anchors[a];
    const std::string at = "anchors[" + std::to_string(a) + "]";
    if (!A.pattern.allFinite() || !A.position.allFinite() || A.position.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      v.errors.push_back(error("non_finite", at + " is not finite (or beyond 1e9)"));
      return v;
    }
    if (point_in_polygon(P, A.pattern, on_tol) <= 0) {
      std::ostringstream s;
      s << at << " at (" << A.pattern.x() << ", " << A.pattern.y() << ") is not inside the sheet"
        << " (an anchor on the border is a contour point)";
      v.errors.push_back(error("anchor_outside", s.str()));
      return v;
    }
  }
  // Keyframes: validated like the contour, the keyframe and point named.
  if (!scene.keyframes.empty()) {
    if (scene.keyframes.size() < 2) {
      v.errors.push_back(error("bad_keyframes", "an animation needs at least 2 keyframes, not 1"));
      return v;
    }
    for (size_t k = 0; k < scene.keyframes.size(); ++k) {
      const Keyframe& K = scene.keyframes[k];
      const std::string at = "keyframes[" + std::to_string(k) + "]";
      if (!std::isfinite(K.time) || std::abs(K.time) > kMaxCoordinate) {
        v.errors.push_back(error("non_finite", at + ".time is not a finite number"));
        return v;
      }
      if (k > 0 && !(K.time > scene.keyframes[k - 1].time)) {
        std::ostringstream s;
        s << at << ".time " << K.time << " is not after keyframes[" << k - 1 << "].time " << scene.keyframes[k - 1].time
          << " (times must increase)";
        v.errors.push_back(error("keyframe_order", s.str()));
        return v;
      }
      if (K.contour.size() != scene.pattern.size()) {
        v.errors.push_back(error("count_mismatch", at + ".contour has " + std::to_string(K.contour.size()) +
                                                       " points; the pattern has " + std::to_string(scene.pattern.size())));
        return v;
      }
      for (size_t i = 0; i < K.contour.size(); ++i)
        if (!K.contour[i].allFinite() || K.contour[i].cwiseAbs().maxCoeff() > kMaxCoordinate) {
          v.errors.push_back(error("non_finite", at + ".contour point " + std::to_string(i) + " is not finite (or beyond 1e9)", int(i)));
          return v;
        }
    }
  }
  // Holes, then the stretch warning: an isometric sheet cannot have a contour edge longer than its
  // pattern edge. One message for all of them, the worst first (its index is the one the studio shows).
  std::vector<std::pair<double, std::string>> hole_stretched;
  validate_holes(scene, diag, options.stretch_tolerance, v, hole_stretched);
  if (!v.ok()) return v;
  validate_cuts(scene, diag, options.stretch_tolerance, v, hole_stretched);
  if (!v.ok()) return v;
  struct Stretched {
    double ratio;
    std::string edge;  // "i-j", or "holes[k] edge i-j"
    int index;         // the outline's edge, or -1
  };
  std::vector<Stretched> stretched;
  // An outline edge with a cut's mouth on it is two pieces, each ending at one of the lips.
  std::vector<std::vector<std::pair<double, std::array<Vec3, 2>>>> mouths(n);  // per edge: (share, lips)
  {
    const std::vector<CutPoints> cuts = cut_points(scene);
    for (size_t c = 0; c < cuts.size(); ++c)
      if (cuts[c].mouth_edge >= 0)
        mouths[cuts[c].mouth_edge].push_back({cuts[c].mouth_t, {scene.cuts[c].left[0], scene.cuts[c].right[0]}});
  }
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    std::sort(mouths[i].begin(), mouths[i].end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    // Walking i -> j, the piece before a mouth ends at its left lip when the pattern is
    // counter-clockwise (the border walks into the cut along it), at its right lip when clockwise.
    const bool ccw = area > 0;
    double from_t = 0;
    Vec3 from = C[i];
    double worst = -1;
    auto piece = [&](double t1, const Vec3& to) {
      const double l2 = (t1 - from_t) * (P[j] - P[i]).norm(), l3 = (to - from).norm();
      if (l2 > 0) worst = std::max(worst, (l3 - l2) / l2);
    };
    for (const auto& [t, lips] : mouths[i]) {
      piece(t, ccw ? lips[0] : lips[1]);
      from_t = t, from = ccw ? lips[1] : lips[0];
    }
    piece(1, C[j]);
    if (worst > options.stretch_tolerance) stretched.push_back({worst, std::to_string(i) + "-" + std::to_string(j), i});
  }
  for (const auto& [r, edge] : hole_stretched) stretched.push_back({r, edge, -1});
  if (!stretched.empty()) {
    std::stable_sort(stretched.begin(), stretched.end(), [](const auto& a, const auto& b) { return a.ratio > b.ratio; });
    std::ostringstream s;
    s.precision(3);
    s << (stretched[0].index >= 0 ? "contour edge " : "") << stretched[0].edge << " is " << 100 * stretched[0].ratio
      << "% longer than its pattern edge";
    const size_t shown = std::min<size_t>(stretched.size(), 4);
    for (size_t k = 1; k < shown; ++k) s << ", " << stretched[k].edge << " " << 100 * stretched[k].ratio << "%";
    if (stretched.size() > shown) s << " and " << stretched.size() - shown << " more";
    s << (stretched.size() == 1 ? "; no isometric sheet has it" : "; no isometric sheet has them");
    v.warnings.push_back({Message::Severity::Warning, "stretched_edge", s.str(), stretched[0].index});
  }
  return v;
}

}  // namespace paperfold
