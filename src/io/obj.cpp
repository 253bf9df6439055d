#include "io/obj.h"

#include "io/files.h"

#include <sstream>

namespace paperfold::io {

std::string mesh_to_obj(const FoldMesh& M, const std::string& name) {
  std::ostringstream o;
  o.precision(12);
  o << "# paperfold fold mesh: v = 3D position, vt = pattern coordinates (scene units)\n";
  o << "o " << (name.empty() ? "sheet" : name) << "\n";
  for (const auto& p : M.position) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& p : M.pattern) o << "vt " << p.x() << " " << p.y() << "\n";
  for (const auto& t : M.triangles)
    o << "f " << t[0] + 1 << "/" << t[0] + 1 << " " << t[1] + 1 << "/" << t[1] + 1 << " " << t[2] + 1 << "/"
      << t[2] + 1 << "\n";
  return o.str();
}

std::string write_obj(const std::string& path, const FoldMesh& mesh, const std::string& name) {
  return write_file_atomic(path, mesh_to_obj(mesh, name));
}

}  // namespace paperfold::io
