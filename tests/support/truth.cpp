#include "support/truth.h"

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <set>

#include "core/sheet/geometry.h"

namespace paperfold::test_support {
namespace {

// Barycentric coordinates of p in triangle abc; all >= -eps when inside.
Vec3 barycentric(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d = cross2(b - a, c - a);
  if (std::abs(d) < 1e-300) return Vec3(-1, -1, -1);
  const double u = cross2(b - p, c - p) / d, v = cross2(c - p, a - p) / d;
  return Vec3(u, v, 1 - u - v);
}

struct Tris {
  std::vector<Vec2> uv;
  std::vector<Vec3> x;
  std::vector<std::array<int, 3>> t;
  // The 3D point at pattern point p (the triangle holding it, or the nearest by barycentric slack).
  Vec3 at(const Vec2& p) const {
    double best = -1e300;
    Vec3 out = Vec3::Zero();
    for (const auto& tr : t) {
      const Vec3 w = barycentric(p, uv[tr[0]], uv[tr[1]], uv[tr[2]]);
      const double slack = w.minCoeff();
      if (slack > best) best = slack, out = w[0] * x[tr[0]] + w[1] * x[tr[1]] + w[2] * x[tr[2]];
      if (slack >= -1e-12) break;
    }
    return out;
  }
  // Sample points of every triangle: corners, edge midpoints, centroid and thirds.
  std::vector<Vec2> samples() const {
    std::vector<Vec2> s;
    for (const auto& tr : t)
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; i + j <= 4; ++j) {
          const double a = i / 4.0, b = j / 4.0;
          s.push_back(a * uv[tr[0]] + b * uv[tr[1]] + (1 - a - b) * uv[tr[2]]);
        }
    return s;
  }
};

}  // namespace

double form_distance(const FoldMesh& M, const std::vector<Vec2>& flat, const std::vector<Vec3>& folded,
                     const std::vector<std::vector<int>>& faces) {
  Tris truth{flat, folded, {}}, mesh{M.pattern, M.position, {}};
  for (const auto& f : faces)
    for (size_t k = 1; k + 1 < f.size(); ++k) truth.t.push_back({f[0], f[k], f[k + 1]});
  for (const Tri& t : M.triangles) mesh.t.push_back({t[0], t[1], t[2]});
  Eigen::AlignedBox3d box;
  for (const Vec3& p : folded) box.extend(p);
  double worst = 0;
  for (const Vec2& p : mesh.samples()) worst = std::max(worst, (mesh.at(p) - truth.at(p)).norm());
  for (const Vec2& p : truth.samples()) worst = std::max(worst, (mesh.at(p) - truth.at(p)).norm());
  return worst / std::max(box.diagonal().norm(), 1e-300);
}

TruthDistance truth_distance(const FoldMesh& M, const std::function<Vec3(const Vec2&)>& g) {
  TruthDistance D;
  Eigen::AlignedBox3d box;
  for (const auto& p : M.pattern) box.extend(g(p));
  const double diag = box.diagonal().norm();
  const int K = 4;  // barycentric grid per triangle
  double sum = 0;
  long count = 0;
  for (const Tri& t : M.triangles) {
    for (int i = 0; i <= K; ++i) {
      for (int j = 0; i + j <= K; ++j) {
        double a = double(i) / K, b = double(j) / K, c = 1 - a - b;
        Vec2 u = a * M.pattern[t[0]] + b * M.pattern[t[1]] + c * M.pattern[t[2]];
        Vec3 x = a * M.position[t[0]] + b * M.position[t[1]] + c * M.position[t[2]];
        double d = (x - g(u)).norm() / diag;
        D.max = std::max(D.max, d);
        sum += d;
        ++count;
      }
    }
  }
  D.mean = count ? sum / double(count) : 0;
  for (size_t v = 0; v < M.position.size(); ++v)
    D.vertex_max = std::max(D.vertex_max, (M.position[v] - g(M.pattern[v])).norm() / diag);
  return D;
}

std::string mesh_invariant_problem(const FoldMesh& M, int holes, int pieces) {
  const int V = int(M.position.size());
  std::map<std::pair<int, int>, int> directed;
  double total = 0;
  for (const Tri& t : M.triangles) total += std::abs(cross2(M.pattern[t[1]] - M.pattern[t[0]], M.pattern[t[2]] - M.pattern[t[0]]));
  const double tiny = 1e-14 * total;
  for (size_t f = 0; f < M.triangles.size(); ++f) {
    const Tri& t = M.triangles[f];
    for (int k : t)
      if (k < 0 || k >= V) return "triangle " + std::to_string(f) + " has a vertex out of range";
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return "triangle " + std::to_string(f) + " repeats a vertex";
    double a2 = cross2(M.pattern[t[1]] - M.pattern[t[0]], M.pattern[t[2]] - M.pattern[t[0]]);
    if (a2 <= tiny) return "triangle " + std::to_string(f) + " is degenerate or inverted in the pattern";
    double a3 = (M.position[t[1]] - M.position[t[0]]).cross(M.position[t[2]] - M.position[t[0]]).norm();
    if (!(a3 > 1e-14 * total)) return "triangle " + std::to_string(f) + " is degenerate in 3D";
    for (int k = 0; k < 3; ++k) {
      auto e = std::make_pair(t[k], t[(k + 1) % 3]);
      if (++directed[e] > 1) return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " is used twice in one direction";
    }
  }
  // Boundary: directed edges without a twin must form one closed loop.
  std::map<int, int> next;
  int boundary_edges = 0;
  for (const auto& [e, n] : directed) {
    if (directed.count({e.second, e.first})) continue;
    if (next.count(e.first)) return "vertex " + std::to_string(e.first) + " is a non-manifold boundary vertex";
    next[e.first] = e.second;
    ++boundary_edges;
  }
  if (boundary_edges == 0) return "the mesh has no boundary";
  // Walk every loop: each boundary edge in exactly one.
  std::set<int> walked;
  int loops = 0;
  for (const auto& [first, unused] : next) {
    if (walked.count(first)) continue;
    int cur = first, steps = 0;
    do {
      auto it = next.find(cur);
      if (it == next.end()) return "the boundary is not closed at vertex " + std::to_string(cur);
      walked.insert(cur);
      cur = it->second;
      ++steps;
    } while (cur != first && steps <= boundary_edges);
    if (cur != first) return "the boundary is not closed at vertex " + std::to_string(first);
    ++loops;
  }
  if (loops != pieces + holes)
    return "the boundary has " + std::to_string(loops) + " loops, not " + std::to_string(pieces + holes);
  std::set<int> used;
  for (const Tri& t : M.triangles) used.insert(t.begin(), t.end());
  if (int(used.size()) != V) return "some vertices are in no triangle";
  const int E = int(M.edges.size());
  const int chi = V - E + int(M.triangles.size());
  if (chi != pieces - holes) return "Euler characteristic is " + std::to_string(chi) + ", not " + std::to_string(pieces - holes);
  return {};
}

std::string fold_edges_problem(const SubdivisionTree& T, const FoldMesh& M, int level) {
  // Fold segments may be split by Steiner points: check that each fold segment's 2D extent is
  // covered by mesh edges lying on it.
  std::set<std::pair<int, int>> edges;
  for (const auto& e : M.edges) edges.insert({e[0], e[1]});
  for (size_t s = 0; s < T.splits.size(); ++s) {
    if (level >= 0 && T.splits[s].level > level) continue;
    const auto& pl = T.splits[s].polyline;
    for (size_t k = 0; k + 1 < pl.size(); ++k) {
      const Vec2 A = T.pattern[pl[k]], B = T.pattern[pl[k + 1]];
      const double len = (B - A).norm();
      // Mesh vertices on segment AB, ordered by parameter.
      std::vector<std::pair<double, int>> on;
      for (size_t v = 0; v < M.pattern.size(); ++v) {
        Vec2 p = M.pattern[v];
        double t = (p - A).dot(B - A) / (len * len);
        if (t < -1e-9 || t > 1 + 1e-9) continue;
        if (std::abs(cross2(B - A, p - A)) / len > 1e-9 * len) continue;
        on.push_back({t, int(v)});
      }
      std::sort(on.begin(), on.end());
      if (on.size() < 2 || on.front().first > 1e-9 || on.back().first < 1 - 1e-9)
        return "split " + std::to_string(s) + ": fold segment " + std::to_string(k) + " has no mesh vertices at its ends";
      // Vertices at one place (a cut's two lips) are one stop along the segment: some edge must join
      // each stop to the next.
      std::vector<std::vector<int>> stops;
      for (size_t i = 0; i < on.size(); ++i) {
        if (stops.empty() || on[i].first - on[i - 1].first > 1e-9) stops.emplace_back();
        stops.back().push_back(on[i].second);
      }
      for (size_t i = 0; i + 1 < stops.size(); ++i) {
        bool joined = false;
        for (int a : stops[i])
          for (int b : stops[i + 1]) joined |= edges.count({std::min(a, b), std::max(a, b)}) > 0;
        if (!joined)
          return "split " + std::to_string(s) + ": fold segment " + std::to_string(k) + " is not a chain of mesh edges";
      }
    }
  }
  return {};
}

}  // namespace paperfold::test_support
