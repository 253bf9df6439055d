#include "io/animation_formats.h"

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "io/files.h"
#include "io/fold_format.h"
#include "io/gltf_model.h"
#include "io/obj.h"

namespace paperfold::io {
namespace {

// Per render vertex: the normal of its corner group for positions x (area-weighted face normals).
std::vector<Vec3> render_normals(const RenderMesh& R, const std::vector<Vec3>& x) {
  std::vector<Vec3> n(R.position.size(), Vec3::Zero());
  for (const Tri& t : R.triangles) {
    const Vec3 a = x[R.source_vertex[t[0]]], b = x[R.source_vertex[t[1]]], c = x[R.source_vertex[t[2]]];
    const Vec3 f = (b - a).cross(c - a);
    for (int k : t) n[k] += f;
  }
  for (auto& v : n) v = v.norm() > 0 ? Vec3(v.normalized()) : Vec3(0, 0, 1);
  return n;
}

int add_floats(tinygltf::Model& model, const std::vector<float>& data, int type, bool bounds) {
  auto& buffer = model.buffers[0];
  const size_t offset = buffer.data.size();
  const auto* b = reinterpret_cast<const unsigned char*>(data.data());
  buffer.data.insert(buffer.data.end(), b, b + data.size() * 4);
  tinygltf::BufferView bv;
  bv.buffer = 0;
  bv.byteOffset = offset;
  bv.byteLength = data.size() * 4;
  model.bufferViews.push_back(bv);
  tinygltf::Accessor a;
  a.bufferView = int(model.bufferViews.size()) - 1;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  const int width = type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
  a.count = data.size() / width;
  a.type = type;
  if (bounds) {  // glTF requires them on POSITION accessors, morph targets included
    a.minValues.assign(width, 1e300);
    a.maxValues.assign(width, -1e300);
    for (size_t i = 0; i < data.size(); ++i) {
      a.minValues[i % width] = std::min(a.minValues[i % width], double(data[i]));
      a.maxValues[i % width] = std::max(a.maxValues[i % width], double(data[i]));
    }
  }
  model.accessors.push_back(a);
  return int(model.accessors.size()) - 1;
}

}  // namespace

std::string write_animated_glb(const std::string& path, const AnimatedFold& a, const std::string& name, double fps) {
  const FoldMesh& M = a.base.mesh;
  FoldMesh first = M;
  if (!a.frames.empty()) first.position = a.frames[0];
  const RenderMesh R = split_normals(first, &a.hinge_edge);
  tinygltf::Model model;
  if (std::string e = sheet_model(first, R, name, "", model); !e.empty()) return e;
  const std::vector<Vec3> n0 = render_normals(R, first.position);
  tinygltf::Primitive& prim = model.meshes[0].primitives[0];
  const size_t F = a.frames.size();
  for (size_t k = 0; k < F; ++k) {
    const std::vector<Vec3> nk = render_normals(R, a.frames[k]);
    std::vector<float> dp, dn;
    for (size_t v = 0; v < R.position.size(); ++v) {
      const Vec3 d = a.frames[k][R.source_vertex[v]] - first.position[R.source_vertex[v]];
      dp.insert(dp.end(), {float(d.x()), float(d.y()), float(d.z())});
      const Vec3 e = nk[v] - n0[v];
      dn.insert(dn.end(), {float(e.x()), float(e.y()), float(e.z())});
    }
    prim.targets.push_back({{"POSITION", add_floats(model, dp, TINYGLTF_TYPE_VEC3, true)},
                            {"NORMAL", add_floats(model, dn, TINYGLTF_TYPE_VEC3, false)}});
  }
  auto& mesh = model.meshes[0];
  mesh.weights.assign(F, 0.0);
  if (F) mesh.weights[0] = 1.0;
  // Frame k alone at k / fps: one-hot weights, linear in between.
  std::vector<float> times, weights;
  for (size_t k = 0; k < F; ++k) {
    times.push_back(float(double(k) / fps));
    for (size_t j = 0; j < F; ++j) weights.push_back(j == k ? 1.f : 0.f);
  }
  tinygltf::Animation anim;
  anim.name = name.empty() ? "fold" : name;
  tinygltf::AnimationSampler sampler;
  sampler.input = add_floats(model, times, TINYGLTF_TYPE_SCALAR, true);
  sampler.output = add_floats(model, weights, TINYGLTF_TYPE_SCALAR, false);
  sampler.interpolation = "LINEAR";
  anim.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  anim.channels.push_back(channel);
  model.animations.push_back(anim);
  return write_model(path, model);
}

std::string animated_fold_text(const AnimatedFold& a, const std::string& name) {
  FoldMesh first = a.base.mesh;
  if (!a.frames.empty()) first.position = a.frames[0];
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(mesh_to_fold(first, a.base.tree, name));
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  for (size_t k = 0; k < a.frames.size(); ++k) {
    nlohmann::ordered_json f;
    f["frame_title"] = "frame " + std::to_string(k);
    f["frame_classes"] = {"foldedForm"};
    f["frame_parent"] = 0;
    f["frame_inherit"] = true;
    f["paperfold:time"] = a.times[k];
    nlohmann::ordered_json coords = nlohmann::ordered_json::array();
    for (const Vec3& x : a.frames[k]) coords.push_back({x.x(), x.y(), x.z()});
    f["vertices_coords"] = std::move(coords);
    frames.push_back(std::move(f));
  }
  j["file_frames"] = std::move(frames);
  return j.dump(1) + "\n";
}

bool is_frame_pattern(const std::string& path) {
  static const std::regex field("%0?[0-9]*d");
  return std::distance(std::sregex_iterator(path.begin(), path.end(), field), std::sregex_iterator()) == 1 &&
         std::count(path.begin(), path.end(), '%') == 1;
}

std::string frame_path(const std::string& pattern, int frame) {
  std::vector<char> buf(pattern.size() + 32);
  std::snprintf(buf.data(), buf.size(), pattern.c_str(), frame);
  return buf.data();
}

std::string write_obj_sequence(const std::string& pattern, const AnimatedFold& a, const std::string& name) {
  FoldMesh m = a.base.mesh;
  const auto dir = std::filesystem::path(frame_path(pattern, 0)).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);  // the sequence's folder
  if (ec) return "cannot create folder '" + dir.string() + "': " + ec.message();
  for (size_t k = 0; k < a.frames.size(); ++k) {
    m.position = a.frames[k];
    if (std::string e = write_obj(frame_path(pattern, int(k)), m, name); !e.empty()) return e;
  }
  return {};
}

std::string animation_report_json(const AnimatedFold& a, double fps) {
  nlohmann::ordered_json r;
  r["frames"] = a.frames.size();
  r["fps"] = fps;
  r["topology_changes"] = a.topology_changes;
  r["max_mean_rel_edge_error"] = a.max_mean_rel_edge_error;
  r["max_max_rel_edge_error"] = a.max_max_rel_edge_error;
  r["max_vertex_step"] = a.max_vertex_step;
  r["time_ms"] = a.time_ms;
  r["method"] = a.method;
  r["fallback_reason"] = a.fallback_reason;
  r["hinges"] = a.hinges;
  r["interpolated_frames"] = a.interpolated_frames;
  r["made_valid_frames"] = a.made_valid_frames;
  r["median_vertex_step"] = a.median_vertex_step;
  r["vertices"] = a.base.mesh.position.size();
  r["triangles"] = a.base.mesh.triangles.size();
  nlohmann::ordered_json w = nlohmann::ordered_json::array();
  for (const auto& m : a.warnings) w.push_back({{"code", m.code}, {"text", m.text}});
  r["warnings"] = std::move(w);
  return r.dump(2) + "\n";
}

}  // namespace paperfold::io
