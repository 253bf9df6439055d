#include "core/sheet/cuts.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"

namespace paperfold {
namespace {

Message cut_error(std::string code, std::string text) { return {Message::Severity::Error, std::move(code), std::move(text), -1}; }

// The outline edge (and share along it) within `tol` of p, or -1.
int on_outline(const std::vector<Vec2>& P, const Vec2& p, double tol, double& t) {
  for (size_t i = 0; i < P.size(); ++i)
    if (segment_distance(p, P[i], P[(i + 1) % P.size()], &t) <= tol) return int(i);
  return -1;
}

bool mouth_on_border(const Scene& scene, const Cut& c, double tol) {
  double t = 0;
  return !c.pattern.empty() && on_outline(scene.pattern, c.pattern[0], tol, t) >= 0;
}

// For a crease pattern's cut, which may run to the border anywhere and meet other cuts: where it
// leaves the paper (a point or a segment's middle outside the outline or inside a hole), or "".
std::string off_paper(const Scene& scene, const BorderIndex& outline, const Cut& c, double tol) {
  auto off = [&](const Vec2& p) {
    if (outline.point_in_polygon(p, tol) < 0) return true;
    for (const Hole& h : scene.holes)
      if (point_in_polygon(h.pattern, p, tol) > 0) return true;
    return false;
  };
  for (size_t i = 0; i < c.pattern.size(); ++i)
    if (off(c.pattern[i])) return " point " + std::to_string(i) + " at " + point_text(c.pattern[i]) + " is off the paper";
  for (size_t i = 0; i + 1 < c.pattern.size(); ++i)
    if (off(0.5 * (c.pattern[i] + c.pattern[i + 1])))
      return " segment " + std::to_string(i) + "-" + std::to_string(i + 1) + " leaves the paper";
  return "";
}

}  // namespace

void validate_cuts(const Scene& scene, double diag, double stretch_tolerance, Validation& v,
                   std::vector<std::pair<double, std::string>>& stretched) {
  if (scene.cuts.empty()) return;
  // With creases the crease solver's sheet opens the cuts (core/creases/crease_sheet.h): a flat
  // crease pattern is solved, a folded frame laid out as it places every point.
  const bool crease_pattern = !scene.creases.empty();
  if (!scene.keyframes.empty() || (!scene.anchors.empty() && scene.creases.empty())) {
    v.errors.push_back(cut_error("cuts_unsupported", "a sheet with cuts is not animated yet, and anchors on it need "
                                                     "creases (a folded frame's)"));
    return;
  }
  const double tol = 1e-6 * diag;
  const BorderIndex outline(scene.pattern);
  for (size_t c = 0; c < scene.cuts.size(); ++c) {
    const Cut& C = scene.cuts[c];
    const std::string at = "cuts[" + std::to_string(c) + "]";
    const int k = int(C.pattern.size());
    if (k < 2) {
      v.errors.push_back(cut_error("bad_cut", at + " has " + std::to_string(k) + " points; a cut needs 2 or more"));
      return;
    }
    if (C.left.size() != C.pattern.size() || C.right.size() != C.pattern.size()) {
      v.errors.push_back(cut_error("count_mismatch", at + ": the pattern has " + std::to_string(k) + " points but the lips have " +
                                                         std::to_string(C.left.size()) + " (left) and " +
                                                         std::to_string(C.right.size()) + " (right)"));
      return;
    }
    for (int i = 0; i < k; ++i) {
      if (!C.pattern[i].allFinite() || !C.left[i].allFinite() || !C.right[i].allFinite() ||
          C.pattern[i].cwiseAbs().maxCoeff() > 1e9 || C.left[i].cwiseAbs().maxCoeff() > 1e9 ||
          C.right[i].cwiseAbs().maxCoeff() > 1e9) {
        v.errors.push_back(cut_error("non_finite", at + " point " + std::to_string(i) + " is not finite (or beyond 1e9)"));
        return;
      }
      if (i + 1 < k && (C.pattern[i] - C.pattern[i + 1]).norm() <= 1e-12 * diag) {
        v.errors.push_back(cut_error("repeated_point", at + ": points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                                                           " are the same point"));
        return;
      }
    }
    if (crease_pattern) {  // the crease solver's sheet takes any cuts on the paper (core/creases/crease_sheet.h)
      if (const std::string out = off_paper(scene, outline, C, tol); !out.empty()) {
        v.errors.push_back(cut_error("cut_outside", at + out));
        return;
      }
      continue;
    }
    const bool opens = mouth_on_border(scene, C, tol);
    if (opens)
      for (const Vec2& corner : scene.pattern)
        if ((corner - C.pattern[0]).norm() <= tol) {
          v.errors.push_back(cut_error("cut_at_corner", at + " opens at " + point_text(C.pattern[0]) +
                                                            ", a corner of the outline; a cut opens inside an outline edge"));
          return;
        }
    for (int i = opens ? 1 : 0; i < k; ++i) {
      bool in_hole = false;
      for (const Hole& h : scene.holes) in_hole |= point_in_polygon(h.pattern, C.pattern[i], tol) >= 0;
      if (outline.point_in_polygon(C.pattern[i], tol) <= 0 || in_hole) {
        v.errors.push_back(cut_error("cut_outside", at + " point " + std::to_string(i) + " at " + point_text(C.pattern[i]) +
                                                        (in_hole ? " is in a hole" : " is not inside the sheet")));
        return;
      }
    }
    for (int i = 0; i + 1 < k; ++i) {
      bool leaves = outline.meets_border(C.pattern[i], C.pattern[i + 1], 0.0);
      for (const Hole& h : scene.holes) leaves |= segment_meets_border(h.pattern, C.pattern[i], C.pattern[i + 1], 0.0);
      if (leaves) {
        v.errors.push_back(cut_error("cut_outside", at + " segment " + std::to_string(i) + "-" + std::to_string(i + 1) +
                                                        " leaves the sheet"));
        return;
      }
    }
    // Apart from itself and the cuts before it.
    for (size_t d = 0; d <= c; ++d) {
      const Cut& D = scene.cuts[d];
      for (int i = 0; i + 1 < k; ++i)
        for (int j = 0; j + 1 < int(D.pattern.size()); ++j) {
          if (d == c && j >= i - 1) break;  // itself: segments before the one before
          if (segments_intersect(C.pattern[i], C.pattern[i + 1], D.pattern[j], D.pattern[j + 1], 0.0)) {
            std::ostringstream s;
            s << (d == c ? at + " meets itself" : "cuts[" + std::to_string(d) + "] and " + at + " meet") << ": segment "
              << i << "-" << i + 1 << (d == c ? " meets segment " : " of the one meets segment ") << j << "-" << j + 1;
            v.errors.push_back(cut_error("cuts_cross", s.str()));
            return;
          }
        }
    }
    for (int i = 0; i + 1 < k; ++i) {
      const double l2 = (C.pattern[i + 1] - C.pattern[i]).norm();
      for (const auto* lip : {&C.left, &C.right}) {
        const double l3 = ((*lip)[i + 1] - (*lip)[i]).norm();
        if ((l3 - l2) / l2 > stretch_tolerance)
          stretched.emplace_back((l3 - l2) / l2, at + (lip == &C.left ? " left" : " right") + " lip edge " + std::to_string(i) +
                                                     "-" + std::to_string(i + 1));
      }
    }
  }
}

std::vector<CutPoints> cut_points(const Scene& scene) {
  std::vector<CutPoints> out;
  if (scene.cuts.empty()) return out;  // asked on every fold and drag frame
  int next = int(scene.pattern.size());
  for (const Hole& h : scene.holes) next += int(h.pattern.size());
  Eigen::AlignedBox2d box;
  for (const Vec2& p : scene.pattern) box.extend(p);
  const double tol = 1e-6 * box.diagonal().norm();
  for (const Cut& c : scene.cuts) {
    CutPoints P;
    const int k = int(c.pattern.size());
    P.mouth_edge = on_outline(scene.pattern, c.pattern[0], tol, P.mouth_t);
    for (int i = 0; i < k; ++i) P.left.push_back(next++);
    P.right.resize(k);
    for (int i = 0; i < k; ++i) {
      const bool tip = i == k - 1 || (i == 0 && P.mouth_edge < 0);
      P.right[i] = tip ? P.left[i] : next++;
    }
    out.push_back(std::move(P));
  }
  return out;
}

CutLoops cut_loops(const Scene& scene) {
  CutLoops L;
  const int n = int(scene.pattern.size());
  const bool ccw = signed_area(scene.pattern) > 0;
  const std::vector<CutPoints> cuts = cut_points(scene);
  // The counter-clockwise outline edge a -> b is scene edge min(a, b) (cyclically); a mouth's share
  // along it runs from a.
  std::vector<std::vector<std::pair<double, int>>> mouths(n);  // per loop position: (share, cut)
  for (size_t c = 0; c < cuts.size(); ++c) {
    const CutPoints& P = cuts[c];
    if (P.mouth_edge < 0) {
      std::vector<int> loop;
      const int k = int(P.left.size());
      for (int i = 0; i < k; ++i) loop.push_back(P.left[i]);
      for (int i = k - 2; i >= 1; --i) loop.push_back(P.right[i]);
      L.inner.push_back(std::move(loop));
      L.tips.push_back(P.left[k - 1]);
      continue;
    }
    const int pos = ccw ? P.mouth_edge : n - 1 - ((P.mouth_edge + 1) % n);  // loop position of the edge's start
    mouths[pos].emplace_back(ccw ? P.mouth_t : 1 - P.mouth_t, int(c));
    L.tips.push_back(P.left.back());
  }
  for (int q = 0; q < n; ++q) {
    L.outline.push_back(ccw ? q : n - 1 - q);
    std::sort(mouths[q].begin(), mouths[q].end());
    for (const auto& [t, c] : mouths[q]) {
      const CutPoints& P = cuts[c];
      const int k = int(P.left.size());
      for (int i = 0; i < k; ++i) L.outline.push_back(P.left[i]);  // in along the left lip to the tip
      for (int i = k - 2; i >= 0; --i) L.outline.push_back(P.right[i]);  // and out along the right
    }
  }
  return L;
}

}  // namespace paperfold
