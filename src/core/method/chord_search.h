// The recursion's chord searches on one region (paper §3.1). A region is loaded once; then its
// straight chords (those that keep their pattern length, vertex to vertex or from a vertex to a point
// inside a contour edge) and its least compressed chord are searched on it. A chord is a candidate
// only when its segment runs inside the region, touching the border only at its ends.
#pragma once
#include <optional>
#include <vector>

#include "core/method/subdivision_memo.h"
#include "core/sheet/options.h"
#include "core/sheet/polygon.h"
#include "core/sheet/types.h"
#include "core/tree/tree.h"

namespace paperfold {

class RegionChords {
 public:
  static constexpr int kShaving = 8;  // a chord with fewer than 1/8 of the region's points on a side shaves it

  // spacing: the outline's mean point spacing; tol: lengths below it are zero in the chord tests.
  RegionChords(const FoldOptions& options, double spacing, double tol) : opt_(options), spacing_(spacing), tol_(tol) {}

  // Loads region R of tree T: its border's pattern and 3D points, in the region's order.
  void load(const SubdivisionTree& T, const Region& R);

  const std::vector<Vec2>& P2() const { return P2_; }
  const std::vector<Vec3>& P3() const { return P3_; }
  double area2() const { return prefix_.back(); }  // twice the region's area (positive: counterclockwise)

  // The most balanced vertex chord within length_tolerance, then the most exact.
  std::optional<StraightChord> vertex_chord() const;
  // The most balanced chord from a vertex to a point inside one of the contour edges (on_contour per
  // boundary edge) within length_tolerance, with at least min_balance points on its smaller side.
  std::optional<StraightChord> edge_chord(const std::vector<char>& on_contour, int min_balance) const;
  // The least compressed vertex chord (never a stretched one) that splits the region into comparable
  // parts and cuts off no sliver.
  std::optional<StraightChord> least_compressed() const;

  Vec2 end2(const BorderEnd& e) const;  // a chord end's pattern point
  Vec3 end3(const BorderEnd& e) const;  // ... and its 3D point
  int balance(const BorderEnd& a, const BorderEnd& b) const;  // points on the smaller side

 private:
  static constexpr double kSliver = 0.05;     // smallest side area / chord length² for an inexact split
  static constexpr double kClearance = 0.003;  // least distance / chord length from a chord to a concave corner
  static constexpr int kIndexedRegion = 64;    // non-convex regions this large index their edges (core/sheet/polygon.h)
  static constexpr int kFullSearch = 256;      // larger regions search their vertex chords sparsely first
  static constexpr int kRefusers = 2;          // edges remembered per vertex for refusing its chords
  static constexpr int kRefuserReach = 3;      // ... each tried with this many neighbours on either side

  const FoldOptions& opt_;
  double spacing_ = 1;
  double tol_ = 0;
  std::vector<Vec2> P2_;
  std::vector<Vec3> P3_;
  std::vector<double> prefix_{0.0};  // prefix_[k] = Σ_{q<k} cross(P2[q], P2[q+1]) (cyclic, prefix_[m] closes)
  bool convex_ = true;               // the region is convex: a chord is inside when both sides have area
  std::optional<BorderIndex> index_;  // a large non-convex region's edges, for the inside tests
  mutable std::vector<int> refused_by_;  // per boundary vertex: the edges that refused its last chords

  double chain(int i, int k) const;
  double side_area2(const BorderEnd& a, const BorderEnd& b) const;
  bool inside_chord(const BorderEnd& a, const BorderEnd& b, double area2) const;
  bool opens_inward(const BorderEnd& e, const Vec2& d) const;
  int side_count(const BorderEnd& a, const BorderEnd& b) const;
  std::optional<StraightChord> vertex_chord_among(int stride, double area2) const;
  std::optional<StraightChord> around(const StraightChord& c, int stride, double area2) const;
};

}  // namespace paperfold
