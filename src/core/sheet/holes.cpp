#include "core/sheet/holes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

#include "core/sheet/cuts.h"
#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"

namespace paperfold {
namespace {

constexpr int kNearLoopPoints = 256;  // a hole's bridge starts at one of the loop's points nearest it

Message hole_error(std::string code, std::string text, int index = -1) {
  return {Message::Severity::Error, std::move(code), std::move(text), index};
}

std::string edge_text(int i, int n) { return std::to_string(i) + "-" + std::to_string((i + 1) % n); }

// The first pair of edges of loops a and b (the same loop when `same`) that meet, neighbours in one
// loop aside; {-1, -1} when none do.
std::array<int, 2> first_meeting(const std::vector<Vec2>& a, const std::vector<Vec2>& b, bool same) {
  const int na = int(a.size()), nb = int(b.size());
  for (int i = 0; i < na; ++i) {
    const Vec2 &p = a[i], &q = a[(i + 1) % na];
    const Eigen::AlignedBox2d box = Eigen::AlignedBox2d(p.cwiseMin(q), p.cwiseMax(q));
    for (int j = same ? i + 1 : 0; j < nb; ++j) {
      if (same && (j == i + 1 || (i == 0 && j == na - 1))) continue;
      const Vec2 &r = b[j], &s = b[(j + 1) % nb];
      if (!box.intersects(Eigen::AlignedBox2d(r.cwiseMin(s), r.cwiseMax(s)))) continue;
      if (segments_intersect(p, q, r, s, 0.0)) return {i, j};
    }
  }
  return {-1, -1};
}

}  // namespace

std::vector<Vec2> all_pattern_points(const Scene& scene) {
  std::vector<Vec2> out = scene.pattern;
  for (const Hole& h : scene.holes) out.insert(out.end(), h.pattern.begin(), h.pattern.end());
  const std::vector<CutPoints> cuts = cut_points(scene);
  for (size_t c = 0; c < cuts.size(); ++c)
    for (const auto* lip : {&cuts[c].left, &cuts[c].right})
      for (size_t i = 0; i < lip->size(); ++i)
        if ((*lip)[i] >= int(out.size())) out.push_back(scene.cuts[c].pattern[i]);
  return out;
}

std::vector<Vec3> all_contour_points(const Scene& scene) {
  std::vector<Vec3> out = scene.contour;
  for (const Hole& h : scene.holes) out.insert(out.end(), h.contour.begin(), h.contour.end());
  const std::vector<CutPoints> cuts = cut_points(scene);
  for (size_t c = 0; c < cuts.size(); ++c)
    for (const auto* lip : {&cuts[c].left, &cuts[c].right})
      for (size_t i = 0; i < lip->size(); ++i)
        if ((*lip)[i] >= int(out.size())) out.push_back((lip == &cuts[c].left ? scene.cuts[c].left : scene.cuts[c].right)[i]);
  return out;
}

void validate_holes(const Scene& scene, double diag, double stretch_tolerance, Validation& v,
                    std::vector<std::pair<double, std::string>>& stretched) {
  if (scene.holes.empty()) return;
  // Creases and anchors take their splits first, the holes joined to the border along the creases
  // (core/creases/crease_bridges.h); a flat crease pattern is the crease solver's.
  if (!scene.keyframes.empty()) {
    v.errors.push_back(hole_error("holes_unsupported", "a sheet with holes is not animated yet: its keyframes would move "
                                                       "the outline alone"));
    return;
  }
  const double on_tol = 1e-6 * diag;
  const BorderIndex outline(scene.pattern);
  std::vector<Eigen::AlignedBox2d> boxes;
  for (size_t k = 0; k < scene.holes.size(); ++k) {
    const Hole& H = scene.holes[k];
    const std::string at = "holes[" + std::to_string(k) + "]";
    const int n = int(H.pattern.size());
    if (n < 3) {
      v.errors.push_back(hole_error("bad_hole", at + " has " + std::to_string(n) + " points; a hole needs 3 or more"));
      return;
    }
    if (H.contour.size() != H.pattern.size()) {
      v.errors.push_back(hole_error("count_mismatch", at + ": the pattern has " + std::to_string(n) +
                                                     " points but the contour has " + std::to_string(H.contour.size())));
      return;
    }
    for (int i = 0; i < n; ++i) {
      if (!H.pattern[i].allFinite() || !H.contour[i].allFinite() || H.pattern[i].cwiseAbs().maxCoeff() > 1e9 ||
          H.contour[i].cwiseAbs().maxCoeff() > 1e9) {
        v.errors.push_back(hole_error("non_finite", at + " point " + std::to_string(i) + " is not finite (or beyond 1e9)", i));
        return;
      }
      if ((H.pattern[i] - H.pattern[(i + 1) % n]).norm() <= 1e-12 * diag) {
        v.errors.push_back(hole_error("repeated_point", at + ": points " + std::to_string(i) + " and " +
                                                       std::to_string((i + 1) % n) + " are the same point", i));
        return;
      }
    }
    if (std::abs(signed_area(H.pattern)) <= 1e-12 * diag * diag) {
      v.errors.push_back(hole_error("zero_area", at + " has zero area"));
      return;
    }
    if (const auto m = first_meeting(H.pattern, H.pattern, true); m[0] >= 0) {
      v.errors.push_back(hole_error("self_intersecting", at + " intersects itself: edge " + edge_text(m[0], n) +
                                                        " crosses edge " + edge_text(m[1], n), m[0]));
      return;
    }
    for (int i = 0; i < n; ++i)
      if (outline.point_in_polygon(H.pattern[i], on_tol) <= 0) {
        v.errors.push_back(hole_error("hole_outside", at + " point " + std::to_string(i) + " at " +
                                                     point_text(H.pattern[i]) + " is not inside the sheet", i));
        return;
      }
    for (int i = 0; i < n; ++i)
      if (outline.meets_border(H.pattern[i], H.pattern[(i + 1) % n], 0.0)) {
        v.errors.push_back(hole_error("hole_outside", at + " edge " + edge_text(i, n) + " leaves the sheet", i));
        return;
      }
    boxes.emplace_back();
    for (const Vec2& p : H.pattern) boxes.back().extend(p);
    for (size_t l = 0; l < k; ++l) {
      if (!boxes[l].intersects(boxes[k])) continue;  // apart: they can neither cross nor nest
      const Hole& G = scene.holes[l];
      const std::string other = "holes[" + std::to_string(l) + "]";
      if (const auto m = first_meeting(G.pattern, H.pattern, false); m[0] >= 0) {
        v.errors.push_back(hole_error("holes_cross", other + " and " + at + " cross: edge " + edge_text(m[0], int(G.pattern.size())) +
                                                    " meets edge " + edge_text(m[1], n)));
        return;
      }
      if (point_in_polygon(G.pattern, H.pattern[0], 0.0) > 0 || point_in_polygon(H.pattern, G.pattern[0], 0.0) > 0) {
        v.errors.push_back(hole_error("holes_cross", "one of " + other + " and " + at + " lies inside the other"));
        return;
      }
    }
    for (int i = 0; i < n; ++i) {
      const double l2 = (H.pattern[i] - H.pattern[(i + 1) % n]).norm(), l3 = (H.contour[i] - H.contour[(i + 1) % n]).norm();
      if ((l3 - l2) / l2 > stretch_tolerance) stretched.emplace_back((l3 - l2) / l2, at + " edge " + edge_text(i, n));
    }
  }
}

namespace {

std::vector<Vec2> points_of(const std::vector<Vec2>& pattern, const std::vector<int>& ids) {
  std::vector<Vec2> p;
  p.reserve(ids.size());
  for (int id : ids) p.push_back(pattern[id]);
  return p;
}

// The bridge from the loop to hole H (a loop index and a hole index): among pairs that run inside
// the sheet, one that keeps its 3D length within length_tolerance if any, the shortest first.
// `others` are the holes not joined yet, H included. The loop points nearest the hole are tried
// first (a bridge is usually short); then each hole point against the whole loop for one that
// keeps its length; then the shortest of all. {-1, -1} when holes not joined yet block every bridge.
std::array<int, 2> find_bridge(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position,
                               const std::vector<int>& loop, const std::vector<int>& H,
                               const std::vector<std::vector<Vec2>>& others, double length_tolerance, double tol,
                               bool first_only) {
  const std::vector<Vec2> loop2 = points_of(pattern, loop);
  const int hole_ends = first_only ? 1 : int(H.size());  // the hole points a bridge may end at
  const BorderIndex index(loop2);
  const int m = int(loop.size());
  Eigen::AlignedBox2d hole_box;
  for (int id : H) hole_box.extend(pattern[id]);
  std::vector<std::pair<double, int>> near;
  near.reserve(loop.size());
  for (int a = 0; a < m; ++a) near.emplace_back(hole_box.squaredExteriorDistance(pattern[loop[a]]), a);
  const size_t first = std::min(near.size(), size_t(kNearLoopPoints));
  std::nth_element(near.begin(), near.begin() + first, near.end());
  struct Candidate {
    int rank;  // 0: keeps its length
    double length;
    int at, v;
    bool operator>(const Candidate& o) const { return rank != o.rank ? rank > o.rank : length > o.length; }
  };
  const auto clear = [&](int at, int v) {
    const Vec2 &A = loop2[at], &B = pattern[H[v]];
    // It starts into the sheet at this copy of its loop point (a point bridged before is on the
    // loop twice, each copy with its own share of the corner).
    const Vec2 w = loop2[(at + 1) % m] - A, back = loop2[(at + m - 1) % m] - A, d = B - A;
    const bool into = cross2(w, back) > 0 ? cross2(w, d) > 0 && cross2(d, back) > 0 : cross2(w, d) > 0 || cross2(d, back) > 0;
    if (!into || index.meets_border(A, B, tol)) return false;
    const Vec2 mid = 0.5 * (A + B);
    if (index.point_in_polygon(mid, tol) <= 0) return false;
    for (const auto& o : others)
      if (segment_meets_border(o, A, B, tol) || point_in_polygon(o, mid, tol) >= 0) return false;
    return true;
  };
  const auto keeps_length = [&](int a, int b, double l2) {
    return std::abs((position[loop[a]] - position[H[b]]).norm() - l2) <= length_tolerance * l2;
  };
  // 1. Among the nearest loop points: the shortest that keeps its length, else the shortest.
  std::array<int, 2> fallback{-1, -1};
  {
    std::vector<Candidate> all;
    all.reserve(first * H.size());
    for (size_t q = 0; q < first; ++q)
      for (int b = 0, a = near[q].second; b < hole_ends; ++b) {
        const double l2 = (pattern[loop[a]] - pattern[H[b]]).norm();
        if (l2 > tol) all.push_back({keeps_length(a, b, l2) ? 0 : 1, l2, a, b});
      }
    std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue(std::greater<>{}, std::move(all));
    for (; !queue.empty(); queue.pop()) {
      const Candidate& c = queue.top();
      if (!clear(c.at, c.v)) continue;
      if (c.rank == 0) return {c.at, c.v};
      fallback = {c.at, c.v};
      break;
    }
  }
  // 2. From each hole point in turn, the shortest bridge to any loop point that keeps its length
  // (a ruling through the hole often ends far along the outline).
  for (int b = 0; b < hole_ends; ++b) {
    std::vector<std::pair<double, int>> exact;
    for (int a = 0; a < m; ++a) {
      const double l2 = (pattern[loop[a]] - pattern[H[b]]).norm();
      if (l2 > tol && keeps_length(a, b, l2)) exact.emplace_back(l2, a);
    }
    std::sort(exact.begin(), exact.end());
    for (const auto& [unused, a] : exact)
      if (clear(a, b)) return {a, b};
  }
  if (fallback[0] >= 0) return fallback;
  // 3. The shortest of all.
  std::vector<Candidate> all;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < hole_ends; ++b) {
      const double l2 = (pattern[loop[a]] - pattern[H[b]]).norm();
      if (l2 > tol) all.push_back({0, l2, a, b});
    }
  std::sort(all.begin(), all.end(), [](const Candidate& x, const Candidate& y) { return x.length < y.length; });
  for (const Candidate& c : all)
    if (clear(c.at, c.v)) return {c.at, c.v};
  return {-1, -1};
}

}  // namespace

JoinedBorder join_holes(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position, int outline_points,
                        const std::vector<int>& hole_points, double length_tolerance) {
  std::vector<int> outer;
  for (int i = 0; i < outline_points; ++i) outer.push_back(i);
  if (signed_area(points_of(pattern, outer)) < 0) std::reverse(outer.begin(), outer.end());
  // The holes' loops, clockwise.
  std::vector<std::vector<int>> holes;
  for (int k = 0, first = outline_points; k < int(hole_points.size()); first += hole_points[k], ++k) {
    std::vector<int> ids(hole_points[k]);
    for (int i = 0; i < hole_points[k]; ++i) ids[i] = first + i;
    if (signed_area(points_of(pattern, ids)) > 0) std::reverse(ids.begin(), ids.end());
    holes.push_back(std::move(ids));
  }
  return join_loops(pattern, position, outer, holes, std::vector<char>(holes.size(), 0), length_tolerance);
}

JoinedBorder join_loops(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position, const std::vector<int>& outer,
                        const std::vector<std::vector<int>>& holes, const std::vector<char>& first_only,
                        double length_tolerance) {
  JoinedBorder J;
  J.loop = outer;
  J.on_contour.assign(J.loop.size(), 1);
  Eigen::AlignedBox2d box;
  for (const Vec2& p : pattern) box.extend(p);
  const double tol = 1e-9 * box.diagonal().norm();
  J.bridges.assign(holes.size(), {-1, -1});
  J.bridge_error.assign(holes.size(), 0);
  // A hole whose every bridge is blocked by holes not joined yet waits for a later pass, when they
  // are part of the loop.
  std::vector<char> joined(holes.size(), 0);
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t k = 0; k < holes.size(); ++k) {
      if (joined[k]) continue;
      const std::vector<int>& H = holes[k];
      std::vector<std::vector<Vec2>> others;
      for (size_t l = 0; l < holes.size(); ++l)
        if (!joined[l]) others.push_back(points_of(pattern, holes[l]));
      const auto [at, v] = find_bridge(pattern, position, J.loop, H, others, length_tolerance, tol, first_only[k] != 0);
      if (at < 0) continue;
      // Splice: ..., loop[at], H[v], H[v + 1], ..., H[v - 1], H[v], loop[at], loop[at + 1], ...
      std::vector<int> loop(J.loop.begin(), J.loop.begin() + at + 1);
      std::vector<char> flags(J.on_contour.begin(), J.on_contour.begin() + at);
      flags.push_back(0);  // loop[at] -> H[v]: the bridge
      const int h = int(H.size());
      for (int i = 0; i <= h; ++i) {
        loop.push_back(H[(v + i) % h]);
        flags.push_back(i < h ? 1 : 0);  // around the hole, then H[v] -> loop[at] back over the bridge
      }
      loop.push_back(J.loop[at]);
      flags.push_back(J.on_contour[at]);
      loop.insert(loop.end(), J.loop.begin() + at + 1, J.loop.end());
      flags.insert(flags.end(), J.on_contour.begin() + at + 1, J.on_contour.end());
      const double l2 = (pattern[J.loop[at]] - pattern[H[v]]).norm();
      J.bridges[k] = {J.loop[at], H[v]};
      J.bridge_error[k] = ((position[J.loop[at]] - position[H[v]]).norm() - l2) / l2;
      J.loop = std::move(loop);
      J.on_contour = std::move(flags);
      joined[k] = 1;
      progress = true;
    }
  }
  return J;
}

}  // namespace paperfold
