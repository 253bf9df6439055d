// `paperfold drag SCENE --point I ... (--to=X,Y,Z | --by=DX,DY,DZ) [--pin K ...] [--mode M] [--steps N]
// -o OUT.json [--report R.json]`: exactly the studio's drag (editor::DragGesture) over N frames from
// press to release; writes the dragged scene with its settings unchanged and a JSON report.
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "core/fold.h"
#include "editor/gesture.h"
#include "editor/make_valid.h"
#include "io/files.h"
#include "io/mesh_formats.h"
#include "io/scene_json.h"

namespace paperfold::cli {
namespace {

int refuse(const std::string& code, const std::string& text) {
  std::cerr << "paperfold: error [" << code << "]: " << text << "\n";
  return 2;
}

// "X,Y,Z" -> a finite vector; the message when it is not one.
std::string parse_vector(const std::string& flag, const std::string& text, Vec3& v) {
  std::stringstream s(text);
  std::string part;
  int k = 0;
  while (std::getline(s, part, ',')) {
    if (k == 3) return flag + " takes three numbers X,Y,Z, not '" + text + "'";
    try {
      size_t used = 0;
      v[k] = std::stod(part, &used);
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      return flag + " takes three numbers X,Y,Z, not '" + text + "'";
    }
    ++k;
  }
  if (k != 3) return flag + " takes three numbers X,Y,Z, not '" + text + "'";
  if (!v.allFinite()) return flag + " must be finite, not '" + text + "'";
  return {};
}

}  // namespace

int run_drag(const DragArgs& a) {
  // Every argument is checked before the scene is read and before anything is written.
  editor::DragMode mode;
  if (a.mode == "paper") mode = editor::DragMode::Paper;
  else if (a.mode == "chain") mode = editor::DragMode::Chain;
  else if (a.mode == "free") mode = editor::DragMode::Free;
  else return refuse("bad_mode", "--mode takes paper, chain or free, not '" + a.mode + "'");
  if (a.points.empty()) return refuse("missing_point", "give the point to drag with --point I");
  if (a.to.empty() == a.by.empty())
    return refuse("missing_move", a.to.empty() ? "give the move with --to=X,Y,Z or --by=DX,DY,DZ"
                                               : "give one move: --to or --by, not both");
  Vec3 move;
  if (std::string e = parse_vector(a.to.empty() ? "--by" : "--to", a.to.empty() ? a.by : a.to, move); !e.empty())
    return refuse("bad_vector", e);
  if (a.steps < 1 || a.steps > 100000) return refuse("bad_steps", "--steps must be in [1, 100000], not " + std::to_string(a.steps));
  if (a.output.size() < 5 || a.output.compare(a.output.size() - 5, 5, ".json") != 0)
    return refuse("unknown_extension", "drag writes a scene .json, not '" + a.output + "'");

  io::SceneLoad L = io::load_any_scene(a.scene);
  for (const auto& m : L.warnings) std::cerr << "paperfold: warning [" << m.code << "]: " << m.text << "\n";
  if (!L.ok()) {
    for (const auto& m : L.errors) std::cerr << "paperfold: error [" << m.code << "]: " << m.text << "\n";
    return 2;
  }
  const Scene& scene = *L.scene;
  const int n = int(scene.pattern.size());
  std::set<int> pins(a.pins.begin(), a.pins.end());
  for (int i : a.points)
    if (i < 0 || i >= n) return refuse("bad_index", "--point " + std::to_string(i) + " is not a contour point (0.." + std::to_string(n - 1) + ")");
  for (int i : a.pins)
    if (i < 0 || i >= n) return refuse("bad_index", "--pin " + std::to_string(i) + " is not a contour point (0.." + std::to_string(n - 1) + ")");
  for (int i : a.points)
    if (pins.count(i)) return refuse("pinned_and_grabbed", "point " + std::to_string(i) + " is both pinned and grabbed");
  std::vector<int> grabbed;
  for (int i : a.points)
    if (std::find(grabbed.begin(), grabbed.end(), i) == grabbed.end()) grabbed.push_back(i);

  // The sheet a paper drag moves is the scene's fold, as in the studio.
  const FoldResult base = fold(scene, scene.settings);
  if (!base.ok) {
    for (const auto& m : base.errors) std::cerr << "paperfold: error [" << m.code << "]: " << m.text << "\n";
    return 2;
  }
  const Vec3 offset = a.to.empty() ? move : Vec3(move - scene.contour[grabbed[0]]);
  std::vector<double> ms;
  Scene out;
  std::vector<int> idx, inserted_after;
  if (mode == editor::DragMode::Paper && offset.norm() == 0) {
    // A zero move in paper mode is "make valid": the contour of the nearest simple sheet.
    const auto t0 = std::chrono::steady_clock::now();
    editor::MakeValidResult mv = editor::make_valid(scene);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!mv.ok) {
      for (const auto& m : mv.errors) std::cerr << "paperfold: error [" << m.code << "]: " << m.text << "\n";
      return 2;
    }
    out = std::move(mv.scene);
    idx = std::move(mv.index_of_start);
    inserted_after = std::move(mv.inserted_after);
  } else {
    editor::DragGesture g = editor::DragGesture::press_sheet(scene, &base.tree, grabbed, grabbed[0], pins, mode);
    for (int k = 1; k <= a.steps; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      g.move_by(offset * (double(k) / a.steps));
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    g.settle();  // the release, as in the studio
    out = g.scene();
    idx = g.index_of_start();
    inserted_after = g.inserted_after();
  }
  double max_move = 0;
  const bool made_valid = mode == editor::DragMode::Paper && offset.norm() == 0;
  for (int i = 0; i < n; ++i)
    if (made_valid || std::find(grabbed.begin(), grabbed.end(), i) == grabbed.end())
      max_move = std::max(max_move, (out.contour[idx[i]] - scene.contour[i]).norm());
  const auto v = editor::contour_validity(out);
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  nlohmann::json r;
  r["mode"] = a.mode;
  r["steps"] = made_valid ? 0 : a.steps;
  r["made_valid"] = made_valid;
  r["solve_ms"] = sorted[sorted.size() / 2];
  r["solve_ms_max"] = sorted.back();
  r["reach_error"] = (out.contour[idx[grabbed[0]]] - (scene.contour[grabbed[0]] + offset)).norm();
  r["max_edge_error"] = v.max_edge_error;
  r["max_chord_stretch"] = v.max_chord_stretch;
  r["max_move"] = max_move;
  r["points"] = out.pattern.size();
  nlohmann::json inserted = nlohmann::json::array();
  std::vector<char> original(out.pattern.size(), 0);
  for (int i = 0; i < n; ++i) original[idx[i]] = 1;
  for (size_t p = 0, k = 0; p < out.pattern.size(); ++p) {
    if (original[p]) continue;
    inserted.push_back({{"index", p}, {"after", inserted_after[k++]}, {"pattern", {out.pattern[p].x(), out.pattern[p].y()}}});
  }
  r["inserted"] = inserted;
  const std::string report = r.dump(2) + "\n";
  if (std::string e = io::save_scene_file(a.output, out); !e.empty()) {
    std::cerr << "paperfold: error [write_failed]: " << e << "\n";
    return 1;
  }
  if (a.report.empty() || a.report == "-") {
    std::cout << report;
  } else if (std::string e = io::write_file_atomic(a.report, report); !e.empty()) {
    std::cerr << "paperfold: error [write_failed]: " << e << "\n";
    return 1;
  }
  return 0;
}

}  // namespace paperfold::cli
