// Scene: the input of the method (paper §3.1): a simple pattern polygon Γ̄ (convex or not), the 3D
// placement Γ of its contour (point i of `pattern` corresponds to point i of `contour`), and holes:
// inner loops of the sheet, each with its own 3D placement.
#pragma once
#include <limits>
#include <string>
#include <vector>

#include "core/sheet/options.h"
#include "core/sheet/types.h"

namespace paperfold {

// A crease prescribed in the pattern: a polyline that runs from border to border or ends on another
// crease, as in a crease pattern. Assignment 'M' mountain, 'V' valley, 'F' flat (a facet line), 'U'
// unassigned; `angle` the fold angle in degrees when known (NaN otherwise).
struct Crease {
  std::vector<Vec2> pattern;
  char assignment = 'U';
  double angle = std::numeric_limits<double>::quiet_NaN();
};

// An interior point of the sheet with a known 3D position (a contour point is an anchor on the border).
struct Anchor {
  Vec2 pattern = Vec2::Zero();
  Vec3 position = Vec3::Zero();
};

// A hole in the sheet: an inner loop of its border, with the 3D placement of every point (a
// contour of its own). Either orientation.
struct Hole {
  std::vector<Vec2> pattern;
  std::vector<Vec3> contour;
};

// A cut: a slit through the sheet along a pattern polyline, the border running along both its lips.
// Its first point lies inside an outline edge (the cut opens there) or inside the sheet; its other
// points lie inside. `left` and `right` place the lips in 3D, point by point: the lips on the left
// and on the right of the walk from the first point to the last. Where the cut ends inside the sheet
// (its tip: the last point, and the first of a cut that does not open on the border) the two lips
// meet, at their left position.
struct Cut {
  std::vector<Vec2> pattern;
  std::vector<Vec3> left, right;
};

// A further piece of the sheet: a sheet of its own beside the first (a file with two sheets side by
// side), folded on its own; its outline, the 3D placement of every point, and its holes.
struct Piece {
  std::vector<Vec2> pattern;
  std::vector<Vec3> contour;
  std::vector<Hole> holes;
};

// A pose of the contour at a time (seconds): an animated scene's keyframe.
struct Keyframe {
  double time = 0;
  std::vector<Vec3> contour;  // the pattern's point count
};
struct Scene {
  std::string name;
  std::vector<Vec2> pattern;
  std::vector<Vec3> contour;
  std::vector<Hole> holes;      // optional: inner loops, inside the outline and apart from each other
  std::vector<Piece> pieces;    // optional: further sheets, apart from this one and each other in the pattern
  std::vector<Cut> cuts;        // optional: slits in this piece, apart from each other and the holes
  std::vector<Crease> creases;  // optional: splits taken first (paper §5)
  std::vector<Anchor> anchors;  // optional: interior points the sheet passes through
  std::vector<Keyframe> keyframes;  // optional: 2 or more, increasing times (`contour` is the pose edited)
  FoldOptions settings;         // fold options stored with the scene ("settings" in JSON)
};

struct Validation {
  std::vector<Message> errors;    // the scene cannot be folded
  std::vector<Message> warnings;  // folded anyway; shown to the user
  bool ok() const { return errors.empty(); }
};

// Checks everything the engine relies on; every message names the problem and the point/edge index.
// Errors: fewer than 3 points, counts that differ, non-finite or huge numbers, repeated consecutive
// pattern points, zero-area (collinear) pattern, self-intersecting pattern (the two edges named),
// creases or anchors outside the sheet, with too few points or an unknown assignment (index named),
// keyframes that are fewer than 2, out of order, of the wrong point count or not finite (the keyframe
// and point named); holes validated as the outline is, and refused when they leave the sheet, cross
// or hold one another (the hole named), or come with keyframes (not animated yet);
// cuts validated against the sheet, its holes and each other (core/sheet/cuts.h); further pieces
// validated each as a scene of its own (core/sheet/pieces.h).
// Warnings: contour edges longer than their pattern edge by more than options.stretch_tolerance,
// holes' edges included.
Validation validate_scene(const Scene& scene, const FoldOptions& options);

// Equality of a scene's parts (a crease's missing angle, NaN, equals another missing one).
bool same_creases(const std::vector<Crease>& a, const std::vector<Crease>& b);
bool same_anchors(const std::vector<Anchor>& a, const std::vector<Anchor>& b);
bool same_keyframes(const std::vector<Keyframe>& a, const std::vector<Keyframe>& b);
bool same_holes(const std::vector<Hole>& a, const std::vector<Hole>& b);
bool same_pieces(const std::vector<Piece>& a, const std::vector<Piece>& b);
bool same_cuts(const std::vector<Cut>& a, const std::vector<Cut>& b);
// What a fold reads of a scene besides its settings: pattern, contour, holes, cuts, pieces, creases and anchors.
bool same_geometry(const Scene& a, const Scene& b);

// True when every placed point lies where the pattern has it, at z = 0: the contour, the holes'
// contours and both lips of every cut, with no anchor giving a folded position. A flat sheet with
// creases is a crease pattern for the crease solver (core/creases/crease_pattern.h).
bool lies_flat(const Scene& scene);

// Signed area of the pattern polygon (positive when counter-clockwise).
double signed_area(const std::vector<Vec2>& polygon);

}  // namespace paperfold
