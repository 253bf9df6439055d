// The paper drag of a crease pattern: a sheet whose creases meet inside it moves as rigid origami.
// Its facets stay flat and every edge keeps its length, its creases turn freely from their current
// angles, the grabbed points are pulled toward their targets, and the rest moves as little as it can
// (the crease solver's drag, core/creases/crease_solver). No crease is ever added across a facet.
// Each frame is the sheet's folded frame: contour = the moved border (crease ends on the border are
// contour points), anchors = the moved crease points inside, creases = the sheet's creases.
#pragma once
#include <memory>
#include <set>
#include <vector>

#include "core/creases/crease_sheet.h"
#include "core/creases/crease_solver.h"
#include "core/sheet/scene.h"
#include "editor/paper_drag.h"

namespace paperfold::editor {

// True when a paper drag of `scene` is a crease drag: an unfolded crease pattern (the crease solver
// folds it), or a scene whose creases meet inside the sheet and whose anchors place every crease
// point (a folded frame).
bool is_crease_drag_scene(const Scene& scene);

class CreaseDrag {
 public:
  // Null when `scene` is not a crease drag scene (see is_crease_drag_scene) or cannot be placed.
  // `state`: the solved state of an unfolded crease pattern (the fold on screen); without it the
  // pattern is folded here, to its fold amount.
  static std::shared_ptr<CreaseDrag> make(const Scene& scene, const CreaseState* state, std::vector<int> grabbed,
                                          std::set<int> pinned, CreaseDragOptions options = {});
  // The grabbed points moved by `offset` from their press positions; warm-starts from the last frame.
  PaperFrame solve(const Vec3& offset);
  // Each grabbed point toward its own target (in the order of `grabbed`).
  PaperFrame solve_targets(const std::vector<Vec3>& targets);
  // Where the scene's contour points are at press time (the folded state, not the flat pattern).
  const std::vector<Vec3>& start_positions() const { return start_positions_; }
  const CreaseSolveReport& report() const { return report_; }

 private:
  CreaseDrag() = default;
  Scene scene_;
  CreaseSheet sheet_;
  CreaseState state_;
  CreaseDragOptions options_;
  std::shared_ptr<CreaseDragWorkspace> workspace_ = make_crease_drag_workspace();  // kept from frame to frame
  std::vector<int> grabbed_;            // scene contour points
  std::vector<int> grabbed_vertex_;     // their sheet vertices
  std::vector<CreaseGoal> pins_;
  std::vector<int> vertex_of_point_;    // scene contour point -> sheet vertex
  std::vector<int> index_of_start_;     // scene contour point -> folded frame contour point
  std::vector<int> inserted_after_;     // per frame contour point not in the scene: the scene point before it
  std::vector<Vec3> start_positions_;
  CreaseSolveReport report_;
  double diagonal_ = 1;
  double last_reach_ = 1e300;  // the last frame's reach error
};

}  // namespace paperfold::editor
