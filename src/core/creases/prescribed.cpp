#include "core/creases/prescribed.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "core/creases/crease_bridges.h"
#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"
#include "core/sheet/scene.h"

namespace paperfold {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kContradicted = 1e-3;  // relative length change above which the sheet contradicts a crease

struct Node {
  Vec2 p = Vec2::Zero();
  int id = -1;          // tree point
  int loop = -1, edge = -1;  // the border loop and its edge it lies inside (a border point to insert), -1 if none
  double t = 0;
  bool known = false;   // 3D position given (contour, anchor)
  Vec3 x = Vec3::Zero();
  int anchor = -1;
};

struct EdgeInfo {
  char assignment = 'U';
  double angle = 0;
  int crease = -1;
};

std::vector<Vec2> region_polygon(const SubdivisionTree& T, int r) {
  std::vector<Vec2> poly;
  for (int id : T.regions[r].boundary) poly.push_back(T.pattern[id]);
  return poly;
}

class Prescriber {
 public:
  Prescriber(SubdivisionTree& T, const Scene& s, double length_tolerance) : T_(T), S_(s), length_tolerance_(length_tolerance) {
    Eigen::AlignedBox2d box;
    for (const Vec2& p : s.pattern) box.extend(p);
    diag_ = box.diagonal().norm();
    snap_ = 1e-6 * diag_;
    // The border loops in tree points: the outline's, then each hole's (core/sheet/holes.h).
    int first = 0;
    for (size_t l = 0; l <= s.holes.size(); ++l) {
      const int size = int(l == 0 ? s.pattern.size() : s.holes[l - 1].pattern.size());
      std::vector<int> ids(size);
      for (int i = 0; i < size; ++i) ids[i] = first + i;
      first += size;
      loops_.push_back(std::move(ids));
    }
  }

  std::vector<int> run() {
    T_.anchor_point.assign(S_.anchors.size(), -1);
    build_graph();
    place_nodes();
    insert_border_points();
    std::vector<int> leaves = split_faces();
    split_at_free_anchors(leaves);
    check_contradictions();
    return leaves;
  }

 private:
  SubdivisionTree& T_;
  const Scene& S_;
  double length_tolerance_ = 0;
  double diag_ = 1, snap_ = 1e-6;
  std::vector<std::vector<int>> loops_;  // the border loops' tree points, in the scene's order
  std::set<std::pair<int, int>> bridges_;  // crease edges (tree points) that join a hole to the border
  std::map<std::pair<int, int>, EdgeInfo> tree_edges_;  // edges_ by tree points (tree_edges())
  std::vector<Node> node_;
  std::map<std::pair<int, int>, EdgeInfo> edges_;  // node pairs (low, high)
  struct Line {
    int a, b;                                  // the crease segment's end nodes
    std::vector<std::pair<double, int>> on;    // nodes inside it, by share along it
  };
  std::vector<Line> lines_;
  int unused_ = 0;                                 // crease edges that could not become folds

  // Named in the text (creases[i], anchors[k]); the message's index is for contour points, so none.
  void warn(const std::string& code, const std::string& text) {
    T_.messages.push_back({Message::Severity::Warning, code, text, -1});
  }

  int node_at(const Vec2& p) {
    for (size_t i = 0; i < node_.size(); ++i)
      if ((node_[i].p - p).norm() <= snap_) return int(i);
    node_.push_back({p});
    return int(node_.size()) - 1;
  }

  void build_graph() {
    struct Seg {
      int a, b;
      EdgeInfo info;
    };
    std::vector<Seg> segs;
    for (size_t c = 0; c < S_.creases.size(); ++c) {
      const Crease& K = S_.creases[c];
      const EdgeInfo info{K.assignment, K.angle, int(c)};
      for (size_t k = 0; k + 1 < K.pattern.size(); ++k) {
        const int a = node_at(K.pattern[k]), b = node_at(K.pattern[k + 1]);
        if (a != b) segs.push_back({a, b, info});
      }
    }
    // Where creases cross, a point of both.
    for (size_t i = 0; i < segs.size(); ++i)
      for (size_t j = i + 1; j < segs.size(); ++j) {
        const Vec2 a = node_[segs[i].a].p, b = node_[segs[i].b].p, c = node_[segs[j].a].p, d = node_[segs[j].b].p;
        const double den = cross2(b - a, d - c);
        if (std::abs(den) <= 1e-12 * (b - a).norm() * (d - c).norm()) continue;
        const double s = cross2(c - a, d - c) / den, t = cross2(c - a, b - a) / den;
        if (s > 1e-9 && s < 1 - 1e-9 && t > 1e-9 && t < 1 - 1e-9) node_at(a + s * (b - a));
      }
    // Anchors on a crease are points of it.
    for (size_t k = 0; k < S_.anchors.size(); ++k)
      for (const Seg& g : segs)
        if (segment_distance(S_.anchors[k].pattern, node_[g.a].p, node_[g.b].p) <= snap_) {
          node_[node_at(S_.anchors[k].pattern)].anchor = int(k);
          break;
        }
    // Each segment in pieces between the points on it.
    for (const Seg& g : segs) {
      std::vector<std::pair<double, int>> on{{0.0, g.a}, {1.0, g.b}};
      for (int v = 0; v < int(node_.size()); ++v) {
        if (v == g.a || v == g.b) continue;
        double t = 0;
        if (segment_distance(node_[v].p, node_[g.a].p, node_[g.b].p, &t) <= snap_ && t > 0 && t < 1) on.push_back({t, v});
      }
      std::sort(on.begin(), on.end());
      for (size_t i = 0; i + 1 < on.size(); ++i)
        if (on[i].second != on[i + 1].second) edges_[std::minmax(on[i].second, on[i + 1].second)] = g.info;
      lines_.push_back({g.a, g.b, std::vector<std::pair<double, int>>(on.begin() + 1, on.end() - 1)});
    }
  }

  // Contour points and anchors are known; border points take the contour's interpolation; the rest
  // the harmonic average of their neighbours along the creases.
  void place_nodes() {
    for (size_t k = 0; k < S_.anchors.size(); ++k) {
      const int v = node_at(S_.anchors[k].pattern);  // a free anchor becomes a node too, placed later
      node_[v].anchor = int(k);
    }
    for (Node& N : node_) {
      for (const std::vector<int>& L : loops_)
        for (size_t i = 0; i < L.size() && N.id < 0; ++i)
          if ((T_.pattern[L[i]] - N.p).norm() <= snap_) N.id = L[i], N.known = true, N.x = T_.position[L[i]];
      for (int l = 0; l < int(loops_.size()) && N.id < 0 && N.edge < 0; ++l) {
        const std::vector<int>& L = loops_[l];
        const int n = int(L.size());
        for (int i = 0; i < n && N.edge < 0; ++i) {
          double t = 0;
          const int a = L[i], b = L[(i + 1) % n];
          if (segment_distance(N.p, T_.pattern[a], T_.pattern[b], &t) <= snap_ && t > 0 && t < 1) {
            N.loop = l, N.edge = i, N.t = t, N.known = true;
            N.x = (1 - t) * T_.position[a] + t * T_.position[b];
          }
        }
      }
      if (!N.known && N.anchor >= 0) N.known = true, N.x = S_.anchors[N.anchor].position;
    }
    // A point inside a straight crease whose ends are known lies on it in 3D too (a straight fold):
    // of the creases through it, the one whose ends keep their distance best places it.
    std::vector<double> fit(node_.size(), kInf);
    std::vector<Vec3> at(node_.size());
    for (const Line& l : lines_) {
      const Node &A = node_[l.a], &B = node_[l.b];
      if (!A.known || !B.known) continue;
      const double l2 = (A.p - B.p).norm(), err = std::abs((A.x - B.x).norm() - l2) / std::max(l2, 1e-300);
      for (const auto& [t, v] : l.on)
        if (!node_[v].known && err < fit[v]) fit[v] = err, at[v] = (1 - t) * A.x + t * B.x;
    }
    for (size_t v = 0; v < node_.size(); ++v)
      if (fit[v] < kInf) node_[v].known = true, node_[v].x = at[v];
    std::vector<std::vector<std::pair<int, double>>> nb(node_.size());
    for (const auto& [e, info] : edges_) {
      const double w = 1.0 / std::max((node_[e.first].p - node_[e.second].p).norm(), 1e-300);
      nb[e.first].push_back({e.second, w});
      nb[e.second].push_back({e.first, w});
    }
    // Unknown points reachable from a known one, seeded at the nearest known neighbour's position.
    std::vector<char> reach(node_.size(), 0);
    std::deque<int> q;
    for (int v = 0; v < int(node_.size()); ++v)
      if (node_[v].known) reach[v] = 1, q.push_back(v);
    while (!q.empty()) {
      const int v = q.front();
      q.pop_front();
      for (auto [u, w] : nb[v])
        if (!reach[u]) reach[u] = 1, node_[u].x = node_[v].x, q.push_back(u);
    }
    for (int it = 0; it < 5000; ++it) {  // Gauss–Seidel
      double change = 0;
      for (int v = 0; v < int(node_.size()); ++v) {
        if (node_[v].known || !reach[v] || nb[v].empty()) continue;
        Vec3 sum = Vec3::Zero();
        double ws = 0;
        for (auto [u, w] : nb[v]) sum += w * node_[u].x, ws += w;
        const Vec3 x = sum / ws;
        change = std::max(change, (x - node_[v].x).norm());
        node_[v].x = x;
      }
      if (change <= 1e-13 * diag_) break;
    }
    for (auto it = edges_.begin(); it != edges_.end();) {
      if (reach[it->first.first] && reach[it->first.second]) { ++it; continue; }
      ++unused_;
      it = edges_.erase(it);
    }
  }

  // Creases that end inside a border edge split it: new points of the root's boundary. A sheet with
  // holes joins them to the border along the creases where it can (core/creases/crease_bridges.h).
  void insert_border_points() {
    std::vector<std::vector<std::vector<std::pair<double, int>>>> on_edge(loops_.size());
    for (size_t l = 0; l < loops_.size(); ++l) on_edge[l].resize(loops_[l].size());
    for (int v = 0; v < int(node_.size()); ++v) {
      Node& N = node_[v];
      if (N.id >= 0) continue;
      if (N.edge < 0 && N.anchor >= 0 && !has_edges(v)) continue;  // a free anchor: placed with its line
      T_.pattern.push_back(N.p);
      T_.position.push_back(N.x);
      T_.point_split.push_back(-1);
      N.id = int(T_.pattern.size()) - 1;
      if (N.anchor >= 0) T_.anchor_point[N.anchor] = N.id;
      if (N.edge >= 0) on_edge[N.loop][N.edge].push_back({N.t, N.id});
    }
    std::vector<std::vector<int>> loops;
    for (size_t l = 0; l < loops_.size(); ++l) {
      std::vector<int> loop;
      for (size_t i = 0; i < loops_[l].size(); ++i) {
        loop.push_back(loops_[l][i]);
        std::sort(on_edge[l][i].begin(), on_edge[l][i].end());
        for (const auto& [t, id] : on_edge[l][i]) loop.push_back(id);
      }
      // The outline counter-clockwise, the holes clockwise: the sheet on the left of each.
      const double area = signed_area(l == 0 ? S_.pattern : S_.holes[l - 1].pattern);
      if ((l == 0) == (area < 0)) std::reverse(loop.begin(), loop.end());
      loops.push_back(std::move(loop));
    }
    Region& root = T_.regions[0];
    if (loops.size() == 1) {
      root.boundary = loops[0];
      root.on_contour.assign(root.boundary.size(), 1);
      return;
    }
    std::vector<std::pair<int, int>> creases;
    for (const auto& [key, i] : tree_edges()) creases.push_back(key);
    CreaseBridges B = join_along_creases(T_.pattern, T_.position, loops[0], {loops.begin() + 1, loops.end()}, creases,
                                         length_tolerance_);
    root.boundary = std::move(B.loop);
    root.on_contour = std::move(B.on_contour);
    T_.hole_bridges = std::move(B.hole_bridges);
    // Each crease bridge is a fold of the creases' own: a split of no region, there from level 1 on
    // as the root's prescribed splits are.
    for (const std::vector<int>& path : B.paths) {
      Split S;
      S.kind = SplitKind::Prescribed;
      S.region = -1;
      S.polyline = path;
      const double l2 = (T_.pattern[path.front()] - T_.pattern[path.back()]).norm();
      S.chord_error = l2 > 0 ? ((T_.position[path.front()] - T_.position[path.back()]).norm() - l2) / l2 : 0;
      T_.splits.push_back(std::move(S));
      for (size_t k = 0; k + 1 < path.size(); ++k) {
        const auto key = std::minmax(path[k], path[k + 1]);
        bridges_.insert(key);
        const EdgeInfo& i = tree_edges().at(key);
        T_.prescribed.push_back({key.first, key.second, i.assignment, i.angle, i.crease});
      }
    }
  }

  // The crease graph's edges by tree points (every node has its point once insert_border_points ran).
  const std::map<std::pair<int, int>, EdgeInfo>& tree_edges() {
    if (tree_edges_.empty())
      for (const auto& [e, i] : edges_) tree_edges_[std::minmax(node_[e.first].id, node_[e.second].id)] = i;
    return tree_edges_;
  }

  bool has_edges(int v) const {
    for (const auto& [e, info] : edges_)
      if (e.first == v || e.second == v) return true;
    return false;
  }

  // Border-to-border paths of the crease graph, one split each, until no region holds a crease.
  std::vector<int> split_faces() {
    std::vector<int> leaves;
    std::vector<std::pair<int, std::vector<std::pair<int, int>>>> work;  // region, its crease edges (tree ids)
    const std::map<std::pair<int, int>, EdgeInfo>& info = tree_edges();
    std::vector<std::pair<int, int>> all;
    for (const auto& [e, i] : edges_) {  // in the graph's order, as the paths are sought
      const auto key = std::minmax(node_[e.first].id, node_[e.second].id);
      if (!bridges_.count(key)) all.push_back(key);  // a bridge is a fold already
    }
    work.push_back({0, all});
    const double tol = 1e-7 * diag_;
    while (!work.empty()) {
      const int r = work.back().first;
      const std::vector<std::pair<int, int>> E = std::move(work.back().second);
      work.pop_back();
      if (E.empty()) {
        leaves.push_back(r);
        continue;
      }
      const std::vector<int> boundary = T_.regions[r].boundary;
      std::map<int, int> at;  // tree id -> boundary index
      for (int i = 0; i < int(boundary.size()); ++i) at[boundary[i]] = i;
      std::map<int, std::vector<int>> nb;
      for (const auto& [u, v] : E) nb[u].push_back(v), nb[v].push_back(u);
      std::vector<int> path = find_path(boundary, at, nb);
      const std::vector<Vec2> poly = region_polygon(T_, r);
      bool inside = path.size() >= 2;
      for (size_t k = 0; inside && k + 1 < path.size(); ++k)
        inside = segment_inside(poly, T_.pattern[path[k]], T_.pattern[path[k + 1]], tol);
      auto drop = [&](const std::vector<std::pair<int, int>>& gone) {
        std::vector<std::pair<int, int>> rest;
        for (const auto& e : E)
          if (std::find(gone.begin(), gone.end(), e) == gone.end()) rest.push_back(e);
        unused_ += int(E.size() - rest.size());
        return rest;
      };
      if (path.empty()) {  // what is left ends inside the region: no fold can carry it
        unused_ += int(E.size());
        leaves.push_back(r);
        continue;
      }
      std::vector<std::pair<int, int>> used;
      for (size_t k = 0; k + 1 < path.size(); ++k) used.push_back(std::minmax(path[k], path[k + 1]));
      if (!inside) {
        work.push_back({r, drop(used)});
        continue;
      }
      Split S;
      S.kind = SplitKind::Prescribed;
      const int a = path.front(), b = path.back();
      const double l2 = (T_.pattern[a] - T_.pattern[b]).norm();
      S.chord_error = l2 > 0 ? ((T_.position[a] - T_.position[b]).norm() - l2) / l2 : 0;
      const std::vector<int> interior(path.begin() + 1, path.end() - 1);
      // A point the boundary walks twice (a bridge's end): the corner the path leaves into.
      const int ia = corner_toward(T_.pattern, boundary, a, T_.pattern[path[1]]);
      const int ib = corner_toward(T_.pattern, boundary, b, T_.pattern[path[path.size() - 2]]);
      split_region(T_, r, {ia, 0}, {ib, 0}, interior, S);
      for (const auto& e : used) {
        const EdgeInfo& i = info.at(e);
        T_.prescribed.push_back({e.first, e.second, i.assignment, i.angle, i.crease});
      }
      std::vector<std::pair<int, int>> rest = drop(used);
      unused_ -= int(used.size());  // drop() counted the used ones
      const int kids[2] = {T_.regions[r].children[0], T_.regions[r].children[1]};
      std::vector<std::pair<int, int>> side[2];
      for (int s = 0; s < 2; ++s) {
        const std::vector<Vec2> sp = region_polygon(T_, kids[s]);
        for (const auto& e : rest)
          if (point_in_polygon(sp, 0.5 * (T_.pattern[e.first] + T_.pattern[e.second]), tol) > 0) side[s].push_back(e);
      }
      unused_ += int(rest.size() - side[0].size() - side[1].size());
      work.push_back({kids[1], side[1]});
      work.push_back({kids[0], side[0]});
    }
    if (unused_ > 0)
      warn("creases_not_used",
           std::to_string(unused_) + " prescribed crease segment" + (unused_ == 1 ? "" : "s") +
               " could not become a fold (ending inside the sheet with no way on to the border)");
    return leaves;
  }

  // The fewest-edge path from a boundary point, through interior crease points, to another one.
  static std::vector<int> find_path(const std::vector<int>& boundary, const std::map<int, int>& at,
                                    const std::map<int, std::vector<int>>& nb) {
    for (int s : boundary) {
      if (!nb.count(s)) continue;
      std::map<int, int> prev{{s, s}};
      std::deque<int> q{s};
      while (!q.empty()) {
        const int v = q.front();
        q.pop_front();
        for (int u : nb.at(v)) {
          if (prev.count(u)) continue;
          prev[u] = v;
          if (at.count(u)) {
            std::vector<int> path{u};
            while (path.back() != s) path.push_back(prev[path.back()]);
            std::reverse(path.begin(), path.end());
            return path;
          }
          if (nb.count(u)) q.push_back(u);
        }
      }
    }
    return {};
  }

  // A free anchor splits the leaf holding it along the line through it that keeps its length best.
  void split_at_free_anchors(std::vector<int>& leaves) {
    for (size_t k = 0; k < S_.anchors.size(); ++k) {
      if (T_.anchor_point[k] >= 0) continue;
      const Anchor& A = S_.anchors[k];
      int leaf = -1;
      for (size_t i = 0; i < leaves.size() && leaf < 0; ++i)
        if (point_in_polygon(region_polygon(T_, leaves[i]), A.pattern, snap_) > 0) leaf = int(i);
      if (leaf < 0) {
        warn("anchor_not_used", "anchors[" + std::to_string(k) + "] at " + point_text(A.pattern) + " lies on a fold line, not on a crease point");
        continue;
      }
      const int r = leaves[leaf];
      const std::vector<int>& B = T_.regions[r].boundary;
      const int m = int(B.size());
      double best = kInf;
      BorderEnd ends[2];
      // Directions: every degree, and towards each boundary point (an end there is exact in 3D).
      std::vector<Vec2> dirs;
      for (int s = 0; s < 180; ++s) dirs.emplace_back(std::cos(std::numbers::pi * s / 180), std::sin(std::numbers::pi * s / 180));
      for (int id : B)
        if ((T_.pattern[id] - A.pattern).norm() > snap_) dirs.push_back((T_.pattern[id] - A.pattern).normalized());
      for (const Vec2& d : dirs) {
        BorderEnd e[2];
        double err = 0;
        bool ok = true;
        for (int side = 0; side < 2 && ok; ++side) {
          const Vec2 dir = side == 0 ? d : Vec2(-d);
          double nearest = kInf;
          for (int i = 0; i < m; ++i) {  // the first border edge the ray meets
            const Vec2 p = T_.pattern[B[i]], q = T_.pattern[B[(i + 1) % m]];
            const double den = cross2(dir, q - p);
            if (std::abs(den) < 1e-15) continue;
            const double u = cross2(A.pattern - p, dir) / den, dist = cross2(A.pattern - p, q - p) / den;
            if (u < 0 || u > 1 || dist <= snap_ || dist >= nearest) continue;
            nearest = dist;
            e[side] = {i, u};
          }
          if (nearest == kInf) { ok = false; break; }
          const int i = e[side].edge;
          if (e[side].t * (T_.pattern[B[(i + 1) % m]] - T_.pattern[B[i]]).norm() <= snap_) e[side].t = 0;
          else if ((1 - e[side].t) * (T_.pattern[B[(i + 1) % m]] - T_.pattern[B[i]]).norm() <= snap_) e[side] = {(i + 1) % m, 0};
          // An end inside a fold edge would split it on one side only (the region beyond keeps the
          // whole edge): ends lie on contour edges or at boundary points.
          if (e[side].t != 0 && !T_.regions[r].on_contour[e[side].edge]) { ok = false; break; }
          const double t = e[side].t;
          const Vec2 p2 = (1 - t) * T_.pattern[B[e[side].edge]] + t * T_.pattern[B[(e[side].edge + 1) % m]];
          const Vec3 p3 = (1 - t) * T_.position[B[e[side].edge]] + t * T_.position[B[(e[side].edge + 1) % m]];
          const double l2 = (p2 - A.pattern).norm(), l3 = (p3 - A.position).norm();
          err += std::pow((l3 - l2) / l2, 2);
        }
        if (ok && (e[0].edge != e[1].edge || e[0].t != e[1].t) && err < best) best = err, ends[0] = e[0], ends[1] = e[1];
      }
      if (best == kInf) {
        warn("anchor_not_used", "anchors[" + std::to_string(k) + "] at " + point_text(A.pattern) + ": no line through it reaches the border");
        continue;
      }
      T_.pattern.push_back(A.pattern);
      T_.position.push_back(A.position);
      T_.point_split.push_back(int(T_.splits.size()));
      const int id = int(T_.pattern.size()) - 1;
      T_.anchor_point[k] = id;
      Split S;
      S.kind = SplitKind::Anchored;
      S.chord_error = std::sqrt(best / 2);
      split_region(T_, r, ends[0], ends[1], {id}, S);
      leaves[leaf] = T_.regions[r].children[0];
      leaves.push_back(T_.regions[r].children[1]);
      if (std::sqrt(best / 2) > kContradicted) {
        std::ostringstream s;
        s.precision(3);
        s << "anchors[" << k << "] at " << point_text(A.pattern) << ": no straight line of the sheet through it keeps its length (the best is off by "
          << 100 * std::sqrt(best / 2) << "%): the sheet stretches there";
        warn("stretched_anchor", s.str());
      }
    }
  }

  // A crease whose ends are farther apart in 3D than on the sheet, or an anchor farther from a
  // contour point than the sheet allows: named, not silently distorted.
  void check_contradictions() {
    double worst = 0;
    int worst_crease = -1;
    for (const PrescribedEdge& e : T_.prescribed) {
      const double l2 = (T_.pattern[e.a] - T_.pattern[e.b]).norm(), l3 = (T_.position[e.a] - T_.position[e.b]).norm();
      const double r = l2 > 0 ? std::abs(l3 - l2) / l2 : 0;
      if (r > worst) worst = r, worst_crease = e.crease;
    }
    if (worst > kContradicted) {
      std::ostringstream s;
      s.precision(3);
      s << "creases[" << worst_crease << "] changes length by " << 100 * worst
        << "% between its points in 3D: the sheet cannot have it as given";
      warn("contradicted_crease", s.str());
    }
    if (S_.anchors.empty()) return;
    const SheetDistance on_sheet(S_.pattern);
    double stretch = 0;
    int wa = -1, wp = -1;
    for (size_t k = 0; k < S_.anchors.size(); ++k)
      for (int i = 0; i < T_.contour_points; ++i) {
        const double l3 = (S_.anchors[k].position - S_.contour[i]).norm();
        const double straight = (S_.anchors[k].pattern - S_.pattern[i]).norm();
        if (straight <= 0 || (l3 - straight) / straight <= stretch) continue;
        const double l2 = on_sheet(S_.anchors[k].pattern, S_.pattern[i]);
        if ((l3 - l2) / l2 > stretch) stretch = (l3 - l2) / l2, wa = int(k), wp = i;
      }
    if (stretch > kContradicted) {
      std::ostringstream s;
      s.precision(3);
      s << "anchors[" << wa << "] is " << 100 * stretch << "% farther from contour point " << wp
        << " in 3D than on the sheet: no isometric sheet has both";
      warn("stretched_anchor", s.str());
    }
  }
};

}  // namespace

std::vector<int> apply_prescribed(SubdivisionTree& T, const Scene& scene, const FoldOptions& options) {
  if (scene.creases.empty() && scene.anchors.empty()) return {0};
  return Prescriber(T, scene, options.length_tolerance).run();
}

}  // namespace paperfold
