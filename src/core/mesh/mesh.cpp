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

}  // namespace paperfold
