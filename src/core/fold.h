// The public entry of the engine: fold(scene, options) -> FoldResult (paper §3), pure and deterministic.
#pragma once
#include <vector>

#include "core/options.h"
#include "core/scene.h"
#include "core/subdivision.h"
#include "core/types.h"

namespace paperfold {

enum class EdgeClass { Boundary = 0, Mountain = 1, Valley = 2, Flat = 3 };
const char* to_string(EdgeClass c);

// A fold-aligned triangle mesh with per-element data in parallel arrays indexed by id.
struct FoldMesh {
  // Per vertex. Vertices 0..n-1 are the scene's contour points in input order.
  std::vector<Vec3> position;
  std::vector<Vec2> pattern;
  std::vector<int> vertex_point;  // subdivision-tree point id, -1 for a Steiner point of the refinement
  // Per triangle, counter-clockwise in pattern space; the region (tree index) it belongs to.
  std::vector<Tri> triangles;
  std::vector<int> triangle_region;
  // Per edge.
  std::vector<EdgeIds> edges;
  std::vector<double> edge_length;          // 3D
  std::vector<double> edge_pattern_length;  // 2D
  std::vector<double> edge_rel_error;       // |L - L̄| / L̄
  std::vector<double> edge_dihedral;        // signed fold angle in radians: + valley, - mountain, 0 flat/boundary
  std::vector<int> edge_split;              // split whose fold the edge lies on, -1 if none
  std::vector<EdgeClass> edge_class;
  std::vector<char> edge_assignment;        // a prescribed crease's assignment ('M', 'V', 'F'), 0 if none
};

struct MeshStats {
  int vertices = 0, triangles = 0, edges = 0;
  double mean_rel_edge_error = 0, max_rel_edge_error = 0;
  double rms_edge_error = 0;  // sqrt(Σ (L - L̄)² / Σ L̄²)
  double area_3d = 0, area_pattern = 0, area_ratio = 1;
};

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
  bool preferred_intersection_free = false;  // the straight-only fold was taken for having none
  // The polish (FoldOptions::polish): the greedy mesh's rms edge error (what the fold gives without
  // it; equal to stats.rms_edge_error when there was no polish), and how it went.
  bool polished = false;
  double greedy_rms_edge_error = 0;
  int polish_iterations = 0, polish_added_points = 0;
  double time_ms = 0;              // folding only (with the polish, without the self-intersection check)
};

// Validates, subdivides and triangulates. Never throws on bad input: errors name the problem.
FoldResult fold(const Scene& scene, const FoldOptions& options);

// The mesh of the recursion cut at `level` (0: no folds; < 0 or >= depth: the full mesh).
FoldMesh mesh_at_level(const SubdivisionTree& tree, int level, const FoldOptions& options);

// The full-depth mesh with every region that is not rigid refined by CGAL's Delaunay mesher (edges up
// to max_edge, in pattern units; 20.7° minimum angle away from small input angles), its interior
// Steiner points placed on `surface` (the same tree's unrefined mesh) at their pattern point: the
// greedy sheet with more vertices, where the polish starts.
FoldMesh refined_mesh(const SubdivisionTree& tree, const FoldMesh& surface, double max_edge, const FoldOptions& options);

MeshStats compute_stats(const FoldMesh& mesh);

// The same mesh at new vertex positions (an animation frame): lengths, errors, dihedral angles and
// classes recomputed, fold membership and prescribed assignments kept.
void reposition(FoldMesh& mesh, const std::vector<Vec3>& positions, double flat_angle_degrees);

}  // namespace paperfold
