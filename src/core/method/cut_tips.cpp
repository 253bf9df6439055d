#include "core/method/cut_tips.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "core/sheet/polygon.h"

namespace paperfold {

std::vector<int> split_cut_tips(SubdivisionTree& T, const std::vector<int>& tips, double length_tolerance) {
  Eigen::AlignedBox2d box;
  for (int i = 0; i < T.contour_points; ++i) box.extend(T.pattern[i]);
  const double tol = 1e-9 * box.diagonal().norm();
  for (const int tip : tips) {
    int r = -1, at = -1;
    for (int q = 0; q < int(T.regions.size()) && r < 0; ++q) {
      if (T.regions[q].split >= 0) continue;
      const auto& B = T.regions[q].boundary;
      const auto it = std::find(B.begin(), B.end(), tip);
      if (it != B.end()) r = q, at = int(it - B.begin());
    }
    if (r < 0) continue;
    const std::vector<int> boundary = T.regions[r].boundary;
    const int m = int(boundary.size());
    std::vector<Vec2> poly(m);
    for (int i = 0; i < m; ++i) poly[i] = T.pattern[boundary[i]];
    const Vec2 A = T.pattern[tip];
    const Vec3 A3 = T.position[tip];
    int best = -1;
    bool best_keeps = false;
    double best_length = std::numeric_limits<double>::infinity();
    for (int j = 0; j < m; ++j) {
      const Vec2 B = poly[j];
      const double l2 = (B - A).norm();
      if (l2 <= tol || boundary[j] == tip) continue;
      const bool keeps = std::abs((T.position[boundary[j]] - A3).norm() - l2) <= length_tolerance * l2;
      if (best >= 0 && (best_keeps && !keeps)) continue;
      if (best >= 0 && best_keeps == keeps && l2 >= best_length) continue;
      if (!segment_inside(poly, A, B, tol)) continue;
      best = j, best_keeps = keeps, best_length = l2;
    }
    if (best < 0) continue;
    Split S;
    S.kind = SplitKind::Straight;
    S.chord_error = ((T.position[boundary[best]] - A3).norm() - best_length) / best_length;
    const int k = split_region(T, r, BorderEnd{at, 0}, BorderEnd{best, 0}, {}, S);
    // Level 0: the cut is open in every mesh of the tree, the coarsest included.
    T.splits[k].level = 0;
    for (int child : T.regions[r].children) T.regions[child].level = T.regions[r].level;
  }
  std::vector<int> leaves;
  for (int q = 0; q < int(T.regions.size()); ++q)
    if (T.regions[q].split < 0) leaves.push_back(q);
  return leaves;
}

}  // namespace paperfold
