// The studio's panel (Dear ImGui): scene, edit, levels, display, fold options, statistics, messages,
// screenshots; and the unsaved-changes prompt.
#include "app/studio.h"


#include "io/mesh_formats.h"

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

void option_widgets(App& a) {
  bool changed = false;
  for (const auto& f : fold_option_fields()) {
    ImGui::PushID(f.name);
    if (f.type == OptionField::Type::Bool) {
      changed |= ImGui::Checkbox(f.name, f.as_bool(a.options));
    } else if (f.type == OptionField::Type::Int) {
      int v = *f.as_int(a.options);
      if (ImGui::InputInt(f.name, &v)) {
        *f.as_int(a.options) = std::clamp(v, int(f.min_value), int(f.max_value));
        changed = true;
      }
    } else {
      double v = *f.as_double(a.options);
      if (ImGui::InputDouble(f.name, &v, 0, 0, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue)) {
        if (v >= f.min_value && v <= f.max_value) {
          *f.as_double(a.options) = v;
          changed = true;
        } else {
          a.messages = {{Message::Severity::Error, "bad_option",
                         std::string(f.name) + " must be in [" + std::to_string(f.min_value) + ", " + std::to_string(f.max_value) + "]", -1}};
        }
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.help);
    ImGui::PopID();
  }
  if (ImGui::Button("Reset to defaults")) {
    a.options = FoldOptions{};
    changed = true;
  }
  if (changed) {
    a.scene.settings = a.options;
    a.unsaved = true;
    request_fold(a);
  }
}

void unsaved_prompt(App& a) {
  if (a.pending == App::Pending::None) return;
  ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", a.scene.name.c_str());
    ImGui::TextDisabled("S: save, D: discard, Esc: cancel");
    // Keys answer too (taken from the queue, so keys() does not also act on them).
    int key = 0;
    for (auto [k, mods] : a.key_presses)
      if (!mods && (k == GLFW_KEY_S || k == GLFW_KEY_D || k == GLFW_KEY_ESCAPE)) key = k;
    if (key) a.key_presses.clear();
    if (ImGui::Button("Save") || key == GLFW_KEY_S) {
      save_scene(a);
      if (!a.unsaved) do_pending(a);
      else a.pending = App::Pending::None;  // the save failed: the message says why; nothing is lost
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard") || key == GLFW_KEY_D) {
      do_pending(a);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || key == GLFW_KEY_ESCAPE) {
      a.pending = App::Pending::None;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void panel(App& a) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(a.height)));
  // The panel's background is a clear of its strip (frame()), not a blended rectangle: on a software
  // renderer that blend is a millisecond a frame.
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
  ImGui::Begin("paperfold", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PopStyleColor();
  ImGui::Text("%s%s", a.scene.name.c_str(), a.unsaved ? " *" : "");
  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputText("path", a.path_buffer, sizeof a.path_buffer);
    if (ImGui::Button("Open")) ask_or_do(a, App::Pending::OpenFile, a.path_buffer);
    ImGui::SameLine();
    if (ImGui::Button("Save")) save_scene(a);
    ImGui::SameLine();
    if (ImGui::BeginCombo("##examples", "Examples")) {
      for (size_t i = 0; i < assets::count(); ++i) {
        if (ImGui::Selectable(assets::name_at(i))) ask_or_do(a, App::Pending::OpenExample, assets::name_at(i));
      }
      ImGui::EndCombo();
    }
    ImGui::InputText("export", a.export_buffer, sizeof a.export_buffer);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("mesh file by extension: %s", io::supported_mesh_extensions());
    ImGui::SameLine();
    if (ImGui::Button("Export") && a.have_result) {
      io::ExportOptions o;
      o.obj_textured = a.export_textured;
      o.texture_image = a.image_path;
      std::string err = io::write_mesh_file(a.export_buffer, shown_mesh(a), a.result.tree, a.scene.name, o);
      a.status = err.empty() ? std::string("exported ") + a.export_buffer : err;
    }
    ImGui::Checkbox("OBJ with texture", &a.export_textured);
    if (ImGui::Button("Undo")) step_history(a, false);
    ImGui::SameLine();
    if (ImGui::Button("Redo")) step_history(a, true);
    ImGui::SameLine();
    ImGui::TextDisabled("%zu edits", a.history.size());
  }
  if (ImGui::CollapsingHeader("Edit", ImGuiTreeNodeFlags_DefaultOpen)) {
    int mode = int(a.drag_mode);
    ImGui::RadioButton("paper", &mode, 0);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("The sheet moves as paper: its folds turn as hinges and new creases form;\nno chord stretches.");
    ImGui::SameLine();
    ImGui::RadioButton("chain", &mode, 1);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The contour as an inextensible chain: neighbours follow, chords may stretch.");
    ImGui::SameLine();
    ImGui::RadioButton("free", &mode, 2);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Only the grabbed points move.");
    a.drag_mode = editor::DragMode(mode);
    if (ImGui::Button("Make valid")) {
      const Scene before = a.scene;
      if (make_contour_valid(a)) {
        commit_edit(a, before, "make valid");
        request_fold(a);
      }
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Move the contour to the nearest one a simple sheet has: edges keep their length,\n"
                        "no chord is longer than in the pattern (for a file's contour, free edits, FOLD imports).");
    ImGui::SameLine();
    if (ImGui::Button("Pin selected")) for (int p : a.selection.points) a.pinned.insert(p);
    ImGui::SameLine();
    if (ImGui::Button("Unpin all")) a.pinned.clear();
    ImGui::Checkbox("draft while dragging", &a.draft_while_dragging);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Fold with straight folds only during a drag (fast), with every option on release.");
    ImGui::TextDisabled("%zu selected, %zu pinned. Drag points; hold X/Y/Z for an axis.", a.selection.points.size(), a.pinned.size());
  }
  if (ImGui::CollapsingHeader("Levels", ImGuiTreeNodeFlags_DefaultOpen)) {
    int level = a.stepper.level;
    if (ImGui::SliderInt("level", &level, 0, std::max(0, a.stepper.depth))) a.stepper.level = level;
    if (ImGui::Button("< prev")) a.stepper.previous();
    ImGui::SameLine();
    if (ImGui::Button("next >")) a.stepper.next();
    ImGui::SameLine();
    ImGui::Checkbox("play", &a.stepper.playing);
    if (a.stepper.level < a.stepper.depth) ImGui::TextColored(ImVec4(0.8f, 0.6f, 0, 1), "level %d folds in yellow", a.stepper.level);
  }
  if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool ch = false;
    ch |= ImGui::Checkbox("creases", &a.show_creases);
    ImGui::SameLine();
    ch |= ImGui::Checkbox("wireframe", &a.wireframe);
    ImGui::SameLine();
    ch |= ImGui::Checkbox("folds 2D", &a.show_folds2d);
    ch |= ImGui::Checkbox("edge length error", &a.show_error);
    ch |= ImGui::SliderFloat("error range", &a.error_max, 0.001f, 0.2f, "%.3f", ImGuiSliderFlags_Logarithmic);
    // Legend of the error colour map.
    ImDrawList* dl = ImGui::GetWindowDrawList();
    ImVec2 p = ImGui::GetCursorScreenPos();
    for (int i = 0; i < 64; ++i) {
      vec3 c = colormap(i / 63.0f);
      dl->AddRectFilled(ImVec2(p.x + i * 4, p.y), ImVec2(p.x + i * 4 + 4, p.y + 12), ImColor(c.r, c.g, c.b));
    }
    ImGui::Dummy(ImVec2(256, 14));
    ImGui::Text("0%%%*s%.1f%%", 40, "", 100 * a.error_max);
    ImGui::TextColored(ImVec4(0.9f, 0.1f, 0.1f, 1), "mountain");
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.1f, 0.25f, 0.95f, 1), "valley");
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.9f, 0.0f, 0.8f, 1), "stretched contour edge");
    ImGui::SliderFloat("flag contour edges off by", &a.flag_tolerance, 0.001f, 0.2f, "%.3f", ImGuiSliderFlags_Logarithmic);
    ImGui::Checkbox("##grid", &a.show_grid);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("grid lines on the sheet");
    ImGui::SameLine();
    ImGui::SliderFloat("grid", &a.grid_spacing, 0.01f, 1.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    ImGui::SetNextItemWidth(a.image.get() ? 150.0f : 230.0f);
    ImGui::InputText("##image", a.image_buffer, sizeof a.image_buffer);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("an image (PNG, JPEG, ...) over the pattern's bounding square");
    ImGui::SameLine();
    if (ImGui::Button("Load image")) {
      std::string err = load_image(a, a.image_buffer);
      a.status = err.empty() ? "image " + a.image_path : err;
    }
    if (a.image.get()) {
      ImGui::SameLine();
      if (ImGui::Button("No image")) {
        a.image.reset();
        a.image_path.clear();
      }
    }
    if (ImGui::Button("Frame all")) frame_all(a);
    for (const char* v : {"front", "top", "right", "iso"}) {
      ImGui::SameLine();
      if (ImGui::Button(v)) set_camera(a, v);
    }
    if (ch) a.mesh_dirty = true;
  }
  if (ImGui::CollapsingHeader("Fold options")) option_widgets(a);
  if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen) && a.have_result) {
    const MeshStats& s = a.shown_stats;
    ImGui::Text("vertices %d  triangles %d", s.vertices, s.triangles);
    ImGui::Text("folds: %d straight, %d curved, %d kinked; depth %d", a.result.straight_folds, a.result.curved_folds,
                a.result.kinked_folds, a.result.depth);
    ImGui::Text("edge error: mean %.3f%%  max %.3f%%", 100 * s.mean_rel_edge_error, 100 * s.max_rel_edge_error);
    ImGui::Text("area ratio %.4f   fold %.2f ms", s.area_ratio, a.result.time_ms);
  }
  if (a.worker.busy()) ImGui::TextColored(ImVec4(0.2f, 0.5f, 0.9f, 1), "folding... %c", "|/-\\"[int(ImGui::GetTime() * 8) % 4]);
  // Warnings, errors and the last action's result, under the statistics they are about.
  for (const auto& m : a.messages) {  // wrapped: they name the element and can be long
    ImGui::PushStyleColor(ImGuiCol_Text, m.severity == Message::Severity::Error ? ImVec4(0.85f, 0.1f, 0.1f, 1)
                                                                                : ImVec4(0.75f, 0.5f, 0, 1));
    ImGui::TextWrapped("%s", m.text.c_str());
    ImGui::PopStyleColor();
  }
  if (!a.status.empty()) ImGui::TextWrapped("%s", a.status.c_str());
  if (ImGui::CollapsingHeader("Screenshot", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Combo("of", &a.shot_target, "window\0pattern view\0sheet view\0");
    ImGui::Combo("scale", &a.shot_scale, "1x\0" "1x\0" "2x\0" "2x\0" "4x\0");
    if (a.shot_scale == 0) a.shot_scale = 1;
    if (ImGui::Button("Save PNG (F12)")) take_screenshot(a);
    if (!a.last_shot.empty()) ImGui::TextWrapped("%s", a.last_shot.c_str());
  }
  ImGui::End();
  // Box selection rectangle.
  if (a.drag.boxing) {
    ImGui::GetForegroundDrawList()->AddRect(ImVec2(a.drag.box_start.x, a.drag.box_start.y),
                                            ImVec2(a.drag.box_end.x, a.drag.box_end.y), IM_COL32(40, 120, 220, 255));
  }
}

}  // namespace paperfold::app
