// The cubic curved fold: the solvers lower E from the straight start, also when under-determined.
#include <gtest/gtest.h>

#include "core/method/curved_fold.h"
#include "core/sheet/options.h"

using namespace paperfold;

namespace {
// A strip whose middle line must bulge: two fixed ends 1.6 apart with rest lengths summing to 2.
CubicProblem bulge_problem(int samples) {
  CubicProblem P;
  P.p0 = Vec3(0, 0, 0);
  P.p1 = Vec3(1.6, 0, 0);
  const int N = samples + 1;
  for (int k = 1; k < N; ++k) P.s.push_back(double(k) / N);
  // Chain edges p0 - s1 - ... - p1, each of rest length 2 / N.
  P.fixed = {P.p0, P.p1};
  int prev = 0;
  for (int k = 0; k < samples; ++k) {
    P.edges.push_back({prev, -(k + 1)});
    P.rest.push_back(2.0 / N);
    prev = -(k + 1);
  }
  P.edges.push_back({prev, 1});
  P.rest.push_back(2.0 / N);
  return P;
}
}  // namespace

TEST(CurvedFold, BothSolversLowerTheErrorFromTheStraightLine) {
  for (int solver : {kSolverLevenbergMarquardt, kSolverLBFGS}) {
    CubicProblem P = bulge_problem(8);
    CubicFit f = fit_cubic(P, Vec3(0, 0, 1), 0.3, solver, 100);
    EXPECT_GT(f.straight_error, 1e-3);
    EXPECT_LT(f.error, 0.05 * f.straight_error) << "solver " << solver;
    // The curve keeps its ends.
    EXPECT_EQ(cubic_point(P.p0, P.p1, f.a, f.b, 0.0), P.p0);
    EXPECT_TRUE(cubic_point(P.p0, P.p1, f.a, f.b, 1.0).isApprox(P.p1));
  }
}

TEST(CurvedFold, UnderDeterminedProblemsStayFinite) {
  CubicProblem P = bulge_problem(1);  // 2 residuals for 6 unknowns: regularised
  CubicFit f = fit_cubic(P, Vec3(0, 0, 1), 0.3, kSolverLevenbergMarquardt, 50);
  EXPECT_TRUE(f.a.allFinite() && f.b.allFinite());
  EXPECT_LE(f.error, f.straight_error);
}
