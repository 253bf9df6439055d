#include "core/method/bent_fold.h"

#include <algorithm>
#include <cmath>

namespace paperfold {

BentFold best_bent_fold(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, int ia, int ib, double Es, double spacing,
                        const Vec3& normal, const FoldOptions& options, const CubicProblemOf& cubic_problem) {
  // Candidates bent out of the chord: the cubic of the paper, and a kinked fold (the exact image of
  // a straight pattern segment crossing one sharp crease: two straight pieces meeting at a free point).
  SplitKind best_kind = SplitKind::Straight;
  double best_error = (1 - options.curved_min_gain) * Es;
  std::vector<double> best_s;
  std::vector<Vec3> best_samples;
  Vec3 best_a = Vec3::Zero(), best_b = Vec3::Zero();
  const double d2 = (P2[ia] - P2[ib]).norm();
  const double d3 = (P3[ia] - P3[ib]).norm();
  if (options.kinked_folds) {
    for (double t : {0.2, 0.35, 0.5, 0.65, 0.8}) {
      CubicProblem P = cubic_problem(ia, ib, {t});
      KinkFit kf = fit_kink(P, normal, d2, options.solver_max_iterations);
      if (kf.error < best_error) {
        best_kind = SplitKind::Kinked;
        best_error = kf.error;
        best_s = {t};
        best_samples = {kf.point};
      }
    }
  }
  // The cubic is tried unless a kinked fold already removed almost all of the error.
  if (options.curved_folds && best_error > 1e-3 * Es) {
    const int N = std::clamp(int(std::lround(d2 / spacing)), 2, 32);
    std::vector<double> s;
    for (int k = 1; k < N; ++k) s.push_back(double(k) / N);
    CubicProblem P = cubic_problem(ia, ib, s);
    const double bulge = std::sqrt(std::max(0.0, 3.0 * d3 * (d2 - d3) / 8.0));
    CubicFit cf = fit_cubic(P, normal, bulge, options.curve_solver, options.solver_max_iterations);
    if (cf.error < best_error) {
      best_kind = SplitKind::Curved;
      best_error = cf.error;
      best_s = s;
      best_samples.clear();
      for (double t : s) best_samples.push_back(cubic_point(P.p0, P.p1, cf.a, cf.b, t));
      best_a = cf.a;
      best_b = cf.b;
    }
  }
  // A crease curved in the pattern too, from the cubic (or the straight chord); it has to beat the
  // best candidate so far by its own share.
  std::vector<Vec2> best_samples2;
  double best_alpha = 0, best_beta = 0;
  if (options.curved_folds && options.curved_creases && best_error > 1e-3 * Es) {
    const int N = std::clamp(int(std::lround(d2 / spacing)), 3, 32);
    std::vector<double> s;
    for (int k = 1; k < N; ++k) s.push_back(double(k) / N);
    CreaseFit fit;
    const bool from_cubic = best_kind == SplitKind::Curved;
    const double e = fit_region_crease(P2, P3, ia, ib, s, from_cubic ? best_a : Vec3::Zero(),
                                       from_cubic ? best_b : Vec3::Zero(), spacing, options.solver_max_iterations, fit);
    const double bar = std::min(best_error, (1 - options.curved_min_gain) * Es);
    if (e < (1 - options.curved_crease_min_gain) * bar) {
      best_kind = SplitKind::CurvedCrease;
      best_error = e;
      best_s = s;
      best_samples.clear();
      best_samples2.clear();
      for (double t : s) {
        best_samples.push_back(cubic_point(P3[ia], P3[ib], fit.a, fit.b, t));
        best_samples2.push_back(crease_pattern_point(P2[ia], P2[ib], fit.alpha, fit.beta, t));
      }
      best_a = fit.a;
      best_b = fit.b;
      best_alpha = fit.alpha;
      best_beta = fit.beta;
    }
  }
  BentFold out;
  out.kind = best_kind;
  out.error = best_error;
  out.s = std::move(best_s);
  out.samples = std::move(best_samples);
  out.samples2 = std::move(best_samples2);
  out.a = best_a;
  out.b = best_b;
  out.alpha = best_alpha;
  out.beta = best_beta;
  return out;
}

}  // namespace paperfold
