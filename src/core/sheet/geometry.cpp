#include "core/sheet/geometry.h"

#include <sstream>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace paperfold {

std::string point_text(const Vec2& p) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

RigidFit fit_rigid(const std::vector<Vec2>& pattern, const std::vector<Vec3>& contour) {
  RigidFit fit;
  const size_t n = pattern.size();
  if (n == 0) return fit;
  Vec3 c2 = Vec3::Zero(), c3 = Vec3::Zero();
  for (size_t i = 0; i < n; ++i) {
    c2 += Vec3(pattern[i].x(), pattern[i].y(), 0);
    c3 += contour[i];
  }
  c2 /= double(n);
  c3 /= double(n);
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    Vec3 a = Vec3(pattern[i].x(), pattern[i].y(), 0) - c2;
    H += a * (contour[i] - c3).transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  fit.rotation = svd.matrixV() * D * svd.matrixU().transpose();
  fit.translation = c3 - fit.rotation * c2;
  double s = 0;
  for (size_t i = 0; i < n; ++i) s += (fit.apply(pattern[i]) - contour[i]).squaredNorm();
  fit.rms_residual = std::sqrt(s / double(n));
  return fit;
}

void mean_value_weights(const std::vector<Vec2>& poly, const Vec2& p, std::vector<double>& w) {
  const size_t n = poly.size();
  w.assign(n, 0.0);
  // tan(alpha_i / 2) for the angle at p between poly[i] and poly[i+1].
  thread_local std::vector<double> t, r;
  t.resize(n);
  r.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Vec2 a = poly[i] - p;
    r[i] = a.norm();
    if (r[i] < 1e-300) {  // p is a polygon vertex
      w[i] = 1;
      return;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    Vec2 a = poly[i] - p, b = poly[(i + 1) % n] - p;
    double c = cross2(a, b), d = a.dot(b);
    // tan(alpha/2) = sin / (1 + cos) = c / (r_i r_j + d)
    double den = r[i] * r[(i + 1) % n] + d;
    t[i] = den > 1e-300 ? c / den : 0.0;
  }
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    w[i] = (t[(i + n - 1) % n] + t[i]) / r[i];
    sum += w[i];
  }
  if (std::abs(sum) < 1e-300) {
    w.assign(n, 1.0 / double(n));
    return;
  }
  for (auto& x : w) x /= sum;
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double eps) {
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) { return cross2(q - p, r - p); };
  double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  auto sgn = [eps](double v) { return v > eps ? 1 : (v < -eps ? -1 : 0); };
  int s1 = sgn(d1), s2 = sgn(d2), s3 = sgn(d3), s4 = sgn(d4);
  if (s1 * s2 < 0 && s3 * s4 < 0) return true;
  auto on_seg = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on [p,q] given collinear
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  if (s1 == 0 && on_seg(c, d, a)) return true;
  if (s2 == 0 && on_seg(c, d, b)) return true;
  if (s3 == 0 && on_seg(a, b, c)) return true;
  if (s4 == 0 && on_seg(a, b, d)) return true;
  return false;
}


}  // namespace paperfold
