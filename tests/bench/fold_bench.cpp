// Fold time against contour size, straight-only and with curved folds; the drag solver; the two
// cubic solvers; every curved truth. Run: build/tests/fold_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (the truths alone: --benchmark_filter=BM_FoldTruth)
#include <benchmark/benchmark.h>

#include "core/animation/animation.h"
#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/polish/polish.h"
#include "support/crease_truths.h"
#include "support/curved_truths.h"

#include <Eigen/Geometry>
#include "core/checks/self_intersection.h"
#include "editor/editor.h"
#include "editor/gesture.h"

using namespace paperfold;

// Folds example `name` with st.range(0) contour points and reports its size and fold counts.
static void fold_example(benchmark::State& st, const char* name) {
  ExampleScene ex = make_example(name, int(st.range(0)));
  FoldOptions o;
  FoldResult R;
  for (auto _ : st) {
    R = fold(ex.scene, o);
    benchmark::DoNotOptimize(R.mesh.triangles.data());
  }
  double points = double(ex.scene.pattern.size());
  for (const Hole& h : ex.scene.holes) points += double(h.pattern.size());
  st.counters["points"] = points;  // the holes' border points included
  st.counters["triangles"] = R.stats.triangles;
  st.counters["splits"] = double(R.tree.splits.size());
  st.counters["bent"] = R.curved_folds + R.kinked_folds;
  st.counters["rms_err"] = R.stats.rms_edge_error;
}
static void BM_FoldStraight(benchmark::State& st) { fold_example(st, "cylinder"); }
static void BM_FoldCurved(benchmark::State& st) { fold_example(st, "curved-fold"); }
// Non-convex sheets: the star folded along its inner pentagon, and rolled on a cylinder.
static void BM_FoldStar(benchmark::State& st) { fold_example(st, "star"); }
static void BM_FoldStarCylinder(benchmark::State& st) { fold_example(st, "star-cylinder"); }
static void BM_FoldLetterU(benchmark::State& st) { fold_example(st, "letter-u"); }
// Ten holes in a rolled plate: 1,000 border points, 400 of them around the holes.
static void BM_FoldTenHoles(benchmark::State& st) { fold_example(st, "ten-holes"); }
BENCHMARK(BM_FoldTenHoles)->Arg(250)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FoldStraight)->RangeMultiplier(2)->Range(32, 1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FoldStar)->RangeMultiplier(4)->Range(64, 1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FoldStarCylinder)->RangeMultiplier(4)->Range(64, 1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FoldLetterU)->RangeMultiplier(4)->Range(64, 1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FoldCurved)->RangeMultiplier(2)->Range(32, 1024)->Unit(benchmark::kMillisecond);

// Every curved truth (tests/support/curved_truths), default options, at about 256 and 1,024
// contour points: BM_FoldTruth/<name>/<points>. The scene is made once, outside the timing.
static const bool kTruthBenchmarks = [] {
  for (const paperfold::testing::CurvedTruth& t : paperfold::testing::curved_truths())
    for (int n : {256, 1024}) {
      const std::string name = "BM_FoldTruth/" + t.name + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(name.c_str(), [t, n](benchmark::State& st) {
        const ExampleScene ex = paperfold::testing::curved_truth_scene(t, n);
        FoldResult R;
        for (auto _ : st) {
          R = fold(ex.scene, FoldOptions{});
          benchmark::DoNotOptimize(R.mesh.triangles.data());
        }
        st.counters["points"] = double(ex.scene.pattern.size());
        st.counters["splits"] = double(R.tree.splits.size());
      })->Unit(benchmark::kMillisecond);
    }
  return true;
}();

// Curve solvers on the curved-fold scene: time and the summed E after the curved splits.
static void BM_CurveSolver(benchmark::State& st) {
  ExampleScene ex = make_example("curved-fold", 128);
  FoldOptions o;
  o.curve_solver = int(st.range(0));
  o.kinked_folds = false;       // cubics only, and keep them, so both solvers are measured on the
  o.compare_straight = false;   // same kind of work
  FoldResult R;
  for (auto _ : st) R = fold(ex.scene, o);
  double e = 0;
  int n = 0;
  for (const auto& s : R.tree.splits)
    if (s.kind == SplitKind::Curved) { e += s.error_after / std::max(1e-300, s.error_before); ++n; }
  st.counters["curved"] = n;
  st.counters["mean_E_after_over_before"] = n ? e / n : 0;
  st.counters["rms_err"] = R.stats.rms_edge_error;
  st.SetLabel(o.curve_solver == kSolverLBFGS ? "LBFGSpp" : "Eigen LM");
}
BENCHMARK(BM_CurveSolver)->Arg(kSolverLevenbergMarquardt)->Arg(kSolverLBFGS)->Unit(benchmark::kMillisecond);

static void BM_StronglyCompressed(benchmark::State& st) {
  ExampleScene ex = make_example("pinched-base", 8);
  ExampleScene ex2 = make_example("compressed", 256);
  for (auto _ : st) {
    benchmark::DoNotOptimize(fold(ex.scene, FoldOptions{}).mesh.triangles.size());
    benchmark::DoNotOptimize(fold(ex2.scene, FoldOptions{}).mesh.triangles.size());
  }
}
BENCHMARK(BM_StronglyCompressed)->Unit(benchmark::kMillisecond);

// The length-preserving drag solver on a 256-point contour (it should take well under a millisecond).
static void BM_DragSolver(benchmark::State& st) {
  ExampleScene ex = make_example("cylinder", int(st.range(0)));
  editor::ContourDrag drag(ex.scene, {10}, editor::DragMode::Chain, {});
  double z = 0;
  for (auto _ : st) {
    z += 1e-3;
    benchmark::DoNotOptimize(drag.moved(Vec3(0, 0, 0.1 + std::fmod(z, 0.2))).contour.data());
  }
}
BENCHMARK(BM_DragSolver)->Arg(256)->Unit(benchmark::kMicrosecond);

// The self-intersection check alone on the fold's mesh (it should cost under 10 % of the fold).
static void self_intersections_of(benchmark::State& st, const char* name) {
  const FoldResult R = fold(make_example(name, int(st.range(0))).scene, {});
  SelfIntersections si;
  for (auto _ : st) {
    si = find_self_intersections(R.mesh, &R.tree);
    benchmark::DoNotOptimize(si.pairs);
  }
  st.counters["triangles"] = double(R.mesh.triangles.size());
  st.counters["fold_ms"] = R.time_ms;  // the fold without the check (time_ms stops before it)
  st.counters["pairs"] = si.pairs;
}
static void BM_SelfIntersections(benchmark::State& st) { self_intersections_of(st, "cylinder"); }
static void BM_SelfIntersectionsLetterU(benchmark::State& st) { self_intersections_of(st, "letter-u"); }
static void BM_SelfIntersectionsCurved(benchmark::State& st) { self_intersections_of(st, "curved-fold"); }
static void BM_SelfIntersectionsCompressed(benchmark::State& st) { self_intersections_of(st, "compressed"); }
BENCHMARK(BM_SelfIntersections)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersectionsLetterU)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersectionsCurved)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersectionsCompressed)->Arg(512)->Unit(benchmark::kMillisecond);

// One second at 24 fps (25 frames) of an animated example at st.range(0) contour points (the
// target: under 1 s at 128 points). Keyframe times are scaled to span one second.
static void animate_example(benchmark::State& st, const char* name) {
  AnimatedExample ex = make_animated_example(name, int(st.range(0)));
  const double span = ex.scene.keyframes.back().time - ex.scene.keyframes.front().time;
  for (auto& k : ex.scene.keyframes) k.time /= span;
  AnimatedFold A;
  for (auto _ : st) {
    A = animate(ex.scene, ex.scene.settings, {});
    benchmark::DoNotOptimize(A.frames.data());
  }
  st.counters["frames"] = double(A.frames.size());
  st.counters["hinges"] = A.hinges;
  st.counters["max_edge_err"] = A.max_max_rel_edge_error;
}
static void BM_AnimateRollingCylinder(benchmark::State& st) { animate_example(st, "rolling-cylinder"); }
static void BM_AnimateOpeningAccordion(benchmark::State& st) { animate_example(st, "opening-accordion"); }
BENCHMARK(BM_AnimateRollingCylinder)->Arg(128)->Arg(512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnimateOpeningAccordion)->Arg(128)->Unit(benchmark::kMillisecond);

// Crease patterns: an n x n Miura-ori (its truth's angles) folded from flat to fold amount 0.5, the
// crease solve included (the target: 20 x 20 in 50 ms); and one step of the studio's slider (+0.02,
// warm-started from the state before; the target: under 16 ms up to 1,000 crease edges).
static void BM_CreasePatternMiura(benchmark::State& st) {
  const paperfold::testing::CreaseTruth T = paperfold::testing::miura_truth(int(st.range(0)), int(st.range(0)), 1, 1, 20, 50);
  paperfold::FoldOptions o;
  o.fold_amount = 0.5;
  o.check_self_intersections = false;
  paperfold::FoldResult R;
  for (auto _ : st) benchmark::DoNotOptimize(R = paperfold::fold(T.scene, o));
  st.counters["creases"] = R.prescribed_creases;
  st.counters["solve_ms"] = R.crease_pattern.report.time_ms;
  st.counters["iterations"] = R.crease_pattern.report.iterations;
}
BENCHMARK(BM_CreasePatternMiura)->Arg(10)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

static void BM_CreaseSliderStep(benchmark::State& st) {
  const paperfold::testing::CreaseTruth T = paperfold::testing::miura_truth(int(st.range(0)), int(st.range(0)), 1, 1, 20, 50);
  paperfold::FoldOptions o;
  o.fold_amount = 0.5;
  o.check_self_intersections = false;
  const paperfold::FoldResult start = paperfold::fold(T.scene, o);
  o.fold_amount = 0.52;
  paperfold::FoldResult R;
  for (auto _ : st) benchmark::DoNotOptimize(R = paperfold::fold(T.scene, o, &start.crease_pattern.state));
  st.counters["creases"] = R.prescribed_creases;
  st.counters["iterations"] = R.crease_pattern.report.iterations;
}
BENCHMARK(BM_CreaseSliderStep)->Arg(10)->Arg(20)->Arg(23)->Unit(benchmark::kMillisecond);

// One frame of a crease drag (editor/crease_drag): a Miura-ori's corner pulled a little further each
// frame, from the pattern folded to 0.5, as the studio's paper drag does it.
static void BM_CreaseDragFrame(benchmark::State& st) {
  const paperfold::testing::CreaseTruth T = paperfold::testing::miura_truth(int(st.range(0)), int(st.range(0)), 1, 1, 20, 50);
  paperfold::FoldOptions o;
  o.fold_amount = 0.5;
  o.check_self_intersections = false;
  paperfold::Scene scene = T.scene;
  scene.settings = o;
  const paperfold::FoldResult start = paperfold::fold(scene, o);
  editor::DragGesture g = editor::DragGesture::press_sheet(scene, nullptr, {0}, 0, {}, editor::DragMode::Paper, {},
                                                           Vec3::UnitZ(), &start.crease_pattern.state);
  int frame = 0;
  for (auto _ : st) {
    ++frame;
    benchmark::DoNotOptimize(g.move_by(Vec3(0.01, 0.01, 0.02) * double(frame % 50)));
  }
  st.counters["creases"] = start.prescribed_creases;
}
BENCHMARK(BM_CreaseDragFrame)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

// The polish alone (the target: under 50 ms for 2,000 vertices), on the greedy mesh of a
// strongly compressed sheet and on a curved fold whose non-rigid pieces were refined first.
static void polish_of(benchmark::State& st, const char* name, double max_edge, int splits) {
  FoldOptions o;
  o.polish_splits = splits;
  o.check_self_intersections = false;
  const ExampleScene ex = make_example(name, int(st.range(0)));
  const FoldResult R = fold(ex.scene, o);
  Eigen::AlignedBox2d box;
  for (const Vec2& p : ex.scene.pattern) box.extend(p);
  const FoldMesh start = max_edge > 0 ? refined_mesh(R.tree, R.mesh, max_edge * box.diagonal().norm(), o) : R.mesh;
  PolishStats P;
  for (auto _ : st) {
    FoldMesh m = start;
    P = polish_mesh(m, o);
    benchmark::DoNotOptimize(m.position.data());
  }
  st.counters["vertices"] = double(start.position.size());
  st.counters["free"] = P.free_vertices;
  st.counters["iterations"] = P.iterations;
  st.counters["rms_before"] = P.greedy_rms_edge_error;
  st.counters["rms_after"] = P.rms_edge_error;
  st.counters["rounds"] = P.rounds;
  st.counters["fold_ms"] = R.time_ms;
}
// The vertex-moving solve alone (no split rounds), with the default split rounds, and refined first.
static void BM_PolishCompressed(benchmark::State& st) { polish_of(st, "compressed", 0, 0); }
static void BM_PolishCompressedSplits(benchmark::State& st) { polish_of(st, "compressed", 0, FoldOptions{}.polish_splits); }
static void BM_PolishCurvedRefined(benchmark::State& st) { polish_of(st, "curved-fold", 0.01, 0); }
BENCHMARK(BM_PolishCompressed)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PolishCompressedSplits)->Arg(128)->Arg(512)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PolishCurvedRefined)->Arg(512)->Unit(benchmark::kMillisecond);
