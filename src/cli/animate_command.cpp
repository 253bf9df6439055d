// `paperfold animate SCENE [--fps F] [--fold-sweep A,B --duration S] -o OUT.glb [-o DIR/frame_%04d.obj]
// [-o OUT.fold] [--report R.json]`: the scene's keyframes (or a crease pattern's fold amount swept from
// A to B) folded into frames of one mesh (core/animation), written as a glb with morph targets and an
// animation, a FOLD file with a frame per frame, or an OBJ per frame.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "core/animation/animation.h"
#include "core/animation/fold_sweep.h"
#include "editor/make_valid.h"
#include "io/animation_formats.h"
#include "io/files.h"
#include "io/mesh_formats.h"  // load_any_scene

namespace paperfold::cli {
namespace {
int refuse(const std::string& code, const std::string& text) {
  std::cerr << "paperfold: error [" << code << "]: " << text << "\n";
  return 2;
}
std::string extension_of(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  return e.empty() ? e : e.substr(1);
}
}  // namespace

int run_animate(const AnimateArgs& a) {
  // Every argument is checked before the scene is read and before anything is written.
  if (!(a.fps > 0 && a.fps <= 1000)) return refuse("bad_fps", "--fps must be in (0, 1000], not " + std::to_string(a.fps));
  for (const auto& out : a.outputs) {
    const std::string ext = extension_of(out);
    if (ext == "glb" || ext == "fold") continue;
    if (ext == "obj" && io::is_frame_pattern(out)) continue;
    if (ext == "obj")
      return refuse("unknown_extension", "an OBJ sequence needs one frame number field, as in frames/frame_%04d.obj, not '" + out + "'");
    return refuse("unknown_extension", "animate writes .glb, .fold or a frame_%04d.obj sequence, not '" + out + "'");
  }
  FoldSweep sweep;
  if (!a.fold_sweep.empty()) {
    char comma = 0, extra = 0;
    std::istringstream in(a.fold_sweep);
    if (!(in >> sweep.from >> comma >> sweep.to) || comma != ',' || (in >> extra) || !(sweep.from >= 0 && sweep.from <= 1) ||
        !(sweep.to >= 0 && sweep.to <= 1))
      return refuse("bad_sweep", "--fold-sweep takes two fold amounts in [0, 1] as A,B, not '" + a.fold_sweep + "'");
    if (!(a.duration > 0 && a.duration <= 3600))
      return refuse("bad_sweep", "--duration must be in (0, 3600] seconds, not " + std::to_string(a.duration));
    sweep.duration = a.duration;
    sweep.fps = a.fps;
  }
  io::SceneLoad L = io::load_any_scene(a.scene);
  for (const auto& m : L.warnings) std::cerr << "paperfold: warning [" << m.code << "]: " << m.text << "\n";
  if (!L.ok()) {
    for (const auto& m : L.errors) std::cerr << "paperfold: error [" << m.code << "]: " << m.text << "\n";
    return 2;
  }
  FoldOptions options = L.scene->settings;
  if (std::string bad = apply_option_texts(a.overrides, options); !bad.empty()) return refuse("bad_option", bad);
  AnimationOptions ao;
  ao.fps = a.fps;
  ao.make_valid = editor::valid_contour;  // the drag's hinge solver, as `fold --make-valid`
  const AnimatedFold A = a.fold_sweep.empty() ? animate(*L.scene, options, ao) : sweep_fold_amount(*L.scene, options, sweep);
  if (!A.ok) {
    for (const auto& m : A.errors) std::cerr << "paperfold: error [" << m.code << "]: " << m.text << "\n";
    return 2;
  }
  for (const auto& m : A.warnings) std::cerr << "paperfold: warning [" << m.code << "]: " << m.text << "\n";
  for (const auto& out : a.outputs) {
    const std::string ext = extension_of(out);
    std::string e;
    if (ext == "glb") e = io::write_animated_glb(out, A, L.scene->name, a.fps);
    else if (ext == "fold") e = io::write_file_atomic(out, io::animated_fold_text(A, L.scene->name));
    else e = io::write_obj_sequence(out, A, L.scene->name);
    if (!e.empty()) {
      std::cerr << "paperfold: error [write_failed]: " << e << "\n";
      return 1;
    }
  }
  const std::string report = io::animation_report_json(A, a.fps);
  return emit_report(a.report, report, !a.outputs.empty());
}

}  // namespace paperfold::cli
