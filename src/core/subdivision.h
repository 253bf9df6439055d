// The recursive subdivision of paper §3.1–3.2: regions (simple polygonal pieces of the pattern, with
// their 3D contour) split along straight folds (eq. 1) or cubic curved folds, recorded as a tree whose
// every level can be turned into a mesh.
#pragma once
#include <vector>

#include "core/options.h"
#include "core/scene.h"
#include "core/types.h"

namespace paperfold {

// Straight: the 3D fold is the chord. Curved: a cubic (paper §3.2). Kinked: two straight pieces
// meeting at one free point (a straight pattern segment crossing one sharp crease).
enum class SplitKind { Straight = 0, Curved = 1, Kinked = 2 };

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
  int region = -1;               // the region it divides
  int level = 1;                 // region level + 1: the fold appears in meshes of level >= this
  SplitKind kind = SplitKind::Straight;
  std::vector<int> polyline;     // point ids from Γ(t1) to Γ(t2); 2 for straight, more for curved
  double chord_error = 0;        // (|Γ(t1)-Γ(t2)| - |Γ̄(t1)-Γ̄(t2)|) / |Γ̄(t1)-Γ̄(t2)| (negative: compressed)
  double error_before = 0;       // E of the region's Delaunay triangulation without interior points
  double error_after = 0;        // E of both sides' triangulations with the fold
  Vec3 cubic_a = Vec3::Zero();   // c(s) = P0 + s (P1 - P0) + s (1 - s) (a + b s) for curved folds
  Vec3 cubic_b = Vec3::Zero();
};

struct SubdivisionTree {
  // Per point (parallel arrays): the first `contour_points` are the scene's points in input order;
  // later ones are chord ends on contour edges and curved-fold samples.
  std::vector<Vec2> pattern;
  std::vector<Vec3> position;
  std::vector<int> point_split;  // split that created the point, -1 for scene points
  int contour_points = 0;
  std::vector<Region> regions;   // regions[0] is the whole pattern
  std::vector<Split> splits;
  int depth = 0;                 // deepest region level
  std::vector<Message> messages; // budget or depth limits that were hit
};

// Runs the recursion on a validated scene (see validate_scene).
SubdivisionTree build_subdivision(const Scene& scene, const FoldOptions& options);

// The regions of the tree cut at `level`: regions at that level plus leaves above it.
// level < 0 or >= depth gives the leaves.
std::vector<int> regions_at_level(const SubdivisionTree& tree, int level);

}  // namespace paperfold
