// Subcommands of the paperfold binary, over the same core functions and FoldOptions as the studio.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/sheet/options.h"
#include "io/mesh_formats.h"

namespace paperfold::cli {

// Option values given on the command line, by field name; applied over the scene's settings by
// apply_option_texts (core/options).
using OptionOverrides = std::map<std::string, std::string>;

// Writes a report: to `path`, or stdout for "-" (and for an empty path when nothing else was written).
// Returns the exit code (1 when the file cannot be written).
int emit_report(const std::string& path, const std::string& report, bool wrote_outputs);

struct FoldArgs {
  std::string scene;  // path, or empty for the embedded default
  std::vector<std::string> outputs;
  std::string report;
  int level = -1;
  OptionOverrides overrides;
  io::ExportOptions export_options;
  bool make_valid = false;  // fold the contour of the nearest simple sheet (editor::make_valid)
};
int run_fold(const FoldArgs& args);

// Any readable scene (.json, .fold, .svg) to a scene .json.
int run_convert(const std::string& in, const std::string& out);

int run_example(const std::string& name, int points, const std::string& out);

// `paperfold animate`: the scene's keyframes to frames of one mesh (glb, FOLD, OBJ sequence, report).
struct AnimateArgs {
  std::string scene;
  std::vector<std::string> outputs;  // .glb, .fold, or frame_%04d.obj
  std::string report;
  double fps = 24;
  std::string fold_sweep;  // "A,B": a crease pattern folding from fold amount A to B
  double duration = 2;     // seconds, with fold_sweep
  OptionOverrides overrides;
};
int run_animate(const AnimateArgs& args);

}  // namespace paperfold::cli

namespace paperfold::cli {

// `paperfold drag`: the studio's drag gesture over `steps` frames, from press to release.
struct DragArgs {
  std::string scene, output, report;
  std::vector<int> points, pins;
  std::string to, by;            // "X,Y,Z"
  std::string mode = "paper";    // paper, chain or free
  int steps = 20;
  int piece = 0;                 // the piece whose points --point names (0: the scene's own outline)
};
int run_drag(const DragArgs& args);

}  // namespace paperfold::cli
