#include "core/creases/crease_sheet.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <map>
#include <set>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"
#include "core/sheet/triangulation.h"

namespace paperfold {
namespace {

// What a segment of the arrangement is: the border (a hole's too), a piece of scene cut `cut`, or a
// piece of scene crease `crease`.
struct ArrangementLabel {
  char assignment = 'B';  // 'B', 'C', 'M', 'V', 'U', 'F'
  double angle = 0;       // degrees, NaN when not given
  int crease = -1;
  int cut = -1;
};

struct ArrangementSegment {
  int a, b;
  ArrangementLabel label;
  std::vector<std::pair<double, int>> on;  // points inside it, by share along it
};

// Points of the plane bucketed in square cells of side `cell`: merging within a radius, and the
// segments near a point.
class CellGrid {
 public:
  explicit CellGrid(double cell) : cell_(cell) {}
  long long key(long long i, long long j) const { return (i << 32) ^ (j & 0xffffffff); }
  long long cell_i(double v) const { return static_cast<long long>(std::floor(v / cell_)); }
  void add(const Vec2& p, int id) { cells_[key(cell_i(p.x()), cell_i(p.y()))].push_back(id); }
  // Every id in the cells that a box around [lo, hi] touches.
  template <class F>
  void visit(const Vec2& lo, const Vec2& hi, F f) const {
    for (long long i = cell_i(lo.x()); i <= cell_i(hi.x()); ++i)
      for (long long j = cell_i(lo.y()); j <= cell_i(hi.y()); ++j)
        if (auto it = cells_.find(key(i, j)); it != cells_.end())
          for (int id : it->second) f(id);
  }
  // Adds `id` to every cell that the segment's box touches.
  void add_box(const Vec2& lo, const Vec2& hi, int id) {
    for (long long i = cell_i(lo.x()); i <= cell_i(hi.x()); ++i)
      for (long long j = cell_i(lo.y()); j <= cell_i(hi.y()); ++j) cells_[key(i, j)].push_back(id);
  }

 private:
  double cell_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

class SheetBuilder {
 public:
  SheetBuilder(const Scene& s, double snap) : S_(s), points_grid_(1.0) {
    Eigen::AlignedBox2d box;
    for (const Vec2& p : s.pattern) box.extend(p);
    diag_ = std::max(box.diagonal().norm(), 1e-300);
    snap_ = snap > 0 ? snap : 1e-6 * diag_;
    points_grid_ = CellGrid(std::max(snap_ * 4, 1e-300));
  }

  CreaseSheet run() {
    CreaseSheet C;
    const int n = int(S_.pattern.size());
    for (int i = 0; i < n; ++i) point(S_.pattern[i], i);
    for (int i = 0; i < n; ++i) segs_.push_back({i, (i + 1) % n, ArrangementLabel{}, {}});
    for (const Hole& H : S_.holes) {
      std::vector<int> ids;
      for (const Vec2& p : H.pattern) ids.push_back(point(p));
      for (size_t i = 0; i < ids.size(); ++i) segs_.push_back({ids[i], ids[(i + 1) % ids.size()], ArrangementLabel{}, {}});
      hole_points_.push_back(std::move(ids));
    }
    cut_segments_.resize(S_.cuts.size());
    for (size_t c = 0; c < S_.cuts.size(); ++c) {
      const Cut& K = S_.cuts[c];
      for (size_t k = 0; k + 1 < K.pattern.size(); ++k) {
        const int a = point(K.pattern[k]), b = point(K.pattern[k + 1]);
        cut_segments_[c].push_back(int(segs_.size()));
        segs_.push_back({a, b, ArrangementLabel{'C', 0, -1, int(c)}, {}});
      }
    }
    for (size_t c = 0; c < S_.creases.size(); ++c) {
      const Crease& K = S_.creases[c];
      const ArrangementLabel L{K.assignment, K.angle, int(c)};
      for (size_t k = 0; k + 1 < K.pattern.size(); ++k) {
        const int a = point(K.pattern[k]), b = point(K.pattern[k + 1]);
        if (a != b) segs_.push_back({a, b, L, {}});
      }
    }
    split_crossings();
    split_at_points();
    collect_edges();
    label_dangling(C);
    triangulate(C);
    if (C.ok()) find_loops(C);
    return C;
  }

 private:
  const Scene& S_;
  double diag_ = 1, snap_ = 1e-6;
  std::vector<Vec2> P_;
  std::vector<int> scene_point_;
  CellGrid points_grid_;
  std::vector<ArrangementSegment> segs_;
  std::map<std::pair<int, int>, ArrangementLabel> edges_;
  std::vector<std::vector<int>> hole_points_;  // per scene hole: its points
  std::vector<std::vector<int>> cut_segments_;  // per scene cut: its segments, in order
  std::vector<std::vector<int>> cut_chain_;     // per scene cut: its points in order, crease ends included
  std::vector<int> original_;                   // per vertex: the point it copies (itself but on a cut's right lip)
  std::vector<std::pair<int, int>> border_edges_;  // counter-clockwise around the sheet

  static bool parts_sheet(char assignment) { return assignment == 'B' || assignment == 'C'; }

  // The point at p: an existing one within the snap, or a new one.
  int point(const Vec2& p, int scene_point = -1) {
    int found = -1;
    double best = snap_;
    points_grid_.visit(p - Vec2(snap_, snap_), p + Vec2(snap_, snap_), [&](int id) {
      const double d = (P_[id] - p).norm();
      if (d <= best) best = d, found = id;
    });
    if (found >= 0) return found;
    P_.push_back(p);
    scene_point_.push_back(scene_point);
    points_grid_.add(p, int(P_.size()) - 1);
    return int(P_.size()) - 1;
  }

  CellGrid segment_grid(double& cell) const {
    cell = diag_ / std::max(1.0, std::sqrt(double(segs_.size())));
    CellGrid g(cell);
    for (int s = 0; s < int(segs_.size()); ++s) {
      const Vec2 &a = P_[segs_[s].a], &b = P_[segs_[s].b];
      g.add_box(a.cwiseMin(b), a.cwiseMax(b), s);
    }
    return g;
  }

  // Where two segments cross away from their ends, a point of both.
  void split_crossings() {
    double cell = 0;
    const CellGrid g = segment_grid(cell);
    std::unordered_set<long long> tried;
    const int m = int(segs_.size());
    for (int i = 0; i < m; ++i) {
      const Vec2 a = P_[segs_[i].a], b = P_[segs_[i].b];
      g.visit(a.cwiseMin(b), a.cwiseMax(b), [&](int j) {
        if (j <= i || !tried.insert((static_cast<long long>(i) << 32) | j).second) return;
        const ArrangementSegment &S = segs_[i], &T = segs_[j];
        if (S.a == T.a || S.a == T.b || S.b == T.a || S.b == T.b) return;
        const Vec2 c = P_[T.a], d = P_[T.b];
        const double den = cross2(b - a, d - c);
        if (std::abs(den) <= 1e-12 * (b - a).norm() * (d - c).norm()) return;
        const double s = cross2(c - a, d - c) / den, t = cross2(c - a, b - a) / den;
        const double es = snap_ / (b - a).norm(), et = snap_ / (d - c).norm();
        if (s > es && s < 1 - es && t > et && t < 1 - et) point(a + s * (b - a));
      });
    }
  }

  // Every point within the snap of a segment's inside splits it; one near the border moves onto it.
  void split_at_points() {
    double cell = 0;
    const CellGrid g = segment_grid(cell);
    for (int v = 0; v < int(P_.size()); ++v) {
      const Vec2 p = P_[v];
      int on_border = -1;
      double border_t = 0;
      g.visit(p - Vec2(snap_, snap_), p + Vec2(snap_, snap_), [&](int s) {
        ArrangementSegment& S = segs_[s];
        if (S.a == v || S.b == v) return;
        double t = 0;
        if (segment_distance(p, P_[S.a], P_[S.b], &t) > snap_ || t <= 0 || t >= 1) return;
        for (const auto& [t2, w] : S.on)
          if (w == v) return;
        S.on.push_back({t, v});
        if (S.label.assignment == 'B') on_border = s, border_t = t;
      });
      if (on_border >= 0 && scene_point_[v] < 0) {
        const ArrangementSegment& S = segs_[on_border];
        P_[v] = (1 - border_t) * P_[S.a] + border_t * P_[S.b];
      }
    }
  }

  void collect_edges() {
    cut_chain_.assign(S_.cuts.size(), {});
    for (ArrangementSegment& S : segs_) {
      std::sort(S.on.begin(), S.on.end());
      std::vector<int> chain{S.a};
      for (const auto& [t, v] : S.on) chain.push_back(v);
      chain.push_back(S.b);
      for (size_t k = 0; k + 1 < chain.size(); ++k) {
        if (chain[k] == chain[k + 1]) continue;
        const auto key = std::minmax(chain[k], chain[k + 1]);
        auto [it, fresh] = edges_.emplace(key, S.label);
        // The border and the cuts win over a crease along them.
        if (!fresh && parts_sheet(S.label.assignment) && it->second.assignment != 'B') it->second = S.label;
      }
      if (S.label.cut >= 0) {
        std::vector<int>& to = cut_chain_[S.label.cut];
        for (int v : chain)
          if (to.empty() || to.back() != v) to.push_back(v);
      }
    }
  }

  // Crease pieces that end inside a facet (at a point no other crease or the border reaches) cannot
  // turn: they stay as flat facet edges.
  void label_dangling(CreaseSheet& C) {
    std::vector<int> degree(P_.size(), 0);
    std::vector<char> border(P_.size(), 0);
    for (const auto& [k, L] : edges_) {
      if (L.assignment == 'F') continue;
      ++degree[k.first], ++degree[k.second];
      if (parts_sheet(L.assignment)) border[k.first] = border[k.second] = 1;
    }
    bool changed = true;
    while (changed) {
      changed = false;
      for (auto& [k, L] : edges_) {
        if (parts_sheet(L.assignment) || L.assignment == 'F') continue;
        const bool loose = (!border[k.first] && degree[k.first] == 1) || (!border[k.second] && degree[k.second] == 1);
        if (!loose) continue;
        L.assignment = 'F';
        L.crease = -1;  // no longer the scene's crease: it is not a fold
        --degree[k.first], --degree[k.second];
        ++C.dangling;
        changed = true;
      }
    }
    if (C.dangling > 0)
      C.messages.push_back({Message::Severity::Warning, "crease_ends_inside",
                            std::to_string(C.dangling) +
                                " crease piece(s) end inside a facet, where no other crease meets them; they stay flat",
                            -1});
  }

  // The triangles inside the border: those behind an odd number of border edges from the outside
  // (the hull's edges), a hole's inside behind two. Robust where a centroid test is not: slivers along
  // the border, between a border point and a crease end put onto it, are told apart by the border
  // edges themselves. Cuts and creases do not count: paper lies on both sides of them.
  std::vector<Tri> inside_triangles(const std::vector<Tri>& all) const {
    std::unordered_map<long long, std::vector<int>> by_edge;
    for (int t = 0; t < int(all.size()); ++t)
      for (int k = 0; k < 3; ++k) by_edge[edge_key(all[t][k], all[t][(k + 1) % 3])].push_back(t);
    auto border_edge = [&](int u, int v) {
      const auto it = edges_.find(std::minmax(u, v));
      return it != edges_.end() && it->second.assignment == 'B';
    };
    // Breadth first by depth: across a plain edge at the same depth, across a border edge one deeper.
    std::vector<int> depth(all.size(), -1);
    std::deque<std::pair<int, int>> queue;  // (triangle, depth)
    for (const auto& [key, ts] : by_edge)
      if (ts.size() == 1) {
        const int u = int(key >> 32), v = int(key & 0xffffffff);
        if (border_edge(u, v)) queue.push_back({ts[0], 1});
        else queue.push_front({ts[0], 0});
      }
    while (!queue.empty()) {
      const auto [t, d] = queue.front();
      queue.pop_front();
      if (depth[t] >= 0) continue;
      depth[t] = d;
      for (int k = 0; k < 3; ++k) {
        const int u = all[t][k], v = all[t][(k + 1) % 3];
        const bool cross = border_edge(u, v);
        for (int w : by_edge[edge_key(u, v)])
          if (depth[w] < 0) {
            if (cross) queue.push_back({w, d + 1});
            else queue.push_front({w, d});
          }
      }
    }
    std::vector<Tri> in;
    for (size_t t = 0; t < all.size(); ++t)
      if (depth[t] % 2 == 1) in.push_back(all[t]);
    return in;
  }

  // Each point on a cut, but its tips, becomes a vertex per side: the triangles around it fall into
  // fans between the cuts through it (two along one cut, three where cuts meet), and each fan but the
  // first gets a copy of the point. Records each scene cut's lips.
  void open_cuts(CreaseSheet& C) {
    original_.resize(P_.size());
    for (size_t v = 0; v < P_.size(); ++v) original_[v] = int(v);
    C.cuts.assign(S_.cuts.size(), {});
    if (S_.cuts.empty()) return;
    auto is_cut = [&](int u, int v) {
      const auto it = edges_.find(std::minmax(u, v));
      return it != edges_.end() && it->second.assignment == 'C';
    };
    const std::vector<Tri> before = C.triangles;
    std::unordered_map<long long, int> left_of;  // directed edge (u, v) -> the triangle that runs from u to v
    std::unordered_map<int, std::vector<int>> around;  // point -> triangles that use it
    for (int t = 0; t < int(before.size()); ++t)
      for (int k = 0; k < 3; ++k) {
        left_of[(static_cast<long long>(before[t][k]) << 32) | before[t][(k + 1) % 3]] = t;
        around[before[t][k]].push_back(t);
      }
    std::set<int> on_cuts;
    for (const auto& [e, L] : edges_)
      if (L.assignment == 'C') on_cuts.insert(e.first), on_cuts.insert(e.second);
    for (int v : on_cuts) {
      const std::vector<int>& ts = around[v];
      // Two triangles around v are in one fan when they share an edge at v that is not a cut.
      std::vector<int> fan(ts.size(), -1);
      int fans = 0;
      for (size_t i = 0; i < ts.size(); ++i) {
        if (fan[i] >= 0) continue;
        std::vector<size_t> stack{i};
        fan[i] = fans;
        while (!stack.empty()) {
          const size_t a = stack.back();
          stack.pop_back();
          for (int w : before[ts[a]]) {
            if (w == v || is_cut(v, w)) continue;
            for (size_t b = 0; b < ts.size(); ++b)
              if (fan[b] < 0 && std::find(before[ts[b]].begin(), before[ts[b]].end(), w) != before[ts[b]].end())
                fan[b] = fans, stack.push_back(b);
          }
        }
        ++fans;
      }
      for (int f = 1; f < fans; ++f) {
        const int copy = int(P_.size());
        P_.push_back(P_[v]);
        scene_point_.push_back(-1);
        original_.push_back(v);
        for (size_t i = 0; i < ts.size(); ++i)
          if (fan[i] == f)
            for (int& w : C.triangles[ts[i]])
              if (w == v) w = copy;
      }
    }
    // Each lip point: the vertex that the triangle on that side of the cut's walk has there.
    auto vertex_in = [&](int u, int v, int at) {
      const auto it = left_of.find((static_cast<long long>(u) << 32) | v);
      if (it == left_of.end()) return at;
      for (int k = 0; k < 3; ++k)
        if (before[it->second][k] == at) return C.triangles[it->second][k];
      return at;
    };
    for (size_t c = 0; c < cut_chain_.size(); ++c) {
      const std::vector<int>& chain = cut_chain_[c];
      for (size_t k = 0; k < chain.size(); ++k) {
        const int u = k + 1 < chain.size() ? chain[k] : chain[k - 1], w = k + 1 < chain.size() ? chain[k + 1] : chain[k];
        C.cuts[c].left.push_back(vertex_in(u, w, chain[k]));
        C.cuts[c].right.push_back(vertex_in(w, u, chain[k]));
      }
    }
  }

  // The border loops: the outer one from scene point 0, the others (holes, cuts inside the sheet)
  // after it, and which is each scene hole's.
  void find_loops(CreaseSheet& C) {
    std::unordered_map<int, int> next;
    for (size_t h = 0; h < border_edges_.size(); ++h) next[border_edges_[h].first] = border_edges_[h].second;
    std::vector<char> walked(P_.size(), 0);
    auto walk = [&](int start) {
      std::vector<int> loop;
      for (int v = start; !walked[v];) {
        walked[v] = 1;
        loop.push_back(v);
        const auto it = next.find(v);
        if (it == next.end()) break;
        v = it->second;
      }
      return loop;
    };
    C.border = walk(0);
    size_t count = C.border.size();
    for (const auto& [u, v] : border_edges_)
      if (!walked[u]) {
        C.loops.push_back(walk(u));
        count += C.loops.back().size();
      }
    if (count != border_edges_.size() || next.size() != border_edges_.size()) {
      C.messages.push_back({Message::Severity::Error, "crease_arrangement",
                            "the creases cut the sheet apart: its border does not run in loops around it", -1});
      return;
    }
    for (const std::vector<int>& ids : hole_points_) {
      std::vector<int> of;
      for (const std::vector<int>& loop : C.loops)
        if (std::find(loop.begin(), loop.end(), ids[0]) != loop.end()) of = loop;
      C.holes.push_back(std::move(of));
    }
    if (S_.cuts.empty() && C.loops.size() != S_.holes.size()) {
      C.messages.push_back({Message::Severity::Error, "crease_arrangement",
                            "the creases cut the sheet apart or leave a hole: its border has " +
                                std::to_string(C.loops.size() + 1) + " loops",
                            -1});
      return;
    }
    // The facets must hang together across their hinges: cuts from border to border, or closed
    // around a part, would leave pieces with nothing to hold them.
    std::vector<std::vector<int>> by_vertex(P_.size());
    for (int t = 0; t < int(C.triangles.size()); ++t)
      for (int v : C.triangles[t]) by_vertex[v].push_back(t);
    std::vector<char> reached(C.triangles.size(), 0);
    std::vector<int> stack{0};
    reached[0] = 1;
    size_t held = 1;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int u = C.triangles[t][k], v = C.triangles[t][(k + 1) % 3];
        for (int w : by_vertex[u])
          if (!reached[w] && std::find(C.triangles[w].begin(), C.triangles[w].end(), v) != C.triangles[w].end())
            reached[w] = 1, ++held, stack.push_back(w);
      }
    }
    if (held != C.triangles.size())
      C.messages.push_back({Message::Severity::Error, "cuts_part_sheet",
                            "the cuts part the sheet: " + std::to_string(C.triangles.size() - held) + " of its " +
                                std::to_string(C.triangles.size()) + " facets hang on nothing (a cut from border to "
                                "border, or one closed around a part, cuts a piece off)",
                            -1});
  }

  void triangulate(CreaseSheet& C) {
    std::vector<EdgeIds> segments;
    segments.reserve(edges_.size());
    for (const auto& [k, L] : edges_) segments.push_back({k.first, k.second});
    C.triangles = inside_triangles(constrained_triangulation(P_, segments));
    if (!C.triangles.empty()) open_cuts(C);
    else original_.clear();
    C.pattern = P_;
    C.scene_point = scene_point_;
    if (C.triangles.empty()) {
      C.messages.push_back({Message::Severity::Error, "crease_arrangement",
                            "the creases could not be triangulated: two of them overlap or cross where no point was "
                            "found (try a larger vertex tolerance)",
                            -1});
      return;
    }
    // Edges and the triangles on each side.
    std::unordered_map<long long, std::array<int, 2>> sides;  // edge -> {triangle with low->high, with high->low}
    for (int t = 0; t < int(C.triangles.size()); ++t)
      for (int k = 0; k < 3; ++k) {
        const int u = C.triangles[t][k], v = C.triangles[t][(k + 1) % 3];
        auto [it, fresh] = sides.emplace(edge_key(u, v), std::array<int, 2>{-1, -1});
        it->second[u < v ? 0 : 1] = t;
      }
    auto third = [&](int t, int u, int v) {
      for (int w : C.triangles[t])
        if (w != u && w != v) return w;
      return -1;
    };
    C.on_border.assign(P_.size(), 0);
    std::vector<std::pair<int, int>> border_edges;
    for (const auto& [key, tri] : sides) {
      const int lo = int(key >> 32), hi = int(key & 0xffffffff);
      C.edges.push_back({lo, hi});
      if (tri[0] < 0 || tri[1] < 0) {
        C.on_border[lo] = C.on_border[hi] = 1;
        border_edges.push_back(tri[0] >= 0 ? std::pair{lo, hi} : std::pair{hi, lo});  // counter-clockwise
        continue;
      }
      Hinge H;
      H.a = lo, H.b = hi;
      H.left = third(tri[0], lo, hi), H.right = third(tri[1], lo, hi);
      const auto it = edges_.find(std::minmax(original_[lo], original_[hi]));
      if (it != edges_.end() && !parts_sheet(it->second.assignment)) {
        const ArrangementLabel& L = it->second;
        H.assignment = L.assignment;
        H.crease = L.crease;
        if (L.assignment == 'M' || L.assignment == 'V') {
          H.kind = Hinge::Kind::Driven;
          const double deg = std::isfinite(L.angle) ? std::abs(L.angle) : 180.0;
          H.target = (L.assignment == 'V' ? 1 : -1) * deg * std::numbers::pi / 180.0;
        } else if (L.assignment == 'U') {
          H.kind = Hinge::Kind::Free;
        }
      }
      C.hinges.push_back(H);
      if (H.kind == Hinge::Kind::Driven) ++C.driven;
      else if (H.kind == Hinge::Kind::Free) ++C.free;
      else ++C.facets;
    }
    std::sort(C.edges.begin(), C.edges.end());
    std::sort(C.hinges.begin(), C.hinges.end(), [](const Hinge& x, const Hinge& y) {
      return std::pair(x.a, x.b) < std::pair(y.a, y.b);
    });
    for (const EdgeIds& e : C.edges) C.rest_length.push_back((P_[e[0]] - P_[e[1]]).norm());
    border_edges_ = std::move(border_edges);
    std::vector<char> creased(P_.size(), 0);
    for (const Hinge& H : C.hinges)
      if (H.kind != Hinge::Kind::Facet) creased[H.a] = creased[H.b] = 1;
    for (size_t v = 0; v < P_.size(); ++v) C.interior_vertices += creased[v] && !C.on_border[v];
  }
};

}  // namespace

CreaseSheet build_crease_sheet(const Scene& scene, double snap) {
  CreaseSheet C = SheetBuilder(scene, snap).run();
  C.source = crease_sheet_source(scene, snap);
  return C;
}

std::uint64_t crease_sheet_source(const Scene& scene, double snap) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the values' bits
  auto mix = [&](std::uint64_t v) {
    for (int k = 0; k < 8; ++k) h = (h ^ ((v >> (8 * k)) & 0xff)) * 1099511628211ull;
  };
  auto mix_double = [&](double d) {
    std::uint64_t v = 0;
    std::memcpy(&v, &d, sizeof v);
    mix(v);
  };
  mix_double(snap);
  mix(scene.pattern.size());
  for (const Vec2& p : scene.pattern) mix_double(p.x()), mix_double(p.y());
  mix(scene.holes.size());
  for (const Hole& H : scene.holes) {
    mix(H.pattern.size());
    for (const Vec2& p : H.pattern) mix_double(p.x()), mix_double(p.y());
  }
  mix(scene.cuts.size());
  for (const Cut& K : scene.cuts) {
    mix(K.pattern.size());
    for (const Vec2& p : K.pattern) mix_double(p.x()), mix_double(p.y());
  }
  mix(scene.creases.size());
  for (const Crease& c : scene.creases) {
    mix(std::uint64_t(c.assignment));
    mix_double(c.angle);
    mix(c.pattern.size());
    for (const Vec2& p : c.pattern) mix_double(p.x()), mix_double(p.y());
  }
  return h;
}

}  // namespace paperfold
