// Sheets with cuts and scenes of several pieces, made from exact isometries as the other examples
// are: a flap cut from the border and turned up, a pop-up card whose strip between two cuts folds
// out into a step, and two sheets side by side (a folded square and a rolled plate). A cut sheet's
// truth has two values along the cut, one per lip, so its `truth` is left empty here;
// tests/core/sheet/cuts_test.cpp measures such sheets by side.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/examples/examples.h"

namespace paperfold {
namespace {

// The outline's samples without any within 1e-9 of `mouth` (a cut opens inside an edge).
std::vector<Vec2> without(std::vector<Vec2> outline, const Vec2& mouth) {
  std::erase_if(outline, [&](const Vec2& p) { return (p - mouth).norm() < 1e-9; });
  return outline;
}

// A cut along `points`, its lips placed by the truth on either side (`side(p, +1)` left of the walk,
// `side(p, -1)` right).
Cut cut_of(const std::vector<Vec2>& points, const std::function<Vec3(const Vec2&, int)>& side) {
  Cut c{points, {}, {}};
  for (const Vec2& p : points) c.left.push_back(side(p, +1)), c.right.push_back(side(p, -1));
  return c;
}

}  // namespace

std::vector<std::string> cut_example_names() { return {"slit-flap", "popup-card", "two-sheets"}; }

ExampleScene make_cut_example(const std::string& name, int n) {
  const double pi = std::numbers::pi;
  ExampleScene ex;
  ex.scene.name = name;
  if (name == "slit-flap") {
    // A unit square cut from the middle of its left edge to (0.6, 0.5); the flap above the cut turns
    // up 70 degrees about x = 0.6.
    const double t = 70 * pi / 180;
    const auto g = [t](const Vec2& p, bool flap) {
      if (flap) return Vec3(0.6 - (0.6 - p.x()) * std::cos(t), p.y(), (0.6 - p.x()) * std::sin(t));
      return Vec3(p.x(), p.y(), 0);
    };
    ex.scene.pattern = without(sample_boundary({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0.6, 1}}, n), {0, 0.5});
    for (const Vec2& p : ex.scene.pattern) ex.scene.contour.push_back(g(p, p.x() < 0.6 && p.y() > 0.5));
    std::vector<Vec2> cut;
    const int k = std::max(2, n / 16);
    for (int i = 0; i <= k; ++i) cut.emplace_back(0.6 * i / k, 0.5);
    // Walking in from the left edge, the flap is on the left.
    ex.scene.cuts.push_back(cut_of(cut, [&](const Vec2& p, int s) { return g(p, s > 0 && p.x() < 0.6); }));
    return ex;
  }
  if (name == "popup-card") {
    // A 2 x 1 card opened at 90 degrees along x = 1; the strip between the cuts at y = 0.35 and 0.65
    // (x from 0.7 to 1.3) folds out into a step 0.3 high.
    const auto g = [](const Vec2& p, bool strip) {
      if (strip) return p.x() <= 1 ? Vec3(0.7, p.y(), p.x() - 0.7) : Vec3(0.7 + (p.x() - 1), p.y(), 0.3);
      return p.x() <= 1 ? Vec3(p.x(), p.y(), 0) : Vec3(1, p.y(), p.x() - 1);
    };
    ex.scene.pattern = sample_boundary({{0, 0}, {2, 0}, {2, 1}, {0, 1}}, {{1, 0}, {1, 1}}, n);
    for (const Vec2& p : ex.scene.pattern) ex.scene.contour.push_back(g(p, false));
    for (const double y : {0.35, 0.65}) {
      const std::vector<Vec2> cut{{0.7, y}, {0.85, y}, {1.0, y}, {1.15, y}, {1.3, y}};
      // Walking along +x the strip is on the left of the lower cut, on the right of the upper one.
      ex.scene.cuts.push_back(cut_of(cut, [&](const Vec2& p, int s) { return g(p, (s > 0) == (y < 0.5)); }));
    }
    return ex;
  }
  if (name == "two-sheets") {
    // A unit square folded 120 degrees along x = 0.5, and beside it a 1.5 x 1 plate rolled on a
    // cylinder of radius 0.6.
    const double t = 120 * pi / 180;
    ex.truth = [t](const Vec2& p) {
      if (p.x() < 1.5) return p.x() <= 0.5 ? Vec3(p.x(), p.y(), 0) : Vec3(0.5 + (p.x() - 0.5) * std::cos(t), p.y(), (p.x() - 0.5) * std::sin(t));
      const double s = (p.x() - 2) / 0.6;
      return Vec3(2 + 0.6 * std::sin(s), p.y(), 0.6 * (1 - std::cos(s)));
    };
    ex.scene.pattern = sample_boundary({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0.5, 0}, {0.5, 1}}, n / 2);
    for (const Vec2& p : ex.scene.pattern) ex.scene.contour.push_back(ex.truth(p));
    Piece plate;
    plate.pattern = sample_boundary({{2, 0}, {3.5, 0}, {3.5, 1}, {2, 1}}, {}, n - n / 2);
    for (const Vec2& p : plate.pattern) plate.contour.push_back(ex.truth(p));
    ex.scene.pieces.push_back(std::move(plate));
    return ex;
  }
  throw std::invalid_argument("unknown example scene '" + name + "'");
}

}  // namespace paperfold
