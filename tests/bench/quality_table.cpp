// Prints the quality table of the README: every example scene folded with the defaults, and the
// curved-fold scenes also with cubics only and with straight folds only, against their exact isometry where one is known.
//   build/tests/quality_table [points]
#include <cstdio>
#include <cstdlib>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "support/truth.h"

using namespace paperfold;

static void row(const std::string& label, const ExampleScene& ex, const FoldOptions& o) {
  FoldResult R = fold(ex.scene, o);
  if (!R.ok) {
    std::printf("| %-26s | rejected: %s |\n", label.c_str(), R.errors[0].text.c_str());
    return;
  }
  std::string dist = "n/a";
  if (ex.truth) {
    auto d = test_support::truth_distance(R.mesh, ex.truth);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f%% / %.3f%%", 100 * d.max, 100 * d.mean);
    dist = buf;
  }
  std::printf("| %-26s | %4zu | %5d | %5d | %3d / %3d / %3d / %3d | %2d | %8.4f%% | %8.3f%% | %7.3f%% | %-20s | %8.2f |\n",
              label.c_str(), ex.scene.pattern.size(), R.stats.vertices, R.stats.triangles, R.straight_folds,
              R.curved_folds, R.kinked_folds, R.curved_creases, R.depth, 100 * R.stats.mean_rel_edge_error, 100 * R.stats.max_rel_edge_error,
              100 * (R.stats.area_ratio - 1), dist.c_str(), R.time_ms);
}

int main(int argc, char** argv) {
  int n = argc > 1 ? std::atoi(argv[1]) : 48;
  std::printf("| scene | n | verts | tris | straight / curved / kinked / curved in 2D | depth | mean rel err | max rel err | area err | surface dist max / mean | ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& name : example_names()) {
    ExampleScene ex = make_example(name, n);
    FoldOptions o = ex.scene.settings;
    row(name, ex, o);
    if (ex.curved || name == "compressed" || name == "pinched-base") {
      FoldOptions cubic = o, straight = o;
      // The paper's method: straight folds and cubics only, its pieces triangulated Delaunay.
      cubic.kinked_folds = cubic.sharp_creases = cubic.min_error_leaves = false;
      row(name + " (cubic only)", ex, cubic);
      straight.curved_folds = straight.kinked_folds = straight.sharp_creases = straight.min_error_leaves = false;
      row(name + " (straight only)", ex, straight);
    }
  }
}
