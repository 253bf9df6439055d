// A crease curved in the pattern as well as in space (a real curved crease is curved in
// the pattern too). Its pattern path is a cubic with fixed ends, bulging off the chord along the
// chord's normal n̄:  p̄(s) = Ā + s (B̄ - Ā) + s (1 - s) (α + β s) n̄,
// and its 3D path the cubic of paper §3.2:  c(s) = P0 + s (P1 - P0) + s (1 - s) (a + b s).
// Both are fitted on one E = Σ (L - L̄)² over the two sides' triangulations, whose rest lengths L̄
// now move with the pattern path. The path is a graph over the chord, so it cannot cross itself.
#pragma once
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

struct CreaseProblem {
  Vec2 q0 = Vec2::Zero(), q1 = Vec2::Zero();  // pattern ends (fixed)
  Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();  // 3D ends (fixed)
  std::vector<double> s;       // shares of the free samples, increasing in (0, 1)
  std::vector<Vec2> fixed2;    // the other points (the region's border), pattern
  std::vector<Vec3> fixed3;    // and 3D
  // Edges with a sample end: i >= 0 names fixed point i, i < 0 sample -i - 1.
  std::vector<EdgeIds> edges;
  double fixed_error = 0;      // Σ (L - L̄)² over the edges between fixed points
  double regularization = 1e-8;
};

struct CreaseFit {
  double alpha = 0, beta = 0;  // pattern bulge (lengths, along n̄)
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double error = 0;            // E at the solution, on the problem's edges (without regularization)
};

Vec2 crease_pattern_point(const Vec2& q0, const Vec2& q1, double alpha, double beta, double s);

// Levenberg-Marquardt (Eigen, forward-difference Jacobian) over the eight coefficients, from `start`
// and from it with the pattern bulge α moved by ±bulge; the lowest E wins.
CreaseFit fit_curved_crease(const CreaseProblem& problem, const CreaseFit& start, double bulge, int max_iterations);

// The 3D cubic (a, b) alone fitted by Levenberg-Marquardt on the problem's edges, the pattern path
// (alpha, beta) of `start` held: the 3D path that a guessed pattern path implies.
CreaseFit fit_crease_space(const CreaseProblem& problem, const CreaseFit& start, int max_iterations);

// The shares s at which the pattern path of bulge (alpha, beta) from q0 to q1 is cut into N pieces
// of equal length (N - 1 of them, increasing). Uniform shares along the chord crowd the samples
// where the path runs along it and leave them far apart where it leaves steeply (a folded tab's
// sides).
std::vector<double> arc_length_shares(const Vec2& q0, const Vec2& q1, double alpha, double beta, int N);

// True when the path from vertex ia through `inner` to vertex ib stays inside the region (pattern P2)
// and crosses its border nowhere between its ends.
bool crease_path_inside(const std::vector<Vec2>& P2, int ia, int ib, const std::vector<Vec2>& inner, double spacing);

// The problem of a crease curved in the pattern across a region (pattern P2, 3D P3, counter-clockwise)
// from its vertex ia to its vertex ib, with samples at shares s on the path of bulge (alpha, beta):
// the edges of both sides' constrained Delaunay triangulations with the samples there, or, given the
// 3D cubic (a3, b3), their least-error triangulations. False when the path leaves the region or
// crosses its border between its ends. `spacing` is the contour spacing. A side holding both ends of
// one of `walls` (vertex pairs: the ends of another crease) with its chord inside is triangulated on
// either side of that chord, so that the fit does not read the other crease as strain of its own.
bool region_crease_problem(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, int ia, int ib, const std::vector<double>& s,
                           double alpha, double beta, double spacing, CreaseProblem& problem, const Vec3* a3 = nullptr,
                           const Vec3* b3 = nullptr, const std::vector<EdgeIds>& walls = {});

// Fits a crease curved in the pattern from the 3D cubic (a, b) and the straight path, in two rounds
// (the second on the sides' triangulation of the first round's path). Returns E on the final path's
// own triangulation, also in out.error (infinite when no admissible path was found).
// `final_problem`, when given, gets the problem on the final path's triangulation. With
// `least_error_sides`, the sides are triangulated by least error on the current 3D path. Besides
// the straight path, the fit starts from paths sagging by each of `bulges` (shares of the chord,
// signed along the chord's left normal) with a straight 3D start; a start sagging a tenth of the
// chord or more also from the 3D cubic fitted to its path (fit_crease_space).
double fit_region_crease(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, int ia, int ib, const std::vector<double>& s,
                         const Vec3& a, const Vec3& b, double spacing, int max_iterations, CreaseFit& out,
                         CreaseProblem* final_problem = nullptr, bool least_error_sides = false,
                         const std::vector<double>& bulges = {0.025, -0.025}, const std::vector<EdgeIds>& walls = {});

// The crease's points, freed from the two cubics: each interior point moves off the chord in the
// pattern (one unknown) and in space (three), fitted by Levenberg-Marquardt to the problem's edges
// with a weak pull towards the cubics' bends (second differences), from the cubics' points. A
// cubic cannot follow a long crease whose bend changes along it (a cylinder cut by an oblique
// plane); its points can. Returns the rms strain of the refined points (out: pattern and space).
double refine_crease_points(const CreaseProblem& problem, const CreaseFit& fit, int max_iterations, std::vector<Vec2>& pattern,
                            std::vector<Vec3>& position);

// The root mean square of the relative edge strains (L - L̄) / L̄ over the problem's edges (those
// with a sample end).
double crease_rms_strain(const CreaseProblem& problem, const CreaseFit& fit);

}  // namespace paperfold
