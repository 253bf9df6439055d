// The studio's window lifetime and loop: Dear ImGui's example_glfw_opengl3 shape (poll, new frame,
// build UI, render, swap; shutdown in reverse).
#include "app/studio.h"

#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/app.h"

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

std::string no_display_message() {
  return "paperfold: no display found (DISPLAY is not set). Run the studio under a virtual display:\n"
         "  xvfb-run -a paperfold [SCENE]\n"
         "or fold headless without a window:\n"
         "  paperfold fold SCENE -o mesh.obj --report report.json\n";
}

bool open_window(App& a, int w, int h, bool visible, std::string& error) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    error = no_display_message();
    return false;
  }
  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "paperfold: GLFW error %d: %s\n", code, text); });
  if (!glfwInit()) {
    error = "paperfold: could not initialise GLFW (is the display reachable?)\n" + no_display_message();
    return false;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  // Multisampling costs ~10 ms a frame on Mesa's software renderer; opt in with PAPERFOLD_MSAA=4.
  const char* msaa = std::getenv("PAPERFOLD_MSAA");
  glfwWindowHint(GLFW_SAMPLES, msaa ? std::clamp(std::atoi(msaa), 0, 16) : 0);
  a.window = glfwCreateWindow(w, h, "paperfold studio", nullptr, nullptr);
  if (!a.window) {
    glfwTerminate();
    error = "paperfold: could not create an OpenGL 3.3 core window\n";
    return false;
  }
  glfwMakeContextCurrent(a.window);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(a.window, &a);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsLight();
  // Slider grabs see-through, so the value under them stays readable.
  ImGui::GetStyle().Colors[ImGuiCol_SliderGrab].w = 0.35f;
  ImGui::GetStyle().Colors[ImGuiCol_SliderGrabActive].w = 0.5f;
  ImGui_ImplGlfw_InitForOpenGL(a.window, true);
  glfwSetScrollCallback(a.window, on_scroll);
  glfwSetKeyCallback(a.window, on_key);
  // A click shorter than a frame still reaches the polling in handle_mouse.
  glfwSetInputMode(a.window, GLFW_STICKY_MOUSE_BUTTONS, GLFW_TRUE);
  ImGui_ImplOpenGL3_Init("#version 330");
  if (std::string e = render::load_shaders(a.shaders); !e.empty()) {
    error = "paperfold: " + e + "\n";
    return false;
  }
  for (auto* s : {&a.sheet3d, &a.sheet2d}) s->init({3, 2, 3, 3, 4, 4, 4});
  for (auto* s : {&a.points3d, &a.points2d}) s->init({3, 4});
  a.presentation.gpu = std::make_unique<Presentation::Gpu>();
  a.presentation.gpu->sheet.init({3, 2, 2, 3, 3, 4, 4, 4});
  a.presentation.gpu->ground.init({2});
  for (auto* s : {&a.lines2d, &a.flat2d, &a.curved2d, &a.flagged3d, &a.flagged2d}) s->init();
  layout_views(a);
  return true;
}

void close_window(App& a) {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  // Every GL object goes while its context is still current.
  a.shaders = {};
  a.image.reset();
  a.presentation.gpu.reset();
  for (auto* v : {&a.sheet3d, &a.sheet2d, &a.points3d, &a.points2d}) *v = {};
  for (auto* l : {&a.lines2d, &a.flat2d, &a.curved2d, &a.flagged3d, &a.flagged2d}) *l = {};
  glfwDestroyWindow(a.window);
  glfwTerminate();
}

void frame(App& a) {
  auto t = std::chrono::steady_clock::now();
  glfwPollEvents();
  collect(a);
  layout_views(a);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const int level_before = a.stepper.level;
  double now = glfwGetTime();
  a.stepper.tick(now - a.last_time);
  timeline_tick(a, now - a.last_time);
  a.last_time = now;
  panel(a);
  unsaved_prompt(a);
  keys(a);
  handle_mouse(a);
  if (a.recording.active) {  // the Record button's clip, a frame per loop
    std::string e;
    const bool more = record_step(a, e);
    if (!more) {
      a.recording.last = e.empty() ? "recorded " + std::to_string(a.recording.frames) + " frames to " + shown_path(a.recording.spec.path) : e;
      set_status(a, a.recording.last, !e.empty());
    }
  }
  if (a.stepper.level != level_before) {
    request_fold(a);  // reuses the tree; cuts at the new level
    if (a.timeline.showing) timeline_show(a, a.timeline.time);  // the level on the animation's frame
  }
  // A fold asked for in this frame that is done within a few milliseconds (a drag's draft, usually)
  // is shown in this frame: an edit reaches the screen one frame later instead of two. A longer fold
  // keeps running on the worker and the frame goes on with the mesh it has.
  if (a.fold_requested) {
    a.worker.wait_idle_for(kFoldWait);
    collect(a);
    a.fold_requested = false;
  }
  if (a.mesh_dirty && a.have_result) upload_mesh(a);
  upload_points(a);
  ImGui::Render();
  auto stage = [&](int i) {
    if (!a.stage_ms) return;
    glFinish();
    auto now = std::chrono::steady_clock::now();
    (*a.stage_ms)[i] += std::chrono::duration<double, std::milli>(now - t).count();
    t = now;
  };
  stage(0);
  // No clear of the whole window: the views clear their own rectangles, the panel its strip.
  {
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, int(kPanelWidth), a.height);
    glClearColor(bg.x, bg.y, bg.z, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  draw_views(a, 1, [&](int view) { stage(1 + view); });
  glViewport(0, 0, a.width, a.height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  stage(3);
}

void write_layout(const App& a, const std::string& path) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) return;
  int ww, wh;
  glfwGetWindowSize(a.window, &ww, &wh);
  for (const Vec2& p : screen_points(a, ViewId::Sheet))
    std::fprintf(f, "%d %d\n", int(p.x() * ww / a.width), int(p.y() * wh / a.height));
  std::fclose(f);
  std::rename(tmp.c_str(), path.c_str());
}

int run_studio(const std::string& scene_path) {
  App a;
  std::string error;
  if (!load_initial(a, scene_path, error)) {
    std::cerr << "paperfold: " << error << "\n";
    return 2;
  }
  if (!open_window(a, 1400, 900, true, error)) {
    std::cerr << error;
    return 2;
  }
  if (const char* d = std::getenv("PAPERFOLD_SHOT_DIR")) a.shot_dir = d;
  a.worker.wait_idle();
  collect(a);
  layout_views(a);  // the views' sizes, which framing needs
  view_from_sheet(a);
  // For scripted end-to-end tests (tests/app/drag_e2e.sh): once the first frames are up, the window
  // pixel of each contour point in the 3D view, one "x y" line per point.
  const char* layout_out = std::getenv("PAPERFOLD_LAYOUT_OUT");
  for (int frames = 0; !a.quit; ++frames) {
    if (glfwWindowShouldClose(a.window)) {  // the window's close button or the window manager
      glfwSetWindowShouldClose(a.window, GLFW_FALSE);
      ask_or_do(a, App::Pending::Quit, "");
    }
    frame(a);
    glfwSwapBuffers(a.window);
    if (layout_out && frames == 5) write_layout(a, layout_out);
  }
  close_window(a);
  return 0;
}

}  // namespace paperfold::app
