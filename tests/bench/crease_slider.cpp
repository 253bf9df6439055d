// The studio's fold-amount slider on real crease patterns: each file is folded to a start amount,
// then moved in slider steps of 0.02 (each a full fold warm-started from the step before, as the
// studio's worker does it), and the median step is printed with the file's crease count and the
// median time the crease solver took of it.
//
// Usage: build/tests/crease_slider [--from A] [--steps N] FILE...   (.svg, .fold or scene .json)
// e.g.   build/tests/crease_slider /tmp/os-examples/*.svg
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/fold.h"
#include "io/mesh_formats.h"

using namespace paperfold;

int main(int argc, char** argv) {
  double from = 0.5;
  int steps = 10;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--from" && i + 1 < argc) from = std::atof(argv[++i]);
    else if (a == "--steps" && i + 1 < argc) steps = std::atoi(argv[++i]);
    else files.push_back(a);
  }
  std::printf("| file | crease edges | median step ms | of it solving | iterations | worst step ms | converged steps |\n|---|---|---|---|---|---|---|\n");
  for (const std::string& f : files) {
    const io::SceneLoad L = io::load_any_scene(f);
    const std::string name = f.substr(f.find_last_of('/') + 1);
    if (!L.ok()) {
      std::printf("| %s | refused: %s | | | | | |\n", name.c_str(), L.errors.empty() ? "?" : L.errors[0].code.c_str());
      continue;
    }
    FoldOptions o = L.scene->settings;
    o.fold_amount = from;
    o.check_self_intersections = false;  // the studio checks after release, not per slider frame
    FoldResult R = fold(*L.scene, o);
    if (!R.ok || !R.crease_pattern.solved) {
      std::printf("| %s | not solved | | | | | |\n", name.c_str());
      continue;
    }
    std::vector<double> ms, solve_ms, iterations;
    int converged = 0;
    for (int k = 1; k <= steps; ++k) {
      o.fold_amount = std::min(1.0, from + 0.02 * k);
      const CreaseState warm = R.crease_pattern.state;
      const auto t0 = std::chrono::steady_clock::now();
      R = fold(*L.scene, o, &warm);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      converged += R.crease_pattern.report.converged;
      solve_ms.push_back(R.crease_pattern.report.time_ms);
      iterations.push_back(R.crease_pattern.report.iterations);
    }
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    std::sort(solve_ms.begin(), solve_ms.end());
    std::sort(iterations.begin(), iterations.end());
    std::printf("| %s | %d | %.1f | %.1f | %.0f | %.1f | %d of %d |\n", name.c_str(), R.prescribed_creases,
                sorted[sorted.size() / 2], solve_ms[solve_ms.size() / 2], iterations[iterations.size() / 2], sorted.back(),
                converged, steps);
  }
}
