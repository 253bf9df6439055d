#include "cli/commands.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "editor/paper_drag.h"
#include "editor/make_valid.h"
#include "io/files.h"
#include "io/image.h"
#include "io/mesh_formats.h"
#include "io/report.h"
#include "io/scene_json.h"

namespace paperfold::cli {


namespace {
// "paperfold: error [code]: text" — the bracketed code is the stable message class scripts can test.
void print_messages(const std::vector<Message>& ms, const char* severity) {
  for (const auto& m : ms)
    std::cerr << "paperfold: " << severity << (m.code.empty() ? "" : " [" + m.code + "]") << ": " << m.text << "\n";
}
}  // namespace

int emit_report(const std::string& path, const std::string& report, bool wrote_outputs) {
  if (path.empty() || path == "-") {
    if (path == "-" || !wrote_outputs) std::cout << report;
  } else if (std::string e = io::write_file_atomic(path, report); !e.empty()) {
    std::cerr << "paperfold: error [write_failed]: " << e << "\n";
    return 1;
  }
  return 0;
}

int run_fold(const FoldArgs& a) {
  Scene scene;
  if (a.scene.empty()) {
    scene = io::default_scene();
  } else {
    // --crease-vertex-tolerance also closes an SVG's border and snaps its crease ends as it is read.
    double vertex_tolerance = 0;
    if (a.overrides.count("crease_vertex_tolerance")) {
      FoldOptions probe;
      if (std::string bad = apply_option_texts(a.overrides, probe); !bad.empty()) {
        std::cerr << "paperfold: error [bad_option]: " << bad << "\n";
        return 2;
      }
      vertex_tolerance = probe.crease_vertex_tolerance;
    }
    io::SceneLoad L = io::load_any_scene(a.scene, vertex_tolerance);
    print_messages(L.warnings, "warning");
    if (!L.ok()) {
      print_messages(L.errors, "error");
      return 2;
    }
    scene = *L.scene;
  }
  FoldOptions options = scene.settings;
  if (std::string bad = apply_option_texts(a.overrides, options); !bad.empty()) {
    std::cerr << "paperfold: error [bad_option]: " << bad << "\n";
    return 2;
  }
  nlohmann::json made_valid;
  if (a.make_valid) {
    Scene s = scene;
    s.settings = options;
    editor::MakeValidResult mv = editor::make_valid(s);
    if (!mv.ok) {
      print_messages(mv.errors, "error");
      return 2;
    }
    made_valid = {{"max_move", mv.max_move}, {"max_move_point", mv.max_move_point},
                  {"inserted", mv.scene.pattern.size() - scene.pattern.size()}};
    scene.pattern = mv.scene.pattern;
    scene.contour = mv.scene.contour;
  }
  FoldResult R = fold(scene, options);
  if (!R.ok) {
    bool internal = false;
    for (const auto& e : R.errors) internal |= e.code == "internal";
    print_messages(R.errors, "error");
    return internal ? 1 : 2;
  }
  print_messages(R.warnings, "warning");
  if (a.level > R.depth) {
    std::cerr << "paperfold: warning: level " << a.level << " is beyond the depth " << R.depth
              << "; writing the full mesh\n";
  }
  const bool cut = a.level >= 0 && a.level < R.depth;
  FoldMesh level_mesh;
  if (cut) level_mesh = mesh_at_level(R.tree, a.level, options);
  const FoldMesh& mesh = cut ? level_mesh : R.mesh;
  // Check every output's extension before writing any, so bad arguments write nothing.
  for (const auto& out : a.outputs) {
    if (!io::can_write_mesh(out)) {
      std::cerr << "paperfold: error [unknown_extension]: cannot write '" << out << "': unknown extension (supported: "
                << io::supported_mesh_extensions() << ")\n";
      return 2;
    }
  }
  io::ExportOptions export_options = a.export_options;
  if (!export_options.texture_image.empty()) {
    io::Image image;
    if (std::string e = io::read_image(export_options.texture_image, image); !e.empty()) {
      std::cerr << "paperfold: error [bad_image]: " << e << "\n";
      return 2;
    }
    export_options.obj_textured = true;
  }
  for (const auto& out : a.outputs) {
    if (std::string e = io::write_mesh_file(out, mesh, R.tree, scene.name, export_options); !e.empty()) {
      std::cerr << "paperfold: error [write_failed]: " << e << "\n";
      return 1;
    }
  }
  std::string report = io::report_json(R, mesh, cut ? a.level : R.depth);
  if (a.make_valid) {  // the report gains what making the contour valid moved
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(report);
    j["make_valid"] = made_valid;
    report = j.dump(2) + "\n";
  }
  return emit_report(a.report, report, !a.outputs.empty());
}

int run_convert(const std::string& in, const std::string& out) {
  io::SceneLoad L = io::load_any_scene(in);
  print_messages(L.warnings, "warning");
  if (!L.ok()) {
    print_messages(L.errors, "error");
    return 2;
  }
  const auto dot = out.rfind('.');
  if (dot == std::string::npos || out.substr(dot) != ".json") {
    std::cerr << "paperfold: error [unknown_extension]: convert writes a scene .json, not '" << out << "'\n";
    return 2;
  }
  if (std::string e = io::save_scene_file(out, *L.scene); !e.empty()) {
    std::cerr << "paperfold: error [write_failed]: " << e << "\n";
    return 1;
  }
  return 0;
}

int run_example(const std::string& name, int points, const std::string& out) {
  ExampleScene ex;
  try {
    const auto animated = animated_example_names();
    if (std::find(animated.begin(), animated.end(), name) != animated.end()) ex.scene = make_animated_example(name, points).scene;
    else ex = make_example(name, points);
  } catch (const std::invalid_argument& e) {
    std::cerr << "paperfold: error [unknown_example]: " << e.what() << "; known:";
    for (const auto& n : example_names()) std::cerr << " " << n;
    for (const auto& n : animated_example_names()) std::cerr << " " << n;
    std::cerr << "\n";
    return 2;
  }
  const std::string text = io::scene_to_json(ex.scene);
  if (out.empty() || out == "-") {
    std::cout << text;
    return 0;
  }
  if (std::string e = io::save_scene_file(out, ex.scene); !e.empty()) {
    std::cerr << "paperfold: error [write_failed]: " << e << "\n";
    return 1;
  }
  return 0;
}

}  // namespace paperfold::cli
