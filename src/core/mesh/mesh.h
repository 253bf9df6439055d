// The fold mesh: a triangle mesh in pattern and in space with per-element data in parallel arrays
// (positions, edges with their lengths, errors, dihedral angles, fold membership and classes), and
// its statistics. What fold() returns and what the checks, the polish and every export read.
#pragma once
#include <vector>

#include "core/sheet/types.h"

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

// Appends the mesh of a further piece of the sheet after this one's vertices, its tree points,
// regions and splits numbered from the given offsets (where the piece's tree was appended:
// core/tree/tree.h, append_piece).
void append_mesh(FoldMesh& into, const FoldMesh& piece, int point_offset, int region_offset, int split_offset);

// Counts, edge errors and areas of a mesh.
MeshStats compute_stats(const FoldMesh& mesh);

}  // namespace paperfold
