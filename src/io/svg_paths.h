// The geometry and colour vocabulary of SVG, as crease-pattern files use it: path data (absolute and
// relative M L H V C S Q T A Z) flattened into polylines, transform lists, and stroke colours. Pure
// string-to-geometry functions; svg_format.cpp walks the document with them.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/sheet/types.h"

namespace paperfold::io::svg {

// An SVG transform: x' = a x + c y + e, y' = b x + d y + f.
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 operator()(const Vec2& p) const { return {a * p.x() + c * p.y() + e, b * p.x() + d * p.y() + f}; }
  Affine operator*(const Affine& o) const;  // this after o
  double scale() const;                     // the geometric mean of the axis scales (for tolerances)
};

// Thrown with a short reason on malformed path data or transform lists.
struct SyntaxError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A `transform` attribute: matrix, translate, scale, rotate, skewX, skewY, in order.
Affine parse_transform(const std::string& text);

struct Polyline {
  std::vector<Vec2> points;
  bool closed = false;
};

// Path data into its subpaths. Curves (C S Q T) and elliptical arcs (A) are flattened until no point
// of the curve lies farther from the polyline than `flatness` × the length of its control polygon
// (the arc: of its chord).
std::vector<Polyline> parse_path(const std::string& d, double flatness = 1e-3);

// Numbers of a `points` attribute (polyline, polygon), in pairs.
std::vector<Vec2> parse_points(const std::string& text);

// A colour: `#rgb`, `#rrggbb`, `rgb(r, g, b)` (numbers or percentages) or a CSS name; nullopt for
// `none`, an unknown name or nothing. Components in [0, 1].
std::optional<Vec3> parse_color(const std::string& text);

// Origami Simulator's stroke colours: black border, red mountain, blue valley, magenta undriven
// crease, yellow facet line, green cut; Other for anything not near one of them.
enum class StrokeRole { Border, Mountain, Valley, Undriven, Facet, Cut, Other };
StrokeRole classify(const Vec3& rgb);
const char* to_string(StrokeRole r);

}  // namespace paperfold::io::svg
