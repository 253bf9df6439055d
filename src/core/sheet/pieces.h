// Several pieces in one scene: sheets side by side (a file with two sheets), each folded on its own.
// The scene's own outline is the first piece and `Scene::pieces` the others; a crease or anchor
// belongs to the piece that holds it. Pure geometry, no CGAL.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold {

// The scene cut into one scene per piece (the first is the scene's own outline, with its holes),
// each with the creases and anchors that lie on it (`creases[k]`, `anchors[k]`: their indices in the
// whole scene), its name and settings. A crease or anchor on no piece goes with the first, whose
// validation then refuses it. Keyframes stay with no piece.
struct PieceScenes {
  std::vector<Scene> scenes;
  std::vector<std::vector<int>> creases, anchors;
};
PieceScenes split_pieces(const Scene& scene);

// The scene with its pieces turned `by` places: the first further piece becomes the scene's own
// outline (the one the editor drags) and the old first goes last. Turning by the number of pieces
// (1 + pieces.size()) gives the scene back. Creases and anchors stay (they belong to the piece they
// lie on); a scene with cuts is returned as it is (its cuts are the first piece's).
Scene rotate_pieces(const Scene& scene, int by = 1);

// The box of every piece's outline in the pattern.
Eigen::AlignedBox2d pattern_box(const Scene& scene);

// How a message names piece k: "" for the first (the scene's own outline), "pieces[k-1]: " after.
std::string piece_prefix(int k);

// Validation of a scene with further pieces: each piece validated as a scene of its own (its
// messages prefixed with the piece, its creases and anchors named by their index in the whole
// scene), the points of all pieces counted together against max_points, and the pieces apart in the
// pattern (`pieces_overlap`: an edge of one crosses an edge of another, or one lies on another and not
// in one of its holes). Keyframes are refused (`pieces_unsupported`): they move the first piece alone.
Validation validate_pieces(const Scene& scene, const FoldOptions& options);

// Closed border loops (a file's) sorted into pieces and holes: a loop inside an even number of others
// is a piece's outline (`outlines`, the largest first), one inside an odd number a hole of the
// innermost loop around it (`holes[k]`: the holes of outlines[k]). Loop indices.
struct LoopNesting {
  std::vector<int> outlines;
  std::vector<std::vector<int>> holes;
};
LoopNesting nest_loops(const std::vector<std::vector<Vec2>>& loops);

}  // namespace paperfold
