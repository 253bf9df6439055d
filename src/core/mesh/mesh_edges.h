// A fold mesh's edges from its triangles (lengths, fold membership, dihedral angles, classes), and
// the one change of connectivity after the subdivision: splitting compressed edges at their middle,
// which the polish uses to let a too-short chord bend instead of staying compressed.
#pragma once
#include "core/mesh/mesh.h"

#include <unordered_map>

namespace paperfold {

// The same mesh at new vertex positions (an animation frame): lengths, errors, dihedral angles and
// classes recomputed, fold membership and prescribed assignments kept.
void reposition(FoldMesh& mesh, const std::vector<Vec3>& positions, double flat_angle_degrees);


// Rebuilds M.edges and every per-edge array from M.triangles and M.position. `fold_of_edge` maps
// edge_key(u, v) to the split whose fold the edge lies on.
void build_edges(FoldMesh& M, const std::unordered_map<long long, int>& fold_of_edge, double flat_angle_degrees);

// Prescribed assignments by edge_key: the edge's class is set to it and its dihedral angle's sign
// follows ('F': flat), whatever the geometry says (a flat-folded crease's 180° is ambiguous).
void apply_assignments(FoldMesh& M, const std::unordered_map<long long, char>& assignment_of_edge);

struct EdgeSplitOptions {
  double min_strain = 1e-4;  // split edges whose 3D length is below (1 - min_strain) of their pattern length
  double min_length = 0;     // and whose pattern length is at least this
  int max_edges = 64;        // at most this many per call, the largest |L - L̄| first, no two in a triangle
  bool boundary = true;      // also split boundary edges (contour points stay; the new one may leave the chord)
};

// Splits the most compressed edges at their pattern midpoint. The new vertex (vertex_point -1) is
// placed where its two halves keep their pattern lengths: off the 3D chord by
// h = sqrt((L̄/2)² - (L/2)²), along the sheet's normal there, to the side that fits the edges to the
// neighbours of the edge's ends best. Sub-edges keep the fold
// and boundary they lie on. Returns how many edges were split.
int split_compressed_edges(FoldMesh& M, const EdgeSplitOptions& options, double flat_angle_degrees);

}  // namespace paperfold
