#include "support/crease_truths.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace paperfold::testing {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Vec3 lift(const Vec2& p) { return Vec3(p.x(), p.y(), 0); }

// A crease from a to b of the pattern whose folded positions are A, B, with the
// fold measured between (A, B, L) and (B, A, R).
Crease crease_of(const Vec2& a, const Vec2& b, const Vec3& A, const Vec3& B, const Vec3& L, const Vec3& R) {
  const double t = truth_dihedral(A, B, L, R);
  Crease c;
  c.pattern = {a, b};
  c.assignment = t >= 0 ? 'V' : 'M';
  c.angle = std::abs(t) / kDeg;
  return c;
}

}  // namespace

double truth_dihedral(const Vec3& a, const Vec3& b, const Vec3& l, const Vec3& r) {
  const Vec3 n1 = (b - a).cross(l - a).normalized(), n2 = (a - b).cross(r - b).normalized();
  const double angle = std::atan2(n1.cross(n2).norm(), n1.dot(n2));
  return n1.dot(r - a) >= 0 ? angle : -angle;
}

CreaseTruth miura_truth(int nx, int ny, double a, double b, double delta_degrees, double psi_degrees) {
  const double d = delta_degrees * kDeg, psi = psi_degrees * kDeg;
  const double dy = std::sin(d) / std::cos(psi), dx = std::sqrt(1 - dy * dy);
  auto P = [&](int i, int j) {
    Vec2 p(0, j * b);
    for (int k = 0; k < i; ++k) p += a * Vec2(std::cos(d), (k % 2 ? -1 : 1) * std::sin(d));
    return p;
  };
  auto X = [&](int i, int j) {
    Vec3 x = Vec3::Zero();
    for (int k = 0; k < i; ++k) x += a * Vec3(dx, (k % 2 ? -1 : 1) * dy, 0);
    for (int l = 0; l < j; ++l) x += b * Vec3(0, std::cos(psi), (l % 2 ? -1 : 1) * std::sin(psi));
    return x;
  };
  CreaseTruth T;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) T.points.push_back(P(i, j)), T.folded.push_back(X(i, j));
  Scene& s = T.scene;
  s.name = "miura " + std::to_string(nx) + "x" + std::to_string(ny);
  for (int i = 0; i < nx; ++i) s.pattern.push_back(P(i, 0));
  for (int j = 0; j < ny; ++j) s.pattern.push_back(P(nx, j));
  for (int i = nx; i > 0; --i) s.pattern.push_back(P(i, ny));
  for (int j = ny; j > 0; --j) s.pattern.push_back(P(0, j));
  for (const Vec2& p : s.pattern) s.contour.push_back(lift(p));
  for (int j = 1; j < ny; ++j)  // the zigzags
    for (int i = 0; i < nx; ++i)
      s.creases.push_back(crease_of(P(i, j), P(i + 1, j), X(i, j), X(i + 1, j), X(i, j + 1), X(i, j - 1)));
  for (int i = 1; i < nx; ++i)  // the straight lines
    for (int j = 0; j < ny; ++j)
      s.creases.push_back(crease_of(P(i, j), P(i, j + 1), X(i, j), X(i, j + 1), X(i - 1, j), X(i + 1, j)));
  return T;
}

CreaseTruth vertex_truth(const Vec2& c, const std::vector<double>& directions_degrees, const std::vector<double>& given,
                         const std::vector<double>& guess) {
  const int n = int(directions_degrees.size());
  std::vector<Vec3> dir(n);
  for (int k = 0; k < n; ++k)
    dir[k] = Vec3(std::cos(directions_degrees[k] * kDeg), std::sin(directions_degrees[k] * kDeg), 0);
  // M_k: the rotation of face k (between crease k and k+1); face 0 stays. Crossing crease k + 1
  // turns the far face about it.
  auto frames = [&](const std::vector<double>& rho) {
    std::vector<Eigen::Matrix3d> M(n + 1, Eigen::Matrix3d::Identity());
    for (int k = 1; k <= n; ++k) M[k] = M[k - 1] * Eigen::AngleAxisd(rho[k % n], dir[k % n]).toRotationMatrix();
    return M;
  };
  // Creases 1 .. given.size() turn by the given angles; the others (crease 0 last) are solved so that
  // the loop closes: Newton with the minimum-norm step (there may be more unknowns than the three
  // equations), from the guess and then from other signs and sizes, until every crease turns.
  std::vector<double> rho(n, 0.0);
  for (size_t k = 0; k < given.size(); ++k) rho[k + 1] = given[k];
  std::vector<int> unknown;
  for (int k = int(given.size()) + 1; k < n; ++k) unknown.push_back(k);
  unknown.push_back(0);
  const int u = int(unknown.size());
  auto closure = [&](const std::vector<double>& r) {  // the rotation vector of the loop's product
    const Eigen::AngleAxisd loop(frames(r)[n]);
    return Vec3(loop.angle() * loop.axis());
  };
  std::vector<std::vector<double>> starts{guess};
  for (double m : {0.3, 0.8})
    for (int signs = 0; signs < (1 << u); ++signs) {
      std::vector<double> g(u);
      for (int q = 0; q < u; ++q) g[q] = (signs >> q) & 1 ? -m : m;
      starts.push_back(g);
    }
  bool closed = false;
  for (const std::vector<double>& g : starts) {
    for (int q = 0; q < u; ++q) rho[unknown[q]] = q < int(g.size()) ? g[q] : 0.3;
    for (int it = 0; it < 200 && closure(rho).norm() > 1e-15; ++it) {
      Eigen::MatrixXd J(3, u);
      const Vec3 f = closure(rho);
      for (int q = 0; q < u; ++q) {
        std::vector<double> r2 = rho;
        r2[unknown[q]] += 1e-7;
        J.col(q) = (closure(r2) - f) / 1e-7;
      }
      Eigen::VectorXd step = J.transpose() * (J * J.transpose()).ldlt().solve(-f);
      if (step.norm() > 0.3) step *= 0.3 / step.norm();  // damped: stay on the branch of the start
      for (int q = 0; q < u; ++q) rho[unknown[q]] += step[q];
    }
    closed = (frames(rho)[n] - Eigen::Matrix3d::Identity()).norm() <= 1e-12;
    for (double r : rho) closed &= std::abs(r) >= 0.02 && std::abs(r) < 3.0;
    if (closed) break;
  }
  CreaseTruth T;
  if (!closed) return T;
  const std::vector<Eigen::Matrix3d> M = frames(rho);
  // Where the ray from c along direction k leaves the square.
  auto to_border = [&](const Vec3& d) {
    double t = 1e300;
    for (int axis = 0; axis < 2; ++axis)
      if (std::abs(d[axis]) > 1e-15) t = std::min(t, ((d[axis] > 0 ? 1 : -1) - c[axis]) / d[axis]);
    return Vec2(c + t * Vec2(d.x(), d.y()));
  };
  auto angle_of = [&](const Vec2& p) {
    double a = std::atan2(p.y() - c.y(), p.x() - c.x()) / kDeg - directions_degrees[0];
    while (a < 0) a += 360;
    while (a >= 360) a -= 360;
    return a;
  };
  auto face_of = [&](const Vec2& p) {
    const double a = angle_of(p);
    int f = n - 1;
    for (int k = 0; k + 1 < n; ++k) {
      double lo = directions_degrees[k] - directions_degrees[0], hi = directions_degrees[k + 1] - directions_degrees[0];
      if (a >= lo && a < hi) f = k;
    }
    return f;
  };
  const Vec3 c3 = lift(c);
  auto fold_point = [&](const Vec2& p) { return Vec3(c3 + M[face_of(p)] * (lift(p) - c3)); };
  // The border: the square's corners and the crease ends, counter-clockwise
  // along the square.
  std::vector<Vec2> border{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::vector<Vec2> ends(n);
  for (int k = 0; k < n; ++k) border.push_back(ends[k] = to_border(dir[k]));
  auto along = [](const Vec2& p) {  // position along the square's border from
                                    // (-1, -1), counter-clockwise
    if (std::abs(p.y() + 1) < 1e-12 && p.x() < 1 - 1e-12) return p.x() + 1;
    if (std::abs(p.x() - 1) < 1e-12 && p.y() < 1 - 1e-12) return 2 + p.y() + 1;
    if (std::abs(p.y() - 1) < 1e-12 && p.x() > -1 + 1e-12) return 4 + 1 - p.x();
    return 6 + 1 - p.y();
  };
  std::sort(border.begin(), border.end(), [&](const Vec2& x, const Vec2& y) { return along(x) < along(y); });
  border.erase(
      std::unique(border.begin(), border.end(), [](const Vec2& x, const Vec2& y) { return (x - y).norm() < 1e-12; }),
      border.end());
  Scene& s = T.scene;
  s.name = "vertex of degree " + std::to_string(n);
  s.pattern = border;
  for (const Vec2& p : border) s.contour.push_back(lift(p));
  T.points = border;
  T.points.push_back(c);
  for (const Vec2& p : T.points) T.folded.push_back(fold_point(p));
  // Each crease k: its folded end lies on both faces, the centre stays.
  for (int k = 0; k < n; ++k) {
    const double lo = directions_degrees[k], hi = k + 1 < n ? directions_degrees[k + 1] : directions_degrees[0] + 360;
    const double plo = k > 0 ? directions_degrees[k - 1] : directions_degrees[n - 1] - 360;
    const Vec2 l = c + 0.1 * Vec2(std::cos((lo + hi) / 2 * kDeg), std::sin((lo + hi) / 2 * kDeg));
    const Vec2 r = c + 0.1 * Vec2(std::cos((plo + lo) / 2 * kDeg), std::sin((plo + lo) / 2 * kDeg));
    const Vec3 E = c3 + M[k] * (lift(ends[k]) - c3);
    s.creases.push_back(crease_of(c, ends[k], c3, E, fold_point(l), fold_point(r)));
  }
  return T;
}

}  // namespace paperfold::testing
