// `paperfold drag SCENE --point I ... (--to=X,Y,Z | --by=DX,DY,DZ) [--pin K ...] [--mode M] [--steps N]
// [--piece P] -o OUT.json [--report R.json]`: exactly the studio's drag (editor::DragGesture) over N frames from
// press to release; writes the dragged scene with its settings unchanged and a JSON report.
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "editor/drag_run.h"
#include "io/files.h"
#include "io/mesh_formats.h"  // load_any_scene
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
  editor::DragRequest request;
  request.points = a.points;
  request.pins = a.pins;
  request.mode = a.mode;
  request.steps = a.steps;
  request.piece = a.piece;
  if (a.to.empty() != a.by.empty()) {
    const bool to = !a.to.empty();
    Vec3 move;
    if (std::string e = parse_vector(to ? "--to" : "--by", to ? a.to : a.by, move); !e.empty()) return refuse("bad_vector", e);
    (to ? request.to : request.by) = move;
  } else if (!a.to.empty()) {
    request.to = request.by = Vec3::Zero();  // both given: refused as such below
  }
  if (auto problems = editor::check_drag_request(request); !problems.empty()) return refuse(problems[0].code, problems[0].text);
  if (a.output.size() < 5 || a.output.compare(a.output.size() - 5, 5, ".json") != 0)
    return refuse("unknown_extension", "drag writes a scene .json, not '" + a.output + "'");

  io::SceneLoad L = io::load_any_scene(a.scene);
  for (const auto& m : L.warnings) std::cerr << "paperfold: warning [" << m.code << "]: " << m.text << "\n";
  if (!L.ok()) {
    for (const auto& m : L.errors) std::cerr << "paperfold: error [" << m.code << "]: " << m.text << "\n";
    return 2;
  }
  const editor::DragRun run = editor::run_drag(*L.scene, request);
  if (!run.ok()) {
    for (const auto& m : run.errors) std::cerr << "paperfold: error [" << m.code << "]: " << m.text << "\n";
    return 2;
  }
  const std::string report = editor::drag_report_json(run);
  if (std::string e = io::save_scene_file(a.output, run.scene); !e.empty()) {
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
