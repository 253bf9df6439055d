// The curved-fold fidelity table: the curved-fold ground truths (cylinders mirrored across a plane, whose
// creases are curved in the pattern; curved-fold-steep and curved-fold-wide were held out of the
// tuning), folded by the default, with creases curved in the pattern, and with the polish. Distances
// are two-sided and sampled (CGAL AABB tree, as in the published comparison), / the truth's diagonal.
//   build/tests/curved_truths [points...]   (default: 34 48 64 96 128 194 256 386)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "baselines/baselines.h"
#include "core/examples/examples.h"
#include "core/fold.h"

using namespace paperfold;

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {34, 48, 64, 96, 128, 194, 256, 386};
  struct Variant {
    const char* label;
    void (*set)(FoldOptions&);
  };
  const Variant variants[] = {{"default", [](FoldOptions&) {}},
                              {"curved creases", [](FoldOptions& o) { o.curved_creases = true; }},
                              {"polish", [](FoldOptions& o) { o.polish = true; }}};
  std::printf("| scene | variant | n | surface max (two-sided) | surface mean | area err | rms edge err | ms |\n|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"curved-fold", "curved-fold-steep", "curved-fold-wide", "curved-fold-tilted"}) {
    std::vector<double> worst(3, 0), worst_area(3, 0);
    for (int n : sizes) {
      const ExampleScene ex = make_example(name, n);
      const baselines::SheetMesh truth = baselines::truth_mesh(ex.scene, ex.truth);
      double area = 0;
      for (size_t i = 0; i < ex.scene.pattern.size(); ++i)
        area += 0.5 * (ex.scene.pattern[i].x() * ex.scene.pattern[(i + 1) % ex.scene.pattern.size()].y() -
                       ex.scene.pattern[(i + 1) % ex.scene.pattern.size()].x() * ex.scene.pattern[i].y());
      for (int v = 0; v < 3; ++v) {
        FoldOptions o;
        variants[v].set(o);
        const FoldResult R = fold(ex.scene, o);
        if (!R.ok) continue;
        const baselines::Measures m = baselines::measure({R.mesh.position, R.mesh.pattern, R.mesh.triangles}, truth, area, ex.truth);
        worst[v] = std::max(worst[v], m.distance_max);
        worst_area[v] = std::max(worst_area[v], std::abs(m.area_ratio - 1));
        std::printf("| %s | %s | %zu | %.3f%% | %.3f%% | %+.3f%% | %.3g | %.2f |\n", name, variants[v].label, ex.scene.pattern.size(),
                    100 * m.distance_max, 100 * m.distance_mean, 100 * (m.area_ratio - 1), R.stats.rms_edge_error, R.time_ms);
      }
    }
    for (int v = 0; v < 3; ++v)
      std::printf("| %s | %s | worst | %.3f%% | | %.3f%% | | |\n", name, variants[v].label, 100 * worst[v], 100 * worst_area[v]);
  }
}
