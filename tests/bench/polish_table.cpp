// Prints the polish table of the README: the greedy fold and the polished fold of the curved and
// compressed examples (and the ruled ones, whose truth the polish must not move away from), with
// the rms edge error of each, their ratio, the surface distance to the exact isometry where one is
// known, and the times.
//   build/tests/polish_table [--refine E] [points...]   (default: 48 128 512; E is polish_max_edge)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/examples.h"
#include "core/fold.h"
#include "support/truth.h"

using namespace paperfold;

int main(int argc, char** argv) {
  std::vector<int> sizes;
  double max_edge = 0;  // --refine E: polish_max_edge
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--refine" && i + 1 < argc) max_edge = std::atof(argv[++i]);
    else sizes.push_back(std::atoi(argv[i]));
  }
  if (sizes.empty()) sizes = {48, 128, 512};
  std::printf("| scene | n | verts greedy / polished | rms greedy | rms polished | ratio | surface max greedy / polished | area err greedy / polished | iterations | ms greedy / polished |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string name : {"curved-fold", "compressed", "pinched-base", "cylinder", "cone", "oblique-fold", "star-cylinder"}) {
    for (int n : sizes) {
      const ExampleScene ex = make_example(name, n);
      if (name == "pinched-base" && n != sizes.front()) continue;  // eight points whatever n is
      FoldOptions o = ex.scene.settings;
      o.check_self_intersections = false;
      const FoldResult G = fold(ex.scene, o);
      o.polish = true;
      o.polish_max_edge = max_edge;
      const FoldResult P = fold(ex.scene, o);
      if (!G.ok || !P.ok) {
        std::printf("| %s | %d | rejected |\n", name.c_str(), n);
        continue;
      }
      std::string dist = "n/a";
      if (ex.truth) {
        const auto dg = test_support::truth_distance(G.mesh, ex.truth), dp = test_support::truth_distance(P.mesh, ex.truth);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3f%% / %.3f%%", 100 * dg.max, 100 * dp.max);
        dist = buf;
      }
      const double ratio = P.stats.rms_edge_error > 0 ? G.stats.rms_edge_error / P.stats.rms_edge_error : 0;
      std::printf("| %s | %zu | %d / %d | %.3g | %.3g | %.1f× | %s | %.3f%% / %.3f%% | %d | %.2f / %.2f |\n", name.c_str(),
                  ex.scene.pattern.size(), G.stats.vertices, P.stats.vertices, G.stats.rms_edge_error, P.stats.rms_edge_error,
                  ratio, dist.c_str(), 100 * (G.stats.area_ratio - 1), 100 * (P.stats.area_ratio - 1), P.polish_iterations,
                  G.time_ms, P.time_ms);
    }
  }
}
