// Contours a sheet can have: how far a contour is from one (contour_validity), and the nearest one a
// simple sheet has (make_valid), built with the paper drag's hinge solver.
#pragma once
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold::editor {

// Make valid: the contour of the simple sheet nearest to `scene`'s contour. A contour that is already
// valid (no chord stretched by more than 0.5 %, no contour edge longer by 0.1 % or shorter by 1 % than
// its pattern edge) is returned as it is. Otherwise the sheet is the flat
// pattern folded along the straight folds the engine finds in this contour (exactly isometric, so every
// contour edge keeps its length and no chord is longer than in the pattern), turned to fit every
// contour point in least squares. Like a paper drag it may insert the points where its folds meet the
// border.
struct MakeValidResult {
  bool ok = false;
  std::vector<Message> errors;  // the scene cannot be folded
  Scene scene;
  std::vector<int> index_of_start, inserted_after;
  double max_move = 0;          // the largest move of a contour point, scene units
  int max_move_point = -1;
};
MakeValidResult make_valid(const Scene& scene);
// make_valid's contour at the scene's own points (the points it inserts left out); empty when it fails.
// An animation's in-between frames are made valid with it.
std::vector<Vec3> valid_contour(const Scene& scene);

// How far a contour is from the border of an isometric sheet of its pattern. Chord lengths on the
// sheet are shortest paths inside the pattern (d̄ij, the straight length on a convex one).
struct ContourValidity {
  double max_edge_error = 0;     // contour edges: | |Γi+1 − Γi| − |Γ̄i+1 − Γ̄i| | / |Γ̄i+1 − Γ̄i|
  double max_chord_stretch = 0;  // all point pairs: (|Γi − Γj| − d̄ij) / d̄ij, 0 if none stretched
  int worst_chord[2] = {-1, -1};
};
ContourValidity contour_validity(const Scene& scene);

}  // namespace paperfold::editor
