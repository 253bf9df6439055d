// The recursive subdivision of paper §3.1–3.2: regions (simple polygonal pieces of the pattern, with
// their 3D contour) split along straight folds (eq. 1) or cubic curved folds (core/method/curved_fold),
// kinked folds (core/method/bent_fold) and creases curved in the pattern (core/method/sharp_crease,
// curved_crease), after the prescribed creases (core/creases/prescribed); the tree it records is
// core/tree/tree.h.
#pragma once
#include <vector>

#include "core/method/subdivision_memo.h"
#include "core/sheet/options.h"
#include "core/sheet/scene.h"
#include "core/tree/tree.h"

namespace paperfold {

// Runs the recursion on a validated scene (see validate_scene). A memo, when given, answers what an
// earlier run on the same scene found, and keeps what this one finds (core/method/subdivision_memo.h).
SubdivisionTree build_subdivision(const Scene& scene, const FoldOptions& options, SubdivisionMemo* memo = nullptr);

}  // namespace paperfold
