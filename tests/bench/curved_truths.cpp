// The curved-fold fidelity table: every curved-fold ground truth (the examples' mirrored cylinders and
// tests/support/curved_truths: cones, generalised cylinders, a helix's tangent developable, two
// creases, tight bends), folded by the default and with the polish. Distances are two-sided and
// sampled (CGAL AABB tree, as in the published comparison), / the truth's diagonal. "crossings" are
// pairs of triangles passing through each other, the fold's against the truth's fine mesh.
//   build/tests/curved_truths [--held-out|--tuning] [--variant default|polish] [name...] [points...] [option=value...]
//   (default: every truth, both variants, 64 and 256 points; option=value sets a fold option for both)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "baselines/baselines.h"
#include "core/checks/self_intersection.h"
#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/options.h"
#include "bench/bench_options.h"
#include "support/curved_truths.h"

using namespace paperfold;

namespace {

struct Entry {
  std::string name, kind;
  bool held_out;
  std::function<ExampleScene(int)> make;
};

int truth_crossings(const ExampleScene& ex) {
  const baselines::SheetMesh t = baselines::truth_mesh(ex.scene, ex.truth, 0.02);
  FoldMesh m;
  m.position = t.position;
  m.pattern = t.pattern;
  m.triangles = t.triangles;
  return find_self_intersections(m).pairs;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  std::vector<std::string> names, variants;
  int only = -1;  // 0 tuning, 1 held out
  FoldOptions base;
  for (int i = 1; i < argc; ++i) {
    const int option = bench::take_option(argv[i], base);
    if (option < 0) return 2;
    if (option > 0) continue;
    if (!std::strcmp(argv[i], "--held-out")) only = 1;
    else if (!std::strcmp(argv[i], "--tuning")) only = 0;
    else if (!std::strcmp(argv[i], "--variant") && i + 1 < argc) variants.push_back(argv[++i]);
    else if (std::isdigit(argv[i][0])) sizes.push_back(std::atoi(argv[i]));
    else names.push_back(argv[i]);
  }
  if (sizes.empty()) sizes = {64, 256};
  if (variants.empty()) variants = {"default", "polish"};
  std::vector<Entry> entries;
  for (const char* n : {"curved-fold", "curved-fold-tilted"})
    entries.push_back({n, "cylinder (example)", false, [n](int k) { return make_example(n, k); }});
  for (const char* n : {"curved-fold-steep", "curved-fold-wide"})
    entries.push_back({n, "cylinder (example)", true, [n](int k) { return make_example(n, k); }});
  for (const testing::CurvedTruth& t : testing::curved_truths())
    entries.push_back({t.name, t.kind, t.held_out, [t](int k) { return testing::curved_truth_scene(t, k); }});

  std::printf("| scene | kind | set | variant | n | surface max (two-sided) | area err | crossings (truth) | max edge err | ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  double worst[2][2] = {{0, 0}, {0, 0}};  // [set][variant 0 default, 1 polish]
  for (const Entry& e : entries) {
    if (only >= 0 && int(e.held_out) != only) continue;
    if (!names.empty() && std::find(names.begin(), names.end(), e.name) == names.end()) continue;
    for (int n : sizes) {
      const ExampleScene ex = e.make(n);
      const baselines::SheetMesh truth = baselines::truth_mesh(ex.scene, ex.truth);
      const int truth_x = truth_crossings(ex);
      double area = 0;
      const auto& P = ex.scene.pattern;
      for (size_t i = 0; i < P.size(); ++i) area += 0.5 * (P[i].x() * P[(i + 1) % P.size()].y() - P[(i + 1) % P.size()].x() * P[i].y());
      for (const std::string& v : variants) {
        FoldOptions o = base;
        if (v == "polish") o.polish = true;
        const FoldResult R = fold(ex.scene, o);
        if (!R.ok) {
          std::printf("| %s | %s | %s | %s | %zu | failed: %s | | | | |\n", e.name.c_str(), e.kind.c_str(), e.held_out ? "held out" : "tuning",
                      v.c_str(), P.size(), R.errors.empty() ? "" : R.errors[0].text.c_str());
          continue;
        }
        const baselines::Measures m =
            baselines::measure({R.mesh.position, R.mesh.pattern, R.mesh.triangles}, truth, area, ex.truth);
        worst[e.held_out][v == "polish"] = std::max(worst[e.held_out][v == "polish"], m.distance_max);
        std::printf("| %s | %s | %s | %s | %zu | %.3f%% | %+.3f%% | %d (%d) | %.3f%% | %.2f |\n", e.name.c_str(), e.kind.c_str(),
                    e.held_out ? "held out" : "tuning", v.c_str(), P.size(), 100 * m.distance_max, 100 * (m.area_ratio - 1),
                    R.self_intersections, truth_x, 100 * R.stats.max_rel_edge_error, R.time_ms);
        std::fflush(stdout);
      }
    }
  }
  std::printf("\nworst surface max: tuning %.3f%% (polish %.3f%%), held out %.3f%% (polish %.3f%%)\n", 100 * worst[0][0],
              100 * worst[0][1], 100 * worst[1][0], 100 * worst[1][1]);
}
