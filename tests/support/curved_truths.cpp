#include "support/curved_truths.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/sheet/polygon.h"

namespace paperfold::testing {

namespace {

using Surface = std::function<Vec3(const Vec2&)>;

// A cylinder of radius R, its axis along y, touching the plane z = 0 along x = 0.
Surface cylinder(double R) {
  return [R](const Vec2& p) { return Vec3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); };
}

// A cone with its apex at the pattern point `apex` (3D origin), half-angle asin(k): the pattern's
// angle φ around the apex becomes φ / k around the axis (-z). `towards` is the pattern direction
// of the sheet from the apex, mapped to the ruling in the x-z plane.
Surface cone(Vec2 apex, double k, Vec2 towards) {
  const double phi0 = std::atan2(towards.y(), towards.x());
  const double cosa = std::sqrt(1 - k * k);
  return [=](const Vec2& p) {
    const Vec2 d = p - apex;
    const double rho = d.norm();
    double phi = std::atan2(d.y(), d.x()) - phi0;
    phi = std::remainder(phi, 2 * std::numbers::pi);
    const double a = phi / k;
    return Vec3(rho * k * std::cos(a), rho * k * std::sin(a), -rho * cosa);
  };
}

// A generalised cylinder over the catenary z = a cosh(u / a) - a: arc length x = a sinh(u / a).
Surface catenary(double a) {
  return [a](const Vec2& p) {
    const double s = p.x();
    return Vec3(a * std::asinh(s / a), p.y(), std::sqrt(a * a + s * s) - a);
  };
}

// A generalised cylinder over a cycloid's arch (radius r), arc length measured from its top: the
// curvature grows from 1/(4r) at the top towards the cusps.
Surface cycloid(double r) {
  return [r](const Vec2& p) {
    const double s = p.x() + 4 * r;  // arc length from the arch's start (its top is at 4r)
    const double th = 2 * std::acos(1 - s / (4 * r));
    return Vec3(r * (th - std::sin(th)) - r * std::numbers::pi, p.y(), -r * (1 - std::cos(th)));
  };
}

// The tangent developable of the unit-speed helix γ(s) = (a cos(s/c), a sin(s/c), b s/c),
// c = √(a² + b²): X(s, t) = γ(s) + t γ'(s), t > 0. Its development is the tangent surface of the
// circle of curvature κ = a / c² through the origin, γ̄(s) = (sin κs, 1 - cos κs) / κ.
Surface helix_tangent(double a, double b) {
  const double c = std::sqrt(a * a + b * b), kappa = a / (c * c), r0 = 1 / kappa;
  return [=](const Vec2& p) {
    const Vec2 q = p - Vec2(0, r0);  // from the circle's centre
    const double t = std::sqrt(std::max(0.0, q.squaredNorm() - r0 * r0));
    // q = R(φ) (t, -r0): φ = arg q - arg (t, -r0).
    double phi = std::atan2(q.y(), q.x()) - std::atan2(-r0, t);
    phi = std::remainder(phi, 2 * std::numbers::pi);
    const double s = phi / kappa;
    const Vec3 g(a * std::cos(s / c), a * std::sin(s / c), b * s / c);
    const Vec3 dg(-a / c * std::sin(s / c), a / c * std::cos(s / c), b / c);
    return Vec3(g + t * dg);
  };
}

Vec3 apply(const std::vector<Mirror>& mirrors, bool nested, const Vec3& x0, int* branch) {
  Vec3 x = x0;
  int k = 0, set = 0;
  for (size_t i = 0; i < mirrors.size(); ++i) {
    const Mirror& m = mirrors[i];
    const double d = m.normal.dot(x) - m.offset;
    if (d <= 0) {
      if (nested) break;  // nested: each mirror acts on what the previous one reflected
      continue;
    }
    x -= 2 * d * m.normal;
    ++k;
    set |= 1 << i;
  }
  if (branch) *branch = nested ? k : set;
  return x;
}

// The mirror through the folded sheet's point at pattern p0 whose crease leaves p0 along the
// pattern direction `dir`, folding the part on the left of `dir` by `fold_deg` degrees (the angle
// between the two sides' normals; 180 would fold it flat onto the rest). The sign picks the side.
Mirror mirror_at(const Surface& g, const std::vector<Mirror>& before, bool nested, Vec2 p0, Vec2 dir, double fold_deg) {
  dir.normalize();
  const Vec2 left(-dir.y(), dir.x());
  const double h = 1e-6;
  auto at = [&](const Vec2& p) { return apply(before, nested, g(p), nullptr); };
  const Vec3 x0 = at(p0);
  const Vec3 T = ((at(p0 + h * dir) - at(p0 - h * dir)) / (2 * h)).normalized();
  const Vec3 B = ((at(p0 + h * left) - at(p0 - h * left)) / (2 * h)).normalized();
  const Vec3 N = T.cross(B).normalized();
  const double fold = std::abs(fold_deg) * std::numbers::pi / 180, psi = 0.5 * (std::numbers::pi - fold);
  // The plane holds T and cos ψ B ± sin ψ N; its normal points to the left side (+B).
  const double side = fold_deg >= 0 ? 1.0 : -1.0;
  Mirror m;
  m.normal = (std::sin(psi) * B - side * std::cos(psi) * N).normalized();
  m.offset = m.normal.dot(x0);
  return m;
}

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

CurvedTruth make(std::string name, std::string kind, bool held_out, std::vector<Vec2> corners, Surface g) {
  CurvedTruth t;
  t.name = std::move(name);
  t.kind = std::move(kind);
  t.held_out = held_out;
  t.corners = std::move(corners);
  t.surface = std::move(g);
  return t;
}

}  // namespace

CurvedTruth& fold_at(CurvedTruth& t, Vec2 p0, Vec2 dir, double fold_deg) {
  t.mirrors.push_back(mirror_at(t.surface, t.mirrors, t.nested, p0, dir, fold_deg));
  return t;
}

Vec3 fold_point(const CurvedTruth& t, const Vec2& p, int* branch) { return apply(t.mirrors, t.nested, t.surface(p), branch); }

std::vector<CurvedTruth> curved_truths() {
  std::vector<CurvedTruth> all;
  const auto sheet = rect(-1.5, -1, 1.5, 1);
  auto add = [&](CurvedTruth t) -> CurvedTruth& { return all.emplace_back(std::move(t)); };
  // The tuning set.
  fold_at(add(make("cylinder-oblique", "cylinder", false, sheet, cylinder(1.1))), {0.2, 0.1}, {0.6, 1}, 70);
  fold_at(add(make("cone-far", "cone", false, sheet, cone({0, -3.0}, 0.7, {0, 1}))), {0.1, 0}, {1, 0.3}, 80);
  fold_at(add(make("cone-near", "cone", false, sheet, cone({0.4, -1.25}, 0.55, {0, 1}))), {-0.2, 0.1}, {0.3, 1}, 60);
  fold_at(add(make("catenary", "catenary", false, sheet, catenary(0.7))), {0.3, 0}, {0.4, 1}, 90);
  fold_at(add(make("helix-tangent", "helix-tangent", false, rect(0.3, -1.7, 3.1, -0.15), helix_tangent(1.0, 0.5))), {1.6, -0.9},
          {1, 0.6}, 70);
  {
    // Concentric arcs: two planes square to a cone's axis cut it along circles about the apex.
    CurvedTruth& t = add(make("cone-concentric", "cone", false, rect(-1.4, -0.9, 1.4, 0.9), cone({0, -2.2}, 0.75, {0, 1})));
    const double cosa = std::sqrt(1 - 0.75 * 0.75), r1 = 2.0, r2 = 2.7;
    t.mirrors.push_back({Vec3(0, 0, -1), r1 * cosa});          // ρ > r1 turns up: z' = (ρ - 2 r1) cos α
    t.mirrors.push_back({Vec3(0, 0, 1), (r2 - 2 * r1) * cosa});  // and ρ > r2 turns down again
  }
  fold_at(add(make("cylinder-tight", "cylinder", false, sheet, cylinder(0.7))), {0.1, 0}, {0.5, 1}, 150);
  // Held out: other shapes of each kind, never looked at while tuning.
  // Looked at to find why its tab failed at 66 points: a tuning truth since.
  fold_at(add(make("cylinder-steep-tight", "cylinder", false, rect(-1.3, -0.9, 1.3, 0.9), cylinder(0.55))), {-0.1, 0.1}, {1, 0.8}, 120);
  fold_at(add(make("cone-oblique", "cone", true, sheet, cone({-0.8, -2.2}, 0.65, {0.3, 1}))), {0.2, 0.2}, {1, -0.4}, 100);
  fold_at(add(make("cone-apex-near-tight", "cone", true, sheet, cone({-1.7, 0.2}, 0.5, {1, 0}))), {0.3, 0}, {0.2, 1}, 140);
  fold_at(add(make("cycloid", "cycloid", true, sheet, cycloid(0.55))), {-0.3, 0.1}, {0.7, 1}, 75);
  fold_at(add(make("helix-tangent-steep", "helix-tangent", true, rect(0.4, -1.9, 3.4, -0.2), helix_tangent(0.8, 0.9))), {2.4, -1.0},
          {0.8, 1}, 110);
  {
    CurvedTruth& t = add(make("cylinder-two-creases", "cylinder", true, rect(-1.6, -1, 1.6, 1), cylinder(1.3)));
    fold_at(t, {-0.6, 0}, {-0.1, -1}, 70);
    fold_at(t, {0.6, 0.1}, {0.2, -1}, -60);
  }
  fold_at(add(make("cone-tight", "cone", true, sheet, cone({0.3, -2.6}, 0.6, {0, 1}))), {0, 0.1}, {0.15, 1}, 165);
  // A second held-out batch, made after the method's last change and measured once.
  fold_at(add(make("catenary-tab", "catenary", true, rect(-1.4, -1.1, 1.4, 1.1), catenary(0.9))), {0.4, 0.5}, {1, 0.15}, 140);
  fold_at(add(make("cone-shallow", "cone", true, rect(-1.6, -0.9, 1.6, 0.9), cone({1.0, -3.5}, 0.85, {-0.2, 1}))), {-0.2, -0.1},
          {1, -0.5}, 95);
  fold_at(add(make("cycloid-steep", "cycloid", true, rect(-1.4, -1.2, 1.4, 1.2), cycloid(0.5))), {0.2, -0.2}, {-0.4, 1}, 125);
  {
    // A third held-out batch, made after the two-crease fit was walled and measured once: concentric
    // arcs on another cone, the inner one from the bottom edge to the right, the outer across.
    CurvedTruth& t = add(make("cone-concentric-oblique", "cone", true, rect(-1.5, -0.9, 1.5, 0.9), cone({0.3, -2.6}, 0.7, {0, 1})));
    const double cosa = std::sqrt(1 - 0.7 * 0.7), r1 = 2.2, r2 = 3.0;
    t.mirrors.push_back({Vec3(0, 0, -1), r1 * cosa});
    t.mirrors.push_back({Vec3(0, 0, 1), (r2 - 2 * r1) * cosa});
  }
  // A fourth held-out batch, made after deep starts were fitted from the 3D path they imply and
  // measured once: folded tabs (both crease ends on one edge) on a cone, a cycloid and a tighter
  // cylinder, deeper than wide. The cone's was looked at to spread its samples along its path: a
  // tuning truth since.
  fold_at(add(make("cone-tab", "cone", false, sheet, cone({0.2, -2.4}, 0.6, {0, 1}))), {0.1, 0.3}, {1, -0.6}, 130);
  fold_at(add(make("cycloid-tab", "cycloid", true, sheet, cycloid(0.45))), {-0.2, 0.2}, {1, -0.6}, 130);
  fold_at(add(make("cylinder-tab-deep", "cylinder", true, rect(-1.4, -1, 1.4, 1), cylinder(0.5))), {0.2, -0.2}, {1, 0.6}, 130);
  return all;
}

ExampleScene curved_truth_scene(const CurvedTruth& t, int n) {
  ExampleScene ex;
  ex.truth = [t](const Vec2& p) { return fold_point(t, p); };
  ex.curved = true;
  auto branch = [&](const Vec2& p) {
    int b = 0;
    fold_point(t, p, &b);
    return b;
  };
  std::vector<Vec2> ends;
  const size_t c = t.corners.size();
  for (size_t i = 0; i < c; ++i) {
    const Vec2 a = t.corners[i], b = t.corners[(i + 1) % c];
    const int K = 800;
    for (int k = 0; k < K; ++k) {
      double t0 = double(k) / K, t1 = double(k + 1) / K;
      const int b0 = branch(a + t0 * (b - a));
      if (b0 == branch(a + t1 * (b - a))) continue;
      for (int it = 0; it < 60; ++it) {
        const double tm = 0.5 * (t0 + t1);
        (branch(a + tm * (b - a)) == b0 ? t0 : t1) = tm;
      }
      ends.push_back(a + 0.5 * (t0 + t1) * (b - a));
    }
  }
  ex.scene.name = t.name;
  ex.scene.pattern = sample_boundary(t.corners, ends, n);
  for (const Vec2& p : ex.scene.pattern) ex.scene.contour.push_back(ex.truth(p));
  return ex;
}

IsometryCheck check_isometry(const CurvedTruth& t, int grid) {
  IsometryCheck out;
  Vec2 lo = t.corners[0], hi = t.corners[0];
  for (const Vec2& p : t.corners) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec2 step = (hi - lo) / grid;
  std::vector<int> seen;
  for (int i = 0; i <= grid; ++i)
    for (int j = 0; j <= grid; ++j) {
      const Vec2 p = lo + Vec2(i * step.x(), j * step.y());
      if (point_in_polygon(t.corners, p, 1e-12) < 0) continue;
      int bp = 0;
      const Vec3 gp = fold_point(t, p, &bp);
      if (std::find(seen.begin(), seen.end(), bp) == seen.end()) seen.push_back(bp);
      for (const Vec2& d : {Vec2(step.x(), 0), Vec2(0, step.y()), Vec2(step.x(), step.y()), Vec2(step.x(), -step.y())}) {
        const Vec2 q = p + d;
        if (point_in_polygon(t.corners, q, 1e-12) < 0) continue;
        int bq = 0;
        const double ratio = (fold_point(t, q, &bq) - gp).norm() / d.norm() - 1;
        out.max_stretch = std::max(out.max_stretch, ratio);
        if (bp == bq) out.max_same_branch_error = std::max(out.max_same_branch_error, std::abs(ratio));
      }
    }
  out.branches_seen = int(seen.size());
  return out;
}

}  // namespace paperfold::testing
