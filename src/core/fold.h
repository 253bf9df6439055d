// The public entry of the engine: fold(scene, options) -> FoldResult (paper §3), pure and deterministic.
#pragma once
#include <vector>

#include "core/creases/crease_solver.h"
#include "core/mesh/mesh.h"
#include "core/mesh/mesh_edges.h"
#include "core/method/subdivision.h"
#include "core/sheet/options.h"
#include "core/sheet/scene.h"
#include "core/sheet/types.h"
#include "core/tree/tree.h"

namespace paperfold {

struct FoldResult {
  bool ok = false;                 // false when the scene was rejected (see errors)
  std::vector<Message> errors;
  std::vector<Message> warnings;
  SubdivisionTree tree;
  FoldMesh mesh;                   // the full-depth mesh
  MeshStats stats;
  int straight_folds = 0, curved_folds = 0, kinked_folds = 0, depth = 0;
  int curved_creases = 0;          // folds curved in the pattern too (SplitKind::CurvedCrease)
  int prescribed_creases = 0;      // scene creases that became folds
  double anchor_error = 0;         // largest distance from an anchor to its position; NaN if one was not placed
  int self_intersections = 0;      // pairs of mesh triangles that pass through each other (find_self_intersections)
  std::vector<int> self_intersecting_triangles;
  int stacked_layer_pairs = 0;     // overlapping triangles in one plane: a flat fold's layers, not crossings
  std::vector<int> triangle_layer;  // per triangle, its layer among stacked ones (empty: none stacked)
  bool preferred_intersection_free = false;  // a plainer fold (straight folds only, or no sharp creases) was taken for not passing through itself
  // The polish (FoldOptions::polish): the greedy mesh's rms edge error (what the fold gives without
  // it; equal to stats.rms_edge_error when there was no polish), and how it went.
  bool polished = false;
  double greedy_rms_edge_error = 0;
  int polish_iterations = 0, polish_added_points = 0;
  double time_ms = 0;              // folding only (with the polish, without the self-intersection check)
  // A crease pattern (core/creases/crease_pattern): the solver's state and report, and the folded
  // frame it gave, which the mesh folds (its contour points are the mesh's first vertices).
  struct CreasePattern {
    bool solved = false;
    double fold_amount = 0;
    CreaseSolveReport report;
    CreaseState state;
    Scene folded_frame;
  } crease_pattern;
};

// Validates, subdivides and triangulates. Never throws on bad input: errors name the problem.
// An unfolded crease pattern (creases meeting inside a flat sheet) is first folded by the crease
// solver to options.fold_amount; `warm` (an earlier result's crease_pattern.state) starts it there.
FoldResult fold(const Scene& scene, const FoldOptions& options);
FoldResult fold(const Scene& scene, const FoldOptions& options, const CreaseState* warm);

// The mesh of the recursion cut at `level` (0: no folds; < 0 or >= depth: the full mesh).
FoldMesh mesh_at_level(const SubdivisionTree& tree, int level, const FoldOptions& options);

// The full-depth mesh with every region that is not rigid refined by CGAL's Delaunay mesher (edges up
// to max_edge, in pattern units; 20.7° minimum angle away from small input angles), its interior
// Steiner points placed on `surface` (the same tree's unrefined mesh) at their pattern point: the
// greedy sheet with more vertices, where the polish starts.
FoldMesh refined_mesh(const SubdivisionTree& tree, const FoldMesh& surface, double max_edge, const FoldOptions& options);


}  // namespace paperfold
