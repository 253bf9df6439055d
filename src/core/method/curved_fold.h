// The cubic curved fold of paper §3.2: c(s) = P0 + s (P1 - P0) + s (1 - s) (a + b s), s in [0, 1],
// with fixed ends and six free coefficients (a, b), fitted so that the edges of both sides'
// Delaunay triangulations keep their pattern lengths: min E = Σ (L - L̄)².
#pragma once
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

struct CubicProblem {
  Vec3 p0, p1;                    // fixed curve ends (3D)
  std::vector<double> s;          // curve parameter of each free sample (in (0, 1))
  std::vector<Vec3> fixed;        // 3D positions of the non-sample points
  // Edges whose length depends on the samples. An end index i >= 0 names fixed[i]; an end
  // index i < 0 names sample (-i - 1).
  std::vector<EdgeIds> edges;
  std::vector<double> rest;       // pattern length L̄ of each edge
  double fixed_error = 0;         // Σ (L - L̄)² over edges with no sample end (constant)
  double regularization = 1e-6;   // weight of |a|² + |b|² (keeps small problems well posed)
};

struct CubicFit {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double error = 0;        // E at the solution (without regularization)
  double straight_error = 0;  // E for a = b = 0
  int evaluations = 0;
};

Vec3 cubic_point(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, double s);

double cubic_error(const CubicProblem& problem, const Vec3& a, const Vec3& b);

// Fits from several starts (the straight line and bulges of size `bulge` along ±normal) with the
// chosen solver (kSolverLevenbergMarquardt or kSolverLBFGS) and keeps the lowest E.
CubicFit fit_cubic(const CubicProblem& problem, const Vec3& normal, double bulge, int solver, int max_iterations);

struct KinkFit {
  Vec3 point = Vec3::Zero();  // the free interior point
  double error = 0;           // E at the solution
};

// Kinked fold: `problem` has one sample (at share s); its 3D position is free (3 unknowns) and fitted
// with Levenberg-Marquardt from the straight point and from points on the circle where both pieces
// keep their pattern lengths (total pattern length `length`), on both sides of the region's plane.
KinkFit fit_kink(const CubicProblem& problem, const Vec3& normal, double length, int max_iterations);

}  // namespace paperfold
