// Internal to src/io: a FOLD frame's border read from its faces when its edges do not give it.
// Many files have faces but no `B` assignments, incomplete ones (a border vertex with one border
// edge), or no edges at all; their faces make the border plain: the edges that bound exactly one face.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/sheet/types.h"

namespace paperfold::io {

struct BorderRepair {
  std::string code;  // "" (the frame is left as it is), "border_from_faces" or "edges_from_faces"
  std::string text;  // what was missing and what was done, for the warning
};

// Rewrites `frame` (a flat frame over `vertex_count` vertices) where its border cannot be read from
// its edges but can from its faces, whose one-face edges must then close into loops:
// - without edges_vertices, the edges are the faces' sides, `B` where they bound one face and `U`
//   (unassigned, free to turn) where they join two;
// - without edges_assignment, with no `B` edge, or with a vertex on other than two `B` edges, the
//   edges that bound one face become `B` (added where the file lacks them), `B` edges inside the sheet
//   become `U`, and every other assignment stays.
// A frame whose edges give a border, or whose faces do not, is left alone (the reader then says why).
BorderRepair border_from_faces(nlohmann::json& frame, int vertex_count);

// A border that runs along both lips of a cut (two vertices at one flat place, apart in the folded
// frame) touches itself, which no simple pattern does. Each such vertex of the `loops` (flat vertex
// ids) moves `delta` into its own side of the paper: towards the middle of the faces that hold it
// (`faces`, flat vertex ids; a slit inside the sheet is a loop of no area, whose orientation says
// nothing), else along the bisector of its corner. The lips then lie about 2 delta apart and the
// outline is simple. Returns how many vertices moved.
int open_cut_lips(const std::vector<std::vector<int>>& loops, std::vector<Vec3>& flat, double delta,
                  const std::vector<std::vector<int>>& faces);

}  // namespace paperfold::io
