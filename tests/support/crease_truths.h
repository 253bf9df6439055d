// Crease patterns with known rigid folded states, in closed form or to machine precision, for the
// crease solver's tests and benchmark:
// - the Miura-ori, whose pattern and folded state are both sums of two zigzags (every face an exact
//   parallelogram with the pattern's sides and angles, for every fold);
// - single vertices of any degree inside a square, folded by rotations about their creases whose
//   product closes (the last three angles found by Newton from the others).
// Each truth is a flat scene (pattern, flat contour, creases with the truth's own assignments and
// angles) and the folded position of every crease-pattern point.
#pragma once
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold::testing {

struct CreaseTruth {
  Scene scene;                     // flat: contour = pattern, creases with assignment and angle
  std::vector<Vec2> points;        // every vertex of the crease pattern
  std::vector<Vec3> folded;        // its position in the rigid folded state
};

// An nx × ny Miura-ori of parallelograms with sides a (along the zigzag, at angle delta_degrees off
// the x axis) and b (along y), folded so that the y creases turn by psi_degrees out of the plane.
CreaseTruth miura_truth(int nx, int ny, double a, double b, double delta_degrees, double psi_degrees);

// A vertex at `centre` of the square [-1, 1]² with creases along `directions_degrees` (counter-
// clockwise, to the border); `given` holds the fold angles (radians, valley positive) of all but the
// last three creases, and those three are solved so that the rotations close. `guess` seeds them.
// Returns an empty scene when Newton does not close the vertex.
CreaseTruth vertex_truth(const Vec2& centre, const std::vector<double>& directions_degrees,
                         const std::vector<double>& given, const std::vector<double>& guess);

// The signed dihedral angle (valley positive) of the fold along a-b between the triangle (a, b, l)
// and (b, a, r), computed from the folded positions by the engine's own rule (the far vertex on the
// front side of the first triangle is a valley): an independent check of the solver's angles.
double truth_dihedral(const Vec3& a, const Vec3& b, const Vec3& l, const Vec3& r);

}  // namespace paperfold::testing
