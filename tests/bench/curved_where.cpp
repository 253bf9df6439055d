// Where a fold lies farthest from its truth: for each curved-fold truth and size, the parametric
// distance |mesh(p) - g(p)| / diagonal at sample points of every triangle (barycentric grid), and the
// worst triangle's region, its pattern centroid and the kinds of the folds on its edges.
//   build/tests/curved_where [scene] [points...] [option=value...]
// A scene is an example or one of tests/support/curved_truths (cone-far, catenary, ...). With
// PF_SPLITS=1 in the environment every split of the tree is printed too.
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "bench/bench_options.h"
#include "core/sheet/options.h"
#include "support/curved_truths.h"

using namespace paperfold;

int main(int argc, char** argv) {
  std::vector<std::string> names{"curved-fold", "curved-fold-steep", "curved-fold-wide", "curved-fold-tilted"};
  std::vector<int> sizes;
  FoldOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const size_t eq = a.find('=');
    if (eq != std::string::npos) {  // an option: name=value
      if (bench::take_option(a, o) < 0) return 2;
    } else if (std::isdigit(a[0])) {
      sizes.push_back(std::atoi(a.c_str()));
    } else {
      names = {a};
    }
  }
  if (sizes.empty()) sizes = {34, 48, 64, 96, 128, 194, 256, 386};
  for (const std::string& name : names) {
    for (int n : sizes) {
      ExampleScene ex;
      bool found = false;
      for (const testing::CurvedTruth& t : testing::curved_truths())
        if (t.name == name) ex = testing::curved_truth_scene(t, n), found = true;
      if (!found) ex = make_example(name, n);
      const FoldResult R = fold(ex.scene, o);
      Eigen::AlignedBox3d box;
      for (const Vec3& p : R.mesh.position) box.extend(p);
      const double diag = box.diagonal().norm();
      double worst = 0;
      int wt = -1;
      Vec2 wp(0, 0);
      const int K = 8;
      for (size_t t = 0; t < R.mesh.triangles.size(); ++t) {
        const Tri& T = R.mesh.triangles[t];
        for (int i = 0; i <= K; ++i)
          for (int j = 0; i + j <= K; ++j) {
            const double a = double(i) / K, b = double(j) / K, c = 1 - a - b;
            const Vec2 p = a * R.mesh.pattern[T[0]] + b * R.mesh.pattern[T[1]] + c * R.mesh.pattern[T[2]];
            const Vec3 q = a * R.mesh.position[T[0]] + b * R.mesh.position[T[1]] + c * R.mesh.position[T[2]];
            const double d = (q - ex.truth(p)).norm() / diag;
            if (d > worst) worst = d, wt = int(t), wp = p;
          }
      }
      std::printf("%s n=%zu: parametric max %.3f%% at (%.3f, %.3f), triangle %d region %d; splits:", name.c_str(),
                  ex.scene.pattern.size(), 100 * worst, wp.x(), wp.y(), wt, wt >= 0 ? R.mesh.triangle_region[wt] : -1);
      int counts[6] = {0, 0, 0, 0, 0, 0};
      for (const Split& s : R.tree.splits) counts[int(s.kind)]++;
      std::printf(" %d straight, %d curved, %d kinked, %d curved-crease\n", counts[0], counts[1], counts[2], counts[5]);
      for (const Split& sp : R.tree.splits) {  // how far each crease's points lie from the sheet
        if (sp.kind != SplitKind::CurvedCrease) continue;
        double off = 0;
        for (int id : sp.polyline) off = std::max(off, (R.tree.position[id] - ex.truth(R.tree.pattern[id])).norm() / diag);
        std::printf("   crease level %d (%.3f,%.3f)-(%.3f,%.3f), %zu points: farthest %.3f%% from the truth\n", sp.level,
                    R.tree.pattern[sp.polyline.front()].x(), R.tree.pattern[sp.polyline.front()].y(),
                    R.tree.pattern[sp.polyline.back()].x(), R.tree.pattern[sp.polyline.back()].y(), sp.polyline.size(), 100 * off);
      }
      if (std::getenv("PF_SPLITS"))
        for (const Split& sp : R.tree.splits)
          std::printf("   split %s level %d (%.3f,%.3f)-(%.3f,%.3f) chord err %.2e E %.3g -> %.3g\n", to_string(sp.kind), sp.level,
                      R.tree.pattern[sp.polyline.front()].x(), R.tree.pattern[sp.polyline.front()].y(),
                      R.tree.pattern[sp.polyline.back()].x(), R.tree.pattern[sp.polyline.back()].y(), sp.chord_error, sp.error_before,
                      sp.error_after);
      if (wt >= 0) {
        const Region& G = R.tree.regions[R.mesh.triangle_region[wt]];
        std::printf("   region level %d stop %s, %zu points:", G.level, to_string(G.stop), G.boundary.size());
        for (int id : G.boundary) std::printf(" (%.3f,%.3f)%s", R.tree.pattern[id].x(), R.tree.pattern[id].y(),
                                               R.tree.point_split[id] >= 0 ? to_string(R.tree.splits[R.tree.point_split[id]].kind) : "");
        std::printf("\n");
        for (const Split& sp : R.tree.splits) {  // the folds on the region's border
          const auto in = [&](int id) { return std::find(G.boundary.begin(), G.boundary.end(), id) != G.boundary.end(); };
          if (!in(sp.polyline.front()) || !in(sp.polyline.back())) continue;
          std::printf("   fold %s level %d from (%.3f,%.3f) to (%.3f,%.3f): chord error %.2e, E %.3g -> %.3g\n", to_string(sp.kind), sp.level,
                      R.tree.pattern[sp.polyline.front()].x(), R.tree.pattern[sp.polyline.front()].y(),
                      R.tree.pattern[sp.polyline.back()].x(), R.tree.pattern[sp.polyline.back()].y(), sp.chord_error,
                      sp.error_before, sp.error_after);
        }
        const Tri& T = R.mesh.triangles[wt];
        for (int k = 0; k < 3; ++k) {
          const int v = T[k];
          const Vec2 p = R.mesh.pattern[v];
          const int tp = R.mesh.vertex_point[v];
          const int sp = tp >= 0 ? R.tree.point_split[tp] : -2;
          std::printf("   v%d (%.3f, %.3f) err %.3f%% split %d %s\n", v, p.x(), p.y(),
                      100 * (R.mesh.position[v] - ex.truth(p)).norm() / diag, sp,
                      sp >= 0 ? to_string(R.tree.splits[sp].kind) : "scene");
        }
      }
    }
  }
}
