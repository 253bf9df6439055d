// The global polish (paper §5 names the greedy subdivision's local minima): after the
// subdivision, the mesh's non-rigid pieces gain interior points, and every vertex off the contour is
// moved to minimise Σ (L - L̄)² plus a small bending term, by Levenberg-Marquardt over Eigen's
// sparse Cholesky.
// The contour stays exact.
#pragma once
#include "core/mesh/mesh.h"
#include "core/sheet/options.h"

#include <vector>

namespace paperfold {

struct PolishStats {
  double greedy_rms_edge_error = 0;  // before (on the refined mesh, at its starting positions)
  double rms_edge_error = 0;         // after
  int free_vertices = 0;             // vertices moved (off the contour)
  int added_points = 0;              // Steiner points of the refinement
  int iterations = 0;                // Levenberg-Marquardt iterations
  int rounds = 0;                    // split rounds of the kept mesh (0: the vertex-moving solve alone)
  double time_ms = 0;
};

// Moves mesh vertices that are not on its boundary (the contour) to lower the length error:
// residuals L - L̄ on every edge and sqrt(bending) times the deviation from the affine map across
// every interior edge that is not on a fold (a vertex against the triangle across the edge, in its
// pattern barycentric coordinates, scaled by their size). Positions, lengths, errors, dihedral angles
// and classes are updated; when the solver ends no better than it started, the mesh is unchanged.
// `pinned` (mesh vertex ids: the scene's anchors) stay where they are too.
// With options.polish_splits > 0, rounds of split_compressed_edges (core/mesh_edges) and solves
// follow; the best round is kept if it beats the start with no edge worse than the start's worst
// and, with options.check_self_intersections, no more triangle pairs passing through each other.
PolishStats polish_mesh(FoldMesh& mesh, const FoldOptions& options, const std::vector<int>& pinned = {});

}  // namespace paperfold
