// A flat crease pattern folded by its crease angles alone (an SVG crease pattern carries angles, not
// 3D positions). Where the creases do not meet inside the sheet, each runs from border to border and
// is a hinge: the pieces form a tree and turning each hinge by its angle places them exactly.
#pragma once
#include <string>

#include "core/sheet/scene.h"

namespace paperfold {

// Sets the contour of `scene` (a flat sheet with creases) to the sheet folded along its creases: the
// piece holding contour point 0 stays, each valley turns the far side up (towards the pattern's +z,
// the front), each mountain down, by its angle; F and U creases and unknown angles stay flat. Crease
// ends inside border edges become contour points (the border bends there).
// Returns an empty string on success (or when nothing turns); otherwise, and then the scene is left
// as it was, why the angles alone do not place the sheet: creases that meet or end inside it (a
// crease network with interior vertices needs folded positions, as a FOLD folded frame gives), or a
// crease that is not straight.
std::string place_by_crease_angles(Scene& scene);

}  // namespace paperfold
