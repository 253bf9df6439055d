// Files of an animated fold: a glb with one morph target per frame and its animation, a FOLD file
// whose file_frames hold each frame, an OBJ per frame, and the report of `paperfold animate`.
#pragma once
#include <string>

#include "core/animation/animation.h"

namespace paperfold::io {

// One mesh, one morph target per frame (frame k = base positions + target k; normals too) and an
// animation whose `weights` channel shows frame k alone at time k / fps. Hinges are sharp in every
// frame. Blender imports it as shape keys with an action.
std::string write_animated_glb(const std::string& path, const AnimatedFold& a, const std::string& name, double fps);
// FOLD 1.2: the crease pattern as the key frame, then file_frames[k]: frame k's folded vertices
// (foldedForm, parent 0, inheriting the crease pattern), with its time as "paperfold:time".
std::string animated_fold_text(const AnimatedFold& a, const std::string& name);
// A path with one printf integer field (frame_%04d.obj) names a sequence: one file per frame.
bool is_frame_pattern(const std::string& path);
std::string frame_path(const std::string& pattern, int frame);
// One OBJ per frame (v, vt, f as the fold's OBJ) at frame_path(pattern, k).
std::string write_obj_sequence(const std::string& pattern, const AnimatedFold& a, const std::string& name);
// frames, fps, topology_changes, max_mean_rel_edge_error, max_max_rel_edge_error, max_vertex_step,
// time_ms; then method, fallback_reason, hinges, interpolated_frames, made_valid_frames, median_vertex_step, vertices, triangles, warnings.
std::string animation_report_json(const AnimatedFold& a, double fps);

}  // namespace paperfold::io
