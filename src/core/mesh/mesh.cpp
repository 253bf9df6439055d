#include "core/mesh/mesh.h"

#include <algorithm>
#include <cmath>

#include "core/sheet/geometry.h"

namespace paperfold {

const char* to_string(EdgeClass c) {
  switch (c) {
    case EdgeClass::Boundary: return "boundary";
    case EdgeClass::Mountain: return "mountain";
    case EdgeClass::Valley: return "valley";
    case EdgeClass::Flat: return "flat";
  }
  return "?";
}

MeshStats compute_stats(const FoldMesh& M) {
  MeshStats S;
  S.vertices = int(M.position.size());
  S.triangles = int(M.triangles.size());
  S.edges = int(M.edges.size());
  double sum_rel = 0, sum_sq = 0, sum_rest = 0;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    sum_rel += M.edge_rel_error[e];
    S.max_rel_edge_error = std::max(S.max_rel_edge_error, M.edge_rel_error[e]);
    double d = M.edge_length[e] - M.edge_pattern_length[e];
    sum_sq += d * d;
    sum_rest += M.edge_pattern_length[e] * M.edge_pattern_length[e];
  }
  if (!M.edges.empty()) S.mean_rel_edge_error = sum_rel / double(M.edges.size());
  S.rms_edge_error = sum_rest > 0 ? std::sqrt(sum_sq / sum_rest) : 0.0;
  for (const Tri& t : M.triangles) {
    S.area_3d += 0.5 * (M.position[t[1]] - M.position[t[0]]).cross(M.position[t[2]] - M.position[t[0]]).norm();
    S.area_pattern += 0.5 * cross2(M.pattern[t[1]] - M.pattern[t[0]], M.pattern[t[2]] - M.pattern[t[0]]);
  }
  S.area_ratio = S.area_pattern > 0 ? S.area_3d / S.area_pattern : 1.0;
  return S;
}

void append_mesh(FoldMesh& into, const FoldMesh& piece, int point_offset, int region_offset, int split_offset) {
  const int vertices = int(into.position.size());
  into.position.insert(into.position.end(), piece.position.begin(), piece.position.end());
  into.pattern.insert(into.pattern.end(), piece.pattern.begin(), piece.pattern.end());
  for (int p : piece.vertex_point) into.vertex_point.push_back(p >= 0 ? p + point_offset : p);
  for (Tri t : piece.triangles) {
    for (int& v : t) v += vertices;
    into.triangles.push_back(t);
  }
  for (int r : piece.triangle_region) into.triangle_region.push_back(r >= 0 ? r + region_offset : r);
  for (EdgeIds e : piece.edges) into.edges.push_back({e[0] + vertices, e[1] + vertices});
  auto append = [](auto& a, const auto& b) { a.insert(a.end(), b.begin(), b.end()); };
  append(into.edge_length, piece.edge_length);
  append(into.edge_pattern_length, piece.edge_pattern_length);
  append(into.edge_rel_error, piece.edge_rel_error);
  append(into.edge_dihedral, piece.edge_dihedral);
  for (int s : piece.edge_split) into.edge_split.push_back(s >= 0 ? s + split_offset : s);
  append(into.edge_class, piece.edge_class);
  append(into.edge_assignment, piece.edge_assignment);
}

}  // namespace paperfold
