// paperfold: the studio with no arguments, or a subcommand (fold, drag, convert, view, example).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "cli/commands.h"
#include "core/sheet/options.h"
#include "io/scene_json.h"
#ifdef PAPERFOLD_HAS_STUDIO
#include "app/app.h"
#endif

namespace {

// Registers one --flag per FoldOptions field; values land in `overrides` by field name.
void add_option_flags(CLI::App* cmd, paperfold::cli::OptionOverrides& overrides, std::vector<std::string>& storage) {
  const auto fields = paperfold::fold_option_fields();
  storage.resize(fields.size());
  for (size_t i = 0; i < fields.size(); ++i) {
    const auto& f = fields[i];
    std::string field = f.name;
    auto* o = cmd->add_option_function<std::string>(
                     "--" + paperfold::option_flag_name(f.name), [&overrides, field](const std::string& v) { overrides[field] = v; }, f.help)
                  ->group("Fold options");
    // A switch may stand alone (--ignore-creases) or take true/false.
    if (f.type == paperfold::OptionField::Type::Bool) o->expected(0, 1)->default_str("true");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"paperfold: folded paper geometry from a 2D pattern and a 3D contour (Eurographics 2011 method)"};
  app.require_subcommand(0, 1);
  std::string studio_scene;
  app.add_option("scene", studio_scene, "scene to open in the studio (default: the embedded scene)");

  paperfold::cli::FoldArgs fold_args;
  std::vector<std::string> storage;
  auto* fold = app.add_subcommand("fold", "fold a scene headless: mesh files and a JSON report");
  fold->add_option("scene", fold_args.scene, "")->description("scene: .json, .fold (crease pattern + folded frame) or .svg crease pattern");
  fold->add_option("-o,--output", fold_args.outputs, "mesh file to write, by extension: .obj .glb .ply .fold .svg; may be repeated");
  fold->add_flag("--textured", fold_args.export_options.obj_textured, "OBJ: also write .mtl and a grid .png, vt normalised");
  fold->add_option("--texture", fold_args.export_options.texture_image,
                   "image for the textured OBJ (implies --textured; copied next to it, instead of the grid) and the glb's base colour texture");
  fold->add_flag("--svg-labels", fold_args.export_options.svg_labels, "SVG: label creases with fold angle and level");
  fold->add_flag("--fold-join-edges", fold_args.export_options.fold.join_flat_edges, "FOLD: flat triangulation edges as J, not F");
  fold->add_option("--report", fold_args.report, "report JSON path ('-' for stdout; stdout when no -o)");
  fold->add_flag("--make-valid", fold_args.make_valid,
                 "first move the contour to the nearest one a simple sheet has (report: make_valid.max_move)");
  fold->add_option("--level", fold_args.level, "cut the recursion at this subdivision level")->check(CLI::NonNegativeNumber);
  add_option_flags(fold, fold_args.overrides, storage);

  std::string conv_in, conv_out;
  auto* convert = app.add_subcommand("convert", "convert a .fold or .svg crease pattern into a scene .json");
  convert->add_option("input", conv_in, "input .fold, .svg or .json")->required();
  convert->add_option("output", conv_out, "scene .json to write")->required();

  std::string ex_name, ex_out;
  int ex_points = 48;
  auto* example = app.add_subcommand("example", "write one of the built-in example scenes as JSON");
  example->add_option("name", ex_name, "example name")->required();
  example->add_option("-n,--points", ex_points, "approximate number of contour points")->check(CLI::Range(3, 200000));
  example->add_option("-o,--output", ex_out, "scene JSON to write (default: stdout)");

  paperfold::cli::DragArgs drag_args;
  auto* drag = app.add_subcommand("drag", "drag contour points as the studio does, write the dragged scene and a report");
  drag->add_option("scene", drag_args.scene, "scene: .json, .fold or .svg")->required();
  drag->add_option("--point", drag_args.points, "contour point to drag; may be repeated (the others keep their offsets)");
  drag->add_option("--to", drag_args.to, "target X,Y,Z of the first --point");
  drag->add_option("--by", drag_args.by, "move DX,DY,DZ of the grabbed points");
  drag->add_option("--pin", drag_args.pins, "contour point that stays; may be repeated");
  drag->add_option("--mode", drag_args.mode, "paper (default: hinged isometric moves), chain or free");
  drag->add_option("--steps", drag_args.steps, "drag frames from press to release (default 20)");
  drag->add_option("--piece", drag_args.piece, "the piece to drag, of a scene of several: 0 the scene's own outline (default), K its pieces[K-1]");
  drag->add_option("-o,--output", drag_args.output, "dragged scene .json to write")->required();
  drag->add_option("--report", drag_args.report, "report JSON path (default: stdout)");

  paperfold::cli::AnimateArgs animate_args;
  std::vector<std::string> animate_storage;
  auto* animate = app.add_subcommand("animate", "fold a scene's keyframes into an animation of one mesh");
  animate->add_option("scene", animate_args.scene, "scene with \"keyframes\" (.json), or a crease pattern with --fold-sweep")->required();
  animate->add_option("-o,--output", animate_args.outputs,
                      "file to write: .glb (morph targets and animation), .fold (a frame per frame) or DIR/frame_%04d.obj; may be repeated");
  animate->add_option("--fps", animate_args.fps, "frames per second (default 24): round(duration x fps) + 1 frames");
  animate->add_option("--report", animate_args.report, "report JSON path ('-' for stdout; stdout when no -o)");
  animate->add_option("--fold-sweep", animate_args.fold_sweep, "A,B: a crease pattern folding from fold amount A to B");
  animate->add_option("--duration", animate_args.duration, "seconds of the --fold-sweep (default 2)");
  add_option_flags(animate, animate_args.overrides, animate_storage);

#ifdef PAPERFOLD_HAS_STUDIO
  paperfold::app::ViewArgs view_args;
  std::vector<std::string> view_storage;
  auto* view = app.add_subcommand("view", "open the studio window on a scene, render, save a screenshot, exit");
  view->add_option("scene", view_args.scene, "scene JSON (default: the embedded default scene)");
  view->add_option("--screenshot", view_args.screenshot, "PNG to write");
  view->add_option("--level", view_args.level, "subdivision level to show");
  view->add_option("--size", view_args.size, "window size WxH, e.g. 1280x720");
  view->add_option("--camera", view_args.camera, "3D view direction: sheet (the studio's, default), front, back, left, right, top, iso or yaw,pitch");
  view->add_option("--scale", view_args.scale, "screenshot resolution factor (1, 2 or 4)");
  view->add_option("--bench-drag", view_args.bench_drag, "time N drag frames (fold + upload + draw), print the median");
  view->add_flag("--full-folds", view_args.full_folds, "with --bench-drag: fold with every option, not the drag draft");
  view->add_flag("--error", view_args.show_error, "show the per-edge length error colour map");
  view->add_flag("--wireframe", view_args.wireframe, "show every mesh edge");
  view->add_option("--texture", view_args.texture, "image on the sheet, through the pattern coordinates");
  view->add_option("--time", view_args.time, "an animated scene's frame at this time, in seconds");
  view->add_flag("--presentation", view_args.presentation, "a picture to publish: paper colours, ambient occlusion, a soft contact shadow, multisampled, framed to fill (no panel)");
  view->add_flag("--transparent", view_args.transparent, "with --presentation: no background, ground or shadow (alpha 0 around the sheet)");
  view->add_option("--views", view_args.views, "with --presentation: sheet (the sheet view alone, default) or both (pattern and sheet side by side)");
  view->add_option("--shadow", view_args.shadow, "with --presentation: the contact shadow's darkness, 0 (none) to 1 (default 0.55)");
  view->add_option("--occlusion", view_args.occlusion, "with --presentation: the ambient occlusion's strength, 0 (none, and no bake) to 1 (default)");
  view->add_option("--samples", view_args.samples, "with --presentation: multisampling, 1, 2, 4 (default) or 8");
  view->add_option("--record", view_args.record, "write a clip: OUT.gif, OUT.mp4 or a folder DIR/ of PNGs");
  view->add_option("--time-range", view_args.time_range, "with --record: a keyframed scene from A to B seconds, as A,B");
  view->add_option("--fold-sweep", view_args.fold_sweep, "with --record: a crease pattern's fold amount from A to B, as A,B (each in [0, 1])");
  view->add_flag("--turntable", view_args.turntable, "with --record: one full orbit of the camera");
  view->add_option("--fps", view_args.fps, "with --record: frames per second (default 24)");
  view->add_option("--duration", view_args.duration, "with --record: seconds (default: the time range's length, 3 for a sweep, 6 for a turntable)");
  add_option_flags(view, view_args.overrides, view_storage);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (fold->parsed()) return paperfold::cli::run_fold(fold_args);
  if (convert->parsed()) return paperfold::cli::run_convert(conv_in, conv_out);
  if (example->parsed()) return paperfold::cli::run_example(ex_name, ex_points, ex_out);
  if (drag->parsed()) return paperfold::cli::run_drag(drag_args);
  if (animate->parsed()) return paperfold::cli::run_animate(animate_args);
#ifdef PAPERFOLD_HAS_STUDIO
  if (view->parsed()) {
    view_args.size_given = view->count("--size") > 0;
    return paperfold::app::run_view(view_args);
  }
  return paperfold::app::run_studio(studio_scene);
#else
  std::cerr << "paperfold: this build has no studio; use `paperfold fold SCENE`\n";
  return 2;
#endif
}
