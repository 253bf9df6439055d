// Sheets with holes, made from exact isometries as the other examples are: a frame folded along a
// line across its hole, a plate rolled on a cylinder around three holes, a cone's band with a
// star-shaped hole, and a cylinder with ten holes (the size the speed target names).
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/examples/examples.h"
#include "core/sheet/geometry.h"

namespace paperfold {
namespace {

// The line through o along d as a turn of the side left of it by `angle` about that line.
Vec3 turned(const Vec2& p, const Vec2& o, const Vec2& d, double angle) {
  const Vec2 r = p - o;
  const double along = r.dot(d), off = cross2(d, r);
  const Vec2 foot = o + along * d, n(-d.y(), d.x());
  if (off <= 0) return Vec3(p.x(), p.y(), 0);
  return Vec3(foot.x() + off * std::cos(angle) * n.x(), foot.y() + off * std::cos(angle) * n.y(), off * std::sin(angle));
}

// Where the line through o along d crosses the polygon's edges.
std::vector<Vec2> crossings(const std::vector<Vec2>& corners, const Vec2& o, const Vec2& d) {
  std::vector<Vec2> out;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    const double sa = cross2(d, a - o), sb = cross2(d, b - o);
    if ((sa < 0) != (sb < 0) && sa != sb) out.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  return out;
}

std::vector<Vec2> regular(const Vec2& c, double r, int sides, double turn) {
  std::vector<Vec2> out;
  for (int k = 0; k < sides; ++k) {
    const double a = turn + 2 * std::numbers::pi * k / sides;
    out.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

ExampleScene holed(const std::string& name, const std::vector<Vec2>& outline, const std::vector<std::vector<Vec2>>& holes,
                   const std::function<Vec3(const Vec2&)>& g) {
  ExampleScene ex;
  ex.truth = g;
  ex.scene.name = name;
  ex.scene.pattern = outline;
  for (const Vec2& p : outline) ex.scene.contour.push_back(g(p));
  for (const auto& h : holes) {
    Hole hole;
    hole.pattern = h;
    for (const Vec2& p : h) hole.contour.push_back(g(p));
    ex.scene.holes.push_back(std::move(hole));
  }
  return ex;
}

}  // namespace

std::vector<std::string> holed_example_names() { return {"frame-fold", "holed-cylinder", "holed-cone", "ten-holes"}; }

ExampleScene make_holed_example(const std::string& name, int n) {
  const double pi = std::numbers::pi;
  if (name == "frame-fold") {
    // A 2 x 2 frame around a square hole, folded 100 degrees along a line that crosses the hole.
    const std::vector<Vec2> outer{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, inner{{0.6, 0.6}, {1.4, 0.6}, {1.4, 1.4}, {0.6, 1.4}};
    const Vec2 o(1.0, 0.0), d = Vec2(0.25, 1).normalized();
    const auto g = [o, d, pi](const Vec2& p) { return turned(p, o, d, 100 * pi / 180); };
    return holed(name, sample_boundary(outer, crossings(outer, o, d), n),
                 {sample_boundary(inner, crossings(inner, o, d), std::max(8, n / 3))}, g);
  }
  if (name == "holed-cylinder") {
    // The 3 x 1.2 plate rolled on a cylinder of radius 0.8, around a square, a triangle and a hexagon.
    const double R = 0.8;
    const auto g = [R](const Vec2& p) { return Vec3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); };
    const int m = std::max(8, n / 6);
    return holed(name, sample_boundary({{0, 0}, {3, 0}, {3, 1.2}, {0, 1.2}}, {}, n),
                 {sample_boundary(regular({0.6, 0.6}, 0.3, 4, pi / 4), {}, m),
                  sample_boundary(regular({1.5, 0.55}, 0.3, 3, pi / 2), {}, m),
                  sample_boundary(regular({2.4, 0.6}, 0.3, 6, 0.2), {}, m)},
                 g);
  }
  if (name == "holed-cone") {
    // A band of the cone of half-angle 35 degrees (apex at the origin) with a star-shaped hole.
    const double s = std::sin(35.0 * pi / 180.0), c = std::cos(35.0 * pi / 180.0);
    const auto g = [s, c](const Vec2& p) {
      const double r = p.norm(), th = std::atan2(p.y(), p.x()) / s;
      return Vec3(r * s * std::cos(th), r * s * std::sin(th), r * c);
    };
    const double a = 0.55;
    const std::vector<Vec2> outer{{std::cos(-a), std::sin(-a)}, {2.6 * std::cos(-a), 2.6 * std::sin(-a)},
                                  {2.6 * std::cos(a), 2.6 * std::sin(a)}, {std::cos(a), std::sin(a)}};
    std::vector<Vec2> star;
    for (int k = 0; k < 10; ++k) {
      const double t = 2 * pi * k / 10;
      star.push_back(Vec2(1.8, 0.05) + (k % 2 ? 0.18 : 0.4) * Vec2(std::cos(t), std::sin(t)));
    }
    return holed(name, sample_boundary(outer, {}, n), {sample_boundary(star, {}, std::max(10, n / 3))}, g);
  }
  if (name == "ten-holes") {
    // The plate of holed-cylinder, 4 x 1.6, rolled on a radius of 1.1 around ten small holes in two rows.
    const double R = 1.1;
    const auto g = [R](const Vec2& p) { return Vec3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); };
    const int m = std::max(6, n / 25);  // ten holes of n / 25 points: 40 % of the border
    std::vector<std::vector<Vec2>> holes;
    for (int k = 0; k < 10; ++k)
      holes.push_back(sample_boundary(regular({0.4 + 0.8 * (k % 5), k < 5 ? 0.45 : 1.15}, 0.2, 3 + k % 4, 0.3 * k), {}, m));
    return holed(name, sample_boundary({{0, 0}, {4, 0}, {4, 1.6}, {0, 1.6}}, {}, std::max(n / 2, n - 10 * m)), holes, g);
  }
  throw std::invalid_argument("unknown example scene '" + name + "'");
}

}  // namespace paperfold
