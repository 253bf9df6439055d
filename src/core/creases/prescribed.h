// Prescribed creases and anchors (paper §5: "being able to input just a few position constraints"):
// splits taken before the recursion. The scene's creases become a planar graph, split where they meet
// or cross; its points take their 3D positions from the contour (on the border), from the anchors,
// from a straight crease through them with known ends, or else from their neighbours along the
// creases (a harmonic average).
// Paths of the graph from border to border then split the sheet until the faces of the crease
// arrangement are the regions. Each free anchor (on no crease) splits the region that holds it along
// the straight line through it that keeps its length best, bent at the anchor.
#pragma once
#include <vector>

#include "core/sheet/options.h"
#include "core/sheet/scene.h"
#include "core/tree/tree.h"

namespace paperfold {

// Applies the scene's creases and anchors to a tree that holds only its root region. Returns the
// leaf regions left for the recursion ({0} when the scene has neither). Messages go to T.messages:
// creases that could not be used, creases or anchors the sheet contradicts.
std::vector<int> apply_prescribed(SubdivisionTree& T, const Scene& scene, const FoldOptions& options);

}  // namespace paperfold
