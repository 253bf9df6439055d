// `paperfold view`: the real window, one scene, a screenshot; `--bench-drag N` times a drag as the
// studio does it.
#include "app/studio.h"
#include "editor/gesture.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <unordered_map>

#include "app/app.h"

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

// `view --bench-drag N`: a drag as the studio does it. Each frame moves contour point 0 a little
// (the studio's paper drag, its solver included), refolds, uploads the new mesh, draws both views and the panel and swaps; timed
// to glFinish. Three passes over the same N edits: waiting for each fold (the sum), waiting for each
// draw stage (where the time goes), and the studio's own loop (the fold in the background).
void bench_drag(App& a, int n) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0, Clock::time_point t1) { return std::chrono::duration<double, std::milli>(t1 - t0).count(); };
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  glfwSwapInterval(0);  // the work, not the display's refresh
  std::printf("paperfold: renderer %s, window %dx%d\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
              a.width, a.height);
  // The studio's own gesture in its default mode (paper): the solver's time is part of each frame.
  editor::DragGesture drag = editor::DragGesture::press_sheet(
      a.scene, &a.result.tree, {0}, 0, {}, a.drag_mode, {}, Vec3::UnitZ(),
      a.result.crease_pattern.solved ? &a.result.crease_pattern.state : nullptr);
  const double diag = bounds3(a).diagonal().norm();
  auto edit = [&](int i) {  // the drag's i-th mouse move, folded as a drag does (a draft)
    drag.move_by(Vec3(0, 0, 0.05 * diag * std::sin(0.2 * (i + 1))));
    a.scene.pattern = drag.scene().pattern;
    a.scene.contour = drag.scene().contour;
    a.scene.anchors = drag.scene().anchors;  // a crease drag moves the crease points inside
    a.scene.creases = drag.scene().creases;
    return request_fold(a, true);
  };
  auto present = [&] {
    glfwSwapBuffers(a.window);
    glFinish();
  };

  std::vector<double> frame_ms, fold_ms, wait_ms;
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    edit(i);
    a.worker.wait_idle();
    collect(a);
    const auto t1 = Clock::now();
    frame(a);
    present();
    frame_ms.push_back(ms(t0, Clock::now()));
    wait_ms.push_back(ms(t0, t1));
    fold_ms.push_back(a.result.time_ms);
  }
  std::printf("paperfold: %s, %zu contour points, %s drag, %s: drag frame median %.2f ms (edit to mesh %.2f ms, of it "
              "folding %.2f ms; upload + draw + swap %.2f ms) over %d frames\n",
              a.scene.name.c_str(), a.scene.contour.size(), editor::to_string(a.drag_mode), a.draft_while_dragging ? "draft folds" : "full folds",
              median(frame_ms), median(wait_ms), median(fold_ms), median(frame_ms) - median(wait_ms), n);

  std::array<double, 4> stages{};
  double swap_ms = 0;
  a.stage_ms = &stages;
  for (int i = 0; i < n; ++i) {
    edit(i);
    a.worker.wait_idle();
    collect(a);
    frame(a);
    const auto t0 = Clock::now();
    present();
    swap_ms += ms(t0, Clock::now());
  }
  a.stage_ms = nullptr;
  std::printf("paperfold: stages (means, each waited for): panel + upload %.2f ms, pattern view %.2f ms, "
              "sheet view %.2f ms, panel draw %.2f ms, swap %.2f ms\n",
              stages[0] / n, stages[1] / n, stages[2] / n, stages[3] / n, swap_ms / n);

  std::vector<double> loop_ms, latency_ms;
  std::unordered_map<std::uint64_t, Clock::time_point> submitted;
  std::uint64_t last_shown = a.shown_job;
  auto prev = Clock::now();
  for (int i = 0; i < n; ++i) {
    submitted[edit(i)] = Clock::now();
    frame(a);
    present();
    const auto now = Clock::now();
    loop_ms.push_back(ms(prev, now));
    prev = now;
    if (a.shown_job != last_shown && submitted.count(a.shown_job)) {
      latency_ms.push_back(ms(submitted[a.shown_job], now));
      last_shown = a.shown_job;
    }
  }
  std::printf("paperfold: studio loop (fold in the background): frame median %.2f ms, edit to screen median "
              "%.2f ms, %zu of %d frames showed a new mesh\n",
              median(loop_ms), median(latency_ms), latency_ms.size(), n);
  // The drag ends: the release folds with every option, as in the studio (the screenshot shows it).
  request_fold(a);
  a.worker.wait_idle();
  collect(a);
  frame(a);
}

namespace {
int refuse(const std::string& code, const std::string& text) {
  std::cerr << "paperfold: error [" << code << "]: " << text << "\n";
  return 2;
}

// "A,B" as two numbers.
bool parse_pair(const std::string& text, double& a, double& b) {
  char comma = 0, extra = 0;
  std::istringstream in(text);
  return bool(in >> a >> comma >> b) && comma == ',' && !(in >> extra) && std::isfinite(a) && std::isfinite(b);
}

// The clip's arguments, checked before the scene is read and before anything is written: 0, or the
// exit code of the refusal.
int clip_spec_of(const ViewArgs& args, ClipSpec& s) {
  const bool wants_clip = !args.time_range.empty() || !args.fold_sweep.empty() || args.turntable || args.duration != 0 || args.fps != 24;
  if (args.record.empty()) {
    if (wants_clip) return refuse("needs_record", "--time-range, --fold-sweep, --turntable, --fps and --duration describe a clip: add --record OUT");
    return 0;
  }
  std::string why;
  if (!io::clip_format_of(args.record, s.format, why)) return refuse("unknown_extension", why);
  s.path = args.record;
  if (!args.time_range.empty()) {
    s.time_range = true;
    if (!parse_pair(args.time_range, s.from, s.to) || !(s.to > s.from))
      return refuse("bad_range", "--time-range takes two times A,B in seconds with A < B, not '" + args.time_range + "'");
  }
  if (!args.fold_sweep.empty()) {
    if (s.time_range) return refuse("bad_range", "a clip takes a --time-range or a --fold-sweep, not both");
    s.fold_sweep = true;
    if (!parse_pair(args.fold_sweep, s.from, s.to) || !(s.from >= 0 && s.from <= 1) || !(s.to >= 0 && s.to <= 1))
      return refuse("bad_sweep", "--fold-sweep takes two fold amounts in [0, 1] as A,B, not '" + args.fold_sweep + "'");
  }
  s.turntable = args.turntable;
  if (!s.time_range && !s.fold_sweep && !s.turntable)
    return refuse("nothing_to_record", "--record needs a --time-range, a --fold-sweep or --turntable");
  if (!(args.fps > 0 && args.fps <= 120)) return refuse("bad_fps", "--fps must be in (0, 120], not " + std::to_string(args.fps));
  if (!(args.duration >= 0 && args.duration <= 600))
    return refuse("bad_duration", "--duration must be in (0, 600] seconds, not " + std::to_string(args.duration));
  s.fps = args.fps;
  s.duration = args.duration;
  if (args.transparent && s.format != io::ClipFormat::PngFolder)
    return refuse("bad_option", "--transparent clips are PNG folders (GIF and MP4 keep no alpha), not '" + args.record + "'");
  if (clip_frame_count({s.path, s.format, s.time_range, s.fold_sweep, s.turntable, s.from, s.to, s.fps,
                        s.duration > 0 ? s.duration : s.time_range ? s.to - s.from : 6}) > 10000)
    return refuse("bad_duration", "a clip of more than 10,000 frames (--duration times --fps)");
  return 0;
}
}  // namespace

int run_view(const ViewArgs& args) {
  App a;
  std::string error;
  int w = 1280, h = 720;
  ClipSpec clip;
  if (args.screenshot.empty() && args.record.empty())
    return refuse("nothing_to_write", "view writes a --screenshot PNG, a --record clip or both");
  if (args.views != "" && args.views != "sheet" && args.views != "both")
    return refuse("bad_views", "--views is sheet or both, not '" + args.views + "'");
  if (args.samples != 1 && args.samples != 2 && args.samples != 4 && args.samples != 8)
    return refuse("bad_option", "--samples is 1, 2, 4 or 8, not " + std::to_string(args.samples));
  if (!(args.shadow == -1 || (args.shadow >= 0 && args.shadow <= 1)))
    return refuse("bad_option", "--shadow is a darkness in [0, 1], not " + std::to_string(args.shadow));
  if (!(args.occlusion == -1 || (args.occlusion >= 0 && args.occlusion <= 1)))
    return refuse("bad_option", "--occlusion is a strength in [0, 1], not " + std::to_string(args.occlusion));
  const bool presentation_flags = args.transparent || !args.views.empty() || args.samples != 4 || args.shadow != -1 || args.occlusion != -1;
  if (presentation_flags && !args.presentation && args.record.empty())  // a clip is always a presentation
    return refuse("needs_presentation", "--transparent, --views, --samples, --shadow and --occlusion shape the presentation render: add --presentation (or --record)");
  if (int code = clip_spec_of(args, clip); code) return code;
  const std::string size = args.size_given || args.record.empty() ? args.size : "800x500";
  if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192) {
    std::cerr << "paperfold: --size must be WxH between 64 and 8192, not '" << args.size << "'\n";
    return 2;
  }
  if (args.scale != 1 && args.scale != 2 && args.scale != 4) {
    std::cerr << "paperfold: --scale must be 1, 2 or 4\n";
    return 2;
  }
  if (!load_initial(a, args.scene, error)) {
    std::cerr << "paperfold: " << error << "\n";
    return 2;
  }
  if (!args.overrides.empty()) {  // fold option flags, as `paperfold fold` takes them
    FoldOptions o = a.options;
    if (std::string bad = apply_option_texts(args.overrides, o); !bad.empty()) {
      std::cerr << "paperfold: error [bad_option]: " << bad << "\n";
      return 2;
    }
    a.options = o;
    a.settings_changed = true;
    update_unsaved(a);
    request_fold(a);
  }
  if (!set_camera(a, args.camera)) {
    std::cerr << "paperfold: unknown --camera '" << args.camera << "' (sheet, front, back, left, right, top, iso, or yaw,pitch in degrees)\n";
    return 2;
  }
  const Camera3D chosen = a.cam3;
  a.show_error = args.show_error;
  a.wireframe = args.wireframe;
  a.presentation.enabled = args.presentation;
  a.presentation.transparent = args.transparent;
  a.presentation.both_views = args.views == "both";
  a.presentation.samples = args.samples;
  if (args.shadow >= 0) a.presentation.shadow = float(args.shadow);
  if (args.occlusion >= 0) a.presentation.occlusion = float(args.occlusion);
  if (!open_window(a, w, h, true, error)) {
    std::cerr << error;
    return 2;
  }
  if (!args.texture.empty()) {
    if (std::string e = load_image(a, args.texture); !e.empty()) {
      std::cerr << "paperfold: error [bad_image]: " << e << "\n";
      close_window(a);
      return 2;
    }
  }
  a.worker.wait_idle();
  collect(a);
  if (!a.have_result) {
    // Each message as what it is (a file's warnings come before the fold's error), with its code.
    for (const auto& m : a.messages)
      std::cerr << "paperfold: " << (m.severity == Message::Severity::Error ? "error" : "warning") << " [" << m.code
                << "]: " << m.text << "\n";
    close_window(a);
    return 2;
  }
  if (args.level >= 0) {
    a.stepper.level = std::min(args.level, a.stepper.depth);
    request_fold(a);
    a.worker.wait_idle();
    collect(a);
    a.stepper.level = std::min(args.level, a.stepper.depth);
    a.mesh_dirty = true;
  }
  if (!std::isnan(args.time)) {  // the animation's frame at that time
    if (a.scene.keyframes.size() < 2) {
      std::cerr << "paperfold: error [no_keyframes]: --time needs a scene with \"keyframes\"\n";
      close_window(a);
      return 2;
    }
    timeline_show(a, args.time);
    if (!a.timeline.showing) {
      std::cerr << "paperfold: error [bad_keyframes]: " << a.timeline.error << "\n";
      close_window(a);
      return 2;
    }
  }
  a.cam3.yaw = chosen.yaw;
  a.cam3.pitch = chosen.pitch;
  layout_views(a);  // the views' sizes, which framing needs
  frame_all(a);
  for (int i = 0; i < 3; ++i) {
    frame(a);
    if (i < 2) glfwSwapBuffers(a.window);
  }
  a.draft_while_dragging = !args.full_folds;
  if (args.bench_drag > 0) bench_drag(a, args.bench_drag);
  std::string err;
  if (!args.screenshot.empty()) {
    if (args.presentation) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<unsigned char> px = render_presentation(a, w * args.scale, h * args.scale, float(args.scale), true, err);
      const auto t1 = std::chrono::steady_clock::now();
      if (err.empty()) err = save_png(args.screenshot, w * args.scale, h * args.scale, px);
      auto ms = [](auto from, auto to) { return std::chrono::duration<double, std::milli>(to - from).count(); };
      std::printf("paperfold: presentation %dx%d: drawn in %.0f ms, PNG written in %.0f ms; %d refined triangles, occlusion at %d "
                  "points baked in %.0f ms\n",
                  w * args.scale, h * args.scale, ms(t0, t1), ms(t1, std::chrono::steady_clock::now()), a.presentation.refined_triangles,
                  a.presentation.occlusion_points, a.presentation.bake_ms);
    } else {
      err = screenshot(a, args.screenshot, 0, args.scale);
    }
    if (err.empty()) std::cout << "paperfold: wrote " << args.screenshot << "\n";
  }
  if (err.empty() && !args.record.empty()) {
    a.presentation.both_views = args.views == "both";
    if (std::string e = start_recording(a, clip, w, h); !e.empty()) {
      close_window(a);
      if (e.size() > 2 && e[0] == '[') {  // "[code] text": the scene cannot make this clip
        const size_t end = e.find(']');
        return refuse(e.substr(1, end - 1), e.substr(std::min(e.size(), end + 2)));
      }
      std::cerr << "paperfold: error [write_failed]: " << e << "\n";
      return 1;
    }
    const auto t0 = std::chrono::steady_clock::now();
    while (record_step(a, err)) {
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (err.empty())
      std::printf("paperfold: wrote %s: %d frames of %dx%d at %g fps (%.2f s) in %.1f s\n", args.record.c_str(),
                  a.recording.frames, a.recording.width, a.recording.height, clip.fps, a.recording.frames / clip.fps, s);
  }
  close_window(a);
  if (!err.empty()) {
    std::cerr << "paperfold: " << err << "\n";
    return 1;
  }
  std::cout << "paperfold: panel content " << int(a.panel_content_height) << " of " << a.height << " px"
            << (a.panel_content_height <= a.height ? " (fits)" : " (scrolls)") << "\n";
  return 0;
}

}  // namespace paperfold::app
