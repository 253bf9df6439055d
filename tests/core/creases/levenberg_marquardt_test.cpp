// The shared Levenberg–Marquardt (core/creases/levenberg_marquardt.h): the normal equations it
// assembles into its fixed pattern are Eigen's JᵀJ and Jᵀr, with rows out of order, an entry given
// twice and rows that repeat the columns before them (as a vertex's nine closure rows do); and it
// solves a small nonlinear least-squares problem to the tolerance.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "core/creases/levenberg_marquardt.h"

using namespace paperfold;

namespace lm_test {

// Residuals fixed by their triplets (linear: r = J x - b), in a deliberately awkward order.
struct LinearProblem {
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd b, x;
  int n = 0;
  int unknowns() const { return n; }
  void evaluate(Eigen::VectorXd& r, std::vector<Eigen::Triplet<double>>* J) {
    Eigen::SparseMatrix<double> M(b.size(), n);
    M.setFromTriplets(entries.begin(), entries.end());
    r = M * x - b;
    if (J) *J = entries;
  }
  double trial_cost(const Eigen::VectorXd& dx) const {
    Eigen::SparseMatrix<double> M(b.size(), n);
    M.setFromTriplets(entries.begin(), entries.end());
    return (M * (x + dx) - b).squaredNorm();
  }
  void take(const Eigen::VectorXd& dx) { x += dx; }
};

// Rosenbrock's valley as residuals (10 (y - x²), 1 - x), with a third row that repeats the first's
// columns: the least squares meet at (1, 1) with cost 0.
struct Rosenbrock {
  Eigen::Vector2d x{-1.2, 1.0};
  int unknowns() const { return 2; }
  static Eigen::Vector3d residual(const Eigen::Vector2d& p) {
    return {10 * (p.y() - p.x() * p.x()), 1 - p.x(), 0.5 * (p.y() - p.x() * p.x())};
  }
  void evaluate(Eigen::VectorXd& r, std::vector<Eigen::Triplet<double>>* J) {
    r = residual(x);
    if (!J) return;
    J->clear();
    J->emplace_back(0, 0, -20 * x.x()), J->emplace_back(0, 1, 10.0);
    J->emplace_back(1, 0, -1.0);
    J->emplace_back(2, 0, -x.x()), J->emplace_back(2, 1, 0.5);
  }
  double trial_cost(const Eigen::VectorXd& dx) const { return residual(x + dx).squaredNorm(); }
  void take(const Eigen::VectorXd& dx) { x += dx; }
};

}  // namespace lm_test

TEST(LevenbergMarquardt, TheNormalEquationsAreJTransposeJAndJTransposeR) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  lm_test::LinearProblem p;
  p.n = 12;
  const int rows = 30;
  for (int row = rows - 1; row >= 0; --row) {  // rows from last to first
    const int a = row % p.n, c = (row * 5 + 3) % p.n;
    p.entries.emplace_back(row, a, u(rng));
    p.entries.emplace_back(row, c, u(rng));
    if (row % 7 == 0) p.entries.emplace_back(row, a, u(rng));  // the same entry twice: they add
  }
  // Three rows with the columns of the row before them (shared slots).
  for (int k = 0; k < 3; ++k) {
    p.entries.emplace_back(rows + k, 1, u(rng));
    p.entries.emplace_back(rows + k, 4, u(rng));
  }
  p.b = Eigen::VectorXd::Random(rows + 3);
  p.x = Eigen::VectorXd::Random(p.n);
  LmWorkspace w;
  w.evaluate(p, p.n);
  Eigen::SparseMatrix<double> J(rows + 3, p.n);
  J.setFromTriplets(p.entries.begin(), p.entries.end());
  const Eigen::MatrixXd expect = Eigen::MatrixXd(J.transpose() * J);
  const Eigen::MatrixXd got = Eigen::MatrixXd(w.A);
  for (int i = 0; i < p.n; ++i)
    for (int j = 0; j <= i; ++j) EXPECT_NEAR(got(i, j), expect(i, j), 1e-12) << i << "," << j;
  EXPECT_LT((w.g - J.transpose() * w.r).norm(), 1e-12);
  // A second evaluation at another state reuses the pattern and still agrees.
  p.x = Eigen::VectorXd::Random(p.n);
  w.evaluate(p, p.n);
  EXPECT_LT((w.g - J.transpose() * (J * p.x - p.b)).norm(), 1e-12);
  // And the linear least squares are solved.
  const int iterations = levenberg_marquardt(p, LmStop{50, 1e-28, 1e-14}, w);
  EXPECT_GT(iterations, 0);
  const Eigen::VectorXd best = Eigen::MatrixXd(J).colPivHouseholderQr().solve(p.b);
  EXPECT_LT((p.x - best).norm(), 1e-6);
}

TEST(LevenbergMarquardt, RosenbrocksValleyIsFollowedToItsMinimum) {
  lm_test::Rosenbrock p;
  LmWorkspace w;
  levenberg_marquardt(p, LmStop{200, 1e-24, 0}, w);
  EXPECT_NEAR(p.x.x(), 1.0, 1e-8);
  EXPECT_NEAR(p.x.y(), 1.0, 1e-8);
}
