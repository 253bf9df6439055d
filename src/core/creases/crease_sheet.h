// A crease pattern as a triangulated sheet of rigid facets and hinges: the scene's border (its holes
// included), its cuts and its creases become one planar straight-line graph (points closer than the snap merged, creases split
// where they cross or touch, crease ends near the border put on it), whose faces are triangulated
// (CGAL's constrained Delaunay). Every interior edge of that triangulation is a hinge: a driven
// crease (M or V, toward its angle), a free crease (U), or a facet edge that stays flat (F creases
// and the triangulation's diagonals). Along a cut the sheet has two vertices at each point, one per
// lip, so the lips part as the facets turn. This is the sheet the crease-pattern solver folds.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "core/sheet/scene.h"
#include "core/sheet/types.h"

namespace paperfold {

struct Hinge {
  enum class Kind { Facet = 0, Driven = 1, Free = 2 };
  int a = -1, b = -1;         // the edge; triangle (a, b, left) is counter-clockwise in the pattern
  int left = -1, right = -1;  // the wings: triangles (a, b, left) and (b, a, right)
  Kind kind = Kind::Facet;
  char assignment = 0;        // the crease's 'M', 'V', 'U', 'F'; 0 for a facet diagonal
  double target = 0;          // driven: the fold angle at fold amount 1, radians, valley positive
  int crease = -1;            // the scene crease it lies on, -1 for a diagonal
};

// A cut's two lips in the sheet: per point along the cut (its points and the crease ends on it), the
// vertex on its left and the one on its right (the same vertex at a tip).
struct CutLips {
  std::vector<int> left, right;
};

struct CreaseSheet {
  std::vector<Vec2> pattern;   // per vertex
  std::vector<int> border;     // the outer border loop, counter-clockwise, as vertex ids (into a cut at its mouth)
  std::vector<std::vector<int>> loops;  // the other border loops (holes, cuts inside the sheet), the sheet on their left
  std::vector<std::vector<int>> holes;  // per scene hole: its loop (one of `loops`)
  std::vector<CutLips> cuts;            // per scene cut
  std::vector<int> scene_point;  // per vertex: its scene outline point, -1 for a crease, hole or cut point
  std::vector<char> on_border;   // per vertex
  std::vector<Tri> triangles;    // counter-clockwise in the pattern
  std::vector<EdgeIds> edges;    // every triangulation edge {low, high}
  std::vector<double> rest_length;  // per edge, in the pattern
  std::vector<Hinge> hinges;        // the interior edges
  int driven = 0, free = 0, facets = 0;  // hinges of each kind
  int interior_vertices = 0;     // crease points inside the sheet where creases meet
  int dangling = 0;              // crease pieces ending inside a facet (kept flat)
  std::vector<Message> messages;  // warnings (creases left flat), or the error that stopped it
  std::uint64_t source = 0;      // crease_sheet_source of the scene and snap it was built from
  bool ok() const {
    for (const Message& m : messages)
      if (m.severity == Message::Severity::Error) return false;
    return !triangles.empty();
  }
};

// Builds the sheet of a validated scene's pattern, holes, cuts and creases. `snap` is a length (points closer
// merge, a crease end this close to a segment lies on it); <= 0 uses 1e-6 of the pattern's diagonal.
// A mountain or valley crease without an angle is driven toward 180°.
CreaseSheet build_crease_sheet(const Scene& scene, double snap = 0);

// A hash of what a crease sheet is built from (the pattern, holes and cuts, the creases with their
// assignments and angles, and the snap): two scenes with the same one build the same sheet.
std::uint64_t crease_sheet_source(const Scene& scene, double snap);

}  // namespace paperfold
