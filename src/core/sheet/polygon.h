// Simple polygons of the pattern plane, convex or not: which segments lie inside, and distances
// measured inside the sheet (the shortest path that stays on the paper). Pure geometry, no CGAL.
#pragma once
#include <memory>
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

// Distance from p to the segment a-b; `t`, when given, gets the share along it of the nearest point.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b, double* t = nullptr);

// True when every turn of the closed polygon goes the same way, a point off its neighbours' line by
// at most `tol` (a length) counting as collinear. Either orientation.
bool is_convex_polygon(const std::vector<Vec2>& poly, double tol);

// +1 strictly inside, -1 strictly outside, 0 within `tol` of the border. Either orientation.
int point_in_polygon(const std::vector<Vec2>& poly, const Vec2& p, double tol);

// Whether the segment a-b runs through the polygon's interior, touching the border only at its two
// ends (which are border points). A segment along an edge, through a border vertex or out of the
// sheet is not inside. `tol` is a length (relative tolerances multiply the pattern's size). With
// `clearance` > 0, a concave corner over the segment's middle (beyond `clearance` of its length from
// either end) must also be at least `clearance` × its length away from it: a fold grazing a concave
// corner would leave a nearly flat triangle, whose 3D shape its edge lengths barely fix.
bool segment_inside(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, double tol, double clearance = 0);

// Whether the segment a-b touches or crosses the polygon's border anywhere but at its two ends (a
// border vertex on it, or an edge across it).
bool segment_meets_border(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, double tol);

// Whether the segment a-b stays on the closed sheet (interior or border): the test of a straight
// piece of a shortest path, which may run along edges and through reflex corners.
bool segment_on_sheet(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b, double tol);

// The same answers as point_in_polygon and segment_inside, from an R-tree over the polygon's edges
// (Boost.Geometry's, packed once): each query visits the edges near it, not all n. The recursion asks
// them of one large region thousands of times, so a non-convex sheet folds as fast as a convex one.
class BorderIndex {
 public:
  explicit BorderIndex(const std::vector<Vec2>& poly);
  ~BorderIndex();
  BorderIndex(BorderIndex&&) noexcept;
  BorderIndex& operator=(BorderIndex&&) noexcept;
  int point_in_polygon(const Vec2& p, double tol) const;
  // With `refused_by`: the edge that refused the segment (it crosses or touches it, or its first
  // vertex is a concave corner too near), else -1. A nearby segment is often refused by the same
  // edge or one of its neighbours, which refuses() tests alone: the edges within `reach` of `edge`
  // along the border (true: one of them refuses a-b; false tells nothing).
  bool segment_inside(const Vec2& a, const Vec2& b, double tol, double clearance = 0, int* refused_by = nullptr) const;
  bool refuses(int edge, int reach, const Vec2& a, const Vec2& b, double tol, double clearance = 0) const;
  // segment_meets_border, by the index.
  bool meets_border(const Vec2& a, const Vec2& b, double tol) const;

 private:
  std::vector<Vec2> poly_;
  struct Tree;
  std::unique_ptr<Tree> tree_;
  friend struct IndexedEdges;
};

// Distances on the sheet between points of a simple polygon (on its border or inside): the length
// of the shortest path inside the polygon, which bends only at reflex corners. Equal to the straight
// distance on a convex pattern (then nothing is precomputed).
class SheetDistance {
 public:
  explicit SheetDistance(const std::vector<Vec2>& poly);
  bool convex() const { return reflex_.empty(); }
  // The straight distance when a-b stays on the sheet, else the path around the reflex corners.
  double operator()(const Vec2& a, const Vec2& b) const;
  // Same, for two polygon vertices (faster: their corner visibility is cached).
  double between_vertices(int i, int j) const;

 private:
  std::vector<Vec2> poly_;
  double tol_ = 0;
  std::vector<int> reflex_;                 // polygon vertex ids of the reflex corners
  std::vector<double> corner_dist_;         // r x r shortest paths between reflex corners
  mutable std::vector<std::vector<double>> vertex_to_corner_;  // per polygon vertex, lazily: to each corner
  std::vector<double> to_corners(const Vec2& p) const;          // straight where visible, else inf
  double via_corners(const std::vector<double>& da, const std::vector<double>& db) const;
};

}  // namespace paperfold
