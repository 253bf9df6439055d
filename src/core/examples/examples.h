// Scenes made from exact isometries g of the plane (the ground truths of paper-like sheets):
// rigid motions, folds along lines, generalised cylinders, cones, and a cylinder mirrored across a
// plane (a curved fold). Used for the example assets, the tests and the benchmarks.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold {

struct ExampleScene {
  Scene scene;
  std::function<Vec3(const Vec2&)> truth;  // the isometry g; empty when none is known
  bool curved = false;                     // true when the truth has curved creases
};

// Names: flat-rigid, oblique-fold, accordion, cylinder, cone, curved-fold, compressed, pinched-base,
// the non-convex l-bracket, star, letter-u and star-cylinder, creased-accordion (prescribed
// creases and anchors), the sheets with holes of holed_example_names(), and the cut sheets and
// pieces of cut_example_names().
std::vector<std::string> example_names();
// n = approximate number of contour points (crease ends and corners are always included).
// Throws std::invalid_argument for an unknown name.
ExampleScene make_example(const std::string& name, int n = 48);

// Sheets with holes (core/examples/holed_examples.cpp): frame-fold (a frame folded along a line
// across its hole), holed-cylinder (three holes), holed-cone (a star-shaped hole) and ten-holes.
std::vector<std::string> holed_example_names();
ExampleScene make_holed_example(const std::string& name, int n = 48);

// Sheets with cuts and scenes of several pieces (core/examples/cut_examples.cpp): slit-flap (a flap
// cut from the border, turned up), popup-card (two cuts, the strip between folded out into a step)
// and two-sheets (a folded square beside a rolled plate). The cut sheets' truth is left empty (it has
// two values along a cut).
std::vector<std::string> cut_example_names();
ExampleScene make_cut_example(const std::string& name, int n = 48);

// Keyframed exact isometries, for animation: the scene (its contour is keyframe 0) and each key's truth.
// Names: opening-fold (the oblique fold opening from flat to 150°), rolling-cylinder (a sheet rolled
// on a cylinder whose radius shrinks), opening-accordion (an accordion closing).
struct AnimatedExample {
  Scene scene;
  std::vector<std::function<Vec3(const Vec2&)>> truths;  // per keyframe
};
std::vector<std::string> animated_example_names();
// Throws std::invalid_argument for an unknown name.
AnimatedExample make_animated_example(const std::string& name, int n = 48);

// Points along a simple polygon's boundary: its corners, the `extra` points (on its edges) and about
// n points in all, evenly spaced by perimeter; counter-clockwise from corners[0].
std::vector<Vec2> sample_boundary(const std::vector<Vec2>& corners, const std::vector<Vec2>& extra, int n);

}  // namespace paperfold
