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
};

// Reads <rect>, <line>, <polyline>, <polygon> and <path> with their `transform`s and their groups',
// stroke colours from attributes, `style` or CSS classes of <style> blocks. The black strokes,
// whatever pieces they come in, must chain into one closed loop: an open or branching border is
// refused, naming the stroke and the point. A file with no black stroke falls back to its first
// closed shape (polygon, rect or closed path) as the outline.
SvgCreasePattern parse_svg_crease_pattern(const std::string& text, const std::string& source = "svg");

// The scene: parse_svg_crease_pattern's sheet with its M, V, U and F strokes as prescribed creases
// (M and V with their angle), folded by those angles where every crease runs from border to border
// (place_by_crease_angles); otherwise flat, with a `needs_folded_positions` warning saying why.
SceneLoad parse_svg_scene(const std::string& text, const std::string& source = "svg");

// The crease pattern of a fold: its border black, mountains red and valleys blue, each crease with
// stroke-opacity = |fold angle| / 180°; with `labels`, the angle and level next to each crease.
std::string mesh_to_svg(const FoldMesh& mesh, const SubdivisionTree& tree, bool labels);

}  // namespace paperfold::io
