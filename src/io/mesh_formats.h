// Mesh files for the tools users go on to: OBJ (+MTL and texture), glTF binary, PLY, SVG crease
// patterns; and the one entry that picks a writer by file extension.
#pragma once
#include <string>
#include <vector>

#include "core/fold.h"
#include "io/fold_format.h"
#include "io/svg_format.h"  // mesh_to_svg, parse_svg_scene

namespace paperfold::io {

struct ExportOptions {
  bool obj_textured = false;     // OBJ: write name.mtl and name.png, vt normalised to [0,1]
  std::string texture_image;     // textured OBJ: this image (copied as name.<ext>) instead of the grid;
                                 // glb: this image as the paper's base colour texture
  bool svg_labels = false;       // SVG: fold angle and subdivision level next to each crease
  FoldExportOptions fold;
};

// A copy of the mesh with vertices split along creases (and the border), so normals are shared only
// across smooth edges: sharp creases render sharp. Normals per vertex; uv normalised to [0,1]
// with uv = (pattern - uv_offset) / uv_scale.
struct RenderMesh {
  std::vector<Vec3> position, normal;
  std::vector<Vec2> uv;
  std::vector<Tri> triangles;
  std::vector<int> source_vertex;  // per render vertex: the FoldMesh vertex it is a copy of
  Vec2 uv_offset = Vec2::Zero();
  double uv_scale = 1;
};
// `sharp_edges` (per mesh edge, optional) adds sharp edges: an animation's hinges, flat in some frames.
RenderMesh split_normals(const FoldMesh& mesh, const std::vector<char>* sharp_edges = nullptr);
// Textured OBJ (Blender's conventions): one `v` and one `vt` per mesh vertex, so the sheet stays one
// connected surface; one `vn` per vertex and smooth group, so creases stay sharp (`f v/vt/vn`).

std::string mesh_to_ply(const FoldMesh& mesh, const std::string& name);
// Writes path (.obj) plus the .mtl and the texture next to it: `image` copied, or a grid .png.
std::string write_textured_obj(const std::string& path, const FoldMesh& mesh, const std::string& name,
                               const std::string& image = {});
// glTF 2.0 binary, split along creases as glTF needs; the mesh's extras hold
// `paperfold_welded_vertex` (per glTF vertex, its mesh vertex) and `paperfold_vertex_count`.
// `image` (PNG or JPEG kept, others re-encoded as PNG) as the base colour texture.
std::string write_glb(const std::string& path, const FoldMesh& mesh, const std::string& name,
                      const std::string& image = {});

// By extension: .obj .glb .ply .fold .svg. Returns an empty string on success, otherwise the reason.
std::string write_mesh_file(const std::string& path, const FoldMesh& mesh, const SubdivisionTree& tree,
                            const std::string& name, const ExportOptions& options = {});
const char* supported_mesh_extensions();  // "obj, glb, ply, fold, svg"
bool can_write_mesh(const std::string& path);  // the extension is one of those

// Any scene file by extension: .json (scene), .fold, .svg.
SceneLoad load_any_scene(const std::string& path, double vertex_tolerance = 0);

}  // namespace paperfold::io
