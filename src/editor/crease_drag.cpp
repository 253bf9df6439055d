#include "editor/crease_drag.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/creases/crease_pattern.h"

namespace paperfold::editor {
namespace {

double pattern_diagonal(const Scene& scene) {
  Eigen::AlignedBox2d box;
  for (const Vec2& p : scene.pattern) box.extend(p);
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

CreaseSheet sheet_of(const Scene& scene) {
  return build_crease_sheet(scene, scene.settings.crease_vertex_tolerance * pattern_diagonal(scene));
}

// A cut sheet's folded frame places every point by its contour, lips and anchors (a crease drag's
// frame): its creases fold only as the crease sheet, so it drags as one too.
bool places_its_points(const Scene& scene) {
  return is_unfolded_crease_pattern(scene) || !scene.anchors.empty() || !scene.cuts.empty();
}

// An unfolded crease pattern is the crease solver's whatever its creases (the fold on screen is its
// state); a placed scene is a crease drag's only where creases meet inside (border-to-border creases
// alone are the hinge drag's).
bool drags_as_creases(const Scene& scene, const CreaseSheet& sheet) {
  return sheet.ok() && (is_unfolded_crease_pattern(scene) || sheet.interior_vertices > 0 || !scene.cuts.empty());
}

}  // namespace

bool is_crease_drag_scene(const Scene& scene) {
  if (scene.creases.empty() || scene.settings.ignore_creases || !places_its_points(scene)) return false;
  return drags_as_creases(scene, sheet_of(scene));
}

std::shared_ptr<CreaseDrag> CreaseDrag::make(const Scene& scene, const CreaseState* state, std::vector<int> grabbed,
                                             std::set<int> pinned, CreaseDragOptions options) {
  if (scene.creases.empty() || scene.settings.ignore_creases || !places_its_points(scene) || grabbed.empty()) return nullptr;
  std::shared_ptr<CreaseDrag> d(new CreaseDrag());
  d->scene_ = scene;
  d->sheet_ = sheet_of(scene);
  const CreaseSheet& C = d->sheet_;
  if (!drags_as_creases(scene, C)) return nullptr;
  // The state at press: the fold on screen, the pattern folded here, or the frame's own placement.
  if (is_unfolded_crease_pattern(scene)) {
    if (state && state->position.size() == C.pattern.size() && state->angle.size() == C.hinges.size()) {
      d->state_ = *state;
    } else {
      const CreasePatternFold F = fold_crease_pattern(scene, scene.settings);
      if (!F.errors.empty()) return nullptr;
      d->state_ = F.state;
    }
  } else if (!state_of_frame(scene, C, 1e-9 * std::max(1e-300, pattern_diagonal(scene)), d->state_)) {
    return nullptr;
  }
  const int n = int(scene.pattern.size());
  d->vertex_of_point_.assign(n, -1);
  for (size_t v = 0; v < C.pattern.size(); ++v)
    if (C.scene_point[v] >= 0 && C.scene_point[v] < n && d->vertex_of_point_[C.scene_point[v]] < 0)
      d->vertex_of_point_[C.scene_point[v]] = int(v);
  for (int p = 0; p < n; ++p)
    if (d->vertex_of_point_[p] < 0) return nullptr;  // a contour point merged away
  d->start_positions_.resize(n);
  for (int p = 0; p < n; ++p) d->start_positions_[p] = d->state_.position[d->vertex_of_point_[p]];
  // Scene points in the folded frame's contour, and the frame's points between them.
  const std::vector<int> loop = frame_loop(scene, C);
  std::vector<int> frame_of_vertex(C.pattern.size(), -1);
  for (size_t k = 0; k < loop.size(); ++k) frame_of_vertex[loop[k]] = int(k);
  d->index_of_start_.resize(n);
  for (int p = 0; p < n; ++p) d->index_of_start_[p] = frame_of_vertex[d->vertex_of_point_[p]];
  int before = 0;
  for (int v : loop) {
    const int p = C.scene_point[v];
    if (p >= 0 && p < n) before = p;
    else d->inserted_after_.push_back(before);
  }
  // Goals: the grabbed points (weight 1) and the pinned ones (held hard where they are).
  d->grabbed_ = std::move(grabbed);
  std::vector<char> grabbed_vertex(C.pattern.size(), 0);
  for (int p : d->grabbed_) {
    if (p < 0 || p >= n) return nullptr;
    d->grabbed_vertex_.push_back(d->vertex_of_point_[p]);
    grabbed_vertex[d->vertex_of_point_[p]] = 1;
  }
  for (int p : pinned)
    if (p >= 0 && p < n && !grabbed_vertex[d->vertex_of_point_[p]])
      d->pins_.push_back({d->vertex_of_point_[p], d->start_positions_[p], 30.0});
  // Nothing pinned: the facet nearest the centre that holds no grabbed point stays, so that a pull
  // folds or unfolds the sheet instead of carrying it away.
  options.hold_triangle = d->pins_.empty() ? centre_triangle(C, grabbed_vertex) : -1;
  d->options_ = options;
  d->diagonal_ = pattern_diagonal(scene);
  return d;
}

PaperFrame CreaseDrag::solve(const Vec3& offset) {
  std::vector<Vec3> targets;
  for (int p : grabbed_) targets.push_back(start_positions_[p] + offset);
  return solve_targets(targets);
}

PaperFrame CreaseDrag::solve_targets(const std::vector<Vec3>& targets) {
  std::vector<CreaseGoal> goals;
  for (size_t k = 0; k < grabbed_vertex_.size() && k < targets.size(); ++k)
    goals.push_back({grabbed_vertex_[k], targets[k], 1.0});
  goals.insert(goals.end(), pins_.begin(), pins_.end());
  CreaseState next = state_;
  const CreaseSolveReport R = drag_crease_sheet(sheet_, next, goals, options_, workspace_.get());
  // A frame whose solve failed keeps the last good state.
  const bool finite = std::all_of(next.position.begin(), next.position.end(), [](const Vec3& x) { return x.allFinite(); });
  if (finite && R.max_edge_error <= 1e-6) state_ = std::move(next), report_ = R;
  PaperFrame f;
  f.scene = folded_frame(scene_, sheet_, state_);
  f.index_of_start = index_of_start_;
  f.inserted_after = inserted_after_;
  if (!grabbed_vertex_.empty() && !targets.empty()) f.reach_error = (state_.position[grabbed_vertex_[0]] - targets[0]).norm();
  // Each frame holds every point back a little (the least motion), so it goes most of the way; held
  // at one target, the frames go on while they still gain (the release settles them).
  f.limited = f.reach_error < last_reach_ - 1e-7 * diagonal_;
  last_reach_ = f.reach_error;
  return f;
}

}  // namespace paperfold::editor
