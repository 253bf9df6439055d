// Folding an animated contour (paper §5 names it unsolved): keyframed contours to a sequence of frames
// of one mesh, with one topology, that moves smoothly.
//
// Hinges first. A straight-fold subdivision is planar pieces joined by hinges; where every fold runs
// from border to border the pieces' adjacency is a tree and any change of the hinge angles is exactly
// isometric. So the keyframes' folds are merged onto one set of hinges (a fold that one keyframe lacks
// is flat, 0°, there), each keyframe gives every hinge an angle and the root piece a placement, and
// the frames interpolate those smoothly in time (Catmull–Rom): every frame is an exact sheet.
// Where that fails (folds that cross, bent folds, pieces that are not planar at a key), the contour
// points are interpolated instead (Catmull–Rom) and the rest of keyframe 0's mesh relaxed towards its
// pattern lengths each frame, warm-started from the frame before ("points").
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/fold.h"

namespace paperfold {

struct AnimationOptions {
  double fps = 24;
  // Where the keyframes share no hinges: each interpolated contour is first moved to the nearest one a
  // simple sheet has (the editor's make_valid; the core has no drag solver, so the caller passes it).
  // Returns the contour (the scene's point count) or an empty vector to keep the interpolated one.
  std::function<std::vector<Vec3>(const Scene&)> make_valid;
};

struct AnimatedFold {
  bool ok = false;
  std::vector<Message> errors, warnings;
  Scene scene;                  // the scene the mesh belongs to (hinge ends inserted into its border)
  FoldResult base;              // the one topology: its mesh (frame 0's positions) and tree
  std::vector<double> times;    // per frame, seconds
  std::vector<std::vector<Vec3>> frames;  // per frame, every mesh vertex's position
  std::vector<int> contour_vertex;  // per contour point of the input scene: its vertex in base.mesh
  std::vector<char> hinge_edge;  // per mesh edge: on a hinge (a crease in some frame: always sharp)
  std::string method;           // "hinges" or "points"
  std::string fallback_reason;  // why the hinges were not used ("" for hinges)
  int hinges = 0;
  int topology_changes = 0;     // one mesh for the whole sequence: 0
  int interpolated_frames = 0;  // frames made from interpolated points ("points"), not hinges
  int made_valid_frames = 0;    // of those, frames whose contour make_valid moved
  double max_mean_rel_edge_error = 0, max_max_rel_edge_error = 0;  // over frames
  double max_vertex_step = 0;   // largest frame-to-frame vertex move / pattern diagonal
  double median_vertex_step = 0;
  double time_ms = 0;
};

// Frames at t0 + k / fps, k = 0 .. round((t_last - t0) * fps). Needs scene.keyframes (2 or more).
AnimatedFold animate(const Scene& scene, const FoldOptions& options, const AnimationOptions& animation = {});

// A contour made for `pattern` at the points of `new_pattern`, along the outline (each new point on its
// nearest edge of `pattern`): keyframes follow the border points a paper drag inserts.
std::vector<Vec3> resample_contour(const std::vector<Vec2>& pattern, const std::vector<Vec3>& contour,
                                   const std::vector<Vec2>& new_pattern);

// The frame at time t (clamped to the keyframes' span) as positions of `a.base.mesh`'s vertices.
std::vector<Vec3> frame_at(const AnimatedFold& a, double t);

}  // namespace paperfold
