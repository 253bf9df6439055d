#include "core/examples/examples.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/sheet/geometry.h"

namespace paperfold {

std::vector<std::string> example_names() {
  return {"flat-rigid", "oblique-fold", "accordion",  "cylinder",     "cone",      "curved-fold",
          "compressed", "pinched-base", "l-bracket", "star",        "letter-u",  "star-cylinder",
          "creased-accordion", "frame-fold", "holed-cylinder", "holed-cone", "ten-holes",
          "slit-flap", "popup-card", "two-sheets"};
}

std::vector<Vec2> sample_boundary(const std::vector<Vec2>& corners, const std::vector<Vec2>& extra, int n) {
  const int c = int(corners.size());
  double perimeter = 0;
  for (int i = 0; i < c; ++i) perimeter += (corners[(i + 1) % c] - corners[i]).norm();
  const double step = perimeter / std::max(n, c);
  std::vector<Vec2> out;
  for (int i = 0; i < c; ++i) {
    const Vec2 a = corners[i], b = corners[(i + 1) % c];
    const double len = (b - a).norm();
    std::vector<double> ts{0.0};
    int k = std::max(1, int(std::lround(len / step)));
    for (int j = 1; j < k; ++j) ts.push_back(double(j) / k);
    for (const Vec2& e : extra) {
      double t = (e - a).dot(b - a) / (len * len);
      if (t > 1e-9 && t < 1 - 1e-9 && std::abs(cross2(b - a, e - a)) < 1e-9 * len) ts.push_back(t);
    }
    std::sort(ts.begin(), ts.end());
    // Drop samples too close to a required point; keep the required ones exactly.
    std::vector<double> kept;
    for (double t : ts) {
      bool required = t == 0.0;
      for (const Vec2& e : extra)
        if (std::abs(cross2(b - a, e - a)) < 1e-9 * len && std::abs((e - a).dot(b - a) / (len * len) - t) < 1e-12)
          required = true;
      if (!kept.empty() && (t - kept.back()) * len < 0.3 * step) {
        if (required) kept.back() = t;
        continue;
      }
      kept.push_back(t);
    }
    if (!kept.empty() && (1 - kept.back()) * len < 0.3 * step && kept.size() > 1) kept.pop_back();
    for (double t : kept) out.push_back(a + t * (b - a));
  }
  return out;
}

namespace {

Scene from_truth(const std::string& name, const std::vector<Vec2>& pattern, const std::function<Vec3(const Vec2&)>& g) {
  Scene s;
  s.name = name;
  s.pattern = pattern;
  for (const Vec2& p : pattern) s.contour.push_back(g(p));
  return s;
}

// Generalised cylinder over a unit-speed profile (x -> (γ1, γ2)) given as a polyline of turn angles.
struct Profile {
  std::vector<double> knots;   // x where the direction changes
  std::vector<double> angles;  // direction after each knot (radians), angles[0] before knots[0]
  Vec2 at(double x) const {
    Vec2 p(0, 0);
    double prev = 0;
    size_t k = 0;
    for (; k < knots.size() && knots[k] < x; ++k) {
      p += (knots[k] - prev) * Vec2(std::cos(angles[k]), std::sin(angles[k]));
      prev = knots[k];
    }
    p += (x - prev) * Vec2(std::cos(angles[k]), std::sin(angles[k]));
    return p;
  }
};

// The turn of the plane's points by `angle` about the pattern line through o with direction d.
Vec3 turn_about(const Vec2& p, const Vec2& o, const Vec2& d, double angle) {
  const Vec3 q(p.x(), p.y(), 0), o3(o.x(), o.y(), 0), axis = Vec3(d.x(), d.y(), 0).normalized();
  return o3 + Eigen::AngleAxisd(angle, axis) * (q - o3);
}

Eigen::Matrix3d rotation(double ax, double ay, double az) {
  return (Eigen::AngleAxisd(az, Vec3::UnitZ()) * Eigen::AngleAxisd(ay, Vec3::UnitY()) *
          Eigen::AngleAxisd(ax, Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace

// A cylinder of radius R (axis along y) mirrored across the plane pn·x = pd: the crease is a curve in
// space and in the pattern. The pattern is [-w, w] x [-h, h]; the crease's ends on the border are
// contour points, as in any real contour of a folded sheet (otherwise a contour edge itself would
// cut across the crease).
ExampleScene mirrored_cylinder(const std::string& name, double R, Vec3 pn, double pd, double w, double h, int n) {
  ExampleScene ex;
  pn.normalize();
  auto lift = [R](const Vec2& p) { return Vec3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); };
  ex.truth = [lift, pn, pd](const Vec2& p) {
    const Vec3 q = lift(p);
    const double d = pn.dot(q) - pd;
    return d > 0 ? Vec3(q - 2 * d * pn) : q;
  };
  ex.curved = true;
  const std::vector<Vec2> corners{{-w, -h}, {w, -h}, {w, h}, {-w, h}};
  auto side = [&](const Vec2& p) { return pn.dot(lift(p)) - pd; };
  std::vector<Vec2> ends;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    const int K = 400;
    for (int k = 0; k < K; ++k) {
      double t0 = double(k) / K, t1 = double(k + 1) / K;
      if ((side(a + t0 * (b - a)) > 0) == (side(a + t1 * (b - a)) > 0)) continue;
      for (int it = 0; it < 60; ++it) {
        const double tm = 0.5 * (t0 + t1);
        ((side(a + tm * (b - a)) > 0) == (side(a + t0 * (b - a)) > 0) ? t0 : t1) = tm;
      }
      ends.push_back(a + 0.5 * (t0 + t1) * (b - a));
    }
  }
  ex.scene = from_truth(name, sample_boundary(corners, ends, n), ex.truth);
  return ex;
}

ExampleScene make_example(const std::string& name, int n) {
  ExampleScene ex;
  const double pi = std::numbers::pi;
  if (name == "flat-rigid") {
    Eigen::Matrix3d R = rotation(0.7, -0.4, 1.1);
    Vec3 t(0.3, -0.2, 0.5);
    ex.truth = [R, t](const Vec2& p) { return Vec3(R * Vec3(p.x(), p.y(), 0) + t); };
    ex.scene = from_truth(name, sample_boundary({{-1, -0.7}, {1, -0.7}, {1, 0.7}, {-1, 0.7}}, {}, n), ex.truth);
  } else if (name == "oblique-fold") {
    // Square [-1,1]^2 folded 100 degrees along the line through (-1,-0.4) and (1,0.5).
    const Vec2 a(-1, -0.4), b(1, 0.5);
    const Vec2 d = (b - a).normalized();
    const double angle = 100.0 * pi / 180.0;
    ex.truth = [a, d, angle](const Vec2& p) {
      Vec3 q(p.x(), p.y(), 0);
      if (cross2(d, p - a) <= 0) return q;
      Vec3 axis(d.x(), d.y(), 0), o(a.x(), a.y(), 0);
      return Vec3(o + Eigen::AngleAxisd(-angle, axis) * (q - o));
    };
    ex.scene = from_truth(name, sample_boundary({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, {a, b}, n), ex.truth);
  } else if (name == "accordion") {
    // Rectangle 4 x 1.5 with four parallel folds alternating mountain and valley.
    Profile prof{{0.8, 1.6, 2.4, 3.2}, {0.0, 1.0, -0.2, 1.0, 0.0}};
    ex.truth = [prof](const Vec2& p) {
      Vec2 g = prof.at(p.x());
      return Vec3(g.x(), p.y(), g.y());
    };
    std::vector<Vec2> ends;
    for (double x : prof.knots) { ends.emplace_back(x, 0); ends.emplace_back(x, 1.5); }
    ex.scene = from_truth(name, sample_boundary({{0, 0}, {4, 0}, {4, 1.5}, {0, 1.5}}, ends, n), ex.truth);
  } else if (name == "cylinder") {
    // Rectangle 3 x 1.2 wrapped on a cylinder of radius 1 (0.95 of a half turn).
    const double R = 1.0;
    ex.truth = [R](const Vec2& p) { return Vec3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); };
    ex.scene = from_truth(name, sample_boundary({{0, 0}, {3, 0}, {3, 1.2}, {0, 1.2}}, {}, n), ex.truth);
  } else if (name == "cone") {
    // Trapezoid between rulings of a cone (half-angle 35 degrees), apex at the pattern origin.
    const double s = std::sin(35.0 * pi / 180.0), c = std::cos(35.0 * pi / 180.0);
    ex.truth = [s, c](const Vec2& p) {
      double r = p.norm(), th = std::atan2(p.y(), p.x()) / s;
      return Vec3(r * s * std::cos(th), r * s * std::sin(th), r * c);
    };
    const double a = 0.55;
    std::vector<Vec2> corners{{std::cos(-a), std::sin(-a)},
                              {2.6 * std::cos(-a), 2.6 * std::sin(-a)},
                              {2.6 * std::cos(a), 2.6 * std::sin(a)},
                              {std::cos(a), std::sin(a)}};
    ex.scene = from_truth(name, sample_boundary(corners, {}, n), ex.truth);
  } else if (name == "curved-fold") {
    // A cylinder mirrored across an oblique plane: the crease is a curve in space and in the pattern.
    ex = mirrored_cylinder(name, 1.2, Vec3(0.25, -0.35, 1.0), 0.55, 1.6, 1.0, n);
  } else if (name == "curved-fold-steep") {
    // Held out of the tuning: a tighter cylinder, a steeper plane, a longer sheet.
    ex = mirrored_cylinder(name, 0.9, Vec3(0.5, -0.2, 1.0), 0.45, 1.8, 0.8, n);
  } else if (name == "curved-fold-wide") {
    // Held out of the tuning: a wide cylinder and a nearly axial plane (a long, gentle crease).
    ex = mirrored_cylinder(name, 2.0, Vec3(0.1, 0.45, 1.0), 0.5, 1.5, 1.2, n);
  } else if (name == "curved-fold-tilted") {
    // Added after the sharp-crease step was tuned, to check it on a scene it never saw: a plane
    // tilted the other way, a middle radius, a squarer sheet.
    ex = mirrored_cylinder(name, 1.5, Vec3(-0.3, 0.25, 1.0), 0.6, 1.4, 1.1, n);
  } else if (name == "compressed") {
    // A square whose bottom edge is pushed to 60 % of its length and lifted: the sheet must buckle.
    auto pattern = sample_boundary({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {}, n);
    Scene s;
    s.name = name;
    s.pattern = pattern;
    const double lift = 0.5, h = std::sqrt(4.0 - 0.16 - lift * lift);  // sides keep length 2
    for (const Vec2& p : pattern) {
      double u = p.x() / 2, v = p.y() / 2;
      double x = (1 - v) * (0.4 + 1.2 * u) + v * (2 * u);
      s.contour.emplace_back(x, h * v, (1 - v) * lift);
    }
    ex.scene = s;
  } else if (name == "pinched-base") {
    // An origami-like base: a square's corners pulled up and in; the border across is far shorter.
    std::vector<Vec2> pattern{{-1, -1}, {0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}};
    const double z = std::sqrt(0.375);
    Scene s;
    s.name = name;
    s.pattern = pattern;
    for (const Vec2& p : pattern) {
      bool corner = std::abs(p.x()) == 1 && std::abs(p.y()) == 1;
      s.contour.push_back(corner ? Vec3(0.25 * p.x(), 0.25 * p.y(), z) : Vec3(p.x(), p.y(), 0));
    }
    ex.scene = s;
  } else if (name == "l-bracket") {
    // An L-shaped sheet (a concave corner) with one fold across each arm: the horizontal arm's end
    // turned up 90 degrees, the vertical arm's end turned down 60.
    const double rad = pi / 180.0;
    ex.truth = [rad](const Vec2& p) {
      if (p.x() > 1.4) return turn_about(p, {1.4, 0}, {0, 1}, -90 * rad);
      if (p.y() > 1.4) return turn_about(p, {0, 1.4}, {1, 0}, -60 * rad);
      return Vec3(p.x(), p.y(), 0);
    };
    ex.scene = from_truth(name, sample_boundary({{0, 0}, {2, 0}, {2, 0.8}, {0.8, 0.8}, {0.8, 2}, {0, 2}},
                                                {{1.4, 0}, {1.4, 0.8}, {0, 1.4}, {0.8, 1.4}}, n),
                          ex.truth);
  } else if (name == "star") {
    // A five-pointed star whose points are turned up 50 degrees about the sides of its inner pentagon
    // (the creases meet at the concave corners).
    std::vector<Vec2> corners, inner;
    for (int k = 0; k < 5; ++k) {
      const double a = pi / 2 + 2 * pi * k / 5, b = a + pi / 5;
      corners.emplace_back(std::cos(a), std::sin(a));
      corners.emplace_back(0.45 * std::cos(b), 0.45 * std::sin(b));
      inner.emplace_back(0.45 * std::cos(b), 0.45 * std::sin(b));
    }
    ex.truth = [inner, pi](const Vec2& p) {
      for (int k = 0; k < 5; ++k) {
        const Vec2 o = inner[(k + 4) % 5], d = inner[k] - o;
        if (cross2(d, p - o) < 0) return turn_about(p, o, d, -50 * pi / 180);
      }
      return Vec3(p.x(), p.y(), 0);
    };
    ex.scene = from_truth(name, sample_boundary(corners, {}, n), ex.truth);
  } else if (name == "creased-accordion") {
    // The accordion with its four creases prescribed (assignment and angle) and two anchors on its
    // panels: the fields of a crease pattern, folding to the same sheet.
    ex = make_example("accordion", n);
    ex.scene.name = name;
    const double turn[4] = {1.0, 1.2, 1.2, 1.0};  // radians, from the accordion's profile
    const char assignment[4] = {'V', 'M', 'V', 'M'};
    for (int k = 0; k < 4; ++k) {
      const double x = 0.8 * (k + 1);
      ex.scene.creases.push_back({{{x, 0}, {x, 1.5}}, assignment[k], turn[k] * 180 / pi});
    }
    for (const Vec2& p : {Vec2(0.4, 0.75), Vec2(2.0, 0.75)}) ex.scene.anchors.push_back({p, ex.truth(p)});
  } else if (name == "star-cylinder") {
    // The star (points 1.5 from its centre) rolled on a cylinder of radius 0.8: a curved non-convex
    // sheet whose rulings are cut by the notches between its points.
    std::vector<Vec2> corners;
    for (int k = 0; k < 5; ++k) {
      const double a = pi / 2 + 2 * pi * k / 5, b = a + pi / 5;
      corners.emplace_back(1.5 * std::cos(a), 1.5 * std::sin(a));
      corners.emplace_back(0.675 * std::cos(b), 0.675 * std::sin(b));
    }
    const double R = 0.8;
    ex.truth = [R](const Vec2& p) { return Vec3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); };
    ex.scene = from_truth(name, sample_boundary(corners, {}, n), ex.truth);
  } else if (name == "letter-u") {
    // A U-shaped sheet whose arms are folded along one line across the notch between them, the left
    // arm's end up 70 degrees and the right one's down: the chord across the notch is exact but off the
    // sheet, and the arms' tips end farther apart than in the pattern.
    const double rad = pi / 180.0;
    ex.truth = [rad](const Vec2& p) {
      if (p.y() > 1.5) return turn_about(p, {0, 1.5}, {1, 0}, (p.x() < 1.5 ? 70 : -70) * rad);
      return Vec3(p.x(), p.y(), 0);
    };
    ex.scene = from_truth(name,
                          sample_boundary({{0, 0}, {3, 0}, {3, 2.2}, {2, 2.2}, {2, 0.8}, {1, 0.8}, {1, 2.2}, {0, 2.2}},
                                          {{0, 1.5}, {1, 1.5}, {2, 1.5}, {3, 1.5}}, n),
                          ex.truth);
  } else {
    const std::vector<std::string> holed = holed_example_names();
    if (std::find(holed.begin(), holed.end(), name) != holed.end()) return make_holed_example(name, n);
    return make_cut_example(name, n);  // throws for an unknown name
  }
  return ex;
}

std::vector<std::string> animated_example_names() { return {"opening-fold", "rolling-cylinder", "opening-accordion"}; }

AnimatedExample make_animated_example(const std::string& name, int n) {
  const double pi = std::numbers::pi;
  AnimatedExample ex;
  std::vector<double> times;
  std::vector<Vec2> pattern;
  if (name == "opening-fold") {
    // The square folded along the line through (-1,-0.4) and (1,0.5): 0°, 70°, 150° at 0, 0.5, 1 s.
    const Vec2 a(-1, -0.4), b(1, 0.5), d = (b - a).normalized();
    for (double deg : {0.0, 70.0, 150.0})
      ex.truths.push_back([a, d, angle = deg * pi / 180](const Vec2& p) {
        if (cross2(d, p - a) <= 0) return Vec3(p.x(), p.y(), 0);
        return turn_about(p, a, d, -angle);
      });
    times = {0, 0.5, 1};
    pattern = sample_boundary({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, {a, b}, n);
  } else if (name == "rolling-cylinder") {
    // The 3 x 1.2 rectangle on cylinders of radius 3, 1.5 and 1 (nearly flat to 0.95 of a half turn).
    for (double R : {3.0, 1.5, 1.0})
      ex.truths.push_back([R](const Vec2& p) { return Vec3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); });
    times = {0, 1, 2};
    pattern = sample_boundary({{0, 0}, {3, 0}, {3, 1.2}, {0, 1.2}}, {}, n);
  } else if (name == "opening-accordion") {
    // Four parallel folds, alternately ±40° then ±80°: the strip closing, from flat.
    std::vector<Vec2> crease_ends;
    for (int k = 1; k <= 4; ++k) crease_ends.push_back({0.6 * k, 0}), crease_ends.push_back({0.6 * k, 1});
    for (double deg : {0.0, 40.0, 80.0})
      ex.truths.push_back([angle = deg * pi / 180](const Vec2& p) {
        Profile prof;
        for (int k = 1; k <= 4; ++k) prof.knots.push_back(0.6 * k);
        prof.angles = {0, angle, 0, angle, 0};
        const Vec2 q = prof.at(p.x());
        return Vec3(q.x(), p.y(), q.y());
      });
    times = {0, 1, 2};
    pattern = sample_boundary({{0, 0}, {3, 0}, {3, 1}, {0, 1}}, crease_ends, n);
  } else {
    throw std::invalid_argument("unknown animated example '" + name + "'");
  }
  ex.scene = from_truth(name, pattern, ex.truths[0]);
  for (size_t k = 0; k < times.size(); ++k) {
    Keyframe key{times[k], {}};
    for (const Vec2& p : pattern) key.contour.push_back(ex.truths[k](p));
    ex.scene.keyframes.push_back(std::move(key));
  }
  return ex;
}

}  // namespace paperfold
