#include "core/sheet/geometry.h"

#include <sstream>

#include <Eigen/LU>
#include <Eigen/SVD>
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

}  // namespace paperfold
