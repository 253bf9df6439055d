// Clips of the sheet in the presentation style: a keyframed scene over a time range, a crease
// pattern's fold amount swept, a turntable orbit, or a turntable with either. `view --record` runs
// every frame at once; the studio's Record button runs one frame per loop, so the panel shows progress.
#include "app/studio.h"
#include "core/animation/fold_sweep.h"
#include "core/creases/crease_pattern.h"
#include "core/mesh/mesh_edges.h"

#include <cmath>

namespace paperfold::app {

namespace {

// The points of every frame the clip will show: the camera is framed once, on all of them.
std::vector<Vec3> clip_points(App& a) {
  Recording& R = a.recording;
  std::vector<Vec3> pts;
  for (int k = 0; k < R.frames; k += std::max(1, R.frames / 24)) {
    show_clip_frame(a, k);
    const FoldMesh& M = shown_mesh(a);
    pts.insert(pts.end(), M.position.begin(), M.position.end());
  }
  show_clip_frame(a, R.frames - 1);
  const FoldMesh& M = shown_mesh(a);
  pts.insert(pts.end(), M.position.begin(), M.position.end());
  return pts;
}

// Frames the camera so every clip point is in the picture at every yaw the clip shows: the target at
// the points' centre, the distance the largest any yaw needs.
void frame_clip(App& a, const std::vector<Vec3>& pts, float aspect) {
  const Recording& R = a.recording;
  Eigen::AlignedBox3d box;
  for (const Vec3& p : pts) box.extend(p);
  const int yaws = R.spec.turntable ? 16 : 1;
  const float yaw0 = a.cam3.yaw;
  float distance = 0;
  glm::vec3 target = to_glm(box.center());
  for (int i = 0; i < yaws; ++i) {
    a.cam3.yaw = yaw0 + 6.2831853f * float(i) / float(yaws);
    frame_points(a, pts, aspect, 0.94f);
    distance = std::max(distance, a.cam3.distance + (R.spec.turntable ? glm::length(a.cam3.target - target) : 0.0f));
    if (!R.spec.turntable) target = a.cam3.target;
  }
  a.cam3.yaw = yaw0;
  a.cam3.target = target;
  a.cam3.distance = distance;
}

// Back to no clip, keeping what the last one said (field by field: assigning a whole fresh Recording
// makes gcc 12 warn of its strings as maybe uninitialized).
void reset(Recording& R) {
  R.active = false;
  R.spec = ClipSpec{};
  R.writer = io::ClipWriter();
  R.frames = R.frame_index = R.width = R.height = 0;
  R.sweep.reset();
  R.frame = FoldMesh{};
  R.showing = false;
}

}  // namespace

int clip_frame_count(const ClipSpec& s) {
  const int n = int(std::lround(s.duration * s.fps));
  return s.time_range || s.fold_sweep ? n + 1 : std::max(1, n);
}

double clip_duration(const ClipSpec& s, const Scene& scene) {
  if (s.duration > 0) return s.duration;
  if (s.time_range) return std::abs(s.to - s.from);
  if (s.fold_sweep) return 3;
  (void)scene;
  return 6;  // a turntable
}

void show_clip_frame(App& a, int k) {
  Recording& R = a.recording;
  const ClipSpec& s = R.spec;
  const double u = s.time_range || s.fold_sweep ? (R.frames > 1 ? double(k) / (R.frames - 1) : 0.0) : double(k) / R.frames;
  if (s.time_range) {
    timeline_show(a, s.from + u * (s.to - s.from));
  } else if (s.fold_sweep && R.sweep) {
    const AnimatedFold& A = *R.sweep;
    if (R.frame.triangles.size() != A.base.mesh.triangles.size()) R.frame = A.base.mesh;
    reposition(R.frame, frame_at(A, u * s.duration), a.options.flat_angle_degrees);
    R.showing = true;
    a.mesh_dirty = true;
  }
  if (s.turntable) a.cam3.yaw = R.start_camera.yaw + float(6.283185307179586 * u);
}

std::string start_recording(App& a, const ClipSpec& spec, int width, int height) {
  Recording& R = a.recording;
  if (R.active) return "a clip is already being recorded";
  if (!a.have_result) return "there is no folded sheet to record";
  if (spec.time_range && a.scene.keyframes.size() < 2) return "[no_keyframes] a time range needs a scene with keyframes";
  if (spec.fold_sweep && !is_unfolded_crease_pattern(a.scene))
    return "[not_a_crease_pattern] a fold sweep needs a crease pattern (a flat sheet with creases)";
  if (!spec.time_range && !spec.fold_sweep && !spec.turntable)
    return "[nothing_to_record] a clip needs a time range, a fold sweep or a turntable";
  reset(R);
  R.spec = spec;
  R.spec.duration = clip_duration(spec, a.scene);
  R.frames = clip_frame_count(R.spec);
  R.start_camera = a.cam3;
  R.width = width - (R.spec.format == io::ClipFormat::Mp4 ? width % 2 : 0);
  R.height = height - (R.spec.format == io::ClipFormat::Mp4 ? height % 2 : 0);
  if (spec.fold_sweep) {
    FoldSweep sweep;
    sweep.from = spec.from;
    sweep.to = spec.to;
    sweep.duration = R.spec.duration;
    sweep.fps = (R.frames - 1) / std::max(1e-9, R.spec.duration);
    R.sweep = sweep_fold_amount(a.scene, a.options, sweep);
    if (!R.sweep->ok) {
      std::string why = R.sweep->errors.empty() ? "the fold sweep failed" : R.sweep->errors[0].text;
      reset(R);
      return why;
    }
  }
  if (spec.time_range) {
    timeline_show(a, spec.from);
    if (!a.timeline.showing) {
      reset(R);
      return "[bad_keyframes] " + a.timeline.error;
    }
  }
  const std::vector<Vec3> pts = clip_points(a);
  a.cam3.yaw = R.start_camera.yaw;
  frame_clip(a, pts, float(R.width) / float(R.height));
  R.start_camera.target = a.cam3.target;
  R.start_camera.distance = a.cam3.distance;
  if (std::string e = R.writer.open(spec.path, spec.format, R.width, R.height, spec.fps); !e.empty()) {
    a.cam3 = R.start_camera;
    reset(R);
    return e;
  }
  R.active = true;
  return {};
}

bool record_step(App& a, std::string& error) {
  Recording& R = a.recording;
  if (!R.active) return false;
  show_clip_frame(a, R.frame_index);
  if (a.mesh_dirty) upload_mesh(a);
  const bool transparent = a.presentation.transparent;
  a.presentation.transparent = transparent && R.spec.format == io::ClipFormat::PngFolder;
  std::vector<unsigned char> px = render_presentation(a, R.width, R.height, R.spec.scale, false, error);
  a.presentation.transparent = transparent;
  if (error.empty()) error = R.writer.add_frame(px.data());
  ++R.frame_index;
  const bool done = !error.empty() || R.frame_index >= R.frames;
  if (done) {
    if (error.empty()) error = R.writer.close();
    finish_recording(a);
  }
  return !done;
}

void finish_recording(App& a) {
  Recording& R = a.recording;
  a.cam3.yaw = R.start_camera.yaw;
  R.active = false;
  R.showing = false;
  R.sweep.reset();
  if (R.spec.time_range) a.timeline.showing = false;
  a.mesh_dirty = true;
}

}  // namespace paperfold::app
