// A whole drag from press to release without a window: what `paperfold drag` and the Python module's
// `drag` run. The request is checked first (every problem a Message with the CLI's code), then the
// studio's gesture (DragGesture) moves the grabbed points over `steps` frames and settles.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/sheet/scene.h"
#include "core/sheet/types.h"

namespace paperfold::editor {

struct DragRequest {
  std::vector<int> points;          // contour points to drag (the first one reaches `to`)
  std::vector<int> pins;            // contour points that stay
  std::optional<Vec3> to, by;       // exactly one: the first point's target, or the move of all
  std::string mode = "paper";       // paper, chain or free
  int steps = 20;                   // frames from press to release
  int piece = 0;                    // of a scene of several pieces: 0 its own outline, K its pieces[K-1]
};

// A point the drag added to the pattern (paper mode): its index in the new scene, the start point whose
// edge it splits, its pattern position.
struct InsertedPoint {
  int index = -1, after = -1;
  Vec2 pattern = Vec2::Zero();
};

struct DragRun {
  std::vector<Message> errors;  // the request or the scene was refused; nothing else is set
  Scene scene;                  // the dragged scene, settings unchanged
  std::string mode;
  int steps = 0;
  bool made_valid = false;      // a zero move in paper mode: the nearest contour a simple sheet has
  bool crease_drag = false;     // paper mode on creases meeting inside: rigid origami (editor/crease_drag)
  double solve_ms = 0, solve_ms_max = 0;  // median and largest time per frame
  double reach_error = 0;       // first grabbed point to its target, scene units
  double max_edge_error = 0, max_chord_stretch = 0;  // contour_validity of the result
  double max_move = 0;          // largest move of a point that was not grabbed
  std::vector<InsertedPoint> inserted;
  bool ok() const { return errors.empty(); }
};

// Problems with the request alone (mode, points, move, steps), before any scene is read.
std::vector<Message> check_drag_request(const DragRequest& request);
DragRun run_drag(const Scene& scene, const DragRequest& request);
// The report of `paperfold drag` (JSON, the keys in DragRun's order).
std::string drag_report_json(const DragRun& run);

}  // namespace paperfold::editor
