// Ground truths of curved folds beyond the cylinder, in closed form. Each is a developable surface
// given by its isometry from the plane (a cylinder, a cone, a generalised cylinder over a catenary or
// a cycloid, the tangent developable of a helix), then folded by mirrors: the part of the sheet past
// a plane is reflected across it. A reflection is an isometry that fixes its plane, so the result is
// an exact folded sheet with a curved crease where the surface meets the plane, curved in space and
// in the pattern. Several mirrors make several creases (each applies to the part the previous one
// reflected, so the creases are nested, as concentric arcs are).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/examples/examples.h"
#include "core/sheet/types.h"

namespace paperfold::testing {

// The part of the sheet on the positive side (normal · x > offset) is reflected across the plane.
struct Mirror {
  Vec3 normal;
  double offset = 0;
};

struct CurvedTruth {
  std::string name;
  std::string kind;       // cylinder, cone, catenary, cycloid, helix-tangent
  bool held_out = false;  // kept aside: never looked at while the method's settings were chosen
  std::vector<Vec2> corners;                 // the sheet's outline (counter-clockwise)
  std::function<Vec3(const Vec2&)> surface;  // the developable's isometry, before the mirrors
  std::vector<Mirror> mirrors;
  // Nested mirrors each act on what the previous one reflected (concentric creases). Otherwise each
  // acts on the whole sheet as the previous ones left it, as a sheet crumpled fold after fold: its
  // crease is wherever the plane meets the sheet, and it bends where it crosses earlier creases.
  bool nested = true;
};

// The folded sheet's isometry g and, for each pattern point, its branch: how many nested mirrors it
// went through, or for mirrors in turn the set of those that reflected it (bit k for mirror k).
Vec3 fold_point(const CurvedTruth& t, const Vec2& p, int* branch = nullptr);

// Adds the mirror through the folded sheet's point at pattern p0 whose crease leaves p0 along the
// pattern direction `dir`, folding the part on the left of `dir` by `fold_deg` degrees (the angle
// between the two sides' normals; negative folds the other way).
CurvedTruth& fold_at(CurvedTruth& t, Vec2 p0, Vec2 dir, double fold_deg);

// The scene: about n contour points along the outline, with each crease's ends on the border
// included (found by bisection to 1e-12), and the truth g.
ExampleScene curved_truth_scene(const CurvedTruth& t, int n);

// All of them: the tuning set first, then the held-out ones (held_out = true).
std::vector<CurvedTruth> curved_truths();

// The largest relative stretch |g(p) - g(q)| / |p - q| - 1 over neighbours of a fine pattern grid
// inside the outline, and the largest |stretch| among neighbours on one branch: both are ~0 for an
// exact folded sheet (a chord across a crease may only shorten).
struct IsometryCheck {
  double max_stretch = 0;
  double max_same_branch_error = 0;
  int branches_seen = 0;
};
IsometryCheck check_isometry(const CurvedTruth& t, int grid = 120);

}  // namespace paperfold::testing
