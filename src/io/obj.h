// Wavefront OBJ: v = 3D position, vt = pattern coordinates in scene units, f a/a b/b c/c.
#pragma once
#include <string>

#include "core/fold.h"

namespace paperfold::io {

std::string mesh_to_obj(const FoldMesh& mesh, const std::string& name);
// Returns an empty string on success, otherwise the reason.
std::string write_obj(const std::string& path, const FoldMesh& mesh, const std::string& name);

}  // namespace paperfold::io
