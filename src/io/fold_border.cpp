#include "io/fold_border.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"
#include <vector>

namespace paperfold::io {

using json = nlohmann::json;

BorderRepair border_from_faces(json& frame, int vertex_count) {
  if (!frame.contains("faces_vertices") || !frame["faces_vertices"].is_array() || frame["faces_vertices"].empty()) return {};
  // How many faces each side bounds, in the order the sides first appear.
  std::map<std::pair<int, int>, int> faces_of;
  std::vector<std::pair<int, int>> sides;
  for (const json& f : frame["faces_vertices"]) {
    if (!f.is_array() || f.size() < 3) return {};
    for (size_t i = 0; i < f.size(); ++i) {
      const json &a = f[i], &b = f[(i + 1) % f.size()];
      if (!a.is_number_integer() || !b.is_number_integer()) return {};
      const long long u = a.get<long long>(), v = b.get<long long>();
      if (u < 0 || v < 0 || u >= vertex_count || v >= vertex_count || u == v) return {};
      const std::pair<int, int> key{int(std::min(u, v)), int(std::max(u, v))};
      if (faces_of[key]++ == 0) sides.push_back(key);
    }
  }
  // The one-face sides must close into loops: every vertex on them has two.
  std::map<int, int> degree;
  int border = 0;
  for (const auto& [side, n] : faces_of)
    if (n == 1) ++degree[side.first], ++degree[side.second], ++border;
  if (border == 0) return {};
  for (const auto& [v, d] : degree)
    if (d != 2) return {};

  const bool has_edges = frame.contains("edges_vertices") && frame["edges_vertices"].is_array();
  if (!has_edges) {
    json edges = json::array(), assignment = json::array();
    for (const auto& s : sides) {
      edges.push_back({s.first, s.second});
      assignment.push_back(faces_of[s] == 1 ? "B" : "U");
    }
    frame["edges_vertices"] = edges;
    frame["edges_assignment"] = assignment;
    frame.erase("edges_foldAngle");
    return {"edges_from_faces", "no edges_vertices: the " + std::to_string(sides.size()) + " edges are the faces' sides, the " +
                                    std::to_string(border) + " that bound one face the border (B), the others unassigned (U)"};
  }
  json& E = frame["edges_vertices"];
  for (const json& e : E)
    if (!e.is_array() || e.size() != 2 || !e[0].is_number_integer() || !e[1].is_number_integer()) return {};
  const bool has_assignment = frame.contains("edges_assignment") && frame["edges_assignment"].is_array() &&
                              frame["edges_assignment"].size() == E.size();
  std::string why;
  if (!has_assignment) {
    if (frame.contains("edges_assignment")) return {};  // present but malformed: the reader says so
    why = "no edges_assignment";
  } else {
    std::map<long long, int> b_degree;
    int b_edges = 0;
    for (size_t e = 0; e < E.size(); ++e) {
      const json& a = frame["edges_assignment"][e];
      if (a == "B" || a == "b") ++b_degree[E[e][0].get<long long>()], ++b_degree[E[e][1].get<long long>()], ++b_edges;
    }
    if (b_edges == 0) why = "no border edges (B)";
    for (const auto& [v, d] : b_degree)
      if (d != 2 && why.empty()) why = "border vertex " + std::to_string(v) + " has " + std::to_string(d) + " border edges, not 2";
    if (why.empty()) return {};  // the file's own border reads
  }
  json assignment = json::array();
  std::map<std::pair<int, int>, bool> listed;
  for (size_t e = 0; e < E.size(); ++e) {
    const long long u = E[e][0].get<long long>(), v = E[e][1].get<long long>();
    const std::pair<int, int> key{int(std::min(u, v)), int(std::max(u, v))};
    listed[key] = true;
    const auto it = faces_of.find(key);
    const json old = has_assignment ? frame["edges_assignment"][e] : json("U");
    if (it != faces_of.end() && it->second == 1) assignment.push_back("B");
    else if (old == "B" || old == "b") assignment.push_back("U");
    else assignment.push_back(old);
  }
  const bool angles = frame.contains("edges_foldAngle") && frame["edges_foldAngle"].is_array() &&
                      frame["edges_foldAngle"].size() == E.size();
  int added = 0;
  for (const auto& s : sides)
    if (faces_of[s] == 1 && !listed.count(s)) {
      E.push_back({s.first, s.second});
      assignment.push_back("B");
      if (angles) frame["edges_foldAngle"].push_back(0);
      ++added;
    }
  frame["edges_assignment"] = assignment;
  return {"border_from_faces", why + ": the border is the " + std::to_string(border) + " edges that bound one face" +
                                   (added ? " (" + std::to_string(added) + " of them added)" : "")};
}

int open_cut_lips(const std::vector<std::vector<int>>& loops, std::vector<Vec3>& flat, double delta,
                  const std::vector<std::vector<int>>& faces) {
  const auto at = [&](int v) { return Vec2(flat[v].x(), flat[v].y()); };
  // Vertices of the loops at the same flat place as another of them.
  std::map<std::pair<long long, long long>, std::vector<int>> place;
  const double cell = std::max(delta, 1e-300);
  for (const auto& loop : loops)
    for (int v : loop) place[{(long long)std::llround(flat[v].x() / cell), (long long)std::llround(flat[v].y() / cell)}].push_back(v);
  std::vector<char> lip(flat.size(), 0);
  for (const auto& [key, vs] : place)
    for (int v : vs)
      for (int w : vs)
        if (v != w && (at(v) - at(w)).norm() <= 0.01 * delta) lip[v] = 1;
  // Which side of each loop the paper is on: the left of a loop inside an even number of others
  // when it runs counter-clockwise, of one inside an odd number when it runs clockwise.
  std::vector<std::vector<Vec2>> polys(loops.size());
  for (size_t k = 0; k < loops.size(); ++k)
    for (int v : loops[k]) polys[k].push_back(at(v));
  int moved = 0;
  std::vector<std::pair<int, Vec2>> moves;
  // Towards its faces' middle: the side its paper is on, whatever the loop's orientation.
  std::vector<Vec2> toward(flat.size(), Vec2::Zero());
  for (const auto& f : faces) {
    Vec2 c = Vec2::Zero();
    for (int v : f) c += at(v);
    c /= double(f.size());
    for (int v : f)
      if (v >= 0 && v < int(flat.size()) && lip[v]) toward[v] += (c - at(v)).normalized();
  }
  for (size_t k = 0; k < loops.size(); ++k) {
    const auto& L = loops[k];
    const int m = int(L.size());
    double area = 0;
    for (int i = 0; i < m; ++i) area += cross2(polys[k][i], polys[k][(i + 1) % m]);
    int depth = 0;
    for (size_t o = 0; o < loops.size(); ++o) {
      if (o == k) continue;
      for (int i = 0; i < m; ++i)
        if (!lip[L[i]]) {
          depth += point_in_polygon(polys[o], polys[k][i], 0.0) > 0;
          break;
        }
    }
    const double left = ((depth % 2 == 0) == (area > 0)) ? 1.0 : -1.0;
    for (int i = 0; i < m; ++i) {
      if (!lip[L[i]]) continue;
      const Vec2 p = polys[k][(i + m - 1) % m], v = polys[k][i], q = polys[k][(i + 1) % m];
      const Vec2 a = (v - p).normalized(), b = (q - v).normalized();
      Vec2 n = Vec2(-a.y(), a.x()) + Vec2(-b.y(), b.x());
      if (n.norm() < 1e-9) n = Vec2(-a.y(), a.x());
      n = left * n.normalized();
      if (toward[L[i]].norm() > 1e-9) {
        // Its faces say which side: the bisector (or its opposite) pointing that way.
        if (n.dot(toward[L[i]]) < 0) n = -n;
      }
      moves.emplace_back(L[i], delta * n);
    }
  }
  for (const auto& [v, d] : moves) flat[v].x() += d.x(), flat[v].y() += d.y(), ++moved;
  return moved;
}

}  // namespace paperfold::io
