#include "core/method/curved_fold.h"

#include <Eigen/Geometry>
#include <LBFGS.h>

#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "core/sheet/options.h"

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

// Residuals of the kinked fold: the free point K is the only unknown.
struct KinkFunctor : Eigen::DenseFunctor<double> {
  const CubicProblem& P;
  KinkFunctor(const CubicProblem& p) : Eigen::DenseFunctor<double>(3, int(p.edges.size()) + 3), P(p) {}
  Vec3 pos(int id, const Eigen::VectorXd& x) const { return id >= 0 ? P.fixed[id] : Vec3(x.head<3>()); }
  int operator()(const InputType& x, ValueType& f) const {
    f.resize(values());
    for (size_t e = 0; e < P.edges.size(); ++e)
      f[e] = (pos(P.edges[e][0], x) - pos(P.edges[e][1], x)).norm() - P.rest[e];
    // A weak pull towards the chord point keeps under-determined problems well posed.
    const Vec3 straight = P.p0 + P.s[0] * (P.p1 - P.p0);
    f.tail<3>() = std::sqrt(P.regularization) * (x.head<3>() - straight);
    return 0;
  }
  int df(const InputType& x, JacobianType& J) const {
    J.setZero(values(), 3);
    for (size_t e = 0; e < P.edges.size(); ++e) {
      int u = P.edges[e][0], v = P.edges[e][1];
      Vec3 d = pos(u, x) - pos(v, x);
      double len = d.norm();
      if (len < 1e-300) continue;
      Vec3 g = d / len;
      if (u < 0) J.block<1, 3>(e, 0) += g.transpose();
      if (v < 0) J.block<1, 3>(e, 0) -= g.transpose();
    }
    J.bottomRows<3>() = std::sqrt(P.regularization) * Eigen::Matrix3d::Identity();
    return 0;
  }
};

}  // namespace

KinkFit fit_kink(const CubicProblem& P, const Vec3& normal, double length, int max_iterations) {
  KinkFit best;
  const Vec3 axis = P.p1 - P.p0;
  const double c = axis.norm();
  const double s = P.s[0];
  const Vec3 straight = P.p0 + s * axis;
  auto error_at = [&](const Vec3& k) {
    double e = P.fixed_error;
    for (size_t i = 0; i < P.edges.size(); ++i) {
      auto end = [&](int id) { return id >= 0 ? P.fixed[id] : k; };
      double r = (end(P.edges[i][0]) - end(P.edges[i][1])).norm() - P.rest[i];
      e += r * r;
    }
    return e;
  };
  best.point = straight;
  best.error = error_at(straight);
  std::vector<Vec3> starts{straight};
  if (c > 1e-300) {
    // Points at distance s*length from P0 and (1-s)*length from P1: a circle around the chord.
    const double a = s * length, b = (1 - s) * length;
    const double x0 = (a * a - b * b + c * c) / (2 * c);
    const double r = std::sqrt(std::max(0.0, a * a - x0 * x0));
    const Vec3 t = axis / c;
    Vec3 n1 = normal - normal.dot(t) * t;
    if (n1.norm() < 1e-9) n1 = t.unitOrthogonal();
    n1.normalize();
    const Vec3 centre = P.p0 + x0 * t;
    // Out of the region's plane on either side, where a crease bends the sheet.
    for (const Vec3& dir : {n1, Vec3(-n1)}) starts.push_back(centre + r * dir);
  }
  KinkFunctor f(P);
  for (const Vec3& k0 : starts) {
    Eigen::VectorXd x = k0;
    Eigen::LevenbergMarquardt<KinkFunctor> lm(f);
    lm.setMaxfev(max_iterations);
    lm.minimize(x);
    if (!x.allFinite()) continue;
    const double e = error_at(x.head<3>());
    if (e < best.error) {
      best.error = e;
      best.point = x.head<3>();
    }
  }
  return best;
}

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
