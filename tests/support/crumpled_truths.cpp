#include "support/crumpled_truths.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "core/checks/self_intersection.h"
#include "core/sheet/polygon.h"

namespace paperfold::testing {

namespace crumpled_detail {

struct Spec {
  std::string name;
  bool held_out = false;
  std::vector<Vec2> corners;
  double curl = 0;  // 1 / radius of a cylinder the sheet is first rolled on (0: flat)
  int folds = 6;
  unsigned seed = 1;
  double max_fold_deg = 110;
};

}  // namespace crumpled_detail

FoldMesh truth_grid_mesh(const CurvedTruth& t, int cells) {
  Vec2 lo = t.corners[0], hi = t.corners[0];
  for (const Vec2& p : t.corners) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec2 step = (hi - lo) / cells;
  FoldMesh m;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const Vec2 p = lo + Vec2(i * step.x(), j * step.y());
      m.pattern.push_back(p);
      m.position.push_back(fold_point(t, p));
    }
  auto id = [&](int i, int j) { return j * (cells + 1) + i; };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i)
      for (const Tri& tri : {Tri{id(i, j), id(i + 1, j), id(i + 1, j + 1)}, Tri{id(i, j), id(i + 1, j + 1), id(i, j + 1)}}) {
        const Vec2 c = (m.pattern[tri[0]] + m.pattern[tri[1]] + m.pattern[tri[2]]) / 3;
        if (point_in_polygon(t.corners, c, 1e-12) > 0) m.triangles.push_back(tri);
      }
  return m;
}

namespace crumpled_detail {

// How often the newest mirror's bit changes along the outline (each crease of it that reaches the
// border changes it twice).
int border_crossings(const CurvedTruth& t, int bit) {
  int changes = 0, first = -1, last = -1;
  const size_t c = t.corners.size();
  for (size_t i = 0; i < c; ++i) {
    const Vec2 a = t.corners[i], b = t.corners[(i + 1) % c];
    for (int k = 0; k < 400; ++k) {
      int branch = 0;
      fold_point(t, a + (k / 400.0) * (b - a), &branch);
      const int on = (branch >> bit) & 1;
      if (first < 0) first = on;
      else if (on != last) ++changes;
      last = on;
    }
  }
  return changes + (last != first);
}

CurvedTruth crumple(const Spec& s) {
  CurvedTruth t;
  t.name = s.name;
  t.kind = s.curl > 0 ? "crumpled-rolled" : "crumpled-flat";
  t.held_out = s.held_out;
  t.corners = s.corners;
  t.nested = false;
  const double curl = s.curl;
  if (curl > 0)
    t.surface = [curl](const Vec2& p) { return Vec3(std::sin(p.x() * curl) / curl, p.y(), (1 - std::cos(p.x() * curl)) / curl); };
  else
    t.surface = [](const Vec2& p) { return Vec3(p.x(), p.y(), 0); };
  Vec2 lo = s.corners[0], hi = s.corners[0];
  for (const Vec2& p : s.corners) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  std::mt19937 rng(s.seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int tries = 0; int(t.mirrors.size()) < s.folds && tries < 500; ++tries) {
    // One draw per statement: the order of a call's arguments is the compiler's, and the truths must
    // be the same whoever builds them.
    const double ux = u(rng);
    const double uy = u(rng);
    const Vec2 p0 = lo + Vec2((0.15 + 0.7 * ux) * (hi.x() - lo.x()), (0.15 + 0.7 * uy) * (hi.y() - lo.y()));
    if (point_in_polygon(s.corners, p0, 1e-12) <= 0) continue;
    int b0 = 0;
    fold_point(t, p0, &b0);
    bool on_crease = false;  // the plane is placed by the sheet's tangent at p0: not on a crease
    for (const Vec2& d : {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)}) {
      int b = 0;
      fold_point(t, p0 + 0.02 * d, &b);
      on_crease |= b != b0;
    }
    if (on_crease) continue;
    const double dir = 2 * std::numbers::pi * u(rng);
    const double size = u(rng);
    const double side = u(rng) < 0.5 ? -1 : 1;
    const double deg = (35 + (s.max_fold_deg - 35) * size) * side;
    CurvedTruth next = t;
    fold_at(next, p0, Vec2(std::cos(dir), std::sin(dir)), deg);
    if (border_crossings(next, int(next.mirrors.size()) - 1) < 2) continue;  // a crease across the sheet
    // A coarse grid refuses most crossings cheaply; the fine one sees the rest.
    if (find_self_intersections(truth_grid_mesh(next, 24)).pairs > 0) continue;
    if (find_self_intersections(truth_grid_mesh(next, 48)).pairs > 0) continue;
    t = std::move(next);
  }
  return t;
}

}  // namespace crumpled_detail

std::vector<CurvedTruth> crumpled_truths() {
  using crumpled_detail::Spec;
  const std::vector<Vec2> sheet = {{-1.5, -1}, {1.5, -1}, {1.5, 1}, {-1.5, 1}};
  const std::vector<Vec2> square = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::vector<Vec2> hexagon = {{-1.2, -0.5}, {0, -1.1}, {1.2, -0.5}, {1.2, 0.6}, {0, 1.1}, {-1.2, 0.6}};
  const std::vector<Spec> specs = {
      {"crumpled-flat", false, sheet, 0, 6, 11},
      {"crumpled-square", false, square, 0, 10, 12},
      {"crumpled-rolled", false, sheet, 0.5, 6, 13},
      // Held out: other seeds, a hexagon, steeper folds and a tighter roll.
      {"crumpled-flat-other", true, sheet, 0, 8, 101},
      {"crumpled-hexagon", true, hexagon, 0, 8, 102},
      {"crumpled-steep", true, square, 0, 7, 103, 130},
      {"crumpled-rolled-tight", true, sheet, 0.8, 9, 104},
  };
  std::vector<CurvedTruth> all;
  for (const Spec& s : specs) all.push_back(crumpled_detail::crumple(s));
  return all;
}

}  // namespace paperfold::testing
