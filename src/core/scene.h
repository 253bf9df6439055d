// Scene: the input of the method (paper §3.1): a simple pattern polygon Γ̄ (convex or not, no holes)
// and the 3D placement Γ of its contour; point i of `pattern` corresponds to point i of `contour`.
#pragma once
#include <string>
#include <vector>

#include "core/options.h"
#include "core/types.h"

namespace paperfold {

struct Scene {
  std::string name;
  std::vector<Vec2> pattern;
  std::vector<Vec3> contour;
  FoldOptions settings;  // fold options stored with the scene ("settings" in JSON)
};

struct Validation {
  std::vector<Message> errors;    // the scene cannot be folded
  std::vector<Message> warnings;  // folded anyway; shown to the user
  bool ok() const { return errors.empty(); }
};

// Checks everything the engine relies on; every message names the problem and the point/edge index.
// Errors: fewer than 3 points, counts that differ, non-finite or huge numbers, repeated consecutive
// pattern points, zero-area (collinear) pattern, self-intersecting pattern (the two edges named).
// Warnings: contour edges longer than their pattern edge by more than options.stretch_tolerance.
Validation validate_scene(const Scene& scene, const FoldOptions& options);

// Signed area of the pattern polygon (positive when counter-clockwise).
double signed_area(const std::vector<Vec2>& polygon);

}  // namespace paperfold
