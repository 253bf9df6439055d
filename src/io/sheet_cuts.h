// Internal to src/io: the cuts a reader finds (SVG green strokes, FOLD `C` edges), kept where the
// sheet takes them. A cut the scene refuses (off the paper, or crossing another on a sheet that is
// not a crease pattern), or cuts that would part a crease pattern (core/creases/crease_sheet.h), are
// all left out, so that the sheet still folds uncut, and the warning says why.
#pragma once
#include <string>
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold::io {

// Adds to `scene` a cut per polyline of `patterns`, both lips placed at `lips` (the same count),
// unless they are refused; then `what` (e.g. "green cut stroke") names them in `cuts_ignored`.
void add_cuts_if_taken(Scene& scene, const std::vector<std::vector<Vec2>>& patterns,
                       const std::vector<std::vector<Vec3>>& lips, const std::string& source, const std::string& what,
                       std::vector<Message>& warnings);

}  // namespace paperfold::io
