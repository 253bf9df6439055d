// The sharp-crease step of the subdivision: where no chord of a region keeps its length,
// the region's least-error triangulation shows where the sheet folds; along its sharpest fold a
// crease curved in the pattern is fitted (core/curved_crease), and kept when it lowers the region's
// rms edge strain by a share. Pure geometry on one region's polygon; the subdivision applies it.
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "core/method/curved_crease.h"
#include "core/method/curved_fold.h"
#include "core/sheet/options.h"
#include "core/sheet/types.h"

namespace paperfold {

struct SharpCrease {
  int ia = -1, ib = -1;         // its ends: vertices of the region's polygon
  std::vector<double> s;        // the shares of its interior points along the chord
  std::vector<Vec2> pattern;    // its interior points in the pattern (off the chord)
  std::vector<Vec3> position;   // and in space
  CreaseFit fit;
  double error = 0;             // E over both sides' least-error triangulations
  double rms_strain = 0;        // over the edges it adds
  double rms_strain_before = 0; // over the region's own least-error triangulation
  CreaseProblem problem;        // its fit's problem (the sides' edges)
};

// The paper's cubic problem of a fold from vertex ia to vertex ib with samples at shares s (the
// subdivision's own, so the crease starts from the cubic its recursion would fit).
using CubicProblemOf = std::function<CubicProblem(int ia, int ib, const std::vector<double>& s)>;

// The region is the polygon (pattern P2 counter-clockwise, 3D P3); `spacing` its contour spacing,
// `normal` its best-fit plane's normal. Empty when the step does not apply or no crease gains enough
// (options: sharp_crease_angle, _gain, _tries, _samples, _max_strain; length_tolerance).
// The crease candidates are the pairs of the border's kinks (border_kinks), then the sharpest folds;
// the lowest rms strain wins, and one within length_tolerance ends the search. The winner's samples
// are then spread evenly along its pattern path, and its points freed from the cubics, each kept
// when it fits the sides better.
// With `kinks_only` (the sides of a crease just fitted), only the kinks. `kink` holds, per vertex,
// its border_kinks deficit on the sheet's own border (0 where no crease ends): a region's own
// angles do not show it, as a fold beside a crease end changes the angle there.
// With `below_crease` (a region some ancestor of which a sharp crease split), a region whose
// least-error triangulation is already paper (rms strain within stretch_tolerance) seeks none: the
// crease that shaped this part of the sheet is found, and what is left is bending that the
// recursion's own folds follow.
std::optional<SharpCrease> find_sharp_crease(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, double spacing,
                                             const Vec3& normal, const FoldOptions& options,
                                             const CubicProblemOf& cubic_problem, bool kinks_only,
                                             const std::vector<double>& kink, bool below_crease = false);

// Per vertex of a closed border, the change of its angle in space against its pattern angle
// (radians) where it is at least `min_degrees` and three times its neighbours' (the median of the
// two vertices on each side), else 0: there a crease meets the border, as a contour of a folded
// sheet holds its creases' ends (an isometry keeps the angle between two curves on one piece).
std::vector<double> border_kinks(const std::vector<Vec2>& P2, const std::vector<Vec3>& P3, double min_degrees);

}  // namespace paperfold
