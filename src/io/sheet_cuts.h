// Internal to src/io: the cuts a reader finds (SVG green strokes, FOLD `C` edges), kept where the
// sheet takes them. A cut the scene refuses (off the paper, or crossing another on a sheet that is
// not a crease pattern), or cuts that would part a crease pattern (core/creases/crease_sheet.h), are
// all left out, so that the sheet still folds uncut, and the warning says why.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold::io {

// Adds to `scene` a cut per polyline of `patterns`, both lips placed at `lips` (the same count),
// unless they are refused; then `what` (e.g. "green cut stroke") names them in `cuts_ignored`.
void add_cuts_if_taken(Scene& scene, const std::vector<std::vector<Vec2>>& patterns,
                       const std::vector<std::vector<Vec3>>& lips, const std::string& source, const std::string& what,
                       std::vector<Message>& warnings);

// Chains of cut edges (`next`: each vertex's neighbours along them), each from an end (a vertex of
// `border`, or one where other than two cut edges meet) to the next, those from the border first;
// `closed` counts the edges of loops with no end (closed around a part, which would fall out).
struct CutChains {
  std::vector<std::vector<int>> chains;
  int closed = 0;
};
CutChains chain_cut_edges(const std::map<int, std::vector<int>>& next, const std::set<int>& border);

}  // namespace paperfold::io
