// The drag battery of the README: contour point 0 of six isometric scenes dragged in four directions by
// 5–30 % of the pattern diagonal, with and without a pin on the farthest point, in chain mode (the
// inextensible contour chain) and in paper mode (hinged isometric moves of the sheet). Each drag runs
// 20 frames from press to release, exactly as the studio's gesture does; the dragged scene is then folded
// with the default options.
//   build/tests/drag_battery [points] [--rows] [--scenes a,b,...]   (e.g. the non-convex ones:
//   --scenes l-bracket,star,letter-u,star-cylinder,creased-accordion)
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/polygon.h"
#include "editor/gesture.h"
#include "editor/make_valid.h"
#include "editor/paper_drag.h"

using namespace paperfold;

namespace {

struct Row {
  std::string scene, dir, mode;
  double move = 0;
  bool pinned = false;
  double fold_max = 0, fold_mean = 0, reach = 0, chord = 0, edge = 0, solve_ms = 0, solve_ms_max = 0, jump = 0;
  bool reachable = true;
  int inserted = 0, jump_frame = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Sheet normal and the outward in-plane direction at contour point 0, from a triangle of the fold at it.
void frame_at(const FoldResult& R, const Scene& s, Vec3& normal, Vec3& outward) {
  const FoldMesh& M = R.mesh;
  Vec2 c2 = Vec2::Zero();
  for (const Vec2& p : s.pattern) c2 += p;
  c2 /= double(s.pattern.size());
  for (const Tri& t : M.triangles) {
    int k = t[0] == 0 ? 0 : t[1] == 0 ? 1 : t[2] == 0 ? 2 : -1;
    if (k < 0) continue;
    const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
    Eigen::Matrix2d P;
    P << M.pattern[b] - M.pattern[a], M.pattern[c] - M.pattern[a];
    Eigen::Matrix<double, 3, 2> X;
    X << M.position[b] - M.position[a], M.position[c] - M.position[a];
    const Eigen::Matrix<double, 3, 2> J = X * P.inverse();  // pattern direction -> 3D
    normal = X.col(0).cross(X.col(1)).normalized();
    outward = (J * (s.pattern[0] - c2)).normalized();
    return;
  }
  normal = Vec3::UnitZ();
  outward = Vec3::UnitX();
}

Row run(const std::string& name, const Scene& scene, const FoldResult& base, const Vec3& offset, bool pinned,
        editor::DragMode mode, bool make_valid = false) {
  Row r;
  r.scene = name;
  r.mode = mode == editor::DragMode::Paper ? "paper" : make_valid ? "chain + make valid" : "chain";
  r.pinned = pinned;
  double diag = 0;
  {
    Eigen::AlignedBox2d b;
    for (const Vec2& p : scene.pattern) b.extend(p);
    diag = b.diagonal().norm();
  }
  std::set<int> pins;
  int far = 0;
  for (size_t i = 0; i < scene.pattern.size(); ++i)
    if ((scene.pattern[i] - scene.pattern[0]).norm() > (scene.pattern[far] - scene.pattern[0]).norm()) far = int(i);
  if (pinned) pins.insert(far);
  const Vec3 target = scene.contour[0] + offset;
  // Within the pin's reach: its distance on the sheet (round any notch) from the grabbed point.
  if (pinned) r.reachable = (target - scene.contour[far]).norm() < 0.98 * SheetDistance(scene.pattern).between_vertices(far, 0);
  editor::DragGesture g = editor::DragGesture::press_sheet(scene, &base.tree, {0}, 0, pins, mode);
  const int steps = 20;
  std::vector<double> ms;
  std::vector<Vec3> prev = scene.contour;
  for (int k = 1; k <= steps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    g.move_by(offset * (double(k) / steps));
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    // The largest move of a start point this frame, against the grabbed point's own.
    const Scene& s = g.scene();
    const auto& idx = g.index_of_start();
    // (the hand's move per frame when the grabbed point is held back by a pin).
    double hand = std::max((s.contour[idx[0]] - prev[0]).norm(), offset.norm() / steps), worst = 0;
    for (size_t i = 0; i < prev.size(); ++i) worst = std::max(worst, (s.contour[idx[i]] - prev[i]).norm());
    if (worst / hand > r.jump) r.jump = worst / hand, r.jump_frame = k;
    for (size_t i = 0; i < prev.size(); ++i) prev[i] = s.contour[idx[i]];
  }
  g.settle();  // the release, as in the studio
  Scene valid;
  if (make_valid) {  // the chain drag's contour moved to the nearest simple sheet's (timed as one more frame)
    const auto t0 = std::chrono::steady_clock::now();
    editor::MakeValidResult mv = editor::make_valid(g.scene());
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    valid = mv.ok ? std::move(mv.scene) : g.scene();
  }
  const Scene& s = make_valid ? valid : g.scene();
  r.inserted = int(s.pattern.size() - scene.pattern.size());
  r.solve_ms = median(ms);
  r.solve_ms_max = *std::max_element(ms.begin(), ms.end());
  r.reach = (make_valid ? (s.contour[0] - target).norm() : (s.contour[g.index_of_start()[0]] - target).norm()) / diag;
  const auto v = editor::contour_validity(s);
  r.chord = v.max_chord_stretch;
  r.edge = v.max_edge_error;
  FoldResult F = fold(s, s.settings);
  r.fold_max = F.ok ? F.stats.max_rel_edge_error : 1e9;
  r.fold_mean = F.ok ? F.stats.mean_rel_edge_error : 1e9;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 && argv[1][0] != '-' ? std::atoi(argv[1]) : 48;
  bool rows = false;
  std::vector<std::string> scenes = {"flat-rigid", "oblique-fold", "accordion", "cylinder", "cone", "curved-fold"};
  for (int i = 1; i < argc; ++i) {
    rows |= std::strcmp(argv[i], "--rows") == 0;
    if (std::strcmp(argv[i], "--scenes") == 0 && i + 1 < argc) {
      scenes.clear();
      std::string list = argv[++i];
      for (size_t a = 0, b; a <= list.size(); a = b + 1) {
        b = list.find(',', a);
        if (b == std::string::npos) b = list.size();
        if (b > a) scenes.push_back(list.substr(a, b - a));
      }
    }
  }
  const std::vector<double> moves = {0.05, 0.10, 0.20, 0.30};
  std::vector<Row> all;
  for (const auto& name : scenes) {
    const ExampleScene ex = make_example(name, n);
    const Scene& scene = ex.scene;
    const FoldResult base = fold(scene, scene.settings);
    Vec3 normal, outward;
    frame_at(base, scene, normal, outward);
    Eigen::AlignedBox2d b;
    for (const Vec2& p : scene.pattern) b.extend(p);
    const double diag = b.diagonal().norm();
    const std::vector<std::pair<std::string, Vec3>> dirs = {
        {"normal", normal}, {"outward", outward}, {"inward", -outward}, {"diagonal", (normal - outward).normalized()}};
    for (const auto& [dname, d] : dirs)
      for (double m : moves)
        for (bool pinned : {false, true})
          for (int k = 0; k < 3; ++k) {
            const auto mode = k == 2 ? editor::DragMode::Paper : editor::DragMode::Chain;
            Row r = run(name, scene, base, d * (m * diag), pinned, mode, k == 1);
            r.dir = dname;
            r.move = m;
            all.push_back(r);
            if (rows)
              std::printf("%-13s %-8s %3.0f%% %-5s %-5s fold max %8.3f%% mean %7.3f%%  reach %7.3f%%  chord %7.3f%%  "
                          "edge %7.4f%%  solve %6.3f ms (max %6.3f)  jump %5.2f (frame %d)  +%d\n",
                          name.c_str(), dname.c_str(), 100 * m, pinned ? "pin" : "free", r.mode.c_str(),
                          100 * r.fold_max, 100 * r.fold_mean, 100 * r.reach, 100 * r.chord, 100 * r.edge, r.solve_ms,
                          r.solve_ms_max, r.jump, r.jump_frame, r.inserted);
          }
  }
  std::printf("\nDrag battery, %d contour points: %zu drags per mode (%zu scenes x 4 directions x 4 moves x pin or not), "
              "20 frames each\n\n", n, all.size() / 3, scenes.size());
  std::printf("| mode | fold max edge error: median | worst | <= 1 %% | <= 2 %% | reachable targets reached (0.5 %%) | "
              "reach, median | worst | "
              "chord stretch, worst | contour edge, worst | solve ms/frame, median | worst frame | jump, worst |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* mode : {"chain", "chain + make valid", "paper"}) {
    std::vector<double> fm, reach, chord, edge, ms, msmax, jump;
    int le1 = 0, le2 = 0, count = 0, reached = 0;
    for (const Row& r : all) {
      if (r.mode != mode) continue;
      ++count;
      fm.push_back(r.fold_max);
      le1 += r.fold_max <= 0.01;
      le2 += r.fold_max <= 0.02;
      if (r.reachable) reach.push_back(r.reach), reached += r.reach <= 0.005;
      chord.push_back(r.chord);
      edge.push_back(r.edge);
      ms.push_back(r.solve_ms);
      msmax.push_back(r.solve_ms_max);
      jump.push_back(r.jump);
    }
    auto worst = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
    std::printf("| %s | %.3f %% | %.3f %% | %d of %d | %d of %d | %d of %zu | %.3f %% | %.3f %% | %.3f %% | %.4f %% | %.3f | %.3f | %.2f |\n",
                mode, 100 * median(fm), 100 * worst(fm), le1, count, le2, count, reached, reach.size(), 100 * median(reach),
                100 * worst(reach), 100 * worst(chord),
                100 * worst(edge), median(ms), worst(msmax), worst(jump));
  }
}
