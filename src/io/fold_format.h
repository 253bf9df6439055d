// FOLD (spec 1.2), the origami ecosystem's JSON format: import a crease pattern with its folded form
// as a scene, export a fold mesh as a crease pattern frame with a folded-form child frame.
#pragma once
#include <string>
#include <vector>

#include "core/fold.h"
#include "io/scene_json.h"

namespace paperfold::io {

// The border loop (edges "B", in order) of the flat frame is the pattern; the same vertices in the
// folded frame (3D, in the key frame or in file_frames) are the contour. A file with only a flat frame
// is read flat, and fold() folds it by its crease angles (core/creases/crease_pattern). Its interior
// creases (M, V, F, U; J as F) are the scene's prescribed creases, with |edges_foldAngle| as their
// angle, and the folded frame's interior vertices its anchors.
// Problems are named with the field and index.
// With `form`, also the file's own folded form: every vertex flat and folded, and the flat frame's
// faces (to compare a fold with it).
struct FoldForm {
  std::vector<Vec2> flat;
  std::vector<Vec3> folded;
  std::vector<std::vector<int>> faces;
};
// Vertices closer than `vertex_tolerance` (a share of the flat frame's diagonal; <= 0:
// kFoldVertexTolerance), in the flat frame and in the folded one, merge, with a `vertex_tolerance`
// warning: files slightly off (a border vertex written twice) still close their border.
inline constexpr double kFoldVertexTolerance = 1e-4;
// A border that runs along both lips of an opened cut (coincident flat vertices that the folded frame
// keeps apart) has its lips moved this share of the diagonal apart, each into its own side.
inline constexpr double kCutLipGap = 1e-5;
SceneLoad parse_fold(const std::string& text, const std::string& source = "fold", FoldForm* form = nullptr,
                     double vertex_tolerance = 0);

struct FoldExportOptions {
  bool join_flat_edges = false;  // other triangulation edges as "J" (join) instead of "F" (flat)
};
// Crease pattern key frame (2D), folded-form child frame (3D), B/M/V/F(J), edges_foldAngle in degrees
// (valley positive), faces_vertices; subdivision splits and cubic coefficients under "paperfold:".
std::string mesh_to_fold(const FoldMesh& mesh, const SubdivisionTree& tree, const std::string& name,
                         const FoldExportOptions& options = {});

}  // namespace paperfold::io
