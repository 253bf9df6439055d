#include "core/mesh/mesh_edges.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/sheet/geometry.h"

namespace paperfold {

// Edges, lengths, fold membership, dihedral angles and classes from vertices and triangles.
void build_edges(FoldMesh& M, const std::unordered_map<long long, int>& fold_of_edge, double flat_degrees) {
  std::unordered_map<long long, int> index;
  index.reserve(M.triangles.size() * 2);
  std::vector<std::array<int, 2>> tris;  // triangle with u->v, triangle with v->u
  for (int t = 0; t < int(M.triangles.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      int u = M.triangles[t][k], v = M.triangles[t][(k + 1) % 3];
      auto [it, fresh] = index.emplace(edge_key(u, v), int(M.edges.size()));
      if (fresh) {
        M.edges.push_back({std::min(u, v), std::max(u, v)});
        tris.push_back({-1, -1});
      }
      tris[it->second][u < v ? 0 : 1] = t;
    }
  }
  const size_t E = M.edges.size();
  M.edge_length.resize(E);
  M.edge_pattern_length.resize(E);
  M.edge_rel_error.resize(E);
  M.edge_dihedral.assign(E, 0.0);
  M.edge_split.assign(E, -1);
  M.edge_class.assign(E, EdgeClass::Flat);
  M.edge_assignment.assign(E, 0);
  const double flat = flat_degrees * M_PI / 180.0;
  auto normal = [&](int t) {
    const Tri& T = M.triangles[t];
    return (M.position[T[1]] - M.position[T[0]]).cross(M.position[T[2]] - M.position[T[0]]).normalized();
  };
  auto opposite = [&](int t, int u, int v) {
    for (int k : M.triangles[t])
      if (k != u && k != v) return k;
    return -1;
  };
  for (size_t e = 0; e < E; ++e) {
    int u = M.edges[e][0], v = M.edges[e][1];
    M.edge_length[e] = (M.position[u] - M.position[v]).norm();
    M.edge_pattern_length[e] = (M.pattern[u] - M.pattern[v]).norm();
    M.edge_rel_error[e] = M.edge_pattern_length[e] > 0
                              ? std::abs(M.edge_length[e] - M.edge_pattern_length[e]) / M.edge_pattern_length[e]
                              : 0.0;
    if (auto it = fold_of_edge.find(edge_key(u, v)); it != fold_of_edge.end()) M.edge_split[e] = it->second;
    int t1 = tris[e][0], t2 = tris[e][1];
    if (t1 < 0 || t2 < 0) {
      M.edge_class[e] = EdgeClass::Boundary;
      continue;
    }
    // t1 holds u->v counter-clockwise. Valley: the far vertex of t2 lies on the front (normal) side of t1.
    Vec3 n1 = normal(t1), n2 = normal(t2);
    double angle = std::atan2(n1.cross(n2).norm(), n1.dot(n2));
    int w = opposite(t2, u, v);
    double side = n1.dot(M.position[w] - M.position[u]);
    M.edge_dihedral[e] = side >= 0 ? angle : -angle;
    if (!std::isfinite(angle) || angle < flat) M.edge_class[e] = EdgeClass::Flat;
    else M.edge_class[e] = side >= 0 ? EdgeClass::Valley : EdgeClass::Mountain;
  }
}


namespace {
// Fold membership and prescribed assignments by edge_key, to carry over a rebuild of the edges.
std::unordered_map<long long, int> folds_of(const FoldMesh& M) {
  std::unordered_map<long long, int> out;
  for (size_t e = 0; e < M.edges.size(); ++e)
    if (M.edge_split[e] >= 0) out[edge_key(M.edges[e][0], M.edges[e][1])] = M.edge_split[e];
  return out;
}
std::unordered_map<long long, char> assignments_of(const FoldMesh& M) {
  std::unordered_map<long long, char> out;
  for (size_t e = 0; e < M.edge_assignment.size() && e < M.edges.size(); ++e)
    if (M.edge_assignment[e]) out[edge_key(M.edges[e][0], M.edges[e][1])] = M.edge_assignment[e];
  return out;
}
}  // namespace

void apply_assignments(FoldMesh& M, const std::unordered_map<long long, char>& assignment_of_edge) {
  if (assignment_of_edge.empty()) return;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    const auto it = assignment_of_edge.find(edge_key(M.edges[e][0], M.edges[e][1]));
    if (it == assignment_of_edge.end() || M.edge_class[e] == EdgeClass::Boundary) continue;
    const double angle = std::abs(M.edge_dihedral[e]);
    M.edge_assignment[e] = it->second;
    if (it->second == 'M') M.edge_class[e] = EdgeClass::Mountain, M.edge_dihedral[e] = -angle;
    else if (it->second == 'V') M.edge_class[e] = EdgeClass::Valley, M.edge_dihedral[e] = angle;
    else if (it->second == 'F') M.edge_class[e] = EdgeClass::Flat;
  }
}

void reposition(FoldMesh& M, const std::vector<Vec3>& positions, double flat_angle_degrees) {
  const auto fold_of_edge = folds_of(M);
  const auto assigned = assignments_of(M);
  M.position = positions;
  M.edges.clear();
  build_edges(M, fold_of_edge, flat_angle_degrees);
  apply_assignments(M, assigned);
}

int split_compressed_edges(FoldMesh& M, const EdgeSplitOptions& options, double flat_angle_degrees) {
  // The triangles beside each edge.
  std::unordered_map<long long, std::array<int, 2>> beside;
  for (int t = 0; t < int(M.triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = beside.try_emplace(edge_key(M.triangles[t][k], M.triangles[t][(k + 1) % 3]), std::array<int, 2>{-1, -1});
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = t;
    }
  std::vector<std::vector<int>> neighbours(M.position.size());
  for (const EdgeIds& e : M.edges) neighbours[e[0]].push_back(e[1]), neighbours[e[1]].push_back(e[0]);
  std::vector<int> candidates;
  for (size_t e = 0; e < M.edges.size(); ++e)
    if (M.edge_length[e] < (1 - options.min_strain) * M.edge_pattern_length[e] && M.edge_pattern_length[e] >= options.min_length &&
        (options.boundary || M.edge_class[e] != EdgeClass::Boundary))
      candidates.push_back(int(e));
  auto shortfall = [&](int e) { return M.edge_pattern_length[e] - M.edge_length[e]; };
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return shortfall(a) > shortfall(b); });

  auto fold_of_edge = folds_of(M);
  auto assigned = assignments_of(M);
  std::vector<char> used(M.triangles.size(), 0);
  auto normal = [&](int t) {
    const Tri& T = M.triangles[t];
    return Vec3((M.position[T[1]] - M.position[T[0]]).cross(M.position[T[2]] - M.position[T[0]]).normalized());
  };
  int split = 0;
  for (int e : candidates) {
    if (split >= options.max_edges) break;
    const int u = M.edges[e][0], v = M.edges[e][1];
    const std::array<int, 2> ts = beside[edge_key(u, v)];
    if ((ts[0] >= 0 && used[ts[0]]) || (ts[1] >= 0 && used[ts[1]])) continue;
    const Vec3 a = M.position[u], b = M.position[v], mid = 0.5 * (a + b);
    const Vec2 mid2 = 0.5 * (M.pattern[u] + M.pattern[v]);
    const double L = M.edge_length[e], Lbar = M.edge_pattern_length[e];
    const double h = std::sqrt(std::max(0.0, 0.25 * (Lbar * Lbar - L * L)));
    const Vec3 along = (b - a).normalized();
    if (!along.allFinite()) continue;
    // Out of the sheet, to either side of it (a too-short chord buckles; bending it within the
    // sheet's plane would fold the sheet over itself): the side that fits the edges to the neighbours
    // of u and v best wins.
    Vec3 n = Vec3::Zero();
    for (int t : ts) {
      if (t < 0) continue;
      const Vec3 nt = normal(t);
      if (nt.allFinite()) n += n.dot(nt) < 0 ? Vec3(-nt) : nt;
    }
    const Vec3 directions[2] = {n, -n};
    std::vector<int> corners;
    for (int end : {u, v})
      for (int c : neighbours[end])
        if (c != u && c != v && std::find(corners.begin(), corners.end(), c) == corners.end()) corners.push_back(c);
    Vec3 best = mid;
    double best_cost = std::numeric_limits<double>::infinity();
    for (Vec3 d : directions) {
      d -= d.dot(along) * along;
      if (!(d.norm() > 1e-12 * Lbar)) continue;
      const Vec3 m = mid + h * d.normalized();
      double cost = 0;
      for (int c : corners) {
        const double r = (m - M.position[c]).norm() - (mid2 - M.pattern[c]).norm();
        cost += r * r;
      }
      if (cost < best_cost) best_cost = cost, best = m;
    }
    const int w = int(M.position.size());
    M.position.push_back(best);
    M.pattern.push_back(mid2);
    M.vertex_point.push_back(-1);
    if (auto it = fold_of_edge.find(edge_key(u, v)); it != fold_of_edge.end()) {
      const int s = it->second;
      fold_of_edge[edge_key(u, w)] = s;
      fold_of_edge[edge_key(w, v)] = s;
    }
    if (auto it = assigned.find(edge_key(u, v)); it != assigned.end()) {
      const char a = it->second;
      assigned[edge_key(u, w)] = a;
      assigned[edge_key(w, v)] = a;
    }
    for (int t : ts) {
      if (t < 0) continue;
      // The triangle (p, q, c) with p -> q along the edge becomes (p, w, c) and (w, q, c): same orientation.
      Tri& T = M.triangles[t];
      int k = 0;
      while (!((T[k] == u && T[(k + 1) % 3] == v) || (T[k] == v && T[(k + 1) % 3] == u))) ++k;
      const int p = T[k], q = T[(k + 1) % 3], c = T[(k + 2) % 3];
      T = {p, w, c};
      M.triangles.push_back({w, q, c});
      M.triangle_region.push_back(M.triangle_region[t]);
      used[t] = 1;
      used.push_back(1);
    }
    ++split;
  }
  if (split == 0) return 0;
  M.edges.clear();
  build_edges(M, fold_of_edge, flat_angle_degrees);
  apply_assignments(M, assigned);
  return split;
}

}  // namespace paperfold
