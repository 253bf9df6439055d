#include "core/curved_crease.h"

#include <unsupported/Eigen/LevenbergMarquardt>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/curved_fold.h"

namespace paperfold {

Vec2 crease_pattern_point(const Vec2& q0, const Vec2& q1, double alpha, double beta, double s) {
  const Vec2 d = q1 - q0;
  const double len = d.norm();
  const Vec2 n = len > 0 ? Vec2(-d.y() / len, d.x() / len) : Vec2::Zero();
  return q0 + s * d + s * (1 - s) * (alpha + beta * s) * n;
}

namespace {

// x = (alpha, beta, a, b). Residuals: L - L̄ on the problem's edges, then eight regularization terms.
struct CreaseFunctor : Eigen::DenseFunctor<double> {
  const CreaseProblem& P;
  explicit CreaseFunctor(const CreaseProblem& p) : Eigen::DenseFunctor<double>(8, int(p.edges.size()) + 8), P(p) {}

  int operator()(const InputType& x, ValueType& f) const {
    const Vec3 a = x.segment<3>(2), b = x.segment<3>(5);
    std::vector<Vec2> s2(P.s.size());
    std::vector<Vec3> s3(P.s.size());
    for (size_t k = 0; k < P.s.size(); ++k) {
      s2[k] = crease_pattern_point(P.q0, P.q1, x[0], x[1], P.s[k]);
      s3[k] = cubic_point(P.p0, P.p1, a, b, P.s[k]);
    }
    auto p2 = [&](int id) -> const Vec2& { return id >= 0 ? P.fixed2[id] : s2[-id - 1]; };
    auto p3 = [&](int id) -> const Vec3& { return id >= 0 ? P.fixed3[id] : s3[-id - 1]; };
    f.resize(values());
    for (size_t e = 0; e < P.edges.size(); ++e) {
      const int u = P.edges[e][0], v = P.edges[e][1];
      f[e] = (p3(u) - p3(v)).norm() - (p2(u) - p2(v)).norm();
    }
    f.tail<8>() = std::sqrt(P.regularization) * x;
    return 0;
  }
};

double edge_error(const CreaseProblem& P, const Eigen::VectorXd& x) {
  CreaseFunctor F(P);
  Eigen::VectorXd f;
  F(x, f);
  return f.head(P.edges.size()).squaredNorm();
}

}  // namespace

CreaseFit fit_curved_crease(const CreaseProblem& P, const CreaseFit& start, double bulge, int max_iterations) {
  CreaseFit best;
  best.error = std::numeric_limits<double>::infinity();
  CreaseFunctor F(P);
  Eigen::NumericalDiff<CreaseFunctor> diff(F);
  for (double shift : {0.0, bulge, -bulge}) {
    Eigen::VectorXd x(8);
    x << start.alpha + shift, start.beta, start.a, start.b;
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<CreaseFunctor>> lm(diff);
    lm.setMaxfev(max_iterations * 9);  // a forward-difference Jacobian costs eight evaluations
    lm.minimize(x);
    if (!x.allFinite()) continue;
    const double e = edge_error(P, x);
    if (e < best.error) {
      best.error = e;
      best.alpha = x[0];
      best.beta = x[1];
      best.a = x.segment<3>(2);
      best.b = x.segment<3>(5);
    }
  }
  best.error += P.fixed_error;
  return best;
}

}  // namespace paperfold
