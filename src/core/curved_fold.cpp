#include "core/curved_fold.h"

#include <LBFGS.h>

#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "core/options.h"

namespace paperfold {

Vec3 cubic_point(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, double s) {
  return p0 + s * (p1 - p0) + s * (1 - s) * (a + b * s);
}

namespace {

// Residuals r_e = L_e - L̄_e for the variable edges, then six regularization residuals.
struct Residuals {
  const CubicProblem& P;
  mutable std::vector<Vec3> samples;

  int count() const { return int(P.edges.size()) + 6; }

  void place(const Eigen::VectorXd& x) const {
    Vec3 a = x.segment<3>(0), b = x.segment<3>(3);
    samples.resize(P.s.size());
    for (size_t k = 0; k < P.s.size(); ++k) samples[k] = cubic_point(P.p0, P.p1, a, b, P.s[k]);
  }
  const Vec3& pos(int id) const { return id >= 0 ? P.fixed[id] : samples[-id - 1]; }

  void values(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    place(x);
    r.resize(count());
    for (size_t e = 0; e < P.edges.size(); ++e)
      r[e] = (pos(P.edges[e][0]) - pos(P.edges[e][1])).norm() - P.rest[e];
    double w = std::sqrt(P.regularization);
    for (int i = 0; i < 6; ++i) r[P.edges.size() + i] = w * x[i];
  }

  void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
    place(x);
    J.setZero(count(), 6);
    for (size_t e = 0; e < P.edges.size(); ++e) {
      int u = P.edges[e][0], v = P.edges[e][1];
      Vec3 d = pos(u) - pos(v);
      double len = d.norm();
      if (len < 1e-300) continue;
      Vec3 g = d / len;
      auto add = [&](int id, double sign) {
        if (id >= 0) return;
        double s = P.s[-id - 1];
        double ca = s * (1 - s), cb = s * s * (1 - s);
        J.block<1, 3>(e, 0) += sign * ca * g.transpose();
        J.block<1, 3>(e, 3) += sign * cb * g.transpose();
      };
      add(u, 1.0);
      add(v, -1.0);
    }
    double w = std::sqrt(P.regularization);
    for (int i = 0; i < 6; ++i) J(P.edges.size() + i, i) = w;
  }
};

struct LmFunctor : Eigen::DenseFunctor<double> {
  const Residuals& R;
  mutable int evals = 0;
  explicit LmFunctor(const Residuals& r) : Eigen::DenseFunctor<double>(6, r.count()), R(r) {}
  int operator()(const InputType& x, ValueType& f) const {
    ++evals;
    R.values(x, f);
    return 0;
  }
  int df(const InputType& x, JacobianType& J) const {
    R.jacobian(x, J);
    return 0;
  }
};

struct BfgsObjective {
  const Residuals& R;
  int evals = 0;
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
    ++evals;
    R.values(x, r);
    R.jacobian(x, J);
    grad = 2.0 * J.transpose() * r;
    return r.squaredNorm();
  }
};

}  // namespace

double cubic_error(const CubicProblem& P, const Vec3& a, const Vec3& b) {
  Residuals R{P, {}};
  Eigen::VectorXd x(6), r;
  x << a, b;
  R.values(x, r);
  return P.fixed_error + r.head(P.edges.size()).squaredNorm();
}

CubicFit fit_cubic(const CubicProblem& P, const Vec3& normal, double bulge, int solver, int max_iterations) {
  CubicFit best;
  best.straight_error = cubic_error(P, Vec3::Zero(), Vec3::Zero());
  best.error = best.straight_error;
  Residuals R{P, {}};
  // s (1 - s) peaks at 1/4: a = 4 h n bulges the middle of the curve by h along n.
  const Vec3 starts[3] = {Vec3::Zero(), 4 * bulge * normal, -4 * bulge * normal};
  for (const Vec3& a0 : starts) {
    Eigen::VectorXd x(6);
    x << a0, Vec3::Zero();
    int evals = 0;
    if (solver == kSolverLBFGS) {
      LBFGSpp::LBFGSParam<double> param;
      param.max_iterations = max_iterations;
      param.epsilon = 1e-10;
      param.max_linesearch = 40;
      LBFGSpp::LBFGSSolver<double> lbfgs(param);
      BfgsObjective f{R, 0, {}, {}};
      double fx = 0;
      try {
        lbfgs.minimize(f, x, fx);
      } catch (const std::exception&) {
        // A failed line search leaves x at its last accepted iterate, which we still evaluate.
      }
      evals = f.evals;
    } else {
      LmFunctor f(R);
      Eigen::LevenbergMarquardt<LmFunctor> lm(f);
      lm.setMaxfev(max_iterations);
      lm.minimize(x);
      evals = f.evals;
    }
    best.evaluations += evals;
    if (!x.allFinite()) continue;
    Vec3 a = x.segment<3>(0), b = x.segment<3>(3);
    double e = cubic_error(P, a, b);
    if (e < best.error) {
      best.error = e;
      best.a = a;
      best.b = b;
    }
  }
  return best;
}

}  // namespace paperfold
