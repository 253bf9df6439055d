#include "editor/make_valid.h"

#include <algorithm>
#include <cmath>

#include "core/fold.h"
#include "core/sheet/cuts.h"
#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"
#include "editor/paper_drag.h"

namespace paperfold::editor {

ContourValidity contour_validity(const Scene& s) {
  ContourValidity v;
  const int n = int(s.pattern.size());
  if (int(s.contour.size()) != n) return v;
  // A cut's lips part: an outline edge it opens on is not one straight piece, and a chord across a
  // cut is longer on the sheet than its straight length (round the tip). Both are left out here.
  std::vector<char> mouth(n, 0);
  for (const CutPoints& c : cut_points(s))
    if (c.mouth_edge >= 0) mouth[c.mouth_edge] = 1;
  const auto across_a_cut = [&](const Vec2& a, const Vec2& b) {
    for (const Cut& c : s.cuts)
      for (size_t k = 0; k + 1 < c.pattern.size(); ++k)
        if (segments_intersect(a, b, c.pattern[k], c.pattern[k + 1], 0.0)) return true;
    return false;
  };
  for (int i = 0; i < n; ++i) {
    if (mouth[i]) continue;
    const int j = (i + 1) % n;
    const double l2 = (s.pattern[j] - s.pattern[i]).norm(), l3 = (s.contour[j] - s.contour[i]).norm();
    if (l2 > 0) v.max_edge_error = std::max(v.max_edge_error, std::abs(l3 - l2) / l2);
  }
  // A chord's length on the sheet is the shortest path inside the pattern: on a non-convex sheet a
  // chord across a notch may be longer in 3D than its straight pattern length. The straight length
  // is a lower bound, so only pairs stretched against it (and beyond the worst so far) need the path.
  const SheetDistance on_sheet(s.pattern);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double straight = (s.pattern[j] - s.pattern[i]).norm();
      if (straight <= 0) continue;
      const double l3 = (s.contour[j] - s.contour[i]).norm();
      if ((l3 - straight) / straight <= v.max_chord_stretch) continue;
      if (!s.cuts.empty() && ((j == i + 1 && mouth[i]) || (i == 0 && j == n - 1 && mouth[n - 1]) ||
                              across_a_cut(s.pattern[i], s.pattern[j])))
        continue;
      const double l2 = on_sheet.between_vertices(i, j);
      const double r = (l3 - l2) / l2;
      if (r > v.max_chord_stretch) {
        v.max_chord_stretch = r;
        v.worst_chord[0] = i;
        v.worst_chord[1] = j;
      }
    }
  return v;
}

MakeValidResult make_valid(const Scene& scene) {
  MakeValidResult out;
  const int n = int(scene.pattern.size());
  // A contour that is already valid is its own nearest: no chord (edges included) longer than in the
  // pattern by 0.5 %, no edge longer by 0.1 % or shorter by 1 % (a sampled curved border edge is a
  // little shorter than its pattern edge, as a chord of its arc).
  const Validation check = validate_scene(scene, scene.settings);
  if (!check.ok()) {
    out.errors = check.errors;
    return out;
  }
  if (!scene.cuts.empty()) {  // its hinges and distances are the outline's alone
    out.errors.push_back({Message::Severity::Error, "cuts_unsupported", "make valid does not move sheets with cuts yet", -1});
    return out;
  }
  double stretch = 0, shrink = 0;
  for (int i = 0; i < n; ++i) {
    const double l2 = (scene.pattern[(i + 1) % n] - scene.pattern[i]).norm();
    const double l3 = (scene.contour[(i + 1) % n] - scene.contour[i]).norm();
    stretch = std::max(stretch, (l3 - l2) / l2);
    shrink = std::max(shrink, (l2 - l3) / l2);
  }
  const ContourValidity v = contour_validity(scene);
  if (stretch <= 1e-3 && shrink <= 1e-2 && v.max_chord_stretch <= 5e-3) {
    out.ok = true;
    out.scene = scene;
    for (int i = 0; i < n; ++i) out.index_of_start.push_back(i);
    return out;
  }
  // The hinges: the straight folds the engine finds in this contour (they are where the sheet is
  // straight), laid on the flat pattern.
  FoldOptions o = straight_folds_only(scene.settings);
  o.check_self_intersections = false;  // only the folds are used
  const FoldResult R = fold(scene, o);
  if (!R.ok) {
    out.errors = R.errors;
    return out;
  }
  Scene flat = scene;
  for (int i = 0; i < n; ++i) flat.contour[i] = Vec3(scene.pattern[i].x(), scene.pattern[i].y(), 0);
  PaperDragOptions po;
  po.new_creases = 0;
  po.kicks = false;
  po.max_active_hinges = 96;  // enough to follow a 256-point cone; more costs cubically
  po.reach_weight = 1;
  po.damping = 1e-4;
  po.max_iterations = 80;
  po.max_frame_move = 0;
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  PaperDrag drag(flat, &R.tree, all, {}, po);
  std::vector<Vec2> p2(scene.pattern.begin(), scene.pattern.end());
  std::vector<Vec3> p3(scene.contour.begin(), scene.contour.end());
  const RigidFit fit = fit_rigid(p2, p3);  // the flat sheet placed as well as one rigid motion can
  drag.set_rigid(fit.rotation, fit.translation);
  PaperFrame F = drag.solve_targets(scene.contour);
  out.ok = true;
  out.scene = std::move(F.scene);
  out.scene.name = scene.name;
  out.index_of_start = std::move(F.index_of_start);
  out.inserted_after = std::move(F.inserted_after);
  for (int i = 0; i < n; ++i) {
    const double d = (out.scene.contour[out.index_of_start[i]] - scene.contour[i]).norm();
    if (d > out.max_move) out.max_move = d, out.max_move_point = i;
  }
  return out;
}

std::vector<Vec3> valid_contour(const Scene& scene) {
  const MakeValidResult mv = make_valid(scene);
  std::vector<Vec3> out;
  if (mv.ok)
    for (size_t i = 0; i < scene.contour.size(); ++i) out.push_back(mv.scene.contour[mv.index_of_start[i]]);
  return out;
}

}  // namespace paperfold::editor
