// Mouse and keys: picking, selection, drags of contour and pattern points, the camera, shortcuts.
#include "app/studio.h"
#include "editor/gesture.h"

#include <imgui_impl_glfw.h>
#include <cmath>

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {
// The mouse ray of the 3D view, for the drag gesture.
editor::Ray mouse_ray(const App& a, vec2 m) {
  vec3 o, d;
  ray3(a, m, o, d);
  return {Vec3(o.x, o.y, o.z), Vec3(d.x, d.y, d.z)};
}
}  // namespace

void handle_mouse(App& a) {
  ImGuiIO& io = ImGui::GetIO();
  double mx, my;
  glfwGetCursorPos(a.window, &mx, &my);
  int ww, wh;
  glfwGetWindowSize(a.window, &ww, &wh);
  const float sx = float(a.width) / std::max(1, ww), sy = float(a.height) / std::max(1, wh);
  vec2 m(float(mx) * sx, float(my) * sy);
  const bool left = glfwGetMouseButton(a.window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  const bool right = glfwGetMouseButton(a.window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  const bool middle = glfwGetMouseButton(a.window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  const bool shift = glfwGetKey(a.window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(a.window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  DragState& d = a.drag;
  const bool press_left = left && !d.was_left, release_left = !left && d.was_left;
  const bool press_other = (right && !d.was_right) || (middle && !d.was_middle);
  d.was_left = left;
  d.was_right = right;
  d.was_middle = middle;
  const vec2 delta = m - a.drag.last_mouse;
  a.drag.last_mouse = m;

  const float splitter_x = a.rect3.x;
  if (!io.WantCaptureMouse) {
    // Splitter between the views.
    if (press_left && std::abs(m.x - splitter_x) < 5) a.splitter_drag = true;
    if (a.splitter_drag) {
      if (!left) a.splitter_drag = false;
      float w = std::max(100.0f, a.width - kPanelWidth);
      a.split = std::clamp((m.x - kPanelWidth) / w, 0.15f, 0.85f);
      layout_views(a);
      return;
    }
  }
  ViewId over = a.rect2.contains(m) ? ViewId::Pattern : a.rect3.contains(m) ? ViewId::Sheet : ViewId::None;
  if (io.WantCaptureMouse && a.drag.view == ViewId::None && !a.drag.orbit && !a.drag.pan) over = ViewId::None;

  // Hover.
  int hover = -1;
  if (over != ViewId::None && a.drag.view == ViewId::None) hover = editor::pick_point(screen_points(a, over), Vec2(m.x, m.y), 9);
  if (hover != a.hovered) a.hovered = hover;
  a.hovered_anchor = -1;
  if (hover < 0 && over != ViewId::None && a.drag.view == ViewId::None)
    a.hovered_anchor = editor::pick_point(anchor_screen_points(a, over), Vec2(m.x, m.y), 9);

  // Camera: right drag orbits (3D) or pans (2D); middle or shift+right pans; wheel zooms (in scroll callback).
  if (press_other && over != ViewId::None) {
    a.drag.orbit = right && !shift && over == ViewId::Sheet;
    a.drag.pan = !a.drag.orbit;
    a.drag.view = ViewId::None;
  }
  if (a.drag.orbit || a.drag.pan) {
    if (!right && !middle) {
      a.drag.orbit = a.drag.pan = false;
    } else if (a.drag.orbit) {
      a.cam3.yaw -= delta.x * 0.01f;
      a.cam3.pitch = std::clamp(a.cam3.pitch + delta.y * 0.01f, -1.55f, 1.55f);
    } else if (a.rect2.contains(m - delta)) {
      a.cam2.center -= vec2(delta.x, -delta.y) * (2 * a.cam2.half_height / a.rect2.h);
    } else {
      mat4 inv = glm::inverse(view_proj3(a, a.rect3.w / a.rect3.h));
      vec3 right_v = glm::normalize(vec3(inv[0])), up_v = glm::normalize(vec3(inv[1]));
      float k = a.cam3.distance / a.rect3.h;
      a.cam3.target -= (right_v * delta.x - up_v * delta.y) * k;
    }
    return;
  }

  if (press_left && over != ViewId::None && hover < 0 && a.hovered_anchor >= 0) {
    // An anchor drags alone, in every mode: its 3D position (sheet view) or its pattern position.
    a.drag.view = over;
    a.drag.start_selection = a.selection.points;
    a.drag.start_pins = a.pinned;
    if (over == ViewId::Sheet) {
      const vec3 n = glm::normalize(eye3(a) - a.cam3.target);
      a.drag.gesture.emplace(editor::DragGesture::press_anchor_sheet(a.scene, a.hovered_anchor, mouse_ray(a, m), Vec3(n.x, n.y, n.z)));
    } else {
      const vec2 at = to_pattern(a, m);
      a.drag.gesture.emplace(editor::DragGesture::press_anchor_pattern(a.scene, a.hovered_anchor, Vec2(at.x, at.y)));
    }
    return;
  }
  if (press_left && over != ViewId::None) {
    const int hit = hover;
    if (hit >= 0) {
      if (!a.selection.contains(hit) || shift) a.selection.click(hit, shift);
      std::vector<int> grabbed(a.selection.points.begin(), a.selection.points.end());
      if (grabbed.empty()) return;
      if (over == ViewId::Sheet)
        if (const Message m = editor::drag_refusal(a.scene, a.have_result && a.result.crease_pattern.solved); !m.code.empty()) {
          set_status(a, m.text, true);  // the scene stays as it is
          return;
        }
      a.drag.view = over;
      a.drag.start_selection = a.selection.points;
      a.drag.start_pins = a.pinned;
      if (over == ViewId::Sheet) {
        // The sheet a paper drag moves: the fold on screen when it is this scene's, else folded anew.
        const auto& T = a.result.tree;
        const bool current = a.have_result && T.contour_points == int(a.scene.pattern.size()) &&
                             std::equal(a.scene.pattern.begin(), a.scene.pattern.end(), T.pattern.begin()) &&
                             std::equal(a.scene.contour.begin(), a.scene.contour.end(), T.position.begin());
        const vec3 n = glm::normalize(eye3(a) - a.cam3.target);
        // A crease pattern's drag starts from the solved state on screen.
        const CreaseState* solved = a.have_result && a.result.crease_pattern.solved ? &a.result.crease_pattern.state : nullptr;
        a.drag.gesture.emplace(editor::DragGesture::press_sheet(a.scene, current ? &T : nullptr, grabbed, hit, a.pinned,
                                                                a.drag_mode, mouse_ray(a, m), Vec3(n.x, n.y, n.z), solved));
      } else {
        const vec2 at = to_pattern(a, m);
        a.drag.gesture.emplace(editor::DragGesture::press_pattern(a.scene, grabbed, Vec2(at.x, at.y)));
      }
    } else {
      a.drag.boxing = true;
      a.drag.view = over;
      a.drag.box_start = a.drag.box_end = m;
      if (!shift) a.selection.clear();
    }
    return;
  }
  if (a.drag.boxing) {
    a.drag.box_end = m;
    if (release_left) {
      for (int i : editor::box_select(screen_points(a, a.drag.view), Vec2(a.drag.box_start.x, a.drag.box_start.y), Vec2(m.x, m.y)))
        a.selection.points.insert(i);
      a.drag.boxing = false;
      a.drag.view = ViewId::None;
    }
    return;
  }
  if (!a.drag.gesture) return;
  editor::DragGesture& g = *a.drag.gesture;
  bool changed = false;
  if (g.view() == editor::DragGesture::View::Sheet) {
    int axis = -1;  // hold X, Y or Z to move along that axis only
    for (int k = 0; k < 3; ++k)
      if (glfwGetKey(a.window, GLFW_KEY_X + k) == GLFW_PRESS) axis = k;
    changed = g.move(mouse_ray(a, m), axis);
  } else {
    const vec2 at = to_pattern(a, m);
    changed = g.move_to(Vec2(at.x, at.y));
  }
  // The gesture's scene on screen. A paper drag may insert points (where turned hinges meet the
  // border): selection and pins follow them.
  auto show = [&] {
    a.scene.pattern = g.scene().pattern;
    a.scene.contour = g.scene().contour;
    a.scene.anchors = g.scene().anchors;
    a.scene.creases = g.scene().creases;  // a crease drag's frame has the sheet's own creases
    a.scene.holes = g.scene().holes;      // holes and lips turn with their piece (a paper or crease drag)
    a.scene.cuts = g.scene().cuts;
    a.scene.pieces = g.scene().pieces;
    const auto& idx = g.index_of_start();
    a.selection.points.clear();
    for (int i : a.drag.start_selection) a.selection.points.insert(idx[i]);
    a.pinned.clear();
    for (int i : a.drag.start_pins) a.pinned.insert(idx[i]);
  };
  if (changed) {
    show();
    if (a.timeline.record) timeline_record(a);
    else timeline_edited(a);
    request_fold(a, true);
  }
  if (release_left) {
    if (g.settle()) show();
    // In paper mode an edit of the pattern changes the sheet itself: the contour is then made valid.
    if (g.view() == editor::DragGesture::View::Pattern && a.drag_mode == editor::DragMode::Paper && g.anchor() < 0 &&
        !g.release("").empty())
      make_contour_valid(a);
    commit_edit(a, g.start(), g.anchor() >= 0 ? "drag anchor" : g.view() == editor::DragGesture::View::Sheet ? "drag contour" : "drag pattern");
    a.drag.gesture.reset();
    a.drag.view = ViewId::None;
    request_fold(a);  // full quality once the drag ends
  }
}

void on_scroll(GLFWwindow* w, double dx, double dy) {
  ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
  App* a = static_cast<App*>(glfwGetWindowUserPointer(w));
  if (!a || ImGui::GetIO().WantCaptureMouse) return;
  double mx, my;
  glfwGetCursorPos(w, &mx, &my);
  float f = std::pow(0.88f, float(dy));
  if (a->rect2.contains(vec2(float(mx), float(my)))) a->cam2.half_height *= f;
  else a->cam3.distance *= f;
}

// Shortcut keys come from the GLFW key callback (queued), so a press and release between two frames
// is not lost.
void keys(App& a) {
  std::vector<std::pair<int, int>> pressed;
  pressed.swap(a.key_presses);
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  for (auto [key, mods] : pressed) {
    const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
    if (key == GLFW_KEY_Z && ctrl) {
      step_history(a, shift);
    } else if (key == GLFW_KEY_S && ctrl) {
      save_scene(a);
    } else if (key == GLFW_KEY_Q && ctrl) {
      ask_or_do(a, App::Pending::Quit, "");
    } else if (key == GLFW_KEY_F12) {
      take_screenshot(a);
    } else if (key == GLFW_KEY_F && !ctrl) {
      frame_all(a);
    } else if (key == GLFW_KEY_PAGE_DOWN) {  // down the page: deeper into the recursion
      a.stepper.next();
    } else if (key == GLFW_KEY_PAGE_UP) {
      a.stepper.previous();
    }
  }
}

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  App* a = static_cast<App*>(glfwGetWindowUserPointer(w));
  if (a && action == GLFW_PRESS) a->key_presses.emplace_back(key, mods);
}

}  // namespace paperfold::app
