// FOLD, OBJ (+MTL), glTF binary, PLY and SVG: round trips, independent readers, the shared FOLD samples
// and every rejection with its message.
#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "io/fold_format.h"
#include "io/mesh_formats.h"

using namespace paperfold;

namespace {

std::string tmp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pf_formats_" + std::to_string(::getpid()) + "_" + name)).string();
}
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
FoldResult folded(const char* name, int n = 40) {
  FoldResult R = fold(make_example(name, n).scene, FoldOptions{});
  EXPECT_TRUE(R.ok);
  return R;
}
std::string first_error(const io::SceneLoad& L) { return L.errors.empty() ? "" : L.errors[0].text; }

// Equal as closed loops: same points in the same cyclic order, either direction.
template <class P>
bool same_loop(const std::vector<P>& a, const std::vector<P>& b, double tol) {
  if (a.size() != b.size() || a.empty()) return false;
  const size_t n = a.size();
  for (int dir : {1, -1})
    for (size_t shift = 0; shift < n; ++shift) {
      bool ok = true;
      for (size_t i = 0; i < n && ok; ++i) ok = (a[i] - b[(shift + dir * long(i) + n * n) % n]).norm() <= tol;
      if (ok) return true;
    }
  return false;
}

}  // namespace

TEST(FoldFormat, RoundTripGivesTheSamePatternAndContour) {
  for (const char* name : {"oblique-fold", "accordion", "curved-fold"}) {
    ExampleScene ex = make_example(name, 40);
    FoldResult R = fold(ex.scene, FoldOptions{});
    ASSERT_TRUE(R.ok);
    io::SceneLoad L = io::parse_fold(io::mesh_to_fold(R.mesh, R.tree, name), name);
    ASSERT_TRUE(L.ok()) << first_error(L);
    // The exported border is the contour, plus any chord ends inserted on contour edges.
    const auto& P = ex.scene.pattern;
    std::vector<Vec2> border2;
    std::vector<Vec3> border3;
    for (size_t i = 0; i < L.scene->pattern.size(); ++i) {
      const Vec2 q = L.scene->pattern[i];
      bool original = false;
      for (const auto& p : P) original |= (p - q).norm() < 1e-9;
      if (original) {
        border2.push_back(q);
        border3.push_back(L.scene->contour[i]);
      }
    }
    EXPECT_TRUE(same_loop(border2, P, 1e-9)) << name;
    EXPECT_TRUE(same_loop(border3, ex.scene.contour, 1e-9)) << name;
  }
}

TEST(FoldFormat, TwoSheetsRoundTripAsPiecesAndFoldToTheirFoldedFrame) {
  // Two sheets side by side, each with its crease, flat and folded: a folded frame of two pieces.
  const std::string file = R"({"file_spec": 1.1, "frame_classes": ["creasePattern"],
    "vertices_coords": [[0,0],[1,0],[1,1],[0,1],[0.5,0],[0.5,1],  [2,0],[3,0],[3,1],[2,1],[2,0.5],[3,0.5]],
    "edges_vertices": [[0,4],[4,1],[1,2],[2,5],[5,3],[3,0],[4,5],  [6,7],[7,11],[11,8],[8,9],[9,10],[10,6],[10,11]],
    "edges_assignment": ["B","B","B","B","B","B","V",  "B","B","B","B","B","B","M"],
    "edges_foldAngle": [0,0,0,0,0,0,90,  0,0,0,0,0,0,-60],
    "faces_vertices": [[0,4,5,3],[4,1,2,5],[6,7,11,10],[10,11,8,9]],
    "file_frames": [{"frame_classes": ["foldedForm"], "frame_parent": 0, "frame_inherit": true,
      "vertices_coords": [[0,0,0],[0.5,0,0.5],[0.5,1,0.5],[0,1,0],[0.5,0,0],[0.5,1,0],
                          [2,0,0],[3,0,0],[3,0.75,-0.4330127018922193],[2,0.75,-0.4330127018922193],[2,0.5,0],[3,0.5,0]]}]})";
  io::FoldForm form;
  io::SceneLoad L = io::parse_fold(file, "two.fold", &form);
  ASSERT_TRUE(L.ok()) << first_error(L);
  ASSERT_EQ(L.scene->pieces.size(), 1u);
  EXPECT_EQ(L.scene->creases.size(), 2u);
  FoldResult R = fold(*L.scene, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_EQ(R.prescribed_creases, 2);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-9);
  // Every vertex where the file's folded frame has it.
  for (size_t v = 0; v < R.mesh.pattern.size(); ++v)
    for (size_t w = 0; w < form.flat.size(); ++w)
      if ((R.mesh.pattern[v] - form.flat[w]).norm() < 1e-12) EXPECT_LT((R.mesh.position[v] - form.folded[w]).norm(), 1e-9) << v;
  // Its export holds both sheets, and reads back as two pieces with the same positions.
  io::SceneLoad back = io::parse_fold(io::mesh_to_fold(R.mesh, R.tree, "two"), "two.fold");
  ASSERT_TRUE(back.ok()) << first_error(back);
  EXPECT_EQ(back.scene->pieces.size(), 1u);
  FoldResult again = fold(*back.scene, FoldOptions{});
  ASSERT_TRUE(again.ok);
  EXPECT_NEAR(again.stats.area_3d, R.stats.area_3d, 1e-9);
  EXPECT_LT(again.stats.max_rel_edge_error, 1e-9);
}

TEST(FoldFormat, ExportsOfHoledAndCutSheetsReadBackAndFold) {
  // A frame with a hole, and a pop-up card whose two cuts lie inside the sheet: their exports hold
  // inner border loops (the cuts' lips at one flat place), and they read back and fold by their borders.
  for (const char* name : {"frame-fold", "popup-card", "slit-flap"}) {
    const ExampleScene ex = make_example(name, 48);
    const FoldResult R = fold(ex.scene, FoldOptions{});
    ASSERT_TRUE(R.ok) << name;
    io::SceneLoad L = io::parse_fold(io::mesh_to_fold(R.mesh, R.tree, name), name);
    ASSERT_TRUE(L.ok()) << name << ": " << first_error(L);
    const FoldResult again = fold(*L.scene, FoldOptions{});
    ASSERT_TRUE(again.ok) << name << ": " << again.errors[0].text;
    EXPECT_LT(again.stats.max_rel_edge_error, 1e-3) << name;  // the lips' gap, 1e-5 of the diagonal
    EXPECT_NEAR(again.stats.area_3d, R.stats.area_3d, 1e-3 * R.stats.area_3d) << name;
    std::set<std::string> said;
    for (const Message& m : L.warnings) said.insert(m.code);
    EXPECT_TRUE(said.count(std::string(name) == "frame-fold" ? "creases_ignored" : "cut_lips_opened")) << name;
  }
}

TEST(FoldFormat, ExportHasAssignmentsAnglesFacesAndAFoldedFrame) {
  FoldResult R = folded("accordion", 60);
  auto j = nlohmann::json::parse(io::mesh_to_fold(R.mesh, R.tree, "acc"));
  EXPECT_EQ(j["faces_vertices"].size(), R.mesh.triangles.size());
  EXPECT_EQ(j["edges_assignment"].size(), j["edges_vertices"].size());
  EXPECT_EQ(j["edges_foldAngle"].size(), j["edges_vertices"].size());
  int m = 0, v = 0;
  for (size_t e = 0; e < j["edges_assignment"].size(); ++e) {
    const std::string a = j["edges_assignment"][e];
    const double angle = j["edges_foldAngle"][e];
    if (a == "M") {
      ++m;
      EXPECT_LT(angle, 0);
    } else if (a == "V") {
      ++v;
      EXPECT_GT(angle, 0);
    } else {
      EXPECT_EQ(angle, 0);
    }
  }
  EXPECT_GT(m, 0);
  EXPECT_GT(v, 0);
  EXPECT_EQ(j["file_frames"][0]["frame_classes"][0], "foldedForm");
  EXPECT_EQ(j["file_frames"][0]["vertices_coords"].size(), R.mesh.position.size());
  EXPECT_EQ(j["vertices_coords"][0].size(), 2u) << "the key frame is the 2D crease pattern";
  EXPECT_EQ(j["paperfold:splits"].size(), R.tree.splits.size());
  io::FoldExportOptions join;
  join.join_flat_edges = true;
  auto jj = nlohmann::json::parse(io::mesh_to_fold(R.mesh, R.tree, "acc", join));
  bool any_j = false;
  for (const auto& a : jj["edges_assignment"]) any_j |= a == "J";
  EXPECT_TRUE(any_j);
}

TEST(FoldFormat, SharedSamplesImport) {
  const std::filesystem::path dir = std::filesystem::path(PAPERFOLD_SOURCE_DIR) / ".." / "shared" / "fold-examples";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no " << dir << " on this machine";
  // Flat crease pattern + folded frame (Rabbit Ear pairs): they import, and the convex ones fold.
  for (const char* f : {"strip-with-angle.fold", "panels-6x2-90deg.fold", "square-tube-with-overlap.fold",
                        "command-strip.fold", "maze-u.fold", "cube-octagon.fold"}) {
    io::SceneLoad L = io::load_any_scene((dir / f).string());
    ASSERT_TRUE(L.ok()) << f << ": " << first_error(L);
    EXPECT_GE(L.scene->pattern.size(), 4u) << f;
    FoldResult R = fold(*L.scene, FoldOptions{});
    EXPECT_TRUE(R.ok) << f << ": " << (R.errors.empty() ? "" : R.errors[0].text);
    if (R.ok) {
      EXPECT_GT(R.mesh.triangles.size(), 0u) << f;
    }
  }
  // The folded strip is an exact isometry with straight creases: the fold recovers it exactly.
  io::SceneLoad strip = io::load_any_scene((dir / "strip-with-angle.fold").string());
  FoldResult R = fold(*strip.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-6);
  // A planar file that calls itself a folded form (the cube's crease pattern) is laid flat as it is: it
  // opens as the flat sheet, a non-convex cross that folds as the flat sheet it is.
  io::SceneLoad cube = io::load_any_scene((dir / "cube-cp.fold").string());
  ASSERT_TRUE(cube.ok()) << first_error(cube);
  ASSERT_FALSE(cube.warnings.empty());
  EXPECT_EQ(cube.warnings[0].code, "unfolded");
  for (size_t i = 0; i < cube.scene->contour.size(); ++i) EXPECT_NEAR(cube.scene->contour[i].z(), 0, 1e-12);
  FoldResult flat = fold(*cube.scene, FoldOptions{});
  ASSERT_TRUE(flat.ok) << flat.errors[0].text;
  EXPECT_LT(flat.stats.max_rel_edge_error, 1e-9);
  // Folded-only files (no crease pattern frame) open by laying their faces flat; the border loop of the
  // unfolded sheet is the pattern, the same vertices in 3D the contour.
  for (const char* f : {"box.fold", "simple.fold", "squaretwist.fold", "cube-folded.fold"}) {
    io::SceneLoad L = io::load_any_scene((dir / f).string());
    ASSERT_TRUE(L.ok()) << f << ": " << first_error(L);
    bool unfolded = false;
    for (const auto& w : L.warnings) unfolded |= w.code == "unfolded";
    EXPECT_TRUE(unfolded) << f;
    // Laid flat isometrically: each contour edge keeps its 3D length in the pattern.
    const Scene& s = *L.scene;
    for (size_t i = 0; i < s.pattern.size(); ++i) {
      const size_t j = (i + 1) % s.pattern.size();
      EXPECT_NEAR((s.pattern[j] - s.pattern[i]).norm(), (s.contour[j] - s.contour[i]).norm(), 1e-4) << f << " edge " << i;
    }
  }
  // The square twist unfolds to its square and folds.
  io::SceneLoad twist = io::load_any_scene((dir / "squaretwist.fold").string());
  EXPECT_TRUE(fold(*twist.scene, FoldOptions{}).ok);
}

namespace {
// A small valid FOLD file: a unit square with a diagonal valley, folded.
nlohmann::json square_fold() {
  return nlohmann::json::parse(R"({
    "vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]],
    "edges_assignment": ["B","B","B","B","V"],
    "edges_foldAngle": [0,0,0,0,90],
    "faces_vertices": [[0,1,2],[0,2,3]],
    "file_frames": [{"frame_classes": ["foldedForm"], "frame_parent": 0, "frame_inherit": true,
                     "vertices_coords": [[0,0,0],[1,0,0],[1,1,0],[0.5,0.5,0.7071067811865476]]}]})");
}
io::SceneLoad parse(const nlohmann::json& j) { return io::parse_fold(j.dump(), "t.fold"); }
}  // namespace

TEST(FoldFormat, ReadsTheFoldedFrameThroughInheritance) {
  io::SceneLoad L = parse(square_fold());
  ASSERT_TRUE(L.ok()) << first_error(L);
  EXPECT_EQ(L.scene->pattern.size(), 4u);
  EXPECT_NEAR(L.scene->contour[3].z(), 0.7071, 1e-3);
}

TEST(FoldFormat, RejectionsNameTheFieldAndIndex) {
  auto j = square_fold();
  j["edges_assignment"] = {"F", "F", "F", "F", "V"};
  j.erase("faces_vertices");  // with faces, the border is read from them (FoldCreases.FacesGiveTheBorderTheEdgesDoNot)
  EXPECT_NE(first_error(parse(j)).find("no border edges"), std::string::npos);

  j = square_fold();
  j["edges_assignment"][4] = "Q";
  auto L = parse(j);
  EXPECT_EQ(L.errors[0].code, "unknown_assignment");
  EXPECT_NE(first_error(L).find("edges_assignment[4]"), std::string::npos) << first_error(L);

  j = square_fold();
  j["edges_assignment"].erase(4);
  L = parse(j);
  EXPECT_EQ(L.errors[0].code, "count_mismatch");
  EXPECT_NE(first_error(L).find("edges_assignment has 4 entries but edges_vertices has 5"), std::string::npos);

  j = square_fold();
  j["edges_foldAngle"].erase(0);
  EXPECT_EQ(parse(j).errors[0].code, "count_mismatch");

  // Faces are optional (the B edges give the border) but, where given, must be faces of the vertices.
  j = square_fold();
  j.erase("faces_vertices");
  EXPECT_TRUE(parse(j).ok()) << first_error(parse(j));
  j = square_fold();
  j["faces_vertices"][1] = {0, 2, 9};
  L = parse(j);
  ASSERT_FALSE(L.ok());
  EXPECT_EQ(L.errors[0].code, "wrong_type");
  EXPECT_NE(first_error(L).find("faces_vertices[1] names 9"), std::string::npos) << first_error(L);

  // A frame over another vertex count is another pattern (a file of steps): the flat frame is read
  // alone, and the warning names the frame.
  j = square_fold();
  j["file_frames"][0]["vertices_coords"].erase(3);
  L = parse(j);
  ASSERT_TRUE(L.ok()) << first_error(L);
  bool skipped = false;
  for (const Message& m : L.warnings)
    skipped |= m.code == "frames_skipped" && m.text.find("file_frames[0] has 3 vertices_coords") != std::string::npos;
  EXPECT_TRUE(skipped);

  j = square_fold();
  j["edges_vertices"][2] = {2, 9};
  L = parse(j);
  EXPECT_EQ(L.errors[0].code, "bad_index");
  EXPECT_NE(first_error(L).find("edges_vertices[2]"), std::string::npos);

  // Two border loops: two separate squares.
  j = nlohmann::json::parse(R"({
    "vertices_coords": [[0,0],[1,0],[1,1],[0,1],[2,0],[3,0],[3,1],[2,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[4,5],[5,6],[6,7],[7,4]],
    "edges_assignment": ["B","B","B","B","B","B","B","B"],
    "faces_vertices": [[0,1,2,3],[4,5,6,7]]})");
  L = parse(j);
  ASSERT_TRUE(L.ok());  // two pieces (core/sheet/pieces.h)
  EXPECT_EQ(L.scene->pieces.size(), 1u);

  EXPECT_EQ(io::parse_fold("{\"vertices_coords\": [[0,", "t.fold").errors[0].code, "malformed_json");
  EXPECT_EQ(io::parse_fold(std::string(5000, '['), "t.fold").errors[0].code, "too_deep");
}

TEST(MeshFiles, ObjReadBackGivesPositionsAndUvs) {
  FoldResult R = folded("oblique-fold");
  const std::string path = tmp("t.obj");
  ASSERT_EQ(io::write_mesh_file(path, R.mesh, R.tree, "t", {}), "");
  std::istringstream in(slurp(path));
  std::string line;
  size_t v = 0, vt = 0;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "v") { Vec3 p; l >> p.x() >> p.y() >> p.z(); EXPECT_LT((p - R.mesh.position[v++]).norm(), 1e-9); }
    if (tag == "vt") { Vec2 p; l >> p.x() >> p.y(); EXPECT_LT((p - R.mesh.pattern[vt++]).norm(), 1e-9); }
  }
  EXPECT_EQ(v, R.mesh.position.size());
  EXPECT_EQ(vt, R.mesh.pattern.size());
}

TEST(MeshFiles, TexturedObjCarriesTheUsersImage) {
  FoldResult R = folded("accordion", 60);
  const std::string image = tmp("photo.jpg");
  std::ofstream(image, std::ios::binary) << "JPEG bytes, copied as they are";
  const std::string path = tmp("photo_sheet.obj");
  io::ExportOptions o;
  o.obj_textured = true;
  o.texture_image = image;
  ASSERT_EQ(io::write_mesh_file(path, R.mesh, R.tree, "tex", o), "");
  const auto copy = std::filesystem::path(path).replace_extension(".jpg");
  EXPECT_EQ(slurp(copy.string()), slurp(image));
  EXPECT_NE(slurp(std::filesystem::path(path).replace_extension(".mtl").string()).find("map_Kd " + copy.filename().string()),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(path).replace_extension(".png"))) << "no grid written";
  o.texture_image = tmp("no-such-image.png");
  EXPECT_NE(io::write_mesh_file(tmp("other.obj"), R.mesh, R.tree, "tex", o).find("no-such-image.png"), std::string::npos);
}

TEST(MeshFiles, TexturedObjIsOneWeldedSurfaceWithSharpCreaseNormalsAndRecoverableUvs) {
  FoldResult R = folded("accordion", 60);
  const std::string path = tmp("tex.obj");
  io::ExportOptions o;
  o.obj_textured = true;
  ASSERT_EQ(io::write_mesh_file(path, R.mesh, R.tree, "tex", o), "");
  const std::string obj = slurp(path);
  EXPECT_NE(obj.find("mtllib"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(path).replace_extension(".mtl")));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(path).replace_extension(".png")));
  // Blender's conventions: one v and one vt per mesh vertex (v i is mesh vertex i), normals per corner
  // group (more vn than v: split at creases), uv in [0,1] with pattern = uv * scale + offset.
  double ox = 0, oy = 0, s = 0;
  std::istringstream in(obj);
  std::string line;
  std::vector<Vec3> v, vn;
  std::vector<Vec2> vt;
  std::vector<std::array<std::array<int, 3>, 3>> faces;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "#" && line.find("uv_offset") != std::string::npos) {
      std::string w;
      l >> w >> w >> ox >> oy >> w >> s;  // "# paperfold uv_offset X Y uv_scale S"
    }
    if (tag == "v") { Vec3 p; l >> p.x() >> p.y() >> p.z(); v.push_back(p); }
    if (tag == "vt") { Vec2 p; l >> p.x() >> p.y(); vt.push_back(p); }
    if (tag == "vn") { Vec3 p; l >> p.x() >> p.y() >> p.z(); vn.push_back(p); }
    if (tag == "f") {
      std::array<std::array<int, 3>, 3> f{};
      for (auto& c : f) {
        std::string w;
        l >> w;
        ASSERT_EQ(std::sscanf(w.c_str(), "%d/%d/%d", &c[0], &c[1], &c[2]), 3) << w;
      }
      faces.push_back(f);
    }
  }
  ASSERT_GT(s, 0);
  ASSERT_EQ(v.size(), R.mesh.position.size()) << "one v per mesh vertex";
  ASSERT_EQ(vt.size(), R.mesh.pattern.size());
  EXPECT_GT(vn.size(), v.size()) << "normals are split along creases";
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_LT((v[i] - R.mesh.position[i]).norm(), 1e-9);
    EXPECT_GE(vt[i].minCoeff(), -1e-9);
    EXPECT_LE(vt[i].maxCoeff(), 1 + 1e-9);
    EXPECT_LT((vt[i] * s + Vec2(ox, oy) - R.mesh.pattern[i]).norm(), 1e-6);
  }
  ASSERT_EQ(faces.size(), R.mesh.triangles.size());
  // Faces are the mesh's triangles; across a crease the two faces' normals differ, across a flat edge not.
  std::map<std::pair<int, int>, std::vector<int>> corner_normals;  // (face, vertex) -> vn
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(faces[f][k][0] - 1, R.mesh.triangles[f][k]);
      EXPECT_EQ(faces[f][k][1], faces[f][k][0]);
      corner_normals[{int(f), faces[f][k][0] - 1}].push_back(faces[f][k][2] - 1);
    }
  int sharp = 0;
  for (size_t e = 0; e < R.mesh.edges.size(); ++e) {
    std::vector<int> fs;
    for (size_t f = 0; f < faces.size(); ++f) {
      const Tri& t = R.mesh.triangles[f];
      if (std::count(t.begin(), t.end(), R.mesh.edges[e][0]) && std::count(t.begin(), t.end(), R.mesh.edges[e][1]))
        fs.push_back(int(f));
    }
    if (fs.size() != 2) continue;
    const int a = R.mesh.edges[e][0];
    const bool same = corner_normals[{fs[0], a}][0] == corner_normals[{fs[1], a}][0];
    if (R.mesh.edge_class[e] == EdgeClass::Flat) EXPECT_TRUE(same) << "edge " << e;
    else { EXPECT_FALSE(same) << "crease edge " << e; ++sharp; }
  }
  EXPECT_GT(sharp, 0);
}

TEST(MeshFiles, GlbReadBackWithTinyGltf) {
  FoldResult R = folded("oblique-fold");
  const std::string path = tmp("t.glb");
  ASSERT_EQ(io::write_mesh_file(path, R.mesh, R.tree, "t", {}), "");
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  ASSERT_EQ(model.meshes.size(), 1u);
  const auto& prim = model.meshes[0].primitives[0];
  for (const char* a : {"POSITION", "NORMAL", "TEXCOORD_0"}) EXPECT_TRUE(prim.attributes.count(a)) << a;
  const auto& acc = model.accessors[prim.attributes.at("POSITION")];
  const auto& view = model.bufferViews[acc.bufferView];
  const float* p = reinterpret_cast<const float*>(model.buffers[view.buffer].data.data() + view.byteOffset + acc.byteOffset);
  // Every written position is a mesh vertex.
  for (size_t i = 0; i < acc.count; ++i) {
    Vec3 q(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    double best = 1e9;
    for (const auto& x : R.mesh.position) best = std::min(best, (x - q).norm());
    EXPECT_LT(best, 1e-5);
  }
  EXPECT_EQ(model.accessors[prim.indices].count, R.mesh.triangles.size() * 3);
  // The extras name each glTF vertex's mesh vertex, so tools can weld the split copies back.
  const auto& extras = model.meshes[0].extras;
  ASSERT_TRUE(extras.Has("paperfold_welded_vertex"));
  const auto& welded = extras.Get("paperfold_welded_vertex");
  ASSERT_EQ(welded.ArrayLen(), acc.count);
  EXPECT_EQ(extras.Get("paperfold_vertex_count").GetNumberAsInt(), int(R.mesh.position.size()));
  std::set<int> seen;
  for (size_t i = 0; i < acc.count; ++i) {
    const int w = welded.Get(int(i)).GetNumberAsInt();
    ASSERT_GE(w, 0);
    ASSERT_LT(w, int(R.mesh.position.size()));
    seen.insert(w);
    EXPECT_LT((R.mesh.position[w] - Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2])).norm(), 1e-5);
  }
  EXPECT_EQ(seen.size(), R.mesh.position.size()) << "every mesh vertex is written";
}

TEST(MeshFiles, GlbCarriesTheUsersImageAsTheBaseColourTexture) {
  FoldResult R = folded("oblique-fold");
  // A PNG is embedded as it is; a BMP is re-encoded as PNG (glTF knows only PNG and JPEG).
  std::vector<unsigned char> rgb(4 * 2 * 3, 200);
  const std::string png = tmp("tex.png"), bmp = tmp("tex.bmp");
  ASSERT_TRUE(stbi_write_png(png.c_str(), 4, 2, 3, rgb.data(), 4 * 3));
  ASSERT_TRUE(stbi_write_bmp(bmp.c_str(), 4, 2, 3, rgb.data()));
  for (const std::string& image : {png, bmp}) {
    const std::string path = tmp("textured.glb");
    io::ExportOptions o;
    o.texture_image = image;
    ASSERT_EQ(io::write_mesh_file(path, R.mesh, R.tree, "t", o), "");
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
    ASSERT_EQ(model.images.size(), 1u) << image;
    EXPECT_EQ(model.images[0].mimeType, "image/png");
    EXPECT_EQ(model.images[0].width, 4);
    EXPECT_EQ(model.images[0].height, 2);
    ASSERT_EQ(model.textures.size(), 1u);
    EXPECT_EQ(model.materials[0].pbrMetallicRoughness.baseColorTexture.index, 0);
  }
  io::ExportOptions missing;
  missing.texture_image = tmp("no-such.png");
  EXPECT_NE(io::write_mesh_file(tmp("never.glb"), R.mesh, R.tree, "t", missing).find("no-such.png"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(tmp("never.glb")));
}

TEST(MeshFiles, PlyCarriesPatternCoordinatesAndErrors) {
  FoldResult R = folded("cylinder", 48);
  const std::string path = tmp("t.ply");
  ASSERT_EQ(io::write_mesh_file(path, R.mesh, R.tree, "t", {}), "");
  std::istringstream in(slurp(path));
  std::string line;
  size_t nv = 0, nf = 0, ne = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream l(line);
    std::string a, b;
    l >> a >> b;
    if (a == "element" && b == "vertex") l >> nv;
    if (a == "element" && b == "face") l >> nf;
    if (a == "element" && b == "edge") l >> ne;
  }
  ASSERT_EQ(nv, R.mesh.position.size());
  ASSERT_EQ(nf, R.mesh.triangles.size());
  ASSERT_EQ(ne, R.mesh.edges.size());
  for (size_t v = 0; v < nv; ++v) {
    Vec3 x;
    Vec2 u;
    in >> x.x() >> x.y() >> x.z() >> u.x() >> u.y();
    EXPECT_LT((x - R.mesh.position[v]).norm(), 1e-9);
    EXPECT_LT((u - R.mesh.pattern[v]).norm(), 1e-9);
  }
  for (size_t f = 0; f < nf; ++f) {
    int k, a, b, c;
    double err;
    in >> k >> a >> b >> c >> err;
    EXPECT_EQ(k, 3);
    EXPECT_GE(err, 0);
  }
  int u, v, split, cls;
  double rel, dihedral;
  in >> u >> v >> rel >> dihedral >> split >> cls;
  EXPECT_NEAR(rel, R.mesh.edge_rel_error[0], 1e-9);
}

TEST(MeshFiles, SvgCreasePatternUsesOrigamiStyles) {
  FoldResult R = folded("accordion", 60);
  const std::string svg = io::mesh_to_svg(R.mesh, R.tree, true);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#ff0000\""), std::string::npos) << "mountain red";
  EXPECT_NE(svg.find("stroke=\"#0000ff\""), std::string::npos) << "valley blue";
  EXPECT_NE(svg.find("stroke=\"#000000\""), std::string::npos) << "border black";
  EXPECT_NE(svg.find("stroke-dasharray=\"6 4\""), std::string::npos) << "valley dashed";
  EXPECT_NE(svg.find("<text"), std::string::npos) << "labels";
  EXPECT_NE(io::write_mesh_file(tmp("t.xyz"), R.mesh, R.tree, "t", {}).find("unknown extension"), std::string::npos);
}

TEST(FoldFormat, TheFilesCreasesArePrescribedCreases) {
  const std::string with_crease = R"({"vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"],
    "edges_foldAngle": [0, 0, 0, 0, 90], "faces_vertices": [[0,1,2],[0,2,3]]})";
  io::SceneLoad L = io::parse_fold(with_crease, "square.fold");
  ASSERT_TRUE(L.ok());
  ASSERT_EQ(L.scene->creases.size(), 1u);
  EXPECT_EQ(L.scene->creases[0].assignment, 'V');
  EXPECT_EQ(L.scene->creases[0].angle, 90);
  EXPECT_TRUE(L.scene->anchors.empty()) << "a flat-only file has no folded positions";
  for (const auto& w : L.warnings) EXPECT_NE(w.code, "unused_creases");
  const FoldResult R = fold(*L.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  EXPECT_EQ(R.prescribed_creases, 1);
  int valleys = 0;
  for (EdgeClass c : R.mesh.edge_class) valleys += c == EdgeClass::Valley;
  EXPECT_EQ(valleys, 1) << "the valley is kept though the sheet lies flat";
}
