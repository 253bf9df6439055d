#include "editor/drag_run.h"

#include "core/sheet/pieces.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <set>

#include "core/fold.h"
#include "editor/gesture.h"
#include "editor/make_valid.h"

namespace paperfold::editor {
namespace {
Message refusal(const std::string& code, const std::string& text) { return {Message::Severity::Error, code, text, -1}; }

bool parse_mode(const std::string& name, DragMode& mode) {
  if (name == "paper") mode = DragMode::Paper;
  else if (name == "chain") mode = DragMode::Chain;
  else if (name == "free") mode = DragMode::Free;
  else return false;
  return true;
}
}  // namespace

std::vector<Message> check_drag_request(const DragRequest& r) {
  DragMode mode;
  if (!parse_mode(r.mode, mode)) return {refusal("bad_mode", "--mode takes paper, chain or free, not '" + r.mode + "'")};
  if (r.points.empty()) return {refusal("missing_point", "give the point to drag with --point I")};
  if (r.to.has_value() == r.by.has_value())
    return {refusal("missing_move", r.to ? "give one move: --to or --by, not both" : "give the move with --to=X,Y,Z or --by=DX,DY,DZ")};
  if (!(r.to ? *r.to : *r.by).allFinite()) return {refusal("bad_vector", std::string(r.to ? "--to" : "--by") + " must be finite")};
  if (r.steps < 1 || r.steps > 100000) return {refusal("bad_steps", "--steps must be in [1, 100000], not " + std::to_string(r.steps))};
  return {};
}

DragRun run_drag(const Scene& whole, const DragRequest& a) {
  DragRun run;
  run.errors = check_drag_request(a);
  if (!run.ok()) return run;
  // Another piece is dragged as the first (its points numbered from 0), then turned back into place.
  const int count = 1 + int(whole.pieces.size());
  if (a.piece < 0 || a.piece >= count)
    return run.errors = {refusal("bad_piece", "piece " + std::to_string(a.piece) + " is not a piece of this scene (0.." +
                                                  std::to_string(count - 1) + ")")},
           run;
  if (a.piece > 0 && !whole.cuts.empty())
    return run.errors = {refusal("cuts_unsupported", "the cuts are the first piece's, so only it is dragged")}, run;
  if (a.piece > 0) {
    DragRequest first = a;
    first.piece = 0;
    run = run_drag(rotate_pieces(whole, a.piece), first);
    if (run.ok()) run.scene = rotate_pieces(run.scene, count - a.piece);
    return run;
  }
  const Scene& scene = whole;
  DragMode mode = DragMode::Paper;
  parse_mode(a.mode, mode);
  const int n = int(scene.pattern.size());
  const std::set<int> pins(a.pins.begin(), a.pins.end());
  auto not_a_point = [&](const char* flag, int i) {
    return refusal("bad_index", std::string(flag) + " " + std::to_string(i) + " is not a contour point (0.." + std::to_string(n - 1) + ")");
  };
  for (int i : a.points)
    if (i < 0 || i >= n) return run.errors = {not_a_point("--point", i)}, run;
  for (int i : a.pins)
    if (i < 0 || i >= n) return run.errors = {not_a_point("--pin", i)}, run;
  for (int i : a.points)
    if (pins.count(i)) return run.errors = {refusal("pinned_and_grabbed", "point " + std::to_string(i) + " is both pinned and grabbed")}, run;
  std::vector<int> grabbed;
  for (int i : a.points)
    if (std::find(grabbed.begin(), grabbed.end(), i) == grabbed.end()) grabbed.push_back(i);

  // The sheet a paper drag moves is the scene's fold, as in the studio.
  FoldOptions base_options = scene.settings;
  base_options.check_self_intersections = false;  // only the tree is used
  const FoldResult base = fold(scene, base_options);
  if (!base.ok) return run.errors = base.errors, run;
  if (const Message m = drag_refusal(scene, base.crease_pattern.solved); !m.code.empty()) return run.errors = {m}, run;
  std::vector<double> ms;
  std::vector<int> idx, inserted_after;
  run.mode = a.mode;
  // The gesture at press: where the points are as the drag sees them (a crease pattern's folded state).
  DragGesture g = DragGesture::press_sheet(scene, &base.tree, grabbed, grabbed[0], pins, mode, {}, Vec3::UnitZ(),
                                           base.crease_pattern.solved ? &base.crease_pattern.state : nullptr);
  const std::vector<Vec3> at_press = g.start_positions();
  const Vec3 offset = a.by ? *a.by : Vec3(*a.to - at_press[grabbed[0]]);
  run.crease_drag = g.crease_drag();
  run.made_valid = mode == DragMode::Paper && offset.norm() == 0 && !run.crease_drag;
  run.steps = run.made_valid ? 0 : a.steps;
  if (run.made_valid) {
    const auto t0 = std::chrono::steady_clock::now();
    MakeValidResult mv = make_valid(scene);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!mv.ok) return run.errors = mv.errors, run;
    run.scene = std::move(mv.scene);
    idx = std::move(mv.index_of_start);
    inserted_after = std::move(mv.inserted_after);
  } else {
    for (int k = 1; k <= a.steps; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      g.move_by(offset * (double(k) / a.steps));
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    g.settle();  // the release, as in the studio
    run.scene = g.scene();
    idx = g.index_of_start();
    inserted_after = g.inserted_after();
  }
  for (int i = 0; i < n; ++i)
    if (run.made_valid || std::find(grabbed.begin(), grabbed.end(), i) == grabbed.end())
      run.max_move = std::max(run.max_move, (run.scene.contour[idx[i]] - at_press[i]).norm());
  const ContourValidity v = contour_validity(run.scene);
  std::sort(ms.begin(), ms.end());
  run.solve_ms = ms[ms.size() / 2];
  run.solve_ms_max = ms.back();
  run.reach_error = (run.scene.contour[idx[grabbed[0]]] - (at_press[grabbed[0]] + offset)).norm();
  run.max_edge_error = v.max_edge_error;
  run.max_chord_stretch = v.max_chord_stretch;
  std::vector<char> original(run.scene.pattern.size(), 0);
  for (int i = 0; i < n; ++i) original[idx[i]] = 1;
  for (size_t p = 0, k = 0; p < run.scene.pattern.size(); ++p)
    if (!original[p]) run.inserted.push_back({int(p), inserted_after[k++], run.scene.pattern[p]});
  return run;
}

std::string drag_report_json(const DragRun& run) {
  nlohmann::json r;
  r["mode"] = run.mode;
  r["steps"] = run.steps;
  r["made_valid"] = run.made_valid;
  r["crease_drag"] = run.crease_drag;
  r["solve_ms"] = run.solve_ms;
  r["solve_ms_max"] = run.solve_ms_max;
  r["reach_error"] = run.reach_error;
  r["max_edge_error"] = run.max_edge_error;
  r["max_chord_stretch"] = run.max_chord_stretch;
  r["max_move"] = run.max_move;
  r["points"] = run.scene.pattern.size();
  nlohmann::json inserted = nlohmann::json::array();
  for (const auto& p : run.inserted)
    inserted.push_back({{"index", p.index}, {"after", p.after}, {"pattern", {p.pattern.x(), p.pattern.y()}}});
  r["inserted"] = inserted;
  return r.dump(2) + "\n";
}

}  // namespace paperfold::editor
