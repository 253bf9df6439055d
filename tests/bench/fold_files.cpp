// Prints how far each FOLD file's fold lies from the file's own folded form, with its creases and
// anchors (the default) and from the border alone (--ignore-creases): the largest distance at the
// same pattern point, sampled over the mesh's triangles and the file's faces, in % of the folded
// form's diagonal; the mesh's max edge error; and the fold time.
//   build/tests/fold_files [DIR]   (default ../shared/fold-examples)
#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/fold.h"
#include "core/geometry.h"
#include "io/fold_format.h"

using namespace paperfold;

namespace {

struct Tris {
  std::vector<Vec2> uv;
  std::vector<Vec3> x;
  std::vector<std::array<int, 3>> t;
  Vec3 at(const Vec2& p) const {
    double best = -1e300;
    Vec3 out = Vec3::Zero();
    for (const auto& tr : t) {
      const Vec2 &a = uv[tr[0]], &b = uv[tr[1]], &c = uv[tr[2]];
      const double d = cross2(b - a, c - a);
      if (std::abs(d) < 1e-300) continue;
      const double u = cross2(b - p, c - p) / d, v = cross2(c - p, a - p) / d, w = 1 - u - v;
      const double slack = std::min({u, v, w});
      if (slack > best) best = slack, out = u * x[tr[0]] + v * x[tr[1]] + w * x[tr[2]];
      if (slack >= -1e-12) break;
    }
    return out;
  }
  std::vector<Vec2> samples() const {
    std::vector<Vec2> s;
    for (const auto& tr : t)
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; i + j <= 4; ++j) s.push_back(i / 4.0 * uv[tr[0]] + j / 4.0 * uv[tr[1]] + (1 - (i + j) / 4.0) * uv[tr[2]]);
    return s;
  }
};

double distance(const FoldResult& R, const io::FoldForm& form) {
  Tris truth{form.flat, form.folded, {}}, mesh{R.mesh.pattern, R.mesh.position, {}};
  for (const auto& f : form.faces)
    for (size_t k = 1; k + 1 < f.size(); ++k) truth.t.push_back({f[0], f[k], f[k + 1]});
  for (const Tri& t : R.mesh.triangles) mesh.t.push_back({t[0], t[1], t[2]});
  Eigen::AlignedBox3d box;
  for (const Vec3& p : form.folded) box.extend(p);
  double worst = 0;
  for (const Vec2& p : mesh.samples()) worst = std::max(worst, (mesh.at(p) - truth.at(p)).norm());
  for (const Vec2& p : truth.samples()) worst = std::max(worst, (mesh.at(p) - truth.at(p)).norm());
  return worst / box.diagonal().norm();
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : "../shared/fold-examples";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".fold") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::printf("| file | creases | anchors | with creases: dist / max edge err / ms | border only: dist / max edge err |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream text;
    text << in.rdbuf();
    io::FoldForm form;
    const io::SceneLoad L = io::parse_fold(text.str(), f.filename().string(), &form);
    if (!L.ok() || form.faces.empty()) {
      std::printf("| %s | refused or no faces | | | |\n", f.filename().string().c_str());
      continue;
    }
    FoldOptions border = L.scene->settings;
    border.ignore_creases = true;
    const FoldResult a = fold(*L.scene, L.scene->settings), b = fold(*L.scene, border);
    std::printf("| %s | %zu | %zu | %.4f%% / %.4f%% / %.2f | %.2f%% / %.1f%% |\n", f.filename().string().c_str(),
                L.scene->creases.size(), L.scene->anchors.size(), 100 * distance(a, form), 100 * a.stats.max_rel_edge_error,
                a.time_ms, 100 * distance(b, form), 100 * b.stats.max_rel_edge_error);
  }
}
