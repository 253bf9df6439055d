// The studio: GLFW window, Dear ImGui panels, the 2D pattern and 3D sheet views, the main loop.
#pragma once
#include <limits>
#include <map>
#include <string>

namespace paperfold::app {

struct ViewArgs {
  std::string scene;       // empty: the embedded default
  std::string screenshot;  // PNG path
  int level = -1;
  std::string size = "1400x900";  // the whole panel fits (the studio opens at 1400x820)
  std::string camera = "sheet";  // the studio's: above the sheet's mean plane, tilted 30 degrees
  int scale = 1;
  int bench_drag = 0;       // > 0: time this many simulated drag frames (fold + upload + draw) and print the median
  bool full_folds = false;  // --bench-drag with every fold option (not the studio's drag drafts)
  bool show_error = false;  // the per-edge length error colour map instead of paper, creases and folds
  bool wireframe = false;
  std::string texture;      // image on the sheet (empty: the grid only)
  double time = std::numeric_limits<double>::quiet_NaN();  // an animated scene's frame at this time (s)
  std::map<std::string, std::string> overrides;  // fold option flags (--polish, ...) over the scene's settings
  bool size_given = false;  // --size on the command line (a clip's default size is 800x500)
  // The presentation render (a picture to publish): --presentation, with --transparent and --views.
  bool presentation = false;
  bool transparent = false;
  std::string views;        // "sheet" (default) or "both"
  int samples = 4;          // the presentation's multisampling: 1, 2, 4 or 8
  double shadow = -1;       // the contact shadow's darkness in [0, 1] (< 0: the default)
  double occlusion = -1;    // the ambient occlusion's strength in [0, 1] (< 0: the default, 1; 0: not baked)
  // A clip: --record OUT.gif|OUT.mp4|DIR/ with --time-range A,B, --fold-sweep A,B and/or --turntable.
  std::string record;
  std::string time_range, fold_sweep;
  bool turntable = false;
  double fps = 24;
  double duration = 0;      // 0: the default of what is recorded
};

// Opens the studio on a scene (empty path: the embedded default). Returns the process exit code.
int run_studio(const std::string& scene_path);
// Opens the real window, renders the scene, writes a PNG and exits.
int run_view(const ViewArgs& args);

}  // namespace paperfold::app
