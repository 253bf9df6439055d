// Inside io: the glTF model of a sheet (positions, split normals, uv, material, welded vertex ids), shared
// by the glb writer and the animated glb writer, and its encoding as glb. Includes tiny_gltf.h.
#pragma once
#include <tiny_gltf.h>

#include <string>

#include "io/mesh_formats.h"

namespace paperfold::io {
// Builds `model` (one mesh, one node, one scene) from the render mesh R of M; `image` as in write_glb.
std::string sheet_model(const FoldMesh& M, const RenderMesh& R, const std::string& name, const std::string& image,
                        tinygltf::Model& model);
// Encodes the model as glb and writes it atomically.
std::string write_model(const std::string& path, tinygltf::Model& model);
}  // namespace paperfold::io
