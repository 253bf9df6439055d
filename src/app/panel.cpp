// The studio's panel (Dear ImGui): scene, edit, levels, display, fold options, statistics, messages,
// screenshots; and the unsaved-changes prompt.
#include "app/studio.h"
#include "core/sheet/pieces.h"

#include <filesystem>
#include "core/creases/crease_pattern.h"


#include <cstdio>
#include <string_view>

#include "io/mesh_formats.h"

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {

// Readable labels for the fold options; the tooltip keeps the `settings` name and the help text.
// `percent`: the value is a share shown (and typed) in percent.
struct OptionLabel {
  const char* name;
  const char* label;
  bool percent;
};
constexpr OptionLabel kOptionLabels[] = {
    {"length_tolerance", "straight fold tolerance %", true},
    {"planarity_tolerance", "planar piece tolerance %", true},
    {"edge_search", "chord ends along edges", false},
    {"curved_folds", "curved folds (cubics)", false},
    {"kinked_folds", "kinked folds", false},
    {"curved_creases", "creases curved in the pattern", false},
    {"curved_crease_min_gain", "curved crease min gain %", true},
    {"sharp_creases", "sharp creases (curved, 2D)", false},
    {"sharp_crease_angle", "sharp crease min angle", false},
    {"sharp_crease_gain", "sharp crease min gain %", true},
    {"sharp_crease_tries", "sharp crease tries", false},
    {"sharp_crease_samples", "sharp crease points", false},
    {"sharp_crease_max_strain", "sharp crease max strain %", true},
    {"min_error_leaves", "bent pieces: least error", false},
    {"check_self_intersections", "find self-intersections", false},
    {"intersection_free_ratio", "no-crossing error ratio", false},
    {"polish", "polish (move inner vertices)", false},
    {"polish_max_edge", "polish: refine to edge %", true},
    {"polish_bending", "polish: bending weight", false},
    {"polish_iterations", "polish: iterations", false},
    {"polish_splits", "polish: split rounds", false},
    {"polish_split_strain", "polish: split above strain %", true},
    {"compare_straight", "compare with straight only", false},
    {"ignore_creases", "ignore creases (border only)", false},
    {"curved_min_gain", "curved fold min gain %", true},
    {"split_min_gain", "split min gain %", true},
    {"curve_solver", "curve solver", false},
    {"solver_max_iterations", "solver iterations", false},
    {"min_region_size", "min region (spacings)", false},
    {"max_points", "max contour points", false},
    {"max_depth", "max depth", false},
    {"max_splits", "max splits", false},
    {"mesh_shape_bound", "mesh shape bound", false},
    {"mesh_max_edge", "max mesh edge %", true},
    {"stretch_tolerance", "stretch warning %", true},
    {"distortion_warning", "distortion warning %", true},
    {"flat_angle_degrees", "flat below (degrees)", false},
};

const OptionLabel* label_of(const char* name) {
  for (const auto& l : kOptionLabels)
    if (std::string_view(l.name) == name) return &l;
  return nullptr;
}

}  // namespace

void option_widgets(App& a) {
  bool changed = false;
  for (const auto& f : fold_option_fields()) {
    ImGui::PushID(f.name);
    const OptionLabel* L = label_of(f.name);
    const char* label = L ? L->label : f.name;
    const bool percent = L && L->percent;
    if (f.type == OptionField::Type::Bool) {
      changed |= ImGui::Checkbox(label, f.as_bool(a.options));
    } else if (std::string_view(f.name) == "curve_solver") {
      int v = *f.as_int(a.options);
      if (ImGui::Combo(label, &v, "Levenberg-Marquardt\0L-BFGS\0")) {
        *f.as_int(a.options) = v;
        changed = true;
      }
    } else if (f.type == OptionField::Type::Int) {
      int v = *f.as_int(a.options);
      if (ImGui::InputInt(label, &v)) {
        *f.as_int(a.options) = std::clamp(v, int(f.min_value), int(f.max_value));
        changed = true;
      }
    } else {
      const double k = percent ? 100 : 1;
      double v = *f.as_double(a.options) * k;
      if (ImGui::InputDouble(label, &v, 0, 0, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue)) {
        if (v / k >= f.min_value && v / k <= f.max_value) {
          *f.as_double(a.options) = v / k;
          changed = true;
        } else {
          char text[160];
          std::snprintf(text, sizeof text, "%s must be in [%.6g, %.6g]%s", label, f.min_value * k, f.max_value * k,
                        percent ? " %" : "");
          set_status(a, text, true);
        }
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n(settings: \"%s\")", f.help, f.name);
    ImGui::PopID();
  }
  if (ImGui::Button("Reset to defaults")) {
    a.options = FoldOptions{};
    changed = true;
  }
  if (changed) {
    a.scene.settings = a.options;
    a.settings_changed = true;
    update_unsaved(a);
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

// A file's message starts with the file's path: the panel names the file alone (the Scene section
// shows the path).
std::string panel_text(const std::string& text) {
  const size_t colon = text.find(": ");
  if (colon == std::string::npos || text.find('/') >= colon) return text;
  return std::filesystem::path(text.substr(0, colon)).filename().string() + text.substr(colon);
}

// The last action's result, then the warnings and errors of the sheet on screen (each with "show"
// when it names a point or an edge): in a bounded area that scrolls, so the panel keeps its size
// whatever a file says.
void message_area(App& a) {
  if (a.messages.empty() && a.status.empty()) return;
  const float line = ImGui::GetTextLineHeightWithSpacing();
  ImGui::BeginChild("##messages", ImVec2(0, 4.4f * line), false);
  // The last action's result first: it answers what the user just did, so it is never scrolled away.
  if (!a.status.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, a.status_error ? ImVec4(0.85f, 0.1f, 0.1f, 1) : ImGui::GetStyle().Colors[ImGuiCol_Text]);
    ImGui::TextWrapped("%s", a.status.c_str());
    ImGui::PopStyleColor();
  }
  for (size_t k = 0; k < a.messages.size(); ++k) {
    const Message& m = a.messages[k];
    if (m.index >= 0 && m.index < int(a.scene.contour.size())) {
      ImGui::PushID(int(k));
      if (ImGui::SmallButton("show")) show_message(a, m);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("frame contour point %d and turn the error colours on", m.index);
      ImGui::PopID();
      ImGui::SameLine();
    }
    ImGui::PushStyleColor(ImGuiCol_Text, m.severity == Message::Severity::Error ? ImVec4(0.85f, 0.1f, 0.1f, 1)
                                                                                : ImVec4(0.7f, 0.45f, 0, 1));
    ImGui::TextWrapped("%s", panel_text(m.text).c_str());
    ImGui::PopStyleColor();
  }
  ImGui::EndChild();
}

void panel(App& a) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(a.height)));
  // The panel's background is a clear of its strip (frame()), not a blended rectangle: on a software
  // renderer that blend is a millisecond a frame.
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
  ImGui::Begin("paperfold", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PopStyleColor();
  // Labels sit right of their items: items take a fixed width so the labels fit the panel.
  ImGui::PushItemWidth(ImGui::GetFontSize() * 12);
  ImGui::Text("%s%s", a.scene.name.c_str(), a.unsaved ? " *" : "");
  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##path", a.path_buffer, sizeof a.path_buffer);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nscene file: .json, .fold or .svg (Open), .json (Save)", a.path_buffer);
    if (ImGui::Button("Open")) ask_or_do(a, App::Pending::OpenFile, a.path_buffer);
    ImGui::SameLine();
    if (ImGui::Button("Save")) save_scene(a);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##examples", "Examples")) {
      for (size_t i = 0; i < assets::count(); ++i) {
        if (ImGui::Selectable(assets::name_at(i))) ask_or_do(a, App::Pending::OpenExample, assets::name_at(i));
      }
      ImGui::EndCombo();
    }
    const float button = ImGui::CalcTextSize("Export").x + 2 * ImGui::GetStyle().FramePadding.x;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - button - ImGui::GetStyle().ItemSpacing.x);
    ImGui::InputText("##export", a.export_buffer, sizeof a.export_buffer);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("mesh file by extension: %s", io::supported_mesh_extensions());
    ImGui::SameLine();
    if (ImGui::Button("Export") && a.have_result) {
      io::ExportOptions o;
      o.obj_textured = a.export_textured;
      o.texture_image = a.image_path;
      std::string err = io::write_mesh_file(a.export_buffer, shown_mesh(a), a.result.tree, a.scene.name, o);
      set_status(a, err.empty() ? "exported " + shown_path(a.export_buffer) : err, !err.empty());
    }
    ImGui::Checkbox("OBJ with texture", &a.export_textured);
    if (ImGui::Button("Undo")) step_history(a, false);
    ImGui::SameLine();
    if (ImGui::Button("Redo")) step_history(a, true);
    ImGui::SameLine();
    const size_t c = a.history.cursor();
    if (!a.unsaved) ImGui::TextDisabled("saved");
    else if (a.saved_cursor == std::string::npos || a.settings_changed) ImGui::TextDisabled("unsaved changes");
    else ImGui::TextDisabled("%zu edit%s since saved", c > a.saved_cursor ? c - a.saved_cursor : a.saved_cursor - c,
                             (c > a.saved_cursor ? c - a.saved_cursor : a.saved_cursor - c) == 1 ? "" : "s");
  }
  if (is_unfolded_crease_pattern(a.scene) && !a.options.ignore_creases &&
      ImGui::CollapsingHeader("Crease pattern", ImGuiTreeNodeFlags_DefaultOpen)) {
    float amount = float(a.options.fold_amount);
    ImGui::SetNextItemWidth(-1);
    const bool moved = ImGui::SliderFloat("##fold_amount", &amount, 0.0f, 1.0f, "fold amount %.2f");
    if (ImGui::IsItemActivated()) a.fold_amount_at_press = a.options.fold_amount;
    if (moved) {
      a.options.fold_amount = std::clamp(double(amount), 0.0, 1.0);
      a.scene.settings = a.options;
      request_fold(a);
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) {  // one undoable edit per slide
      Scene before = a.scene;
      before.settings.fold_amount = a.fold_amount_at_press;
      commit_edit(a, before, "fold amount");
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("How far every mountain and valley turns toward its angle (0 flat, 1 fully),\n"
                        "with rigid facets where the pattern allows it.");
    if (a.have_result && a.result.crease_pattern.solved) {
      const CreaseSolveReport& R = a.result.crease_pattern.report;
      ImGui::TextDisabled("%s, creases %.2f deg rms from their goal", R.rigid ? "rigid" : "facets bend", R.crease_angle_rms_error);
      if (!R.rigid) ImGui::TextDisabled("facets bend by up to %.2f deg", R.facet_bending_max);
      if (!R.converged) ImGui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), "the solver did not converge");
    }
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
    if (!a.scene.pieces.empty() && a.scene.cuts.empty()) {
      // The drag edits the scene's own outline: another piece is brought first to be edited.
      if (ImGui::Button("Next piece")) {
        const Scene before = a.scene;
        a.scene = rotate_pieces(a.scene);
        a.selection.clear();
        a.pinned.clear();
        commit_edit(a, before, "next piece");
        request_fold(a);
      }
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Its points are the handles; the one edited before goes last.");
      ImGui::SameLine();
      ImGui::TextDisabled("%zu pieces; the handles are on one", a.scene.pieces.size() + 1);
    }
    ImGui::Checkbox("draft while dragging", &a.draft_while_dragging);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Fold with straight folds only during a drag (fast), with every option on release.");
    // The point under the cursor has its own tooltip (index and position), so one line says the rest.
    ImGui::TextDisabled("%zu selected, %zu pinned; X, Y or Z keeps to an axis", a.selection.points.size(), a.pinned.size());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Drag points in either view. Hold X, Y or Z while dragging in the sheet view to move along that axis.\n"
                        "Shift-click adds to the selection; drag on empty space to select with a box.");
  }
  {
    const std::string title = a.scene.keyframes.empty() ? std::string("Animation")
                                                         : "Animation: " + std::to_string(a.scene.keyframes.size()) + " keyframes";
    if (ImGui::CollapsingHeader((title + "###animation").c_str(), a.scene.keyframes.empty() ? 0 : ImGuiTreeNodeFlags_DefaultOpen))
      timeline_panel(a);
  }
  // The recursion's levels, when it has any (a crease pattern's solved sheet is one piece).
  if (a.stepper.depth > 0 && ImGui::CollapsingHeader("Levels", ImGuiTreeNodeFlags_DefaultOpen)) {
    int level = a.stepper.level;
    if (ImGui::SliderInt("level", &level, 0, std::max(0, a.stepper.depth))) a.stepper.level = level;
    if (ImGui::Button("< prev")) a.stepper.previous();
    ImGui::SameLine();
    if (ImGui::Button("next >")) a.stepper.next();
    ImGui::SameLine();
    ImGui::Checkbox("play", &a.stepper.playing);
    ImGui::SameLine();
    ImGui::TextDisabled("PgDn deeper, PgUp back");
    if (a.stepper.level < a.stepper.depth)
      ImGui::TextColored(ImVec4(kNewFold.r * 0.8f, kNewFold.g * 0.8f, kNewFold.b * 0.8f, 1), "level %d: its new folds in yellow", a.stepper.level);
  }
  if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool ch = false;
    ch |= ImGui::Checkbox("creases", &a.show_creases);
    ImGui::SameLine();
    ch |= ImGui::Checkbox("wireframe", &a.wireframe);
    ImGui::SameLine();
    ch |= ImGui::Checkbox("folds 2D", &a.show_folds2d);
    ch |= ImGui::Checkbox("edge length error", &a.show_error);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ch |= ImGui::SliderFloat("##bend", &a.bend_degrees, 0.0f, 30.0f, "bends under %.0f deg");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Folds that turn by less than this are drawn as smooth bends, not crease lines\n"
                        "(they still count in the levels and statistics; the scene's own creases always show).");
    float error_pct = 100 * a.error_max;
    if (ImGui::SliderFloat("error range", &error_pct, 0.1f, 20.0f, "%.1f %%", ImGuiSliderFlags_Logarithmic)) {
      a.error_max = error_pct / 100;
      ch = true;
    }
    // The legend of what is on screen: the error colour map, or creases and fold lines.
    if (a.show_error) {
      ImDrawList* dl = ImGui::GetWindowDrawList();
      ImVec2 p = ImGui::GetCursorScreenPos();
      for (int i = 0; i < 64; ++i) {
        vec3 c = colormap(i / 63.0f);
        dl->AddRectFilled(ImVec2(p.x + i * 4, p.y), ImVec2(p.x + i * 4 + 4, p.y + 12), ImColor(c.r, c.g, c.b));
      }
      ImGui::Dummy(ImVec2(256, 14));
      ImGui::Text("0 %%");
      ImGui::SameLine(256 - ImGui::CalcTextSize("00.0 %").x + ImGui::GetStyle().WindowPadding.x);
      ImGui::Text("%.1f %%", 100 * a.error_max);
      ImGui::TextDisabled("edge length error; creases: dark lines");
    } else {
      ImGui::TextColored(ImVec4(kMountain.r, kMountain.g, kMountain.b, 1), "mountain");
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(kValley.r, kValley.g, kValley.b, 1), "valley");
      ImGui::SameLine();
      ImGui::TextDisabled("creases%s (?)", a.scene.anchors.empty() ? "" : ", white points: anchors");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Pattern view: the scene's creases in mountain and valley colours; the method's fold lines\n"
                          "take a colour per level; thin grey ones are no crease; a light core marks a curved fold.\n"
                          "White points are the scene's anchors: inside points held in 3D.");
    }
    if (a.have_result && a.result.self_intersections > 0) {
      ImGui::TextColored(ImVec4(kCrossing.r, kCrossing.g, kCrossing.b, 1), "passes through itself: %d triangle pairs",
                         a.result.self_intersections);
    } else if (a.have_result && a.result.preferred_intersection_free) {
      ImGui::TextDisabled("kept a plainer sheet: it does not cross itself (?)");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The first fold passed through itself. A plainer one (straight folds only, or no sharp creases)\n"
                          "keeps its edge lengths nearly as well and does not, so it is the one shown\n"
                          "(fold option: no-crossing error ratio).");
    }
    float flag_pct = 100 * a.flag_tolerance;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(kStretched.r, kStretched.g, kStretched.b, 1));
    if (ImGui::SliderFloat("edges flagged", &flag_pct, 0.1f, 20.0f, "off by %.1f %%", ImGuiSliderFlags_Logarithmic))
      a.flag_tolerance = flag_pct / 100;
    ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("contour edges whose 3D length is off their pattern length by more than this turn magenta");
    ImGui::Checkbox("##grid", &a.show_grid);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("grid lines on the sheet");
    ImGui::SameLine();
    ImGui::SliderFloat("grid spacing", &a.grid_spacing, 0.01f, 1.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    const float load = ImGui::CalcTextSize("Load image").x + 2 * ImGui::GetStyle().FramePadding.x;
    const float none = a.image.get() ? ImGui::CalcTextSize("No image").x + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetStyle().ItemSpacing.x : 0;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - load - none - ImGui::GetStyle().ItemSpacing.x);
    ImGui::InputText("##image", a.image_buffer, sizeof a.image_buffer);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("an image (PNG, JPEG, ...) over the pattern's bounding square");
    ImGui::SameLine();
    if (ImGui::Button("Load image")) {
      std::string err = load_image(a, a.image_buffer);
      set_status(a, err.empty() ? "image " + shown_path(a.image_path) : err, !err.empty());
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
      if (ImGui::Button(v)) set_camera(a, v), frame_all(a);  // the sheet framed from the new side
    }
    if (ch) a.mesh_dirty = true;
  }
  if (ImGui::CollapsingHeader("Fold options")) option_widgets(a);
  if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen) && a.have_result) {
    // Of what is shown: the level's mesh and folds when the recursion is cut.
    const MeshStats& s = a.shown_stats;
    const bool cut = a.stepper.level < a.stepper.depth;
    int folds[6] = {0, 0, 0, 0, 0, 0};  // by SplitKind
    for (const Split& sp : a.result.tree.splits)
      if ((!cut || sp.level <= a.stepper.level) && int(sp.kind) >= 0 && int(sp.kind) < 6) ++folds[int(sp.kind)];
    if (cut) ImGui::Text("level %d of %d", a.stepper.level, a.result.depth);
    if (!a.scene.creases.empty() || !a.scene.anchors.empty())
      ImGui::TextWrapped("scene: %zu creases (%d folded), %zu anchors%s", a.scene.creases.size(), a.result.prescribed_creases,
                         a.scene.anchors.size(), a.options.ignore_creases ? " - ignored" : "");
    // Creases curved in the pattern go on the short first line, only when there are some.
    if (const int cc = folds[int(SplitKind::CurvedCrease)]; cc > 0)
      ImGui::TextWrapped("vertices %d, triangles %d; %d curved in 2D", s.vertices, s.triangles, cc);
    else
      ImGui::TextWrapped("vertices %d, triangles %d", s.vertices, s.triangles);
    if (folds[3] + folds[4] > 0)
      ImGui::TextWrapped("folds: %d prescribed, %d through anchors, %d straight, %d curved, %d kinked; depth %d", folds[3],
                         folds[4], folds[0], folds[1], folds[2], a.result.depth);
    else
      ImGui::TextWrapped("folds: %d straight, %d curved, %d kinked; depth %d", folds[0], folds[1], folds[2], a.result.depth);
    ImGui::TextWrapped("edge error: mean %.3f %%, max %.3f %%", 100 * s.mean_rel_edge_error, 100 * s.max_rel_edge_error);
    if (a.result.polished && !cut)
      ImGui::TextWrapped("area %.4f, %.1f ms, polished %.2g<-%.2g", s.area_ratio, a.result.time_ms, s.rms_edge_error,
                         a.result.greedy_rms_edge_error);
    else
      ImGui::TextWrapped("area ratio %.4f, fold %.2f ms", s.area_ratio, a.result.time_ms);
  }
  if (a.worker.busy()) ImGui::TextColored(ImVec4(0.2f, 0.5f, 0.9f, 1), "folding... %c", "|/-\\"[int(ImGui::GetTime() * 8) % 4]);
  message_area(a);
  if (ImGui::CollapsingHeader("Screenshot", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::Button("Save PNG (F12)")) take_screenshot(a);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.5f);
    ImGui::Combo("##shot_of", &a.shot_target, "whole window\0pattern view\0sheet view\0");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::Combo("##shot_scale", &a.shot_scale, "at 1x\0at 1x\0at 2x\0at 2x\0at 4x\0");
    if (a.shot_scale == 0) a.shot_scale = 1;
    ImGui::TextDisabled("into %s", shown_path(a.shot_dir).c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n(PAPERFOLD_SHOT_DIR sets the folder; files are never overwritten)",
                                                  a.last_shot.empty() ? "no screenshot yet" : a.last_shot.c_str());
    ImGui::SameLine();
    presentation_widgets(a);
  }
  record_panel(a);
  ImGui::PopItemWidth();
  a.panel_content_height = ImGui::GetCursorPosY() + ImGui::GetScrollY();
  ImGui::End();
  // Under the cursor in a view: the point's index and position.
  if (a.hovered >= 0 && a.hovered < int(a.scene.contour.size()) && !a.drag.gesture && !ImGui::GetIO().WantCaptureMouse) {
    const Vec3& q = a.scene.contour[a.hovered];
    ImGui::SetTooltip("point %d  (%.3g, %.3g, %.3g)", a.hovered, q.x(), q.y(), q.z());
  }
  // Box selection rectangle.
  if (a.drag.boxing) {
    ImGui::GetForegroundDrawList()->AddRect(ImVec2(a.drag.box_start.x, a.drag.box_start.y),
                                            ImVec2(a.drag.box_end.x, a.drag.box_end.y), IM_COL32(40, 120, 220, 255));
  }
}

// The presentation style of the sheet view, its pictures and clips.
void presentation_widgets(App& a) {
  Presentation& P = a.presentation;
  if (ImGui::Checkbox("Presentation", &P.enabled)) P.dirty = true;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("paper colours, ambient occlusion and a soft contact shadow in the sheet view;\nscreenshots of it are multisampled and have no panel");
  if (!P.enabled) return;
  ImGui::Checkbox("transparent PNG", &P.transparent);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("screenshots (and PNG-folder clips) with alpha 0 around the sheet:\nno background, ground or shadow");
  ImGui::ColorEdit3("front", &P.front.x, ImGuiColorEditFlags_NoInputs);
  ImGui::SameLine();
  ImGui::ColorEdit3("back", &P.back.x, ImGuiColorEditFlags_NoInputs);
  ImGui::SameLine();
  ImGui::ColorEdit3("ground", &P.background.x, ImGuiColorEditFlags_NoInputs);
  ImGui::SliderFloat("shadow", &P.shadow, 0, 1, "%.2f");
  const bool baked = P.occlusion > 0;
  ImGui::SliderFloat("occlusion", &P.occlusion, 0, 1, "%.2f");
  if (baked != (P.occlusion > 0)) P.dirty = true;  // from or to 0: baked again
}

// Record: a clip of the sheet view in the presentation style, one frame per loop.
void record_panel(App& a) {
  if (!ImGui::CollapsingHeader("Record")) return;
  ClipSpec& c = a.clip;
  Recording& R = a.recording;
  if (R.active) {
    ImGui::ProgressBar(float(R.frame_index) / float(std::max(1, R.frames)), ImVec2(-1, 0));
    ImGui::Text("frame %d of %d", R.frame_index, R.frames);
    if (ImGui::Button("Stop")) {
      finish_recording(a);
      R.writer = io::ClipWriter();  // abandoned: the partial file goes
      set_status(a, "recording stopped; nothing written", false);
    }
    return;
  }
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##clip", a.clip_buffer, sizeof a.clip_buffer);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("OUT.gif, OUT.mp4 or a folder DIR/ of PNGs");
  const bool keys = a.scene.keyframes.size() >= 2, creases = is_unfolded_crease_pattern(a.scene) && !a.options.ignore_creases;
  c.time_range = keys;
  c.fold_sweep = !keys && creases;
  if (keys) {
    c.from = a.scene.keyframes.front().time;
    c.to = a.scene.keyframes.back().time;
    ImGui::Text("keyframes %.2f to %.2f s", c.from, c.to);
  } else if (creases) {
    float ab[2] = {float(c.from), float(c.to)};
    ImGui::SliderFloat2("fold sweep", ab, 0, 1, "%.2f");
    c.from = ab[0], c.to = ab[1];
  }
  ImGui::Checkbox("turntable", &c.turntable);
  float fps = float(c.fps), seconds = float(c.duration);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
  ImGui::InputFloat("fps", &fps, 0, 0, "%.0f");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
  ImGui::InputFloat("seconds", &seconds, 0, 0, "%.1f");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: the keyframes' length, 3 s for a fold sweep, 6 s for a turntable");
  c.fps = std::clamp(double(fps), 1.0, 120.0);
  c.duration = std::clamp(double(seconds), 0.0, 600.0);
  if (ImGui::Button("Record clip")) {
    std::string why;
    c.path = a.clip_buffer;
    if (!io::clip_format_of(c.path, c.format, why)) {
      set_status(a, why, true);
    } else {
      a.presentation.both_views = false;  // a clip is the sheet view
      const int w = int(a.rect3.w), h = int(a.rect3.h);
      const std::string e = start_recording(a, c, w, h);
      if (!e.empty()) set_status(a, e, true);
    }
  }
  if (!R.last.empty()) ImGui::TextWrapped("%s", R.last.c_str());
}

}  // namespace paperfold::app
