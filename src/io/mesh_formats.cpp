#include "io/mesh_formats.h"

#include <stb_image_write.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "io/files.h"
#include "io/image.h"
#include "io/obj.h"

#include <tiny_gltf.h>
#include "io/gltf_model.h"

namespace paperfold::io {
namespace {

std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e.empty() ? e : e.substr(1);
}

long long key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<long long>(a) << 32) | static_cast<unsigned>(b);
}

}  // namespace

RenderMesh split_normals(const FoldMesh& M, const std::vector<char>* sharp_edges) {
  RenderMesh R;
  Eigen::AlignedBox2d box;
  for (const auto& p : M.pattern) box.extend(p);
  R.uv_offset = box.min();
  R.uv_scale = std::max(box.sizes().maxCoeff(), 1e-300);
  std::map<long long, bool> sharp;  // creases and border
  for (size_t e = 0; e < M.edges.size(); ++e)
    sharp[key(M.edges[e][0], M.edges[e][1])] =
        M.edge_class[e] != EdgeClass::Flat || (sharp_edges && (*sharp_edges)[e]);
  const size_t F = M.triangles.size();
  std::vector<Vec3> fn(F);
  for (size_t f = 0; f < F; ++f) {
    const Tri& t = M.triangles[f];
    fn[f] = (M.position[t[1]] - M.position[t[0]]).cross(M.position[t[2]] - M.position[t[0]]);  // area weighted
  }
  // Corners (face, k) around each vertex, joined across smooth edges (union-find).
  std::vector<int> parent(F * 3);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::pair<long long, int>, int> corner_at;  // (edge, vertex) -> first corner seen
  for (size_t f = 0; f < F; ++f) {
    const Tri& t = M.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int v = t[k];
      for (int other : {t[(k + 1) % 3], t[(k + 2) % 3]}) {
        const long long e = key(v, other);
        if (sharp.count(e) && sharp[e]) continue;
        auto [it, fresh] = corner_at.emplace(std::make_pair(e, v), int(f * 3 + k));
        if (!fresh) parent[find(int(f * 3 + k))] = find(it->second);
      }
    }
  }
  std::map<int, int> vertex_of_group;
  std::map<int, Vec3> normal_of_group;
  // try_emplace with zero: Eigen's default Vec3 is uninitialised (a found bug: garbage normals from reused heap).
  for (size_t c = 0; c < F * 3; ++c) normal_of_group.try_emplace(find(int(c)), Vec3::Zero()).first->second += fn[c / 3];
  for (size_t f = 0; f < F; ++f) {
    Tri out;
    for (int k = 0; k < 3; ++k) {
      const int g = find(int(f * 3 + k));
      auto [it, fresh] = vertex_of_group.emplace(g, int(R.position.size()));
      if (fresh) {
        const int v = M.triangles[f][k];
        R.position.push_back(M.position[v]);
        Vec3 n = normal_of_group[g];
        R.normal.push_back(n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 0, 1));
        R.uv.push_back((M.pattern[v] - R.uv_offset) / R.uv_scale);
        R.source_vertex.push_back(v);
      }
      out[k] = it->second;
    }
    R.triangles.push_back(out);
  }
  return R;
}

std::string mesh_to_ply(const FoldMesh& M, const std::string& name) {
  std::ostringstream o;
  o.precision(12);
  o << "ply\nformat ascii 1.0\ncomment paperfold fold mesh " << name
    << "\ncomment u v = pattern coordinates in scene units\n";
  o << "element vertex " << M.position.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nproperty double u\nproperty double v\n";
  o << "element face " << M.triangles.size()
    << "\nproperty list uchar int vertex_indices\nproperty double rel_edge_error\n";
  o << "element edge " << M.edges.size()
    << "\nproperty int vertex1\nproperty int vertex2\nproperty double rel_error\nproperty double dihedral\n"
       "property int split\nproperty uchar edge_class\nend_header\n";
  for (size_t v = 0; v < M.position.size(); ++v)
    o << M.position[v].x() << " " << M.position[v].y() << " " << M.position[v].z() << " " << M.pattern[v].x() << " "
      << M.pattern[v].y() << "\n";
  std::map<long long, double> err;
  for (size_t e = 0; e < M.edges.size(); ++e) err[key(M.edges[e][0], M.edges[e][1])] = M.edge_rel_error[e];
  for (const auto& t : M.triangles) {
    double f = std::max({err[key(t[0], t[1])], err[key(t[1], t[2])], err[key(t[2], t[0])]});
    o << "3 " << t[0] << " " << t[1] << " " << t[2] << " " << f << "\n";
  }
  for (size_t e = 0; e < M.edges.size(); ++e)
    o << M.edges[e][0] << " " << M.edges[e][1] << " " << M.edge_rel_error[e] << " " << M.edge_dihedral[e] << " "
      << M.edge_split[e] << " " << int(M.edge_class[e]) << "\n";
  return o.str();
}

namespace {
// A grid texture: 10 x 10 squares over the pattern's bounding square.
std::string write_grid_png(const std::string& png) {
  const int S = 512;
  std::vector<unsigned char> img(size_t(S) * S * 3);
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x) {
      const bool line = x % (S / 10) < 2 || y % (S / 10) < 2;
      unsigned char* q = &img[(size_t(y) * S + x) * 3];
      q[0] = line ? 90 : 245;
      q[1] = line ? 110 : 240;
      q[2] = line ? 160 : 225;
    }
  std::string png_bytes;
  auto sink = [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size); };
  if (!stbi_write_png_to_func(sink, &png_bytes, S, S, 3, img.data(), S * 3)) return "cannot encode " + png;
  return write_file_atomic(png, png_bytes);
}
}  // namespace

std::string write_textured_obj(const std::string& path, const FoldMesh& M, const std::string& name, const std::string& image) {
  const RenderMesh R = split_normals(M);
  const std::filesystem::path p(path);
  const std::string stem = p.stem().string();
  const std::string mtl = (p.parent_path() / (stem + ".mtl")).string();
  std::string texture_file = stem + ".png";
  if (!image.empty()) {  // the user's image, copied byte for byte next to the OBJ
    std::string ext = std::filesystem::path(image).extension().string();
    texture_file = stem + (ext.empty() ? ".img" : ext);
    std::string bytes;
    if (!read_file(image, bytes)) return "cannot read texture image '" + image + "'";
    const std::string target = (p.parent_path() / texture_file).string();
    if (std::filesystem::absolute(target) != std::filesystem::absolute(image))
      if (std::string e = write_file_atomic(target, bytes); !e.empty()) return e;
  } else if (std::string e = write_grid_png((p.parent_path() / texture_file).string()); !e.empty()) {
    return e;
  }
  std::ostringstream m;
  m << "# paperfold material\nnewmtl paper\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nmap_Kd " << texture_file << "\n";
  if (std::string e = write_file_atomic(mtl, m.str()); !e.empty()) return e;
  std::ostringstream o;
  o.precision(12);
  o << "# paperfold fold mesh, textured: vt = (pattern - offset) / scale; pattern = vt * scale + offset\n";
  o << "# paperfold uv_offset " << R.uv_offset.x() << " " << R.uv_offset.y() << " uv_scale " << R.uv_scale << "\n";
  o << "mtllib " << stem << ".mtl\no " << (name.empty() ? "sheet" : name) << "\nusemtl paper\n";
  // Positions and uv per mesh vertex (the pattern is continuous across creases); normals per corner group.
  for (const auto& x : M.position) o << "v " << x.x() << " " << x.y() << " " << x.z() << "\n";
  for (const auto& q : M.pattern) {
    const Vec2 u = (q - R.uv_offset) / R.uv_scale;
    o << "vt " << u.x() << " " << u.y() << "\n";
  }
  for (const auto& n : R.normal) o << "vn " << n.x() << " " << n.y() << " " << n.z() << "\n";
  for (const auto& t : R.triangles) {
    o << "f";
    for (int k : t) {
      const int v = R.source_vertex[k] + 1;
      o << " " << v << "/" << v << "/" << k + 1;
    }
    o << "\n";
  }
  return write_file_atomic(path, o.str());
}

namespace {
// The user's image as glTF takes it: PNG or JPEG bytes as they are, any other format decoded and
// re-encoded as PNG (glTF 2.0 knows no others).
std::string gltf_image(const std::string& image, std::string& mime, std::string& bytes) {
  if (!read_file(image, bytes)) return "cannot read texture image '" + image + "'";
  auto starts = [&](std::initializer_list<unsigned char> magic) {
    return bytes.size() >= magic.size() && std::equal(magic.begin(), magic.end(), bytes.begin(),
                                                      [](unsigned char m, char b) { return m == static_cast<unsigned char>(b); });
  };
  if (starts({0x89, 'P', 'N', 'G'})) { mime = "image/png"; return {}; }
  if (starts({0xff, 0xd8, 0xff})) { mime = "image/jpeg"; return {}; }
  Image img;
  if (std::string e = read_image(image, img); !e.empty()) return e;
  std::vector<unsigned char> top_first(img.rgba.size());
  const size_t row = size_t(img.width) * 4;
  for (int y = 0; y < img.height; ++y)
    std::copy_n(&img.rgba[size_t(img.height - 1 - y) * row], row, &top_first[size_t(y) * row]);
  bytes.clear();
  auto sink = [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size); };
  if (!stbi_write_png_to_func(sink, &bytes, img.width, img.height, 4, top_first.data(), int(row)))
    return "cannot encode texture image '" + image + "' as PNG";
  mime = "image/png";
  return {};
}
}  // namespace

std::string sheet_model(const FoldMesh& M, const RenderMesh& R, const std::string& name, const std::string& image,
                        tinygltf::Model& model) {
  std::string image_mime, image_bytes;
  if (!image.empty())
    if (std::string e = gltf_image(image, image_mime, image_bytes); !e.empty()) return e;
  tinygltf::Buffer buffer;
  auto append = [&](const void* data, size_t bytes) {
    size_t offset = buffer.data.size();
    const auto* b = static_cast<const unsigned char*>(data);
    buffer.data.insert(buffer.data.end(), b, b + bytes);
    while (buffer.data.size() % 4) buffer.data.push_back(0);
    return offset;
  };
  std::vector<float> pos, nrm, uv;
  std::vector<uint32_t> idx;
  Eigen::AlignedBox3f box;
  for (size_t v = 0; v < R.position.size(); ++v) {
    Eigen::Vector3f p = R.position[v].cast<float>();
    box.extend(p);
    pos.insert(pos.end(), {p.x(), p.y(), p.z()});
    nrm.insert(nrm.end(), {float(R.normal[v].x()), float(R.normal[v].y()), float(R.normal[v].z())});
    uv.insert(uv.end(), {float(R.uv[v].x()), float(1.0 - R.uv[v].y())});  // glTF: v points down the image
  }
  for (const auto& t : R.triangles) idx.insert(idx.end(), {uint32_t(t[0]), uint32_t(t[1]), uint32_t(t[2])});
  struct View { size_t offset, bytes; int target; };
  const View views[4] = {{append(pos.data(), pos.size() * 4), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER},
                         {append(nrm.data(), nrm.size() * 4), nrm.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER},
                         {append(uv.data(), uv.size() * 4), uv.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER},
                         {append(idx.data(), idx.size() * 4), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER}};
  const size_t image_offset = image_bytes.empty() ? 0 : append(image_bytes.data(), image_bytes.size());
  model.buffers.push_back(buffer);
  const int types[4] = {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_SCALAR};
  const size_t counts[4] = {R.position.size(), R.position.size(), R.position.size(), idx.size()};
  for (int i = 0; i < 4; ++i) {
    tinygltf::BufferView bv;
    bv.buffer = 0;
    bv.byteOffset = views[i].offset;
    bv.byteLength = views[i].bytes;
    bv.target = views[i].target;
    model.bufferViews.push_back(bv);
    tinygltf::Accessor a;
    a.bufferView = i;
    a.componentType = i == 3 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT : TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = counts[i];
    a.type = types[i];
    if (i == 0 && !box.isEmpty()) {
      a.minValues = {box.min().x(), box.min().y(), box.min().z()};
      a.maxValues = {box.max().x(), box.max().y(), box.max().z()};
    }
    model.accessors.push_back(a);
  }
  tinygltf::Material mat;
  mat.name = "paper";
  mat.doubleSided = true;
  mat.pbrMetallicRoughness.baseColorFactor = {0.96, 0.94, 0.88, 1.0};
  if (!image_bytes.empty()) {  // the image, in the binary chunk, as the paper's colour
    tinygltf::BufferView bv;
    bv.buffer = 0;
    bv.byteOffset = image_offset;
    bv.byteLength = image_bytes.size();
    model.bufferViews.push_back(bv);
    tinygltf::Image img;
    img.name = "paper";
    img.mimeType = image_mime;
    img.bufferView = int(model.bufferViews.size()) - 1;
    model.images.push_back(img);
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    model.samplers.push_back(sampler);
    tinygltf::Texture tex;
    tex.source = 0;
    tex.sampler = 0;
    model.textures.push_back(tex);
    mat.pbrMetallicRoughness.baseColorTexture.index = 0;
    mat.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 1};
  }
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.9;
  model.materials.push_back(mat);
  tinygltf::Primitive prim;
  prim.attributes = {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}};
  prim.indices = 3;
  prim.material = 0;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Value welded_extras;
  {  // which glTF vertices are one mesh vertex, for tools that weld them back (mesh extras: Blender
     // shows them as the mesh's custom properties)
    tinygltf::Value::Array welded;
    welded.reserve(R.source_vertex.size());
    for (int v : R.source_vertex) welded.emplace_back(v);
    tinygltf::Value::Object extras;
    extras["paperfold_welded_vertex"] = tinygltf::Value(std::move(welded));
    extras["paperfold_vertex_count"] = tinygltf::Value(int(M.position.size()));
    welded_extras = tinygltf::Value(std::move(extras));
  }
  tinygltf::Mesh mesh;
  mesh.name = name.empty() ? "sheet" : name;
  mesh.primitives.push_back(prim);
  mesh.extras = welded_extras;
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = mesh.name;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.asset.version = "2.0";
  model.asset.generator = "paperfold";
  // Pattern coordinates in scene units stay recoverable: uv = (pattern - offset) / scale.
  model.asset.extras = tinygltf::Value(tinygltf::Value::Object{
      {"paperfold_uv_offset", tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(R.uv_offset.x()), tinygltf::Value(R.uv_offset.y())})},
      {"paperfold_uv_scale", tinygltf::Value(R.uv_scale)}});
  return {};
}

std::string write_model(const std::string& path, tinygltf::Model& model) {
  tinygltf::TinyGLTF gltf;
  std::ostringstream glb;
  if (!gltf.WriteGltfSceneToStream(&model, glb, false, true)) return "cannot encode " + path;
  return write_file_atomic(path, glb.str());
}

std::string write_glb(const std::string& path, const FoldMesh& M, const std::string& name, const std::string& image) {
  tinygltf::Model model;
  if (std::string e = sheet_model(M, split_normals(M), name, image, model); !e.empty()) return e;
  return write_model(path, model);
}

const char* supported_mesh_extensions() { return "obj, glb, ply, fold, svg"; }

bool can_write_mesh(const std::string& path) {
  const std::string ext = extension(path);
  return ext == "obj" || ext == "glb" || ext == "ply" || ext == "fold" || ext == "svg";
}

std::string write_mesh_file(const std::string& path, const FoldMesh& mesh, const SubdivisionTree& tree,
                            const std::string& name, const ExportOptions& options) {
  const std::string ext = extension(path);
  if (ext == "obj")
    return options.obj_textured ? write_textured_obj(path, mesh, name, options.texture_image) : write_obj(path, mesh, name);
  if (ext == "glb") return write_glb(path, mesh, name, options.texture_image);
  if (ext == "ply") return write_file_atomic(path, mesh_to_ply(mesh, name));
  if (ext == "fold") return write_file_atomic(path, mesh_to_fold(mesh, tree, name, options.fold));
  if (ext == "svg") return write_file_atomic(path, mesh_to_svg(mesh, tree, options.svg_labels));
  return "cannot write '" + path + "': unknown extension '." + ext + "' (supported: " + supported_mesh_extensions() + ")";
}

SceneLoad load_any_scene(const std::string& path, double vertex_tolerance) {
  const std::string ext = extension(path);
  if (ext != "fold" && ext != "svg") return load_scene_file(path);
  std::string text;
  if (!read_file(path, text)) {
    SceneLoad L;
    L.errors.push_back({Message::Severity::Error, "cannot_open", path + ": cannot open the file", -1});
    return L;
  }
  SceneLoad L = ext == "fold" ? parse_fold(text, path, nullptr, vertex_tolerance) : parse_svg_scene(text, path, vertex_tolerance);
  if (L.scene && (L.scene->name.empty() || L.scene->name == path))
    L.scene->name = std::filesystem::path(path).stem().string();
  return L;
}

}  // namespace paperfold::io
