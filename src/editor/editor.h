// The GL-free interaction model of the studio: picking, selection, drag solvers and undo/redo.
#pragma once
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold::editor {

// Nearest point to `mouse` within `radius` pixels (screen positions given), or -1.
int pick_point(const std::vector<Vec2>& screen, const Vec2& mouse, double radius);
// Points inside the screen rectangle spanned by a and b.
std::vector<int> box_select(const std::vector<Vec2>& screen, const Vec2& a, const Vec2& b);

struct Selection {
  std::set<int> points;
  void click(int point, bool shift);  // shift toggles; plain click selects only that point
  void clear() { points.clear(); }
  bool contains(int p) const { return points.count(p) > 0; }
};

// Paper: hinged isometric moves of the sheet (editor/paper_drag.h). Chain: the contour as an
// inextensible closed chain (neighbours follow, chords may stretch). Free: only the grabbed points move.
enum class DragMode { Paper = 0, Chain = 1, Free = 2 };
const char* to_string(DragMode m);

// Projection solver for the inextensible closed chain (the contour keeps every edge at its pattern
// length): grabbed points go to their targets, pinned points stay, the others move as little as the
// constraints need. FABRIK passes on each arc between fixed points, at most `iterations` per arc.
// Returns the largest remaining
// relative edge-length error.
double solve_inextensible(std::vector<Vec3>& contour, const std::vector<double>& rest,
                          const std::vector<char>& fixed, int iterations = 60);

// Per-edge pattern lengths of a scene's contour (edge i: point i -> i+1).
std::vector<double> pattern_edge_lengths(const Scene& scene);

// Contour edges whose 3D length differs from the pattern length by more than `tolerance` (relative).
std::vector<int> mismatched_edges(const Scene& scene, double tolerance);

// Undo as commands: each edit stores the points it changed, before and after; an edit that changes the
// number of points (a paper drag inserts crease ends) stores both point lists whole.
struct EditCommand {
  std::string label;
  bool whole = false;  // pattern_* and contour_* are the whole lists, ids is empty
  std::vector<int> ids;
  std::vector<Vec2> pattern_before, pattern_after;
  std::vector<Vec3> contour_before, contour_after;
  bool anchors = false;  // the scene's anchors changed (they turn with a paper drag, or were dragged)
  std::vector<Anchor> anchors_before, anchors_after;
  bool holes = false;  // the holes' contours changed (they turn with a paper drag)
  std::vector<Hole> holes_before, holes_after;
  bool cuts = false;  // the cuts' lips changed (they turn with a paper drag)
  std::vector<Cut> cuts_before, cuts_after;
  bool pieces = false;  // the further pieces changed (a file's, opened over this scene)
  std::vector<Piece> pieces_before, pieces_after;
  bool creases = false;  // the scene's creases changed (a crease drag's frame has the sheet's own)
  std::vector<Crease> creases_before, creases_after;
  bool keyframes = false;  // a key was set, replaced or deleted
  std::vector<Keyframe> keyframes_before, keyframes_after;
  bool fold_amount = false;  // a crease pattern's fold amount moved (settings.fold_amount)
  double fold_amount_before = 0, fold_amount_after = 0;
  bool empty() const {
    return !whole && ids.empty() && !anchors && !holes && !cuts && !pieces && !creases && !keyframes && !fold_amount;
  }
};

// Builds the command that turns `before` into `after` (points that differ only, or whole lists when the
// counts differ). empty() when they are equal.
EditCommand diff_command(const std::string& label, const Scene& before, const Scene& after);

class History {
 public:
  void push(EditCommand c);  // drops the redo tail
  bool undo(Scene& scene);
  bool redo(Scene& scene);
  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ < commands_.size(); }
  size_t size() const { return commands_.size(); }
  size_t cursor() const { return cursor_; }  // commands applied: the state after the cursor-th edit
  const EditCommand* last() const { return cursor_ ? &commands_[cursor_ - 1] : nullptr; }

 private:
  std::vector<EditCommand> commands_;
  size_t cursor_ = 0;
};

// The chain and free drags: start from the scene at press time, move the grabbed points by a 3D offset
// (contour) or 2D offset (pattern) and, in chain mode, solves for the rest (the paper mode is PaperDrag).
class ContourDrag {
 public:
  ContourDrag(const Scene& start, std::vector<int> grabbed, DragMode mode, std::set<int> pinned);
  // Scene for the grabbed points moved by `offset` from where they were at press time.
  Scene moved(const Vec3& offset) const;
  const Scene& start() const { return start_; }
  const std::vector<int>& grabbed() const { return grabbed_; }

 private:
  Scene start_;
  std::vector<int> grabbed_;
  DragMode mode_;
  std::set<int> pinned_;
  std::vector<double> rest_;
};

// Pattern-point drag (2D view): grabbed pattern points move by `offset`.
Scene move_pattern(const Scene& start, const std::vector<int>& grabbed, const Vec2& offset);

// Subdivision level step-through: clamps and steps within [0, depth].
struct LevelStepper {
  int depth = 0;
  int level = 0;  // shown level; == depth means the full mesh
  bool playing = false;
  double accumulator = 0;
  void set_depth(int d);
  void next() { level = level < depth ? level + 1 : depth; }
  void previous() { level = level > 0 ? level - 1 : 0; }
  // Advances while playing, one level per `period` seconds, looping to 0 after the last.
  void tick(double dt, double period = 0.6);
};

}  // namespace paperfold::editor
