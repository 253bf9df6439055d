// The studio's animation timeline: keyframes set from the edited contour, scrubbing, playing and
// looping the folded frames (core/animation), recording a drag as keys, exporting the glb.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/studio.h"
#include "io/animation_formats.h"

namespace paperfold::app {
namespace {

// Keyframes made for another pattern (a paper drag inserts border points): each keyframe's contour at
// the new pattern's points, along the old outline.
void conform_keyframes(App& a, const std::vector<Vec2>& key_pattern) {
  if (a.scene.keyframes.empty() || key_pattern == a.scene.pattern || key_pattern.size() < 3) return;
  for (auto& key : a.scene.keyframes) key.contour = resample_contour(key_pattern, key.contour, a.scene.pattern);
}

std::vector<Vec2>& key_pattern_of(App& a) {
  if (a.timeline.key_pattern.empty()) a.timeline.key_pattern = a.scene.pattern;  // the scene's own keys
  return a.timeline.key_pattern;
}

double span_start(const App& a) { return a.scene.keyframes.empty() ? 0 : a.scene.keyframes.front().time; }
double span_end(const App& a) { return a.scene.keyframes.empty() ? 1 : a.scene.keyframes.back().time; }

// Folds the keyframes when they changed; false (with the reason in timeline.error) when they cannot.
bool ensure_animation(App& a) {
  Timeline& T = a.timeline;
  if (T.animation) return T.animation->ok;
  conform_keyframes(a, key_pattern_of(a));
  key_pattern_of(a) = a.scene.pattern;
  AnimationOptions o;
  o.fps = T.fps;
  T.animation = animate(a.scene, a.options, o);
  T.error = T.animation->ok ? "" : (T.animation->errors.empty() ? "cannot animate" : T.animation->errors[0].text);
  return T.animation->ok;
}

}  // namespace

// Sets (or replaces, within half a frame) the key at the timeline's time from the contour on screen:
// the frame shown at that time, which becomes the edited pose too (else the edited contour). One
// undo step, or with `commit` false part of the drag that records it (its release is the step).
void set_key(App& a, bool commit) {
  const Scene before = a.scene;
  if (a.timeline.showing) a.scene.contour = shown_contour(a);
  conform_keyframes(a, key_pattern_of(a));
  const double half = 0.5 / a.timeline.fps;
  auto& keys = a.scene.keyframes;
  auto it = std::find_if(keys.begin(), keys.end(), [&](const Keyframe& k) { return std::abs(k.time - a.timeline.time) <= half; });
  if (it != keys.end()) {
    it->contour = a.scene.contour;
  } else {
    Keyframe k{a.timeline.time, a.scene.contour};
    keys.insert(std::upper_bound(keys.begin(), keys.end(), k.time, [](double t, const Keyframe& x) { return t < x.time; }), k);
  }
  key_pattern_of(a) = a.scene.pattern;
  a.timeline.animation.reset();
  if (commit) commit_edit(a, before, "set key");
}

void delete_key(App& a) {
  auto& keys = a.scene.keyframes;
  if (keys.empty()) return;
  const Scene before = a.scene;
  auto it = std::min_element(keys.begin(), keys.end(), [&](const Keyframe& x, const Keyframe& y) {
    return std::abs(x.time - a.timeline.time) < std::abs(y.time - a.timeline.time);
  });
  keys.erase(it);
  a.timeline.animation.reset();
  commit_edit(a, before, "delete key");
  if (keys.size() < 2) a.timeline.showing = false;
}

const SubdivisionTree& shown_tree(const App& a) {
  return a.timeline.showing && a.timeline.animation && a.timeline.animation->ok ? a.timeline.animation->base.tree : a.result.tree;
}

void timeline_show(App& a, double t) {
  Timeline& T = a.timeline;
  T.time = std::clamp(t, span_start(a), span_end(a));
  if (a.scene.keyframes.size() < 2 || !ensure_animation(a)) {
    T.showing = false;
    return;
  }
  const AnimatedFold& A = *T.animation;
  const std::vector<Vec3> x = frame_at(A, T.time);
  const int level = a.stepper.level;
  if (level >= 0 && a.stepper.level < a.stepper.depth && level < A.base.depth) {
    // A level of the recursion on this frame: the level's mesh, its points where the frame has them.
    T.frame = mesh_at_level(A.base.tree, level, a.options);
    std::vector<int> vertex_of_point(A.base.tree.pattern.size(), -1);
    for (size_t v = 0; v < A.base.mesh.vertex_point.size(); ++v)
      if (A.base.mesh.vertex_point[v] >= 0) vertex_of_point[A.base.mesh.vertex_point[v]] = int(v);
    std::vector<Vec3> y = T.frame.position;
    for (size_t v = 0; v < y.size(); ++v) {
      const int p = T.frame.vertex_point[v];
      if (p >= 0 && vertex_of_point[p] >= 0) y[v] = x[vertex_of_point[p]];
    }
    reposition(T.frame, y, a.options.flat_angle_degrees);
  } else {
    if (T.frame.triangles.size() != A.base.mesh.triangles.size() || !T.showing) T.frame = A.base.mesh;
    reposition(T.frame, x, a.options.flat_angle_degrees);
  }
  T.showing = true;
  a.mesh_dirty = true;
}

void timeline_tick(App& a, double dt) {
  Timeline& T = a.timeline;
  if (!T.playing || a.scene.keyframes.size() < 2) return;
  double t = T.time + dt;
  if (t > span_end(a)) {
    if (T.loop) t = span_start(a) + std::fmod(t - span_start(a), std::max(span_end(a) - span_start(a), 1e-9));
    else t = span_end(a), T.playing = false;
  }
  timeline_show(a, t);
}

void timeline_edited(App& a) {
  a.timeline.showing = false;
  a.timeline.playing = false;
  a.mesh_dirty = true;
}

void timeline_record(App& a) {
  timeline_edited(a);
  set_key(a, false);
  a.timeline.time += 1.0 / a.timeline.fps;
}

void timeline_panel(App& a) {
  Timeline& T = a.timeline;
  const auto& keys = a.scene.keyframes;
  if (keys.size() < 2) ImGui::TextDisabled("%zu keyframe%s (2 or more animate)", keys.size(), keys.size() == 1 ? "" : "s");
  if (keys.size() >= 2) {
    float t = float(T.time);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    if (ImGui::SliderFloat("##time", &t, float(span_start(a)), float(span_end(a)), "t = %.3f s")) {
      T.playing = false;
      timeline_show(a, t);
    }
    if (ImGui::Button(T.playing ? "Pause" : "Play")) {
      T.playing = !T.playing;
      if (T.playing && T.time >= span_end(a)) T.time = span_start(a);
      if (T.playing) timeline_show(a, T.time);
    }
    ImGui::SameLine();
    ImGui::Checkbox("loop", &T.loop);
    ImGui::SameLine();
    if (ImGui::Checkbox("show frame", &T.showing)) {
      if (T.showing) timeline_show(a, T.time);
      a.mesh_dirty = true;
    }
  }
  if (ImGui::Button(std::any_of(keys.begin(), keys.end(), [&](const Keyframe& k) { return std::abs(k.time - T.time) <= 0.5 / T.fps; })
                        ? "Replace key"
                        : "Set key"))
    set_key(a);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the edited contour as the keyframe at t = %.3f s", T.time);
  ImGui::SameLine();
  if (ImGui::Button("Delete key") && !keys.empty()) delete_key(a);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the keyframe nearest t");
  ImGui::SameLine();
  ImGui::Checkbox("record drag", &T.record);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("each drag frame becomes a key, 1/%.0f s apart", T.fps);
  if (keys.size() >= 2) {
    if (ImGui::Button("Export animation")) {
      std::string path = a.export_buffer;
      path = std::filesystem::path(path).replace_extension(".glb").string();
      std::string err = ensure_animation(a) ? io::write_animated_glb(path, *T.animation, a.scene.name, T.fps) : T.error;
      set_status(a, err.empty() ? "exported the animation to " + path : err, !err.empty());
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("glb: a morph target per frame and its animation (the export name, as .glb)");
    if (T.animation && T.animation->ok) {
      ImGui::SameLine();
      ImGui::TextDisabled("%zu frames, %s, max edge %.2f %%", T.animation->frames.size(), T.animation->method.c_str(),
                          100 * T.animation->max_max_rel_edge_error);
    } else if (!T.error.empty()) {
      ImGui::TextColored(ImVec4(0.9f, 0.3f, 0.2f, 1), "%s", T.error.c_str());
    }
  }
}

}  // namespace paperfold::app
