// The crumpled-outline table: each crumpled-sheet truth (tests/support/crumpled_truths: a sheet folded
// again and again by mirrors, so its creases meet inside it) folded from its outline alone, by the
// default and with the polish. The outline holds only the creases' ends, so the sheet inside is the
// method's guess: the table gives how isometric it is (mean and largest relative edge error, area),
// how far from the truth it lies (two-sided, / the truth's diagonal) and whether it passes through
// itself (the truth does not).
//   build/tests/crumpled_outlines [--held-out|--tuning] [points...] [option=value...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "baselines/baselines.h"
#include "core/fold.h"
#include "core/sheet/options.h"
#include "bench/bench_options.h"
#include "support/crumpled_truths.h"

using namespace paperfold;

int main(int argc, char** argv) {
  std::vector<int> sizes;
  int only = -1;  // 0 tuning, 1 held out
  FoldOptions base;
  for (int i = 1; i < argc; ++i) {
    const int option = bench::take_option(argv[i], base);
    if (option < 0) return 2;
    if (option > 0) continue;
    if (!std::strcmp(argv[i], "--held-out")) only = 1;
    else if (!std::strcmp(argv[i], "--tuning")) only = 0;
    else sizes.push_back(std::atoi(argv[i]));
  }
  if (sizes.empty()) sizes = {64, 256};
  std::printf("| scene | folds | set | variant | n | mean edge err | max edge err | area err | surface max | crossings | ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  double worst[2] = {0, 0};
  for (const testing::CurvedTruth& t : testing::crumpled_truths()) {
    if (only >= 0 && int(t.held_out) != only) continue;
    for (int n : sizes) {
      const ExampleScene ex = testing::curved_truth_scene(t, n);
      const baselines::SheetMesh truth = baselines::truth_mesh(ex.scene, ex.truth);
      double area = 0;
      const auto& P = ex.scene.pattern;
      for (size_t i = 0; i < P.size(); ++i) area += 0.5 * (P[i].x() * P[(i + 1) % P.size()].y() - P[(i + 1) % P.size()].x() * P[i].y());
      for (const char* v : {"default", "polish"}) {
        FoldOptions o = base;
        o.polish = !std::strcmp(v, "polish");
        const FoldResult R = fold(ex.scene, o);
        if (!R.ok) {
          std::printf("| %s | %zu | %s | %s | %zu | failed: %s | | | | | |\n", t.name.c_str(), t.mirrors.size(), t.held_out ? "held out" : "tuning", v,
                      P.size(), R.errors.empty() ? "" : R.errors[0].text.c_str());
          continue;
        }
        const baselines::Measures m = baselines::measure({R.mesh.position, R.mesh.pattern, R.mesh.triangles}, truth, area, ex.truth);
        worst[o.polish] = std::max(worst[o.polish], R.stats.mean_rel_edge_error);
        std::printf("| %s | %zu | %s | %s | %zu | %.3f%% | %.2f%% | %+.3f%% | %.2f%% | %d | %.1f |\n", t.name.c_str(), t.mirrors.size(),
                    t.held_out ? "held out" : "tuning", v, P.size(), 100 * R.stats.mean_rel_edge_error, 100 * R.stats.max_rel_edge_error,
                    100 * (m.area_ratio - 1), 100 * m.distance_max, R.self_intersections, R.time_ms);
        std::fflush(stdout);
      }
    }
  }
  std::printf("\nworst mean edge error: default %.3f%%, polish %.3f%%\n", 100 * worst[0], 100 * worst[1]);
}
