// Prints the polish table of the README: the greedy fold and the polished fold of the curved truths and
// compressed examples (and the ruled ones, whose truth the polish must not move away from), with
// the rms edge error of each, their ratio, the surface distance to the exact isometry where one is
// known (with the rms the exact surface has on the greedy mesh's vertices), the largest edge error
// the pairs of triangles passing through each other (the default check is on, so the polish keeps
// clear of new ones) and the times.
//   build/tests/polish_table [--refine E] [points...] [option=value...]
//   (default: 48 128 512; E is polish_max_edge; the options apply to the polished fold)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "support/truth.h"

using namespace paperfold;

int main(int argc, char** argv) {
  std::vector<int> sizes;
  double max_edge = 0;  // --refine E: polish_max_edge
  std::vector<std::pair<const OptionField*, double>> settings;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const size_t eq = a.find('=');
    if (a == "--refine" && i + 1 < argc) max_edge = std::atof(argv[++i]);
    else if (eq != std::string::npos) {
      const OptionField* f = find_option_field(a.substr(0, eq));
      if (!f) return std::fprintf(stderr, "no option %s\n", a.c_str()), 2;
      settings.emplace_back(f, std::atof(a.c_str() + eq + 1));
    } else sizes.push_back(std::atoi(argv[i]));
  }
  if (sizes.empty()) sizes = {48, 128, 512};
  std::printf("| scene | n | verts greedy / polished | rms greedy | rms polished | ratio | rms of the truth on the greedy mesh | max edge err greedy / polished | surface max greedy / polished | area err greedy / polished | crossings greedy / polished | iterations | ms greedy / polished |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string name : {"curved-fold", "curved-fold-steep", "curved-fold-wide", "curved-fold-tilted", "compressed", "pinched-base", "cylinder", "cone", "oblique-fold", "star-cylinder"}) {
    for (int n : sizes) {
      const ExampleScene ex = make_example(name, n);
      if (name == "pinched-base" && n != sizes.front()) continue;  // eight points whatever n is
      FoldOptions o = ex.scene.settings;
      const FoldResult G = fold(ex.scene, o);
      o.polish = true;
      o.polish_max_edge = max_edge;
      for (const auto& [f, v] : settings) {
        if (f->type == OptionField::Type::Double) *f->as_double(o) = v;
        else if (f->type == OptionField::Type::Int) *f->as_int(o) = int(v);
        else *f->as_bool(o) = v != 0;
      }
      const FoldResult P = fold(ex.scene, o);
      if (!G.ok || !P.ok) {
        std::printf("| %s | %d | rejected |\n", name.c_str(), n);
        continue;
      }
      std::string dist = "n/a", floor = "n/a";
      if (ex.truth) {
        const auto dg = test_support::truth_distance(G.mesh, ex.truth), dp = test_support::truth_distance(P.mesh, ex.truth);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3f%% / %.3f%%", 100 * dg.max, 100 * dp.max);
        dist = buf;
        // The exact surface sampled at the greedy mesh's vertices: its rms is what a polish that
        // kept to the truth would reach on this mesh.
        FoldMesh on_truth = G.mesh;
        std::vector<Vec3> at;
        for (const Vec2& q : on_truth.pattern) at.push_back(ex.truth(q));
        reposition(on_truth, at, o.flat_angle_degrees);
        std::snprintf(buf, sizeof buf, "%.3g", compute_stats(on_truth).rms_edge_error);
        floor = buf;
      }
      const double ratio = P.stats.rms_edge_error > 0 ? G.stats.rms_edge_error / P.stats.rms_edge_error : 0;
      std::printf("| %s | %zu | %d / %d | %.3g | %.3g | %.1f× | %s | %.2f%% / %.2f%% | %s | %.3f%% / %.3f%% | %d / %d | %d | %.2f / %.2f |\n", name.c_str(),
                  ex.scene.pattern.size(), G.stats.vertices, P.stats.vertices, G.stats.rms_edge_error, P.stats.rms_edge_error,
                  ratio, floor.c_str(), 100 * G.stats.max_rel_edge_error, 100 * P.stats.max_rel_edge_error, dist.c_str(), 100 * (G.stats.area_ratio - 1), 100 * (P.stats.area_ratio - 1), G.self_intersections, P.self_intersections, P.polish_iterations,
                  G.time_ms, P.time_ms);
    }
  }
}
