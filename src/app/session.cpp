// The studio's session: the scene being edited, folds asked of the worker and collected, open, save,
// undo entries and the unsaved-changes flow.
#include "app/studio.h"

#include <cstdio>
#include <filesystem>


#include "editor/paper_drag.h"
#include "editor/make_valid.h"
#include "io/image.h"
#include "io/mesh_formats.h"
#include "io/scene_json.h"

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

const FoldMesh& shown_mesh(const App& a) {
  if (a.recording.showing) return a.recording.frame;
  if (a.timeline.showing && a.timeline.animation) return a.timeline.frame;
  return (a.stepper.level < a.stepper.depth && !a.level_mesh.triangles.empty()) ? a.level_mesh : a.result.mesh;
}

// Imported files (.fold, .svg) are saved as a scene next to them, never over the original.
std::string save_path_for(const std::string& opened) {
  const bool scene = opened.size() >= 5 && opened.compare(opened.size() - 5, 5, ".json") == 0;
  return scene ? opened : opened + ".json";
}

// Folds the current scene off the UI thread. A draft (while a drag is in progress, when the panel's
// "draft while dragging" is on) uses straight folds only, which is several times cheaper on bent
// sheets; releasing the drag asks for the full fold.
std::uint64_t request_fold(App& a, bool draft) {
  FoldOptions o = a.options;
  a.drafting = draft;
  if (draft && a.draft_while_dragging) {
    o = straight_folds_only(o);
    o.check_self_intersections = false;
  }
  FoldJob job{a.scene, o, a.stepper.level < a.stepper.depth ? a.stepper.level : -1};
  a.fold_requested = true;
  return a.worker.submit(std::move(job));
}

// Everything the old scene had goes: its fold and what is drawn of it, creases, anchors, keyframes,
// settings, pins, selection, undo history, messages and the image on the sheet. Folds asked for the
// old scene that finish later are not shown (collect skips jobs older than this scene's first).
void set_scene(App& a, const Scene& s, const std::string& path) {
  a.scene = s;
  a.timeline = {};
  a.options = s.settings;
  a.scene_path = path;
  std::snprintf(a.path_buffer, sizeof a.path_buffer, "%s", path.c_str());
  a.history = {};
  a.file_warnings.clear();
  a.messages.clear();
  a.selection.clear();
  a.pinned.clear();
  a.hovered = a.hovered_anchor = -1;
  a.drag = {};
  a.result = {};
  a.level_mesh = {};
  a.have_result = false;
  a.mesh_dirty = true;
  a.points_key = {};
  a.stepper = {};
  a.image.reset();
  a.image_path.clear();
  a.image_buffer[0] = 0;
  a.uv_offset = glm::vec2(0.0f);
  a.uv_scale = 1;
  a.settings_changed = false;
  a.saved_cursor = 0;
  update_unsaved(a);
  a.scene_first_job = request_fold(a);
  a.frame_first_fold = true;
}

// Moves the result of the worker onto the screen; a failed fold keeps the last good mesh.
void collect(App& a) {
  auto out = a.worker.take();
  if (!out || out->id < a.scene_first_job) return;  // a fold of the scene that was open before
  if (!out->result.ok) {
    a.messages = a.file_warnings;
    a.messages.insert(a.messages.end(), out->result.errors.begin(), out->result.errors.end());
    set_status(a, "kept the last good mesh", true);
    return;
  }
  a.messages = a.file_warnings;  // what the file said (unused creases, ...) stays with the sheet
  a.messages.insert(a.messages.end(), out->result.warnings.begin(), out->result.warnings.end());
  if (a.status == "kept the last good mesh") a.status.clear();  // an action's result (saved, made valid) stays
  a.result = std::move(out->result);
  a.level_mesh = std::move(out->level_mesh);
  a.have_result = true;
  a.shown_job = out->id;
  a.stepper.set_depth(a.result.depth);
  a.mesh_dirty = true;  // a new mesh arrived: the sheet buffers are rebuilt once, here only
  if (a.frame_first_fold) {  // the sheet as folded, not as its flat contour framed it on opening
    a.frame_first_fold = false;
    frame_all(a);
  }
}

void commit_edit(App& a, const Scene& before, const std::string& label) {
  auto cmd = editor::diff_command(label, before, a.scene);
  if (cmd.empty()) return;
  if (a.saved_cursor > a.history.cursor()) a.saved_cursor = std::string::npos;  // the redo tail with the saved state goes
  a.history.push(std::move(cmd));
  update_unsaved(a);
}

// Loads an image onto the sheet; on failure the message, and the current image stays.
std::string load_image(App& a, const std::string& path) {
  io::Image img;
  if (std::string e = io::read_image(path, img); !e.empty()) return e;
  a.image = render::make_texture(img.width, img.height, img.rgba.data());
  a.image_path = path;
  if (path != a.image_buffer) std::snprintf(a.image_buffer, sizeof a.image_buffer, "%s", path.c_str());
  return {};
}

// A path as the user can find it again: absolute (relative paths are relative to the working folder).
std::string shown_path(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

void set_status(App& a, const std::string& text, bool error) {
  a.status = text;
  a.status_error = error;
}

void save_scene(App& a) {
  std::string err = io::save_scene_file(a.path_buffer, a.scene);
  set_status(a, err.empty() ? "saved " + shown_path(a.path_buffer) : err, !err.empty());
  if (err.empty()) {
    a.scene_path = a.path_buffer;
    a.settings_changed = false;
    a.saved_cursor = a.history.cursor();
    update_unsaved(a);
  }
}

void open_scene(App& a, const std::string& path) {
  io::SceneLoad L = io::load_any_scene(path);  // .json scene, .fold or .svg crease pattern
  if (!L.ok()) {  // the current scene stays, and so do its warnings: the sheet still has them
    // The reader's message may start with the file's name (as the CLI prints it): said once, in full.
    std::string why = L.errors[0].text;
    for (const std::string& name : {path, shown_path(path)})
      if (why.rfind(name + ": ", 0) == 0) why = why.substr(name.size() + 2);
    set_status(a, "could not open " + shown_path(path) + ": " + why, true);
    return;
  }
  set_scene(a, *L.scene, save_path_for(path));
  set_status(a, "opened " + shown_path(path), false);
  a.file_warnings = a.messages = L.warnings;
  view_from_sheet(a);
}

void open_example(App& a, const std::string& name) {
  io::SceneLoad L = io::parse_scene_json(std::string(assets::find(name)), name);
  if (!L.ok()) {
    set_status(a, "could not open the example " + name + ": " + L.errors[0].text, true);
    return;
  }
  set_scene(a, *L.scene, name);
  set_status(a, "opened the example " + name, false);
  view_from_sheet(a);
}

void do_pending(App& a) {
  switch (a.pending) {
    case App::Pending::Quit: a.quit = true; break;
    case App::Pending::OpenFile: open_scene(a, a.pending_target); break;
    case App::Pending::OpenExample: open_example(a, a.pending_target); break;
    case App::Pending::None: break;
  }
  a.pending = App::Pending::None;
}

// Runs the action now, or first asks about unsaved changes (the modal in unsaved_prompt).
void ask_or_do(App& a, App::Pending action, const std::string& target) {
  a.pending = action;
  a.pending_target = target;
  if (!a.unsaved) do_pending(a);
}

bool load_initial(App& a, const std::string& path, std::string& error) {
  if (path.empty()) {
    set_scene(a, io::default_scene(), "scene.json");
    return true;
  }
  io::SceneLoad L = io::load_any_scene(path);
  if (!L.ok()) {
    error = L.errors[0].text;
    return false;
  }
  set_scene(a, *L.scene, save_path_for(path));
  a.file_warnings = a.messages = L.warnings;
  return true;
}

// Undo (or redo) one edit. An edit that changed the number of points (a paper drag's inserted crease
// ends) leaves indices that no longer match: the selection is cleared and pins beyond the end dropped.
void step_history(App& a, bool redo) {
  const size_t before = a.scene.pattern.size();
  const std::vector<Keyframe> keys = a.scene.keyframes;
  if (!(redo ? a.history.redo(a.scene) : a.history.undo(a.scene))) return;
  a.options.fold_amount = a.scene.settings.fold_amount;  // a crease pattern's slide is an edit too
  if (!same_keyframes(keys, a.scene.keyframes)) {
    a.timeline.animation.reset();
    a.timeline.key_pattern.clear();
    if (a.timeline.showing) timeline_show(a, a.timeline.time);
  }
  if (a.scene.pattern.size() != before) {
    a.selection.clear();
    for (auto it = a.pinned.begin(); it != a.pinned.end();) it = *it >= int(a.scene.pattern.size()) ? a.pinned.erase(it) : std::next(it);
  }
  update_unsaved(a);
  request_fold(a);
}

// Dirty when the settings changed or the history is not where it was saved: undo back to the saved
// state is clean again.
void update_unsaved(App& a) { a.unsaved = a.settings_changed || a.history.cursor() != a.saved_cursor; }

// Moves the contour to the nearest one a simple sheet has (editor::make_valid); selection and pins
// follow inserted points. The caller records the edit. Returns false (and shows why) when it cannot.
bool make_contour_valid(App& a) {
  editor::MakeValidResult mv = editor::make_valid(a.scene);
  if (!mv.ok) {
    set_status(a, mv.errors.empty() ? "cannot make this contour valid" : mv.errors[0].text, true);
    return false;
  }
  const size_t inserted = mv.scene.pattern.size() - a.scene.pattern.size();
  a.scene.pattern = std::move(mv.scene.pattern);
  a.scene.contour = std::move(mv.scene.contour);
  std::set<int> sel, pins;
  for (int i : a.selection.points) sel.insert(mv.index_of_start[i]);
  for (int i : a.pinned) pins.insert(mv.index_of_start[i]);
  a.selection.points = std::move(sel);
  a.pinned = std::move(pins);
  char text[200];
  if (mv.max_move_point < 0) std::snprintf(text, sizeof text, "the contour was already valid");
  else
    std::snprintf(text, sizeof text, "made valid: contour point %d moved most, by %.4g; %zu points inserted where folds meet the border",
                  mv.max_move_point, mv.max_move, inserted);
  set_status(a, text, false);
  return true;
}

}  // namespace paperfold::app
