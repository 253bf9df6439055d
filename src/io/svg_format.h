// SVG crease patterns in and out, in Origami Simulator's convention: the border black, mountains
// red, valleys blue, undriven creases magenta, facet lines yellow, cuts green, and a crease's stroke
// opacity its fold angle ÷ 180°.
#pragma once
#include <string>
#include <vector>

#include "core/fold.h"
#include "io/scene_json.h"

namespace paperfold::io {

// A crease stroke of the file, kept for prescribed creases: its polyline in pattern coordinates (the
// SVG's y flipped to point up), assignment 'M', 'V', 'U' (undriven) or 'F' (facet line) and the
// fold angle its opacity gives (M and V; 0 for the others).
struct SvgCrease {
  std::vector<Vec2> pattern;
  char assignment = 'U';
  double angle_degrees = 0;
  std::string stroke;  // where it is in the file, e.g. "<line id="c3"> (element 12)"
};

struct SvgCreasePattern {
  SceneLoad load;  // the pattern (the black border, chained into one loop) as a flat sheet
  std::vector<SvgCrease> creases;
  std::vector<std::vector<Vec2>> cuts;  // green strokes, as pattern polylines (ends near the border on it)
  double vertex_tolerance = 0;  // the merge distance used, in the file's units
};

// Points closer than this share of the drawing's diagonal are one point (Origami Simulator merges
// within 3 units, about 0.2 % of its sheets), and crease ends this close to the border lie on it.
inline constexpr double kSvgVertexTolerance = 2e-3;

// Reads <rect> (with rounded corners), <circle>, <ellipse>, <line>, <polyline>, <polygon>, <path> and
// <use> copies, with their `transform`s and their groups',
// stroke colours from attributes, `style` or CSS classes of <style> blocks. The black strokes,
// whatever pieces they come in, must chain into one closed loop: an open or branching border is
// refused, naming the stroke and the point. A spur (black strokes from the loop to a loose end) is
// left out, with a `border_spur` warning. A file with no black stroke falls back to its first
// closed shape (polygon, rect or closed path) as the outline.
// `vertex_tolerance` (a share of the diagonal; <= 0: kSvgVertexTolerance) closes the border's gaps and
// puts crease ends near the border on it; the scene keeps it as its crease_vertex_tolerance, with
// which the fold merges crease points and splits crossing creases.
SvgCreasePattern parse_svg_crease_pattern(const std::string& text, const std::string& source = "svg",
                                          double vertex_tolerance = 0);

// The scene: parse_svg_crease_pattern's flat sheet with its M, V, U and F strokes as prescribed
// creases (M and V with their angle). It stays flat: fold() folds it by the angles to its fold amount.
SceneLoad parse_svg_scene(const std::string& text, const std::string& source = "svg", double vertex_tolerance = 0);

// The crease pattern of a fold: its border black, mountains red and valleys blue, each crease with
// stroke-opacity = |fold angle| / 180°; with `labels`, the angle and level next to each crease.
std::string mesh_to_svg(const FoldMesh& mesh, const SubdivisionTree& tree, bool labels);

}  // namespace paperfold::io
