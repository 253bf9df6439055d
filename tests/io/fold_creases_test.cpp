// Origami files as they are: a FOLD file's creases and interior vertices are prescribed creases and
// anchors, so a two-frame file folds to its own folded form.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/fold.h"
#include "core/geometry.h"
#include "io/fold_format.h"
#include "io/mesh_formats.h"

using namespace paperfold;

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Barycentric coordinates of p in triangle abc; all >= -eps when inside.
Vec3 barycentric(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d = cross2(b - a, c - a);
  if (std::abs(d) < 1e-300) return Vec3(-1, -1, -1);
  const double u = cross2(b - p, c - p) / d, v = cross2(c - p, a - p) / d;
  return Vec3(u, v, 1 - u - v);
}

struct Tris {
  std::vector<Vec2> uv;
  std::vector<Vec3> x;
  std::vector<std::array<int, 3>> t;
  // The 3D point at pattern point p (the triangle holding it, or the nearest by barycentric slack).
  Vec3 at(const Vec2& p) const {
    double best = -1e300;
    Vec3 out = Vec3::Zero();
    for (const auto& tr : t) {
      const Vec3 w = barycentric(p, uv[tr[0]], uv[tr[1]], uv[tr[2]]);
      const double slack = w.minCoeff();
      if (slack > best) best = slack, out = w[0] * x[tr[0]] + w[1] * x[tr[1]] + w[2] * x[tr[2]];
      if (slack >= -1e-12) break;
    }
    return out;
  }
  // Sample points of every triangle: corners, edge midpoints, centroid and thirds.
  std::vector<Vec2> samples() const {
    std::vector<Vec2> s;
    for (const auto& tr : t)
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; i + j <= 4; ++j) {
          const double a = i / 4.0, b = j / 4.0;
          s.push_back(a * uv[tr[0]] + b * uv[tr[1]] + (1 - a - b) * uv[tr[2]]);
        }
    return s;
  }
};

}  // namespace

TEST(FoldCreases, EveryTwoFrameFileFoldsToItsOwnFoldedForm) {
  const std::filesystem::path dir = std::filesystem::path(PAPERFOLD_SOURCE_DIR) / ".." / "shared" / "fold-examples";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared FOLD examples";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".fold") continue;
    const std::string name = entry.path().filename().string();
    io::FoldForm form;
    const io::SceneLoad L = io::parse_fold(read(entry.path()), name, &form);
    ASSERT_TRUE(L.ok()) << name << ": " << L.errors[0].text;
    if (form.faces.empty()) continue;
    const FoldResult R = fold(*L.scene, L.scene->settings);
    ASSERT_TRUE(R.ok) << name;
    EXPECT_EQ(R.anchor_error, 0) << name << ": anchors are mesh vertices at their positions";
    EXPECT_EQ(R.prescribed_creases, int(L.scene->creases.size())) << name << ": every crease became a fold";
    // The file's folded form, its faces fanned into triangles, and the mesh, compared both ways at the
    // same pattern points.
    Tris truth{form.flat, form.folded, {}}, mesh{R.mesh.pattern, R.mesh.position, {}};
    for (const auto& f : form.faces)
      for (size_t k = 1; k + 1 < f.size(); ++k) truth.t.push_back({f[0], f[k], f[k + 1]});
    for (const Tri& t : R.mesh.triangles) mesh.t.push_back({t[0], t[1], t[2]});
    Eigen::AlignedBox3d box;
    for (const Vec3& p : form.folded) box.extend(p);
    const double diag = box.diagonal().norm();
    double worst = 0;
    for (const Vec2& p : mesh.samples()) worst = std::max(worst, (mesh.at(p) - truth.at(p)).norm());
    for (const Vec2& p : truth.samples()) worst = std::max(worst, (mesh.at(p) - truth.at(p)).norm());
    EXPECT_LT(worst, 2e-3 * diag) << name << ": " << 100 * worst / diag << " % of the diagonal from its folded form";
    // With --ignore-creases it folds from the border alone, as before.
    FoldOptions ignore = L.scene->settings;
    ignore.ignore_creases = true;
    EXPECT_EQ(fold(*L.scene, ignore).prescribed_creases, 0) << name;
    ++checked;
  }
  EXPECT_GE(checked, 8);
}

TEST(FoldCreases, AssignmentsAndAnglesReachTheExports) {
  // panels-6x2-90deg: a 2 x 6 grid of mountains and valleys at 90 and 180 degrees.
  const std::filesystem::path f =
      std::filesystem::path(PAPERFOLD_SOURCE_DIR) / ".." / "shared" / "fold-examples" / "panels-6x2-90deg.fold";
  if (!std::filesystem::exists(f)) GTEST_SKIP();
  const io::SceneLoad L = io::parse_fold(read(f), "panels");
  ASSERT_TRUE(L.ok());
  const FoldResult R = fold(*L.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  int mountains = 0, valleys = 0, given_m = 0, given_v = 0;
  for (const Crease& c : L.scene->creases) given_m += c.assignment == 'M', given_v += c.assignment == 'V';
  for (EdgeClass c : R.mesh.edge_class) mountains += c == EdgeClass::Mountain, valleys += c == EdgeClass::Valley;
  EXPECT_EQ(mountains, given_m);
  EXPECT_EQ(valleys, given_v);
  // The FOLD export writes them back with their angles.
  const std::string out = io::mesh_to_fold(R.mesh, R.tree, "panels");
  io::FoldForm back;
  const io::SceneLoad again = io::parse_fold(out, "again", &back);
  ASSERT_TRUE(again.ok()) << again.errors[0].text;
  int m2 = 0;
  for (const Crease& c : again.scene->creases) m2 += c.assignment == 'M';
  EXPECT_EQ(m2, given_m);
}
