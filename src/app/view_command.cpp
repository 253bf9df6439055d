// `paperfold view`: the real window, one scene, a screenshot; `--bench-drag N` times a drag as the
// studio does it.
#include "app/studio.h"
#include "editor/gesture.h"

#include <cmath>
#include <cstdio>
#include <iostream>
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

int run_view(const ViewArgs& args) {
  App a;
  std::string error;
  int w = 1280, h = 720;
  if (std::sscanf(args.size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192) {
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
  std::string err = screenshot(a, args.screenshot, 0, args.scale);
  close_window(a);
  if (!err.empty()) {
    std::cerr << "paperfold: " << err << "\n";
    return 1;
  }
  std::cout << "paperfold: wrote " << args.screenshot << "\n";
  std::cout << "paperfold: panel content " << int(a.panel_content_height) << " of " << a.height << " px"
            << (a.panel_content_height <= a.height ? " (fits)" : " (scrolls)") << "\n";
  return 0;
}

}  // namespace paperfold::app
