// The studio's state: one App struct (as in Dear ImGui's example_glfw_opengl3), the small types it is
// made of, and the functions the studio's files share. Each .cpp in src/app is one seam of the studio:
// session (scene and fold lifecycle), views (cameras, layout, drawing), buffers (GPU upload), input
// (mouse and keys), panel, screenshot, window (lifetime and loop) and view_command (`paperfold view`).
#pragma once

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <Eigen/Geometry>
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <glm/glm.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "app/worker.h"
#include "io/clip_writer.h"
#include "core/animation/animation.h"
#include "editor/editor.h"
#include "editor/gesture.h"
#include "render/render.h"

namespace paperfold::assets {
std::size_t count();
const char* name_at(std::size_t i);
std::string_view find(std::string_view name);
}  // namespace paperfold::assets

namespace paperfold::app {

constexpr float kPanelWidth = 410;
constexpr float kLineWidth = 2.5f;  // pixels: mesh edges and fold lines in both views

// Colours that mean one thing each, in the views and in the panel's legend. Fold lines of the levels
// take theirs from level_color(), a palette that avoids all of these.
inline const glm::vec3 kMountain{0.9f, 0.1f, 0.1f};
inline const glm::vec3 kValley{0.1f, 0.25f, 0.95f};
inline const glm::vec3 kStretched{0.9f, 0.0f, 0.8f};  // contour edges off their pattern length
inline const glm::vec3 kNewFold{1.0f, 0.85f, 0.0f};   // the shown level's new folds
inline const glm::vec3 kHovered{0.0f, 0.75f, 0.85f};  // the point under the cursor
inline const glm::vec3 kSelected{0.15f, 0.8f, 0.25f};
inline const glm::vec3 kPinned{0.1f, 0.1f, 0.1f};
inline const glm::vec3 kPoint{0.95f, 0.55f, 0.1f};
inline const glm::vec3 kAnchor{1.0f, 1.0f, 1.0f};     // the scene's anchors (interior points held in 3D)
inline const glm::vec3 kCrossing{0.55f, 0.27f, 0.07f};  // triangles where the sheet passes through itself
constexpr std::chrono::microseconds kFoldWait{4000};  // how long a frame waits for a fold it asked for

struct Camera3D {
  float yaw = 0.8f, pitch = 0.55f, distance = 5.0f;
  glm::vec3 target{0.0f};
};
struct Camera2D {
  glm::vec2 center{0.0f};
  float half_height = 1.5f;  // pattern units from centre to top edge
};
enum class ViewId { None, Pattern, Sheet };

struct Rect {
  float x = 0, y = 0, w = 1, h = 1;  // window pixels, y down
  bool contains(glm::vec2 p) const { return p.x >= x && p.x < x + w && p.y >= y && p.y < y + h; }
};

struct DragState {
  ViewId view = ViewId::None;
  std::optional<editor::DragGesture> gesture;  // press to release: what moves, on which plane
  std::set<int> start_selection, start_pins;   // at press, in the start scene's indices
  bool boxing = false;
  glm::vec2 box_start{0}, box_end{0};
  bool orbit = false, pan = false;
  glm::vec2 last_mouse{0};
  bool was_left = false, was_right = false, was_middle = false;  // button states of the last frame
};

// What the point buffers were last built from; they are rebuilt only when it changes.
struct PointsKey {
  std::vector<Vec2> pattern;
  std::vector<Vec3> contour, anchors;
  std::set<int> selected, pinned;
  int hovered = -1;
  int hovered_anchor = -1;
  float flag_tolerance = 0;
  std::vector<int> crossing;  // the shown mesh's self-intersecting triangles
  bool operator==(const PointsKey&) const = default;
};

// The animation timeline: the scene's keyframes folded (core/animation) and the frame at `time` shown
// in place of the fold while `showing`. Any edit of the contour shows the fold again; "Set key" stores it.
struct Timeline {
  bool showing = false;       // the views show the frame at `time`
  double time = 0;
  bool playing = false, loop = true;
  bool record = false;        // each drag frame becomes a key, 1/24 s apart
  float fps = 24;
  std::optional<AnimatedFold> animation;  // of the current keyframes (reset when they change)
  FoldMesh frame;             // the shown frame
  std::vector<Vec2> key_pattern;  // the pattern the keyframes were made for (empty: the scene's)
  std::string error;          // why the keyframes do not animate
};

// The presentation render: the look of a picture to publish rather than of a working view. Paper in a
// front and a back colour with baked ambient occlusion, on a ground that only shows the sheet's soft
// contact shadow, multisampled, the sheet framed to fill the picture. The studio's toggle draws the
// sheet view this way (markers stay, for dragging); `view --presentation` and the Record button
// render it off screen.
struct Presentation {
  bool enabled = false;      // the sheet view and its screenshots and clips
  bool transparent = false;  // no background, ground or shadow: alpha 0 around the sheet
  bool both_views = false;   // pictures: the pattern and the sheet side by side (else the sheet alone)
  glm::vec3 front{0.86f, 0.35f, 0.26f}, back{0.96f, 0.95f, 0.91f};
  glm::vec3 background{0.91f, 0.91f, 0.9f};
  float shadow = 0.55f;      // the contact shadow's darkness where the paper touches the ground (0: none)
  float occlusion = 1.0f;    // how much the ambient occlusion darkens (0: none)
  int samples = 4;           // multisampling of pictures

  // GL objects, made with the window and released before it closes; the streams are rebuilt from the
  // shown mesh when it changes (upload_presentation).
  struct Gpu {
    render::VertexStream sheet, ground;
    render::TextureTarget shadow_map, shadow_blur;
    render::FullscreenPass fullscreen;
  };
  std::unique_ptr<Gpu> gpu;
  bool dirty = true;
  bool shadow_dirty = true;  // the shadow map is drawn again (the sheet changed)
  float ground_z = 0, shadow_reach = 1;
  glm::vec2 shadow_min{0.0f}, shadow_max{1.0f};  // the shadow map's square on the ground
  int refined_triangles = 0, occlusion_points = 0;
  double bake_ms = 0;        // refinement + ambient occlusion of the last upload
};

// What a clip shows. Time ranges and sweeps have round(duration * fps) + 1 frames, both ends
// included; a turntable alone has round(duration * fps), its last frame one step before the first,
// so the clip loops. With a time range or a sweep, a turntable makes one orbit over the clip.
struct ClipSpec {
  std::string path;
  io::ClipFormat format = io::ClipFormat::Gif;
  bool time_range = false, fold_sweep = false, turntable = false;
  double from = 0, to = 1;   // seconds (time range) or fold amounts (sweep)
  double fps = 24;
  double duration = 0;       // seconds; 0: the time range's own length, 3 s for a sweep, 6 s for a turntable
  float scale = 1;           // line widths (a clip at twice the window's size: 2)
};

// A clip being recorded: the writer, the frame it is at, and the frame on screen while it runs.
struct Recording {
  bool active = false;
  ClipSpec spec;
  io::ClipWriter writer;
  int frames = 0, frame_index = 0, width = 0, height = 0;
  Camera3D start_camera;
  std::optional<AnimatedFold> sweep;  // a fold sweep's frames
  FoldMesh frame;                     // its frame on screen
  bool showing = false;
  std::string last;                   // what the last clip did, for the panel
};

struct App {
  GLFWwindow* window = nullptr;
  render::Shaders shaders;
  render::VertexStream sheet3d, sheet2d, points3d, points2d;
  render::LineStream lines2d, flat2d, curved2d, flagged3d, flagged2d;  // the 3D view's mesh edges are drawn by the sheet shader;
                                                        // flat2d: the pattern view's splits that are no crease (thin, grey);
                                                        // curved2d: a light core line on curved and kinked folds
  MeshStats shown_stats;        // statistics of the mesh on screen, computed once per new mesh
  PointsKey points_key;         // inputs of the point buffers last uploaded

  Scene scene;                 // what the user edits
  Timeline timeline;
  std::uint64_t shown_job = 0;  // worker job id of the mesh on screen
  std::uint64_t scene_first_job = 0;  // the first fold asked for the open scene (older ones are not shown)
  double fold_amount_at_press = 0;  // the fold amount when its slider was grabbed (its edit's before)
  bool frame_first_fold = false;  // the open scene's first fold frames the views (a crease pattern folds out of its flat frame)
  bool fold_requested = false;  // a fold was asked for since the last frame was drawn
  std::string scene_path;      // where Save writes
  char path_buffer[512] = {0};
  char export_buffer[512] = "sheet.glb";
  char image_buffer[512] = {0};
  render::Texture image;     // the sheet's image, if one is loaded (else paper and the grid)
  std::string image_path;    // its file, also the texture of a textured OBJ export
  bool show_grid = true;
  glm::vec2 uv_offset{0.0f};      // uv = (pattern - uv_offset) / uv_scale, as in a textured OBJ export
  float uv_scale = 1;
  bool export_textured = false;
  bool draft_while_dragging = true;  // straight folds only during a drag, the full fold on release
  bool drafting = false;  // the last fold asked for is a drag's draft (the presentation bakes no occlusion until the release)
  FoldOptions options;
  FoldWorker worker;
  FoldResult result;           // last good result (full depth)
  FoldMesh level_mesh;         // mesh of stepper.level when below depth
  bool have_result = false;
  bool mesh_dirty = true;      // GPU buffers of the sheet need a rebuild
  std::vector<Message> messages;       // of the sheet on screen: the file's warnings, then the fold's
  std::vector<Message> file_warnings;  // what loading the scene's file said
  std::string status;           // the last action's result (set_status), under the messages
  bool status_error = false;
  bool unsaved = false;          // = settings_changed || history.cursor() != saved_cursor (update_unsaved)
  bool settings_changed = false;  // fold options edited since the last save or load
  size_t saved_cursor = 0;        // history cursor of the saved state; npos when a new edit dropped it

  editor::Selection selection;
  editor::History history;
  editor::LevelStepper stepper;
  editor::DragMode drag_mode = editor::DragMode::Paper;
  std::set<int> pinned;
  int hovered = -1;
  int hovered_anchor = -1;  // the anchor under the cursor (when no contour point is)
  DragState drag;

  Presentation presentation;
  Recording recording;
  ClipSpec clip;  // the panel's Record settings
  char clip_buffer[512] = "paperfold.gif";
  Camera3D cam3;
  Camera2D cam2;
  float split = 0.5f;  // share of the view area given to the pattern view
  bool splitter_drag = false;
  Rect rect2, rect3;

  bool wireframe = false, show_creases = true, show_error = false, show_folds2d = true;
  float error_max = 0.02f;
  float bend_degrees = 8;  // folds turning by less are drawn as bends: smooth shading, no crease line
  float flag_tolerance = 0.01f;  // contour edges whose 3D length is off their pattern length by more are flagged
  float grid_spacing = 0.1f;
  int shot_scale = 1, shot_target = 0;  // 0 window, 1 pattern view, 2 sheet view
  std::string last_shot;
  int shot_counter = 0;
  int width = 1400, height = 800;
  double last_time = 0;
  std::string shot_dir = ".";
  std::vector<std::pair<int, int>> key_presses;  // (key, mods) since the last frame
  // What waits for an answer to "unsaved changes": quitting, or opening a file or an example.
  enum class Pending { None, Quit, OpenFile, OpenExample } pending = Pending::None;
  std::string pending_target;
  bool quit = false;
  float panel_content_height = 0;  // the panel's content, for `view` to say whether the panel fits
  // --bench-drag's stage breakdown: when set, frame() waits for the GL work of each stage and adds
  // its milliseconds here (CPU panel + upload, pattern view, sheet view, ImGui draw).
  std::array<double, 4>* stage_ms = nullptr;
};

inline glm::vec3 to_glm(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }

// session.cpp: the scene, the fold worker and what is on screen.
const FoldMesh& shown_mesh(const App& a);
std::string save_path_for(const std::string& opened);
std::uint64_t request_fold(App& a, bool draft = false);
void set_scene(App& a, const Scene& s, const std::string& path);
void collect(App& a);
void commit_edit(App& a, const Scene& before, const std::string& label);
void step_history(App& a, bool redo);
void update_unsaved(App& a);
std::string shown_path(const std::string& path);
void set_status(App& a, const std::string& text, bool error);
bool make_contour_valid(App& a);
std::string load_image(App& a, const std::string& path);
void save_scene(App& a);
void open_scene(App& a, const std::string& path);
void open_example(App& a, const std::string& name);
void do_pending(App& a);
void ask_or_do(App& a, App::Pending action, const std::string& target);
bool load_initial(App& a, const std::string& path, std::string& error);

// views.cpp: cameras, layout, projection between window pixels and the views, drawing.
Eigen::AlignedBox3d bounds3(const App& a);
glm::mat4 view_proj3(const App& a, float aspect);
glm::vec3 eye3(const App& a);
glm::mat4 view_proj2(const App& a, float aspect);
void frame_all(App& a);
// The sheet view's camera keeps its direction and moves so the sheet fills a picture of this aspect
// (width / height), with `margin` (under 1) of it used.
void frame_sheet(App& a, float aspect, float margin);
void frame_points(App& a, const std::vector<Vec3>& pts, float aspect, float margin);  // the same, on these points
void view_from_sheet(App& a);  // the 3D camera above the sheet, oriented like the pattern view
void show_message(App& a, const Message& m);  // frames the point or edge a message names, error colours on
bool set_camera(App& a, const std::string& name);
void draw_view(App& a, bool flat, const glm::mat4& vp, const glm::vec3& eye, int px, int py, int pw, int ph, float scale = 1,
               bool markers = true);
void draw_markers(App& a, bool flat, const glm::mat4& vp, int ph, float scale);
void bind_sheet_image(const App& a, GLuint program);  // u_use_image, u_image, u_uv_offset, u_uv_scale  // contour points and anchors
void layout_views(App& a);
void draw_views(App& a, int scale = 1, const std::function<void(int)>& after_view = {});
glm::vec2 project(const glm::mat4& vp, const Rect& r, const glm::vec3& p);
// The contour where the sheet view shows it: the edited pose, an animation frame's, or a crease
// pattern's folded border (each pattern point where the crease solver put it).
std::vector<Vec3> shown_contour(const App& a);
// Contour points on screen, in the pattern view or where the sheet view shows them (picking and box
// selection use what is drawn).
std::vector<Vec2> screen_points(const App& a, ViewId v);
std::vector<Vec2> anchor_screen_points(const App& a, ViewId v);  // the scene's anchors, same view
void ray3(const App& a, glm::vec2 m, glm::vec3& origin, glm::vec3& dir);
glm::vec2 to_pattern(const App& a, glm::vec2 m);

// buffers.cpp: GPU buffers of the shown mesh and of the contour points.
glm::vec3 colormap(float t);
glm::vec3 level_color(int level);
void push_line(std::vector<float>& v, const glm::vec3& p, const glm::vec3& q, const glm::vec4& c);
void upload_mesh(App& a);
// Per mesh edge: drawn as a crease (the scene's creases, and folds that turn by the bend angle or more).
std::vector<char> drawn_creases(const App& a, const FoldMesh& M);
// Per triangle: its edge opposite each corner (-1 where the mesh has none).
std::vector<std::array<int, 3>> triangle_edges(const FoldMesh& M);
// Per triangle corner (3t + k): the normal shaded smooth across bends; also the unit face normals.
std::vector<Vec3> corner_normals(const FoldMesh& M, double bend_degrees, std::vector<Vec3>* face_normals = nullptr);
void upload_points(App& a);

// input.cpp: mouse and keys.
void handle_mouse(App& a);
void on_scroll(GLFWwindow* w, double dx, double dy);
void keys(App& a);
void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);

// timeline.cpp: keyframes, scrubbing, playing, recording drags and exporting the animation.
const SubdivisionTree& shown_tree(const App& a);
void timeline_panel(App& a);
void timeline_tick(App& a, double dt);
// Sets (or replaces) the key at the timeline's time from the contour on screen (the shown frame
// becomes the edited pose); one undo step unless `commit` is false (a recording drag's release is).
void set_key(App& a, bool commit = true);
void delete_key(App& a);  // the key nearest the timeline's time, one undo step
void timeline_show(App& a, double t);     // shows the frame at t (folding the keyframes if needed)
void timeline_record(App& a);             // a drag frame: a key at the current time, then 1/fps on
void timeline_edited(App& a);             // the contour changed: the fold is shown again

// panel.cpp: the ImGui panel and the unsaved-changes prompt.
void option_widgets(App& a);
void unsaved_prompt(App& a);
void panel(App& a);
void presentation_widgets(App& a);
void record_panel(App& a);

// screenshot.cpp
std::string save_png(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba);
std::string screenshot(App& a, const std::string& path, int target, int scale);
// The next paperfold-NNN.png in `dir` that does not exist yet (F12 never overwrites a file).
std::string next_shot_path(const std::string& dir, int& counter);
void take_screenshot(App& a);

// presentation.cpp: the presentation render.
void upload_presentation(App& a);  // when the shown mesh changed: refined sheet, occlusion, ground
// The sheet view in the presentation style into the bound framebuffer's viewport (px, py, pw, ph);
// `markers`: the contour points too (the studio's live view).
void draw_presentation(App& a, const glm::mat4& vp, const glm::vec3& eye, int px, int py, int pw, int ph, float scale,
                       bool markers);
// A presentation picture of w x h pixels (the sheet alone, or both views when both_views), top row
// first, RGBA with straight alpha. Frames the sheet first when `frame` is set. Empty on failure.
std::vector<unsigned char> render_presentation(App& a, int w, int h, float scale, bool frame, std::string& error);

// record.cpp: clips.
int clip_frame_count(const ClipSpec& s);                    // s.duration already resolved
double clip_duration(const ClipSpec& s, const Scene& scene);  // s.duration, or its default
void show_clip_frame(App& a, int k);
// Checks the clip against the scene ("[code] text" when it cannot be made), folds a sweep, frames the
// camera on every frame and opens the writer; width x height pixels (MP4: made even).
std::string start_recording(App& a, const ClipSpec& spec, int width, int height);
// Renders and writes the next frame; false when the clip is done (closed) or failed (`error`).
bool record_step(App& a, std::string& error);
void finish_recording(App& a);

// window.cpp: the window's lifetime and one frame of the loop.
std::string no_display_message();
bool open_window(App& a, int w, int h, bool visible, std::string& error);
void close_window(App& a);
void frame(App& a);
void write_layout(const App& a, const std::string& path);

// view_command.cpp: `view --bench-drag`.
void bench_drag(App& a, int n);

}  // namespace paperfold::app
