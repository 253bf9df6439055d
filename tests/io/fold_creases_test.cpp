// Origami files as they are: a FOLD file's creases and interior vertices are prescribed creases and
// anchors, so a two-frame file folds to its own folded form.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/creases/crease_pattern.h"
#include "core/fold.h"
#include "core/sheet/geometry.h"
#include "io/fold_format.h"
#include "io/mesh_formats.h"
#include "support/truth.h"

using namespace paperfold;

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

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
    // A crease pattern alone (no folded frame, or a folded form that lies flat) has the flat sheet as
    // its folded form: at fold amount 0 the crease solver lays it flat, exactly.
    FoldOptions options = L.scene->settings;
    if (is_unfolded_crease_pattern(*L.scene)) options.fold_amount = 0;
    const FoldResult R = fold(*L.scene, options);
    ASSERT_TRUE(R.ok) << name;
    EXPECT_EQ(R.anchor_error, 0) << name << ": anchors are mesh vertices at their positions";
    const Scene& folded = R.crease_pattern.solved ? R.crease_pattern.folded_frame : *L.scene;
    EXPECT_EQ(R.prescribed_creases, int(folded.creases.size())) << name << ": every crease became a fold";
    // The file's folded form against the mesh, compared both ways at the same pattern points.
    const double worst = test_support::form_distance(R.mesh, form.flat, form.folded, form.faces);
    EXPECT_LT(worst, 2e-3) << name << ": " << 100 * worst << " % of the diagonal from its folded form";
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

// A crease pattern whose border vertex is written twice, a rounding error apart: the two merge (a
// `vertex_tolerance` warning), the border closes, and the pattern folds as the clean file does.
// Farther apart than the tolerance, they stay two and the border is refused.
TEST(FoldCreases, VerticesARoundingErrorApartMergeAndTheBorderCloses) {
  auto file = [](double gap) {
    const std::string g = std::to_string(gap);
    return std::string(R"({"file_spec": 1.2, "vertices_coords": [[0,0],[1,0],[1,1],[0,1],[0.4,0.5],[1,)") + g +
           R"(]], "edges_vertices": [[0,1],[5,2],[2,3],[3,0],[4,0],[4,1],[4,2],[4,3]],
        "edges_assignment": ["B","B","B","B","M","M","V","M"], "edges_foldAngle": [0,0,0,0,-90,-90,90,-90]})";
  };
  const io::SceneLoad clean = io::parse_fold(std::regex_replace(file(0), std::regex(R"(\[5,2\])"), "[1,2]"), "clean");
  ASSERT_TRUE(clean.ok()) << clean.errors[0].text;
  const io::SceneLoad off = io::parse_fold(file(1e-7), "off");
  ASSERT_TRUE(off.ok()) << off.errors[0].text;
  bool warned = false;
  for (const Message& m : off.warnings) warned |= m.code == "vertex_tolerance";
  EXPECT_TRUE(warned);
  EXPECT_EQ(off.scene->pattern.size(), clean.scene->pattern.size());
  EXPECT_EQ(off.scene->creases.size(), clean.scene->creases.size());
  FoldOptions o;
  o.fold_amount = 0.5;
  const FoldResult a = fold(*clean.scene, o), b = fold(*off.scene, o);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.mesh.triangles.size(), b.mesh.triangles.size());
  EXPECT_LT(b.stats.max_rel_edge_error, 1e-6);
  const io::SceneLoad far = io::parse_fold(file(0.01), "far");
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.errors[0].code, "bad_border");
  // A larger tolerance, as --crease-vertex-tolerance gives it, merges them too.
  EXPECT_TRUE(io::parse_fold(file(0.01), "far", nullptr, 0.02).ok());
}

// Flat-folded files stack their layers in one plane: those are stacked layer pairs, not a sheet
// passing through itself.
// A waterbomb-like square (four triangles around a centre, two mountains and two valleys) written
// with its border, without B assignments, with a border edge missing, and without edges: the faces
// give the same border every time, so each reads as the same scene and folds as the same sheet.
TEST(FoldCreases, FacesGiveTheBorderTheEdgesDoNot) {
  const std::string coords = R"("vertices_coords": [[0,0],[2,0],[2,2],[0,2],[1,1]], "faces_vertices": [[0,1,4],[1,2,4],[2,3,4],[3,0,4]])";
  auto with = [&](const std::string& edges) { return "{" + coords + (edges.empty() ? "" : ", " + edges) + "}"; };
  const std::string spokes = R"([0,4],[1,4],[2,4],[3,4])";
  const io::SceneLoad full = io::parse_fold(
      with(R"("edges_vertices": [[0,1],[1,2],[2,3],[3,0],)" + spokes + R"(], "edges_assignment": ["B","B","B","B","M","V","M","V"])"), "full");
  ASSERT_TRUE(full.ok()) << full.errors[0].text;
  struct Case {
    std::string name, file, warning;
  };
  const std::vector<Case> cases = {
      {"no B", with(R"("edges_vertices": [[0,1],[1,2],[2,3],[3,0],)" + spokes + R"(], "edges_assignment": ["F","F","F","F","M","V","M","V"])"), "border_from_faces"},
      {"a border edge missing", with(R"("edges_vertices": [[0,1],[1,2],[2,3],)" + spokes + R"(], "edges_assignment": ["B","B","B","M","V","M","V"])"), "border_from_faces"},
      {"no assignment", with(R"("edges_vertices": [[0,1],[1,2],[2,3],[3,0],)" + spokes + "]"), "border_from_faces"},
      {"no edges", with(""), "edges_from_faces"},
  };
  FoldOptions o;
  o.fold_amount = 0.5;
  const FoldResult reference = fold(*full.scene, o);
  ASSERT_TRUE(reference.ok);
  for (const Case& c : cases) {
    const io::SceneLoad L = io::parse_fold(c.file, c.name);
    ASSERT_TRUE(L.ok()) << c.name << ": " << L.errors[0].text;
    bool warned = false;
    for (const Message& m : L.warnings) warned |= m.code == c.warning;
    EXPECT_TRUE(warned) << c.name;
    EXPECT_EQ(L.scene->pattern, full.scene->pattern) << c.name;
    EXPECT_EQ(L.scene->creases.size(), full.scene->creases.size()) << c.name;
    // The explicit file's assignments where the case keeps them; unassigned spokes turn freely.
    const FoldResult r = fold(*L.scene, o);
    ASSERT_TRUE(r.ok) << c.name;
    EXPECT_LT(r.stats.max_rel_edge_error, 1e-6) << c.name;
    if (c.name == "no B" || c.name == "a border edge missing")
      for (size_t i = 0; i < r.mesh.position.size(); ++i)
        EXPECT_LT((r.mesh.position[i] - reference.mesh.position[i]).norm(), 1e-6) << c.name << " vertex " << i;
  }
  // Faces whose one-face sides do not close into loops give no border: the file's own error stays.
  const io::SceneLoad open = io::parse_fold(
      R"({"vertices_coords": [[0,0],[1,0],[1,1],[0,1]], "edges_vertices": [[0,1],[1,2],[2,3],[3,0]], "edges_assignment": ["F","F","F","F"], "faces_vertices": [[0,1,2],[0,1,2]]})", "open");
  EXPECT_FALSE(open.ok());
}

TEST(FoldCreases, FlatFoldedLayersAreStackedNotCrossing) {
  const std::filesystem::path dir = std::filesystem::path(PAPERFOLD_SOURCE_DIR) / ".." / "shared" / "fold-examples";
  if (!std::filesystem::exists(dir / "maze-u.fold")) GTEST_SKIP() << "no shared FOLD examples";
  for (const char* name : {"maze-u.fold", "panels-6x2-90deg.fold"}) {
    const io::SceneLoad L = io::parse_fold(read(dir / name), name);
    ASSERT_TRUE(L.ok()) << name;
    const FoldResult R = fold(*L.scene, L.scene->settings);
    ASSERT_TRUE(R.ok) << name;
    EXPECT_EQ(R.self_intersections, 0) << name;
    EXPECT_GT(R.stacked_layer_pairs, 0) << name;
    EXPECT_EQ(R.triangle_layer.size(), R.mesh.triangles.size()) << name << ": every triangle has a layer";
  }
}

TEST(FoldCreases, CEdgesAreCutsWhoseLipsPart) {
  // A slit of C edges from the left edge, and a valley crease from its tip to the top: the flap
  // above the slit turns and the slit opens.
  const std::string text = R"({"vertices_coords": [[0,0],[10,0],[10,10],[0,10],[0,5],[3,5],[6,5],[6,10]],
      "edges_vertices": [[0,1],[1,2],[2,7],[7,3],[3,4],[4,0],[4,5],[5,6],[6,7],[6,1]],
      "edges_assignment": ["B","B","B","B","B","B","C","C","V","F"],
      "edges_foldAngle": [0,0,0,0,0,0,0,0,120,0]})";
  const io::SceneLoad L = io::parse_fold(text, "slit.fold");
  ASSERT_TRUE(L.ok()) << L.errors[0].text;
  ASSERT_EQ(L.scene->cuts.size(), 1u);
  EXPECT_EQ(L.scene->cuts[0].pattern.size(), 3u);  // one cut through the chain's middle vertex
  EXPECT_EQ(L.scene->cuts[0].pattern[0], Vec2(0, 5));  // from the border in
  FoldOptions all;
  all.fold_amount = 1;
  const FoldResult R = fold(*L.scene, all);
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-9);
  EXPECT_LT(R.crease_pattern.report.crease_angle_rms_error, 1e-6);
  const Cut& lips = R.crease_pattern.folded_frame.cuts.at(0);
  // The flap turns by 120° about x = 6: the mouth's upper lip rises 6 sin 120° off the sheet.
  EXPECT_NEAR((lips.left[0] - lips.right[0]).norm(), 2 * 6 * std::sin(M_PI / 3), 1e-9);

  // C edges closed around a part of the sheet (it would fall out), and C edges from border to
  // border of a crease pattern (they part it): both left out, and said.
  const std::string closed = R"({"vertices_coords": [[0,0],[10,0],[10,10],[0,10],[2,2],[4,2],[3,4],[8,8]],
      "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,7],[4,5],[5,6],[6,4]],
      "edges_assignment": ["B","B","B","B","V","C","C","C"]})";
  const std::string parting = R"({"vertices_coords": [[0,0],[10,0],[10,10],[0,10],[3,4],[8,8]],
      "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,5],[3,4],[4,1]],
      "edges_assignment": ["B","B","B","B","V","C","C"]})";
  for (const std::string& fixed : {closed, parting}) {
    const io::SceneLoad K = io::parse_fold(fixed, "cut.fold");
    ASSERT_TRUE(K.ok()) << K.errors[0].text << "\n" << fixed;
    EXPECT_TRUE(K.scene->cuts.empty()) << fixed;
    bool said = false;
    for (const Message& m : K.warnings) said |= m.code == "cuts_ignored";
    EXPECT_TRUE(said) << fixed;
  }
}
