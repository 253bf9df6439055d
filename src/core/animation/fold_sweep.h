// A crease pattern folding: the fold amount swept from one value to another over a duration, as the
// frames of one mesh (the AnimatedFold the keyframe animation gives, so every animation export takes
// it). Each frame is the crease solver's state at its fold amount, warm-started from the frame
// before; the mesh is the fold at the first amount, its vertices carried by the crease sheet's
// triangles (rigid facets move rigidly, so the frames are exact where the pattern is rigid).
#pragma once
#include "core/animation/animation.h"

namespace paperfold {

struct FoldSweep {
  double from = 0, to = 1;  // fold amounts, each in [0, 1]
  double duration = 2;      // seconds
  double fps = 24;
};

// Needs an unfolded crease pattern (core/creases/crease_pattern: is_unfolded_crease_pattern); errors
// name the problem otherwise (not_a_crease_pattern, bad_sweep).
AnimatedFold sweep_fold_amount(const Scene& scene, const FoldOptions& options, const FoldSweep& sweep);

}  // namespace paperfold
