// The crease-pattern solver on its truths and on crease-pattern files: for each, at fold amounts 1
// and 0.5, whether it converged and stayed rigid, the crease angles' rms error, the largest edge
// error of the folded mesh, the distance to the rigid truth (after the best rigid motion) and the
// time. Files are FOLD or SVG crease patterns given on the command line.
// Usage: crease_table [--amounts 1,0.5] [FILE ...]
#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/creases/crease_pattern.h"
#include "core/fold.h"
#include "io/mesh_formats.h"
#include "support/crease_truths.h"

using namespace paperfold;
using paperfold::testing::CreaseTruth;

namespace {

double truth_distance(const CreaseTruth& T, const CreasePatternFold& F) {
  if (T.points.empty()) return -1;
  Eigen::Matrix3Xd a(3, T.points.size()), b(3, T.points.size());
  for (size_t i = 0; i < T.points.size(); ++i) {
    int best = 0;
    double d = 1e300;
    for (size_t v = 0; v < F.sheet.pattern.size(); ++v)
      if ((F.sheet.pattern[v] - T.points[i]).norm() < d) d = (F.sheet.pattern[v] - T.points[i]).norm(), best = int(v);
    a.col(i) = F.state.position[best];
    b.col(i) = T.folded[i];
  }
  const Eigen::Matrix4d M = Eigen::umeyama(a, b, false);
  Eigen::AlignedBox2d box;
  for (const Vec2& p : T.scene.pattern) box.extend(p);
  double worst = 0;
  for (size_t i = 0; i < T.points.size(); ++i)
    worst = std::max(worst, (M.topLeftCorner<3, 3>() * a.col(i) + M.topRightCorner<3, 1>() - b.col(i)).norm());
  return worst / box.diagonal().norm();
}

void row(const std::string& name, const Scene& scene, const CreaseTruth* truth, double amount) {
  FoldOptions o = scene.settings;
  o.fold_amount = amount;
  const CreasePatternFold F = fold_crease_pattern(scene, o);
  const auto t0 = std::chrono::steady_clock::now();
  const FoldResult R = fold(scene, o);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!F.errors.empty() || !R.ok) {
    std::printf("| %-28s | %4.2f | refused: %s |\n", name.c_str(), amount,
                (F.errors.empty() ? (R.errors.empty() ? "?" : R.errors[0].text) : F.errors[0].text).c_str());
    return;
  }
  const double d = truth ? truth_distance(*truth, F) : -1;
  char dist[32] = "n/a";
  if (d >= 0) std::snprintf(dist, sizeof dist, "%.2e", d);
  std::printf("| %-28s | %4.2f | %5zu | %5d | %-3s | %-3s | %7.3f | %5.2f..%5.2f | %7.4f | %9.2e | %8.2e | %-9s | %7.1f | %7.1f |\n",
              name.c_str(), amount, F.sheet.pattern.size(), F.sheet.driven, F.report.converged ? "yes" : "no",
              F.report.rigid ? "yes" : "no", F.report.crease_angle_rms_error, F.report.crease_turn_min,
              F.report.crease_turn_max, F.report.facet_bending_max, F.report.max_edge_error,
              R.stats.max_rel_edge_error, dist, F.report.time_ms, ms);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> amounts{1.0, 0.5};
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--amounts") == 0 && i + 1 < argc) {
      amounts.clear();
      std::stringstream s(argv[++i]);
      for (std::string t; std::getline(s, t, ',');) amounts.push_back(std::stod(t));
    } else {
      files.push_back(argv[i]);
    }
  }
  std::printf("| pattern | amount | points | driven | converged | rigid | crease rms err (deg) | turn min..max | facet bend max (deg) | solver edge err | mesh edge err | from truth | solve ms | fold ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::pair<std::string, CreaseTruth>> truths = {
      {"miura 4x4 (15, 40)", paperfold::testing::miura_truth(4, 4, 1.0, 1.0, 15, 40)},
      {"miura 6x3 (25, 60)", paperfold::testing::miura_truth(6, 3, 1.0, 1.3, 25, 60)},
      {"miura 20x20 (20, 50)", paperfold::testing::miura_truth(20, 20, 1.0, 1.0, 20, 50)},
      {"miura 8x5 (35, 30) held out", paperfold::testing::miura_truth(8, 5, 1.2, 0.7, 35, 30)},
      {"degree 4", paperfold::testing::vertex_truth({0.1, -0.05}, {0, 70, 170, 280}, {0.9}, {-0.9, 0.9, 0.9})},
      {"degree 4 held out", paperfold::testing::vertex_truth({-0.2, 0.1}, {20, 110, 215, 300}, {-1.2}, {1.2, -1.2, -1.2})},
      {"degree 6", paperfold::testing::vertex_truth({0, 0}, {10, 70, 145, 200, 255, 310}, {0.5, 0.4}, {0.3, -0.3, 0.3, -0.3})},
      {"degree 6 held out", paperfold::testing::vertex_truth({0.15, 0.2}, {0, 50, 120, 185, 240, 290}, {-0.5, -0.1}, {0.3, -0.3, 0.3, -0.3})},
  };
  for (const auto& [name, T] : truths)
    for (double a : amounts) row(name, T.scene, &T, a);
  for (const std::string& f : files) {
    const io::SceneLoad L = io::load_any_scene(f);
    if (!L.ok()) {
      std::printf("| %-28s | refused: %s |\n", f.c_str(), L.errors[0].text.c_str());
      continue;
    }
    const std::string base = f.substr(f.find_last_of('/') + 1);
    for (double a : amounts) row(base, *L.scene, nullptr, a);
  }
  return 0;
}
