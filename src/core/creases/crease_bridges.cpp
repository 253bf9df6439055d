#include "core/creases/crease_bridges.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <set>
#include <unordered_map>

#include "core/sheet/geometry.h"
#include "core/sheet/holes.h"

namespace paperfold {
namespace {

// The counter-clockwise angle from u to v, in (0, 2π].
double ccw_angle(const Vec2& u, const Vec2& v) {
  double a = std::atan2(cross2(u, v), u.dot(v));
  if (a <= 0) a += 2 * std::numbers::pi;
  return a;
}

}  // namespace

int corner_toward(const std::vector<Vec2>& pattern, const std::vector<int>& loop, int id, const Vec2& toward) {
  const int m = int(loop.size());
  int first = -1;
  for (int i = 0; i < m; ++i) {
    if (loop[i] != id) continue;
    if (first < 0) first = i;
    const Vec2 p = pattern[id], next = pattern[loop[(i + 1) % m]] - p, prev = pattern[loop[(i + m - 1) % m]] - p;
    if (ccw_angle(next, toward - p) < ccw_angle(next, prev)) return i;
  }
  return first;
}

CreaseBridges join_along_creases(const std::vector<Vec2>& pattern, const std::vector<Vec3>& position,
                                 const std::vector<int>& outer, const std::vector<std::vector<int>>& holes,
                                 const std::vector<std::pair<int, int>>& creases, double length_tolerance) {
  CreaseBridges B;
  B.loop = outer;
  B.hole_bridges.assign(holes.size(), {-1, -1});
  std::unordered_map<int, int> hole_of;  // point -> the hole whose loop holds it
  std::set<int> on_loop(outer.begin(), outer.end());
  for (size_t k = 0; k < holes.size(); ++k)
    for (int v : holes[k]) hole_of[v] = int(k), on_loop.insert(v);
  std::unordered_map<int, std::vector<int>> next;
  for (const auto& [u, v] : creases) next[u].push_back(v), next[v].push_back(u);
  std::vector<char> joined(holes.size(), 0);
  std::set<int> reached(outer.begin(), outer.end());  // points of the loop so far
  // Shortest crease paths (by pattern length) from the loop so far, through inside points, to a
  // hole not joined yet; the nearest hole joined first, until none is reached.
  for (;;) {
    std::unordered_map<int, double> dist;
    std::unordered_map<int, int> prev;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int s : reached) dist[s] = 0, prev[s] = -1, queue.push({0.0, s});
    int hit = -1;
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[v]) continue;
      if (const auto h = hole_of.find(v); h != hole_of.end() && !joined[h->second]) {
        hit = v;
        break;
      }
      if (on_loop.count(v) && !reached.count(v)) continue;  // a joined hole's point is a source; others end paths
      if (!next.count(v)) continue;
      for (int u : next[v]) {
        if (reached.count(u)) continue;
        const auto hu = hole_of.find(u);
        if (on_loop.count(u) && (hu == hole_of.end() || joined[hu->second])) continue;  // the border: no way on
        const double du = d + (pattern[u] - pattern[v]).norm();
        if (const auto it = dist.find(u); it != dist.end() && it->second <= du) continue;
        dist[u] = du, prev[u] = v, queue.push({du, u});
      }
    }
    if (hit < 0) break;
    std::vector<int> path{hit};
    while (prev[path.back()] >= 0) path.push_back(prev[path.back()]);
    std::reverse(path.begin(), path.end());  // from the loop so far to the hole
    const int k = hole_of[hit];
    const std::vector<int>& H = holes[k];
    const int at = corner_toward(pattern, B.loop, path.front(), pattern[path[1]]);
    const int start = int(std::find(H.begin(), H.end(), hit) - H.begin()), m = int(H.size());
    std::vector<int> loop(B.loop.begin(), B.loop.begin() + at + 1);
    loop.insert(loop.end(), path.begin() + 1, path.end() - 1);
    for (int i = 0; i <= m; ++i) loop.push_back(H[(start + i) % m]);
    loop.insert(loop.end(), path.rbegin() + 1, path.rend() - 1);
    loop.insert(loop.end(), B.loop.begin() + at, B.loop.end());
    B.loop = std::move(loop);
    B.hole_bridges[k] = {path[0], path[1]};
    for (int v : path) reached.insert(v);
    for (int v : H) reached.insert(v);
    B.paths.push_back(std::move(path));
    joined[k] = 1;
  }
  // The rest by the shortest bridges inside the sheet.
  std::vector<std::vector<int>> rest;
  std::vector<int> rest_index;
  for (size_t k = 0; k < holes.size(); ++k)
    if (!joined[k]) rest.push_back(holes[k]), rest_index.push_back(int(k));
  if (!rest.empty()) {
    JoinedBorder J = join_loops(pattern, position, B.loop, rest, std::vector<char>(rest.size(), 0), length_tolerance);
    B.loop = std::move(J.loop);
    for (size_t i = 0; i < rest.size(); ++i) B.hole_bridges[rest_index[i]] = J.bridges[i];
  }
  // Border edges are the loops' own, in their direction; the bridges' two walks are not.
  std::set<std::pair<int, int>> border;
  auto add = [&](const std::vector<int>& l) {
    for (size_t i = 0; i < l.size(); ++i) border.insert({l[i], l[(i + 1) % l.size()]});
  };
  add(outer);
  for (const auto& h : holes) add(h);
  const int n = int(B.loop.size());
  B.on_contour.resize(n);
  for (int i = 0; i < n; ++i) B.on_contour[i] = border.count({B.loop[i], B.loop[(i + 1) % n]}) ? 1 : 0;
  return B;
}

}  // namespace paperfold
