// One drag gesture, GL-free: press (what was hit, in which view, on which drag plane), move (the new
// target, with an axis constraint if one is held), release (the edit command to push). The studio turns
// window events into rays and calls it once per frame; `paperfold drag` and the tests call it directly.
#pragma once
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "core/sheet/scene.h"
#include "core/method/subdivision.h"
#include "editor/crease_drag.h"
#include "editor/editor.h"
#include "editor/paper_drag.h"

namespace paperfold::editor {

// Why a drag in the sheet view cannot move this scene yet (empty when it can): a sheet with cuts and
// no creases (its lips would not follow the outline: `cuts_unsupported`; with creases the crease drag
// moves the lips with their facets), or a crease pattern of several pieces (the
// crease drag moves one sheet: `pieces_unsupported`). `crease_pattern`: the scene folds by the crease
// solver.
Message drag_refusal(const Scene& scene, bool crease_pattern);


struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
};

class DragGesture {
 public:
  enum class View { Pattern, Sheet };

  // Press on contour point `hit` of the 3D view; `grabbed` (the selection, holding `hit`) moves. The
  // drag plane passes through the hit point with normal `plane_normal` (the view direction); `ray` is
  // the mouse ray at press. `tree` is the fold of `scene` (the sheet a paper drag moves); null folds it.
  // A paper drag of a sheet whose creases meet inside it is a crease drag (editor/crease_drag), which
  // starts from `crease_state` (the solved state of an unfolded crease pattern on screen) when given.
  static DragGesture press_sheet(const Scene& scene, const SubdivisionTree* tree, std::vector<int> grabbed, int hit,
                                 std::set<int> pinned, DragMode mode, const Ray& ray = {},
                                 const Vec3& plane_normal = Vec3::UnitZ(), const CreaseState* crease_state = nullptr);
  // Press on pattern point `hit` of the 2D view at pattern position `at`.
  static DragGesture press_pattern(const Scene& scene, std::vector<int> grabbed, const Vec2& at);
  // Press on anchor k: in the sheet view its 3D position follows the mouse on the drag plane (in every
  // mode: the sheet refolds through it); in the pattern view its pattern position does.
  static DragGesture press_anchor_sheet(const Scene& scene, int k, const Ray& ray, const Vec3& plane_normal);
  static DragGesture press_anchor_pattern(const Scene& scene, int k, const Vec2& at);
  int anchor() const { return anchor_; }  // the anchor dragged, -1 for contour points

  // Sheet view: the mouse ray; `axis` 0, 1 or 2 keeps the move along x, y or z. True when the scene changed.
  bool move(const Ray& ray, int axis = -1);
  // Sheet view: the grabbed points' offset from where they were at press.
  bool move_by(const Vec3& offset);
  // Pattern view: the mouse's pattern position.
  bool move_to(const Vec2& at);
  // On release: a paper drag that was held back in a frame (no point moves more than a few times the
  // hand's move per frame) finishes the way to the last target, at most `frames` more solves.
  bool settle(int frames = 30);

  View view() const { return view_; }
  DragMode mode() const { return mode_; }
  const Scene& start() const { return start_; }
  const Scene& scene() const { return scene_; }
  const std::vector<int>& grabbed() const { return grabbed_; }
  // Start point i is point index_of_start()[i] of scene(): a paper drag inserts the points where turned
  // hinges meet the border, between their neighbours.
  const std::vector<int>& index_of_start() const { return index_; }
  const std::vector<int>& inserted_after() const { return inserted_after_; }
  const Vec3& offset() const { return offset_; }
  // Where the start's contour points are as the drag sees them: the folded state for a crease drag
  // (an unfolded crease pattern's contour is flat), else the start's contour.
  const std::vector<Vec3>& start_positions() const { return crease_ ? crease_->start_positions() : start_.contour; }
  bool crease_drag() const { return bool(crease_); }
  double reach_error() const { return reach_error_; }  // first grabbed point from its target (paper mode)
  // The command that turns start() into scene(); empty() when nothing changed.
  EditCommand release(const std::string& label) const { return diff_command(label, start_, scene_); }

 private:
  DragGesture() = default;
  View view_ = View::Sheet;
  DragMode mode_ = DragMode::Paper;
  Scene start_, scene_;
  std::vector<int> grabbed_, index_, inserted_after_;
  Vec3 plane_point_ = Vec3::Zero(), plane_normal_ = Vec3::UnitZ(), start_hit_ = Vec3::Zero(), offset_ = Vec3::Zero();
  Vec2 start_at_ = Vec2::Zero();
  double reach_error_ = 0;
  bool limited_ = false;
  int anchor_ = -1;
  std::shared_ptr<ContourDrag> chain_;  // chain and free modes
  std::shared_ptr<PaperDrag> paper_;    // paper mode
  std::shared_ptr<CreaseDrag> crease_;  // paper mode, creases meeting inside the sheet
};

}  // namespace paperfold::editor
