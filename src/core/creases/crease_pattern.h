// A crease pattern folded by its angles: a flat scene with creases has no folded positions to fold
// from, so the crease solver (core/creases/crease_solver) finds its folded
// state, and that state becomes the scene's folded frame. The contour is the solved border (crease
// ends on border edges become contour points), the holes and the cuts' lips are solved likewise, the anchors are the solved crease points inside the
// sheet, and the creases are the arrangement's edges with their assignments and angles: the scene a
// two-frame FOLD file gives. The fold's mesh is the solved sheet itself, exact where it is rigid.
#pragma once
#include <vector>

#include "core/creases/crease_sheet.h"
#include "core/creases/crease_solver.h"
#include "core/mesh/mesh.h"
#include "core/sheet/options.h"
#include "core/sheet/scene.h"
#include "core/tree/tree.h"

namespace paperfold {

// True for a scene that needs the crease solver: it has creases, its contour is the flat pattern
// itself (z = 0, the pattern's x and y) and no anchor gives a folded position.
bool is_unfolded_crease_pattern(const Scene& scene);

struct CreasePatternFold {
  Scene scene;                 // the folded frame (valid only when errors is empty)
  CreaseSheet sheet;
  // The solved sheet as the fold's mesh: its vertices 0 .. n-1 the folded frame's contour points,
  // every crease an edge with its assignment, every facet triangle as the solver has it; and a tree
  // of the one region (no splits: the creases are given, not found).
  FoldMesh mesh;
  SubdivisionTree tree;
  int creases_used = 0;        // scene creases that are mesh edges
  CreaseState state;           // the solver's state: a warm start for the next fold amount
  CreaseSolveReport report;
  std::vector<Message> errors, warnings;
};

// The outer border of `sheet` in the folded frame's order, without the cuts' lips: the scene's
// orientation, its point 0 first.
std::vector<int> frame_loop(const Scene& scene, const CreaseSheet& sheet);
// The sheet's vertices that are the folded frame's points, in the frame's numbering (all_pattern_points:
// frame_loop, then each hole's loop from its first point, then each cut's left lip and the rest of its
// right, each vertex once where cuts meet).
std::vector<int> frame_points(const Scene& scene, const CreaseSheet& sheet);
// The folded frame of `scene`'s crease sheet in `state`: contour = the solved border in frame_loop's
// order, anchors = the solved points inside, creases = the sheet's crease edges with the angles they
// have in `state`.
Scene folded_frame(const Scene& scene, const CreaseSheet& sheet, const CreaseState& state);
// The state a folded frame (or any scene whose contour and anchors place every point of its crease
// sheet) gives `sheet`, built from that scene: each vertex at its contour point or at the anchor on
// its pattern position (within `tolerance`). False when a vertex has neither.
bool state_of_frame(const Scene& frame, const CreaseSheet& sheet, double tolerance, CreaseState& state);

// Folds `scene` (see is_unfolded_crease_pattern) to options.fold_amount. With `warm` (the state of an
// earlier fold of the same pattern), the solve starts there. The mesh's edges are classed with
// options.flat_angle_degrees.
CreasePatternFold fold_crease_pattern(const Scene& scene, const FoldOptions& options, const CreaseState* warm = nullptr);

// A folded frame with cuts (a crease drag's, or a two-frame FOLD file's): every point of its crease
// sheet placed by the contour, the holes, the cuts' lips and the anchors, and the sheet laid out as
// it is, unsolved. Refused (`cuts_unsupported`) when a crease point inside the sheet has no anchor.
CreasePatternFold fold_placed_crease_pattern(const Scene& scene, const FoldOptions& options);

}  // namespace paperfold
