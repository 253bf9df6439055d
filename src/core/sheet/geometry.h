// Small geometric building blocks of the method: the rigid fit of a pattern polygon onto its
// 3D contour (the planarity test of §3.3) and mean value coordinates (interior points to 3D).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

struct RigidFit {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // 3D = rotation * (x, y, 0) + translation
  Vec3 translation = Vec3::Zero();
  double rms_residual = 0;  // root mean square of |fit(p2) - p3|
  Vec3 apply(const Vec2& p) const { return rotation * Vec3(p.x(), p.y(), 0) + translation; }
};

// Least-squares rigid motion (Kabsch, rotations only) taking the plane points to the 3D points.
RigidFit fit_rigid(const std::vector<Vec2>& pattern, const std::vector<Vec3>& contour);

// Mean value coordinates (Floater 2003) of p strictly inside a polygon; weights sum to 1.
void mean_value_weights(const std::vector<Vec2>& polygon, const Vec2& p, std::vector<double>& weights);

// A pattern point as messages name it: "(x, y)" to four digits.
std::string point_text(const Vec2& p);

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether segments [a, b] and [c, d] cross or touch (orientations within eps count as zero).
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double eps);

// One key per undirected edge {a, b} (for hash maps of mesh edges).
inline long long edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<long long>(a) << 32) | static_cast<unsigned>(b);
}

}  // namespace paperfold
