// The subdivision tree (paper §3.1): regions, the splits that divide them, and the points the folds
// run through, recorded so that every level of the recursion can be turned into a mesh. The method
// (core/method) grows it, prescribed creases (core/creases) take their splits first, and the mesh,
// the checks and the polish read it.
#pragma once
#include <array>
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

// Straight: the 3D fold is the chord. Curved: a cubic (paper §3.2). Kinked: two straight pieces
// meeting at one free point (a straight pattern segment crossing one sharp crease).
// CurvedCrease: curved in the pattern too (a cubic pattern path with the cubic 3D path, fitted
// together).
// Prescribed: a crease the scene gives (its polyline through the crease graph's points). Anchored: a
// straight pattern segment through a free anchor, bent there (two straight 3D pieces).
enum class SplitKind { Straight = 0, Curved = 1, Kinked = 2, Prescribed = 3, Anchored = 4, CurvedCrease = 5 };

// Why a region was not split further.
enum class StopReason { Split = 0, Triangle, Planar, Small, NoGain, DepthLimit, SplitBudget, NoChord };
const char* to_string(StopReason r);
const char* to_string(SplitKind k);

struct Region {
  std::vector<int> boundary;     // point ids, counter-clockwise in pattern space
  std::vector<char> on_contour;  // on_contour[i]: edge boundary[i] -> boundary[i+1] lies on the input contour
  int level = 0;                 // 0 for the whole pattern
  int parent = -1;
  int split = -1;                // the split dividing this region; -1 for a leaf
  int children[2] = {-1, -1};
  StopReason stop = StopReason::Split;
  double planarity = 0;          // rigid-fit RMS residual / region size
};

struct Split {
  int region = -1;               // the region it divides (-1: a crease joining a hole to the border, core/creases/crease_bridges.h)
  int level = 1;                 // region level + 1 (0 for a cut's first splits): the fold appears in meshes of level >= this
  SplitKind kind = SplitKind::Straight;
  std::vector<int> polyline;     // point ids from Γ(t1) to Γ(t2); 2 for straight, more for curved
  double chord_error = 0;        // (|Γ(t1)-Γ(t2)| - |Γ̄(t1)-Γ̄(t2)|) / |Γ̄(t1)-Γ̄(t2)| (negative: compressed)
  double error_before = 0;       // E of the region's Delaunay triangulation without interior points
  double error_after = 0;        // E of both sides' triangulations with the fold
  Vec3 cubic_a = Vec3::Zero();   // c(s) = P0 + s (P1 - P0) + s (1 - s) (a + b s) for curved folds
  Vec3 cubic_b = Vec3::Zero();
  // Curved creases: the pattern path's bulge, p̄(s) = Ā + s (B̄ - Ā) + s (1 - s) (α + β s) n̄.
  double crease_alpha = 0, crease_beta = 0;
};

// A prescribed crease edge between two tree points, with the assignment and angle the scene gives.
struct PrescribedEdge {
  int a = -1, b = -1;
  char assignment = 'U';
  double angle = 0;   // degrees; NaN when not given
  int crease = -1;    // index into scene.creases
};

struct SubdivisionTree {
  // Per point (parallel arrays): the first `contour_points` are the scene's outline points in input
  // order, then its holes' points (hole by hole); later ones are chord ends on contour edges and
  // curved-fold samples.
  std::vector<Vec2> pattern;
  std::vector<Vec3> position;
  std::vector<int> point_split;  // split that created the point, -1 for scene points
  int contour_points = 0;
  std::vector<Region> regions;   // regions[0] is the whole pattern
  std::vector<Split> splits;
  int depth = 0;                 // deepest region level
  std::vector<Message> messages; // budget or depth limits that were hit; prescribed creases not used
  std::vector<PrescribedEdge> prescribed;  // the crease graph's edges that became folds
  std::vector<int> anchor_point;           // per scene anchor: its tree point (-1 if not placed)
  // Per scene hole: the bridge joining it to the root's loop (a point of the loop, a point of the
  // hole). The root's boundary walks each bridge there and back (core/sheet/holes.h).
  std::vector<std::array<int, 2>> hole_bridges;
  // A scene of several pieces (core/sheet/pieces.h): the first piece's tree comes first, and each
  // further piece's follows it, its root region, its first point (its outline's points, then its
  // holes') and its outline's point count. Empty for one piece.
  struct Piece {
    int root = -1, first_point = -1, outline_points = 0;
  };
  std::vector<Piece> pieces;
};

// Appends the tree of a further piece: its points, regions and splits renumbered after this tree's,
// its messages, prescribed edges (their `crease` mapped through `crease_index`, the whole scene's
// numbering) and bridges; the piece recorded in `pieces`. `anchor_point` is left to the caller (it
// is per scene anchor).
void append_piece(SubdivisionTree& into, const SubdivisionTree& piece, const std::vector<int>& crease_index);

// The root regions: 0, then each further piece's.
std::vector<int> tree_roots(const SubdivisionTree& tree);

// One end of a fold on a region's boundary: vertex `edge` (t == 0) or the point at share t along
// boundary edge `edge`.
struct BorderEnd {
  int edge = 0;
  double t = 0;
};

// Splits leaf region r along a fold from end a to end b through the tree points `interior` (a->b
// order). An end inside an edge becomes a new point, its 3D position interpolated along the edge.
// S gives kind, errors and cubic; region, level and polyline are filled in. Returns the split index.
int split_region(SubdivisionTree& T, int r, BorderEnd a, BorderEnd b, const std::vector<int>& interior, Split S);

// The regions of the tree cut at `level`: regions at that level plus leaves above it.
// level < 0 or >= depth gives the leaves.
std::vector<int> regions_at_level(const SubdivisionTree& tree, int level);

}  // namespace paperfold
