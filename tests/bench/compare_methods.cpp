// Writes the published comparison: paperfold against CGAL hole filling and a stiff mass-spring sheet,
// in one run on the same ground-truth contours; the Markdown, its data and gnuplot's PNG plots.
//   build/tests/compare_methods [OUT_DIR]   (default: tests/bench/comparison in the source tree)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "baselines/baselines.h"
#include "core/examples/examples.h"
#include "core/fold.h"

using namespace paperfold;
using baselines::Measures;
using baselines::SheetMesh;

namespace {

constexpr double kBudgetSeconds = 5;  // a method that took longer at size n is not run at 2n

struct Run {
  bool ok = false;
  double ms = 0;  // median wall time
  int reps = 0, vertices = 0, triangles = 0;
  Measures m;
  std::string note;
  SheetMesh mesh;  // the last run's
};

// Runs `make` until 5 repetitions or 2 s (at least once); the median wall time and the last mesh.
Run timed(const std::function<SheetMesh()>& make) {
  Run r;
  std::vector<double> ms;
  SheetMesh mesh;
  double total = 0;
  while (ms.size() < 5 && (ms.empty() || total < 2000)) {
    const auto t0 = std::chrono::steady_clock::now();
    mesh = make();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    total += ms.back();
  }
  std::sort(ms.begin(), ms.end());
  r.ms = ms[ms.size() / 2];
  r.reps = int(ms.size());
  r.ok = !mesh.triangles.empty();
  r.vertices = int(mesh.position.size());
  r.triangles = int(mesh.triangles.size());
  r.mesh = std::move(mesh);
  return r;
}

SheetMesh as_sheet(const FoldMesh& m) { return {m.position, m.pattern, m.triangles}; }

// The fold alone: like the other methods, without the self-intersection check (fold()'s default).
SheetMesh paperfold_sheet(const Scene& s, FoldOptions o) {
  o.check_self_intersections = false;
  FoldResult R = fold(s, o);
  return R.ok ? as_sheet(R.mesh) : SheetMesh{};
}

const char* kMethods[3] = {"paperfold", "hole filling", "spring sheet"};

// All three methods on one scene; `skip[k]` leaves method k out (over budget at a smaller size).
std::vector<Run> run_all(const ExampleScene& ex, const SheetMesh& truth, const bool skip[3]) {
  const Scene& s = ex.scene;
  const double area = std::abs(signed_area(s.pattern));
  std::vector<Run> runs(3);
  std::function<SheetMesh()> makers[3] = {
      [&] { return paperfold_sheet(s, s.settings); },
      [&] { return baselines::fill_hole(s); },
      [&] {
        baselines::SpringStats st;
        SheetMesh m = baselines::spring_sheet(s, {}, &st);
        runs[2].note = std::to_string(st.iterations) + (st.converged ? " Newton steps" : " Newton steps, not converged");
        return m;
      }};
  for (int k = 0; k < 3; ++k) {
    if (skip[k]) {
      runs[k].note = "not run (over " + std::to_string(int(kBudgetSeconds)) + " s at the size before)";
      continue;
    }
    Run r = timed(makers[k]);
    r.note = runs[k].note;
    if (r.ok) {
      r.m = baselines::measure(r.mesh, truth, area, ex.truth);
    } else if (r.note.empty()) {
      r.note = "no mesh";
    }
    runs[k] = r;
  }
  return runs;
}

std::string pct(double v, int digits = 3) {
  if (v < 0) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f %%", digits, 100 * v);
  return b;
}

std::string num(double v, const char* fmt = "%.2f") {
  char b[32];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : std::filesystem::path(PAPERFOLD_SOURCE_DIR) / "tests/bench/comparison";
  std::filesystem::create_directories(out);
  std::ostringstream md;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  md << "# paperfold against hole filling and a spring sheet\n\n"
     << "Written by `build/tests/compare_methods` (" << date << ", one run on " << std::thread::hardware_concurrency()
     << " cores, Release build). Every method gets the same contour of a ground-truth folded sheet, an exact isometry "
        "of the pattern (`core/examples`).\n\n"
     << "- **paperfold**: `fold()` with the scene's settings (the defaults), without its self-intersection check "
        "(`check_self_intersections = false`; the other methods check nothing either). The check costs 0.35 ms on the "
        "1,024-point cylinder and much more on strongly compressed sheets: see the README's speed table.\n"
     << "- **hole filling**: CGAL's `triangulate_hole_polyline`, `refine` and `fair` — the steps of "
        "`triangulate_refine_and_fair_hole`, run on the contour alone (there is no mesh around it).\n"
     << "- **spring sheet**: the pattern meshed by CGAL's Delaunay mesher (edges up to two contour spacings long), stretch springs on "
        "every edge and bending springs across every edge (stiffness 10⁻³ of stretch, flat rest length), the border "
        "pinned to the contour, relaxed by Newton's method (Eigen's sparse LDLT) from a harmonic start until the "
        "gradient vanishes.\n\n"
     << "Measures: time is the median wall time of up to 5 runs (the whole call: validation, meshing, solving). Area is "
        "the 3D area over the pattern's. Edge error is |L − L̄| / L̄ over mesh edges, for the methods with pattern "
        "coordinates. Distance is two-sided: samples on each mesh to the other (CGAL AABB tree), max and mean, as a "
        "share of the true sheet's bounding-box diagonal. From the true sheet the samples are exact (the isometry at "
        "pattern points); towards it they meet the true sheet meshed with edges of at most 0.25 % of the pattern's "
        "diagonal, whose chords cut a crease's corner by up to about 0.2 %: distances below that are at the "
        "measure's resolution.\n\n";

  // 1. The scenes at 128 contour points.
  const std::vector<std::string> scenes = {"oblique-fold", "accordion", "cylinder", "cone", "curved-fold", "star-cylinder"};
  md << "## Quality and time at about 128 contour points\n\n"
     << "| scene | method | ms | vertices | area ratio | edge error mean / max | distance max / mean | note |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  std::ofstream dist_dat(out / "distance.dat");
  dist_dat << "# scene paperfold hole_filling spring_sheet (two-sided max distance, % of diagonal)\n";
  std::map<std::string, std::vector<Run>> at128;
  for (const auto& name : scenes) {
    ExampleScene ex = make_example(name, 128);
    const SheetMesh truth = baselines::truth_mesh(ex.scene, ex.truth);
    const bool none[3] = {false, false, false};
    auto runs = run_all(ex, truth, none);
    at128[name] = runs;
    dist_dat << name;
    for (int k = 0; k < 3; ++k) {
      const Run& r = runs[k];
      md << "| " << name << " (" << ex.scene.pattern.size() << ") | " << kMethods[k] << " | "
         << (r.ok ? num(r.ms) : "–") << " | " << r.vertices << " | " << (r.ok ? num(r.m.area_ratio, "%.4f") : "–")
         << " | " << pct(r.m.mean_edge_error) << " / " << pct(r.m.max_edge_error) << " | " << pct(r.m.distance_max, 2)
         << " / " << pct(r.m.distance_mean, 2) << " | " << r.note << " |\n";
      dist_dat << " " << (r.ok ? 100 * r.m.distance_max : 0);
    }
    dist_dat << "\n";
    std::fprintf(stderr, "compare_methods: %s done\n", name.c_str());
  }
  dist_dat.close();
  md << "\n![two-sided distance to the true sheet](distance.png)\n\n";
  // Speed-up of paperfold per scene.
  md << "paperfold's speed-up, median time of the other method ÷ paperfold's:\n\n| scene | over hole filling | over spring sheet |\n|---|---|---|\n";
  for (const auto& name : scenes) {
    const auto& r = at128[name];
    md << "| " << name << " | " << (r[1].ok ? num(r[1].ms / r[0].ms, "%.0f×") : "–") << " | "
       << (r[2].ok ? num(r[2].ms / r[0].ms, "%.0f×") : "–") << " |\n";
  }

  // 2. Scaling on the cylinder, and paperfold alone on a non-convex and a curved sheet of the same size.
  md << "\n## Scaling: from 128 to 50,000 contour points\n\n"
     << "The three methods on the cylinder; beside them paperfold alone on the star rolled on a cylinder (non-convex) "
        "and on the curved fold, with the contour point limit raised (`max_points = 200000`). A method that took over "
     << int(kBudgetSeconds) << " s at one size is not run at the next.\n\n"
     << "| points | paperfold ms | hole filling ms | spring sheet ms | paperfold distance max | spring sheet distance max "
        "| star-cylinder ms | ÷ cylinder | curved fold ms |\n|---|---|---|---|---|---|---|---|---|\n";
  std::ofstream scale_dat(out / "scaling.dat");
  scale_dat << "# points paperfold_ms hole_filling_ms spring_sheet_ms star_cylinder_ms curved_fold_ms (nan: not run)\n";
  bool skip[3] = {false, false, false};
  const auto alone = [](const std::string& name, int n) {
    ExampleScene ex = make_example(name, n);
    FoldOptions o = ex.scene.settings;
    o.max_points = 200000;
    return timed([&] { return paperfold_sheet(ex.scene, o); });
  };
  for (int n : {128, 256, 512, 1024, 2048, 4096, 8192, 16384, 50000}) {
    ExampleScene ex = make_example("cylinder", n);
    ex.scene.settings.max_points = 200000;
    const SheetMesh truth = baselines::truth_mesh(ex.scene, ex.truth);
    auto runs = run_all(ex, truth, skip);
    scale_dat << ex.scene.pattern.size();
    md << "| " << ex.scene.pattern.size();
    for (int k = 0; k < 3; ++k) {
      const bool ran = !skip[k] && runs[k].ok;
      scale_dat << " " << (ran ? num(runs[k].ms, "%.3f") : "nan");
      md << " | " << (ran ? num(runs[k].ms) : "–");
      if (!skip[k] && runs[k].ms > 1000 * kBudgetSeconds) skip[k] = true;
    }
    md << " | " << pct(runs[0].m.distance_max, 4) << " | " << (runs[2].ok ? pct(runs[2].m.distance_max, 3) : "–");
    const Run star = alone("star-cylinder", n), curved = alone("curved-fold", n);
    scale_dat << " " << (star.ok ? num(star.ms, "%.3f") : "nan") << " " << (curved.ok ? num(curved.ms, "%.3f") : "nan") << "\n";
    md << " | " << (star.ok ? num(star.ms) : "–") << " | " << (star.ok ? num(star.ms / runs[0].ms, "%.2f×") : "–")
       << " | " << (curved.ok ? num(curved.ms) : "–") << " |\n";
    std::fprintf(stderr, "compare_methods: %d points done\n", n);
  }
  scale_dat.close();
  md << "\n![time against contour points](scaling.png)\n\n";

  // 3. The cost of bent folds.
  md << "## The cost of curved folds\n\n"
     << "paperfold with its bent folds (cubic, kinked and sharp creases curved in the pattern, with bent "
        "pieces triangulated by least edge error: the defaults) against straight folds only (`curved_folds = "
        "kinked_folds = sharp_creases = min_error_leaves = false`). The paper reports curved folds about 10× "
        "slower.\n\n"
     << "| scene | points | straight only ms | with curved ms | ratio | straight only distance max | with curved distance max |\n|---|---|---|---|---|---|---|\n";
  for (const std::string name : {"curved-fold", "cone", "compressed", "pinched-base"}) {
    size_t previous_points = 0;
    for (int n : {128, 512}) {
      ExampleScene ex = make_example(name, n);
      if (ex.scene.pattern.size() == previous_points) continue;  // a fixed outline (pinched-base has 8 points)
      previous_points = ex.scene.pattern.size();
      FoldOptions straight = ex.scene.settings, curved = ex.scene.settings;
      straight.curved_folds = straight.kinked_folds = straight.sharp_creases = straight.min_error_leaves = false;
      straight.compare_straight = false;
      curved.compare_straight = false;  // the bent folds' own result and cost, without the straight rerun
      const SheetMesh truth = ex.truth ? baselines::truth_mesh(ex.scene, ex.truth) : SheetMesh{};
      const double area = std::abs(signed_area(ex.scene.pattern));
      Run a = timed([&] { return paperfold_sheet(ex.scene, straight); });
      Run b = timed([&] { return paperfold_sheet(ex.scene, curved); });
      a.m = baselines::measure(a.mesh, truth, area, ex.truth);
      b.m = baselines::measure(b.mesh, truth, area, ex.truth);
      md << "| " << name << " | " << ex.scene.pattern.size() << " | " << num(a.ms) << " | " << num(b.ms) << " | "
         << num(b.ms / a.ms, "%.1f×") << " | " << pct(a.m.distance_max, 2) << " | " << pct(b.m.distance_max, 2) << " |\n";
    }
  }
  md << "\n`compressed` and `pinched-base` have no known true sheet (no distance).\n";

  std::ofstream(out / "benchmarks.md") << md.str();
  // The plots, with gnuplot.
  std::ofstream gp(out / "plots.gp");
  gp << "set terminal pngcairo size 900,540 font 'sans,11'\n"
     << "set output 'scaling.png'\nset logscale xy\nset xlabel 'contour points'\nset ylabel 'median time (ms)'\n"
     << "set key top left\nset grid\nset title 'Time against contour points'\n"
     << "plot 'scaling.dat' using 1:2 with linespoints lw 2 title 'paperfold, cylinder', "
        "'' using 1:3 with linespoints lw 2 title 'hole filling (CGAL), cylinder', "
        "'' using 1:4 with linespoints lw 2 title 'spring sheet, cylinder', "
        "'' using 1:5 with linespoints lw 2 dt 2 title 'paperfold, star-cylinder (non-convex)', "
        "'' using 1:6 with linespoints lw 2 dt 3 title 'paperfold, curved fold'\n"
     << "unset logscale\nset output 'distance.png'\nset logscale y\nset style data histograms\n"
     << "set style histogram clustered gap 1\nset style fill solid 0.8 border -1\nset boxwidth 0.9\n"
     << "set xlabel ''\nset ylabel 'two-sided max distance (% of diagonal)'\nset xtics rotate by -20\n"
     << "set yrange [0.0001:*]\nset title 'Distance to the true sheet at about 128 contour points'\n"
     << "plot 'distance.dat' using ($2 > 0 ? $2 : 0.0001):xtic(1) title 'paperfold', '' using 3 title 'hole filling (CGAL)', "
        "'' using 4 title 'spring sheet'\n";
  gp.close();
  const std::string cmd = "cd '" + out.string() + "' && gnuplot plots.gp";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "compare_methods: gnuplot failed (the Markdown and data are written)\n");
    return 1;
  }
  std::printf("%s", md.str().c_str());
  std::fprintf(stderr, "compare_methods: wrote %s\n", (out / "benchmarks.md").c_str());
  return 0;
}
