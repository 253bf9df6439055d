// Runs the real binary on the assets and reads its report.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct CliRun {
  int code;
  std::string out, err;
};

CliRun run(const std::string& args) {
  auto dir = std::filesystem::temp_directory_path();
  static int counter = 0;
  const std::string tag = std::to_string(getpid()) + "_" + std::to_string(counter++);
  std::string out = (dir / ("pf_cli_out_" + tag)).string(), err = (dir / ("pf_cli_err_" + tag)).string();
  std::string cmd = std::string(PAPERFOLD_BIN) + " " + args + " >" + out + " 2>" + err;
  int status = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string asset(const std::string& name) { return std::string(PAPERFOLD_ASSETS) + "/" + name; }
std::string tmp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_" + name)).string();
}

}  // namespace

TEST(Cli, ReportHasTheContractKeys) {
  CliRun r = run("fold " + asset("accordion.json") + " -o " + tmp("pf_acc.obj") + " --report " + tmp("pf_acc.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(tmp("pf_acc.json"));
  auto j = nlohmann::json::parse(in);
  for (const char* k : {"vertices", "triangles", "depth", "straight_folds", "curved_folds", "mean_rel_edge_error",
                        "max_rel_edge_error", "rms_edge_error", "area_ratio", "time_ms", "warnings"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GT(j["straight_folds"].get<int>(), 0);
  EXPECT_LT(j["mean_rel_edge_error"].get<double>(), 1e-3);
  EXPECT_NEAR(j["area_ratio"].get<double>(), 1.0, 4e-3);
  EXPECT_TRUE(std::filesystem::file_size(tmp("pf_acc.obj")) > 100);
}

TEST(Cli, EveryAssetFolds) {
  for (const auto& e : std::filesystem::directory_iterator(PAPERFOLD_ASSETS)) {
    if (e.path().extension() != ".json") continue;
    CliRun r = run("fold " + e.path().string());
    ASSERT_EQ(r.code, 0) << e.path() << ": " << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["triangles"].get<int>(), 0) << e.path();
  }
}

TEST(Cli, LevelCutsTheRecursion) {
  CliRun full = run("fold " + asset("oblique-fold.json"));
  CliRun l0 = run("fold " + asset("oblique-fold.json") + " --level 0");
  ASSERT_EQ(full.code, 0);
  ASSERT_EQ(l0.code, 0);
  auto jf = nlohmann::json::parse(full.out), j0 = nlohmann::json::parse(l0.out);
  EXPECT_EQ(j0["level"].get<int>(), 0);
  EXPECT_GT(j0["max_rel_edge_error"].get<double>(), jf["max_rel_edge_error"].get<double>());
}

TEST(Cli, OptionFlagsOverrideSceneSettings) {
  CliRun r = run("fold " + asset("curved-fold.json") + " --curved-folds false");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["curved_folds"].get<int>(), 0);
  CliRun bad = run("fold " + asset("curved-fold.json") + " --length-tolerance -3");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--length-tolerance"), std::string::npos) << bad.err;
}

TEST(Cli, BadInputExitsTwoWithAMessage) {
  std::ofstream(tmp("pf_bad.json")) << "{\"pattern\": [[0,0],[1,0]], \"contour\": [[0,0,0],[1,0,0]]}";
  CliRun r = run("fold " + tmp("pf_bad.json") + " -o " + tmp("pf_bad.obj"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("at least 3 are needed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp("pf_bad.obj"))) << "nothing written for bad input";
  CliRun missing = run("fold /nonexistent.json");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos);
}

TEST(Cli, EmbeddedDefaultAndExamples) {
  CliRun r = run("fold");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out)["triangles"].get<int>(), 0);
  CliRun e = run("example cone -n 30");
  ASSERT_EQ(e.code, 0);
  EXPECT_NE(e.out.find("\"contour\""), std::string::npos);
  EXPECT_EQ(run("example nosuch").code, 2);
}

TEST(Cli, OutputsByExtensionSeveralAtOnce) {
  const std::string base = tmp("multi");
  CliRun r = run("fold " + asset("accordion.json") + " -o " + base + ".obj -o " + base + ".glb -o " + base +
                 ".ply -o " + base + ".fold -o " + base + ".svg --svg-labels --report " + base + ".json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* ext : {".obj", ".glb", ".ply", ".fold", ".svg", ".json"})
    EXPECT_GT(std::filesystem::file_size(base + ext), 100u) << ext;
  CliRun bad = run("fold " + asset("accordion.json") + " -o " + base + "2.obj -o " + base + "2.stl");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("unknown extension"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(base + "2.obj")) << "nothing written when one output is bad";
}

TEST(Cli, TextureImageGoesWithTheTexturedObjAndABadOneWritesNothing) {
  const std::string dir = tmp("texture");
  std::filesystem::create_directories(dir);
  // A real 1x1 PNG (the smallest valid file), and a file that only claims to be one.
  const unsigned char png[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 0x0d, 'I', 'H', 'D', 'R', 0, 0, 0, 1, 0, 0,
                               0, 1, 8, 2, 0, 0, 0, 0x90, 0x77, 0x53, 0xde, 0, 0, 0, 0x0c, 'I', 'D', 'A', 'T', 0x08, 0xd7,
                               0x63, 0xf8, 0xcf, 0xc0, 0, 0, 0x03, 0x01, 0x01, 0, 0x18, 0xdd, 0x8d, 0xb0, 0, 0, 0, 0,
                               'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  std::ofstream(dir + "/photo.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  std::ofstream(dir + "/fake.png") << "not a picture";
  CliRun ok = run("fold " + asset("accordion.json") + " -o " + dir + "/sheet.obj --texture " + dir + "/photo.png");
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/sheet.mtl")) << "--texture implies the textured OBJ";
  EXPECT_EQ(std::filesystem::file_size(dir + "/sheet.png"), sizeof png) << "the image itself, not the grid";
  CliRun bad = run("fold " + asset("accordion.json") + " -o " + dir + "/bad.obj --texture " + dir + "/fake.png");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("[bad_image]"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("fake.png"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.obj"));
}

TEST(Cli, ConvertFoldToScene) {
  // Our own FOLD export converts back into a scene that folds.
  const std::string f = tmp("conv.fold"), s = tmp("conv.json");
  ASSERT_EQ(run("fold " + asset("oblique-fold.json") + " -o " + f).code, 0);
  CliRun c = run("convert " + f + " " + s);
  ASSERT_EQ(c.code, 0) << c.err;
  CliRun r = run("fold " + s);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["max_rel_edge_error"].get<double>() < 1e-6, true);
  std::ofstream(tmp("broken.fold")) << "{\"vertices_coords\": [[0,0]], \"edges_vertices\": []}";
  CliRun b = run("convert " + tmp("broken.fold") + " " + tmp("never.json"));
  EXPECT_EQ(b.code, 2);
  EXPECT_FALSE(b.err.empty());
}

TEST(Cli, ConvertKeepsCreasesAndAnchorsAndIgnoreCreasesLeavesThemOut) {
  // A creased scene through FOLD and back: its creases and anchors survive, and fold the same.
  const std::string f = tmp("creased.fold"), s = tmp("creased.json");
  ASSERT_EQ(run("fold " + asset("creased-accordion.json") + " -o " + f).code, 0);
  CliRun c = run("convert " + f + " " + s);
  ASSERT_EQ(c.code, 0) << c.err;
  std::ifstream in(s);
  const nlohmann::json scene = nlohmann::json::parse(in);
  ASSERT_TRUE(scene.contains("creases"));
  ASSERT_TRUE(scene.contains("anchors"));
  int mv = 0;
  for (const auto& k : scene["creases"]) mv += k["assignment"] == "M" || k["assignment"] == "V";
  EXPECT_EQ(mv, 4);
  CliRun r = run("fold " + s);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json rep = nlohmann::json::parse(r.out);
  EXPECT_LT(rep["max_rel_edge_error"].get<double>(), 1e-9);
  EXPECT_EQ(rep["anchor_error"].get<double>(), 0);
  EXPECT_GE(rep["prescribed_creases"].get<int>(), 4);
  CliRun b = run("fold " + s + " --ignore-creases");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(nlohmann::json::parse(b.out)["prescribed_creases"].get<int>(), 0);
}

TEST(Cli, DragWritesTheDraggedSceneAndItsReport) {
  const std::string out = tmp("dragged.json"), report = tmp("drag_report.json");
  CliRun r = run("drag " + asset("accordion.json") + " --point 0 --by=0,0,0.3 --steps 10 -o " + out + " --report " + report);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(report);
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"steps", "solve_ms", "solve_ms_max", "reach_error", "max_edge_error", "max_chord_stretch",
                          "max_move", "inserted"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["steps"], 10);
  EXPECT_LT(j["reach_error"].get<double>(), 1e-3);
  EXPECT_LT(j["max_chord_stretch"].get<double>(), 1e-6);
  // The dragged scene folds as paper, with the settings it had.
  CliRun f = run("fold " + out);
  ASSERT_EQ(f.code, 0) << f.err;
  const auto fr = nlohmann::json::parse(f.out);
  EXPECT_LT(fr["max_rel_edge_error"].get<double>(), 0.01);
  // Chain mode on the same drag leaves a contour no simple sheet has.
  CliRun c = run("drag " + asset("accordion.json") + " --point 0 --by=0,0,0.3 --mode chain -o " + out + " --report " + report);
  ASSERT_EQ(c.code, 0) << c.err;
  std::ifstream cin(report);
  EXPECT_GT(nlohmann::json::parse(cin)["max_chord_stretch"].get<double>(), 0.01);
  std::remove(out.c_str());
  std::remove(report.c_str());
}

TEST(Cli, DragOfAFurtherPieceMovesItAndKeepsThePiecesInTheirPlaces) {
  // two-sheets: a folded square and a rolled plate; the plate's first point is lifted.
  const std::string out = tmp("dragged_piece.json");
  CliRun r = run("drag " + asset("two-sheets.json") + " --piece 1 --point 0 --by=0,0,0.05 --steps 5 -o " + out + " --report -");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out), orig(asset("two-sheets.json"));
  const auto j = nlohmann::json::parse(in), o = nlohmann::json::parse(orig);
  EXPECT_EQ(j["pattern"], o["pattern"]);  // the square is first, as it was, and unmoved
  EXPECT_EQ(j["contour"], o["contour"]);
  ASSERT_EQ(j["pieces"].size(), 1u);
  const auto& before = o["pieces"][0]["contour"][0], after = j["pieces"][0]["contour"][0];
  EXPECT_NEAR(after[2].get<double>() - before[2].get<double>(), 0.05, 1e-3);
  CliRun f = run("fold " + out);
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_LT(nlohmann::json::parse(f.out)["max_rel_edge_error"].get<double>(), 0.01);
  std::remove(out.c_str());
}

TEST(Cli, DragToATargetInsertsCreaseEndsBetweenNeighbours) {
  const std::string scene = tmp("flat.json"), out = tmp("flat_dragged.json"), report = tmp("flat_report.json");
  ASSERT_EQ(run("example flat-rigid -n 24 -o " + scene).code, 0);
  std::ifstream sin(scene);
  const auto s = nlohmann::json::parse(sin);
  const auto p0 = s["contour"][0];
  const std::string to = std::to_string(p0[0].get<double>()) + "," + std::to_string(p0[1].get<double>()) + "," +
                         std::to_string(p0[2].get<double>() + 0.2);
  CliRun r = run("drag " + scene + " --point 0 --pin 12 --to=" + to + " -o " + out + " --report " + report);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream rin(report), oin(out);
  const auto j = nlohmann::json::parse(rin);
  const auto d = nlohmann::json::parse(oin);
  ASSERT_GT(j["inserted"].size(), 0u);
  EXPECT_EQ(d["pattern"].size(), s["pattern"].size() + j["inserted"].size());
  EXPECT_EQ(d["settings"], s["settings"]);
  // The start points keep their order and pattern positions: they are a subsequence of the new pattern.
  size_t k = 0;
  for (const auto& p : d["pattern"])
    if (k < s["pattern"].size() && p == s["pattern"][k]) ++k;
  EXPECT_EQ(k, s["pattern"].size());
  std::remove(scene.c_str());
  std::remove(out.c_str());
  std::remove(report.c_str());
}

TEST(Cli, ADragOfACreasePatternMovesItAsRigidOrigamiAndFoldsBackExactly) {
  const std::string out = tmp("miura_dragged.json"), report = tmp("miura_drag_report.json");
  CliRun r = run("drag " + asset("miura-ori.json") + " --point 0 --by=0.3,0.3,0.4 -o " + out + " --report " + report);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream rin(report), oin(out);
  const auto j = nlohmann::json::parse(rin);
  const auto d = nlohmann::json::parse(oin);
  EXPECT_TRUE(j["crease_drag"].get<bool>());
  EXPECT_LT(j["max_edge_error"].get<double>(), 1e-8);
  EXPECT_GT(j["max_move"].get<double>(), 0.01) << "the rest of the sheet folds along";
  // The dragged scene is the folded frame: crease points inside as anchors, no new creases.
  EXPECT_GT(d["anchors"].size(), 0u);
  CliRun f = run("fold " + out);
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_LT(nlohmann::json::parse(f.out)["max_rel_edge_error"].get<double>(), 1e-8);
  for (const auto& x : {out, report}) std::remove(x.c_str());
}

TEST(Cli, MakeValidFoldsTheNearestSheetAndADragWithNoMoveWritesIt) {
  const std::string bad = tmp("chain_dragged.json"), valid = tmp("made_valid.json"), report = tmp("mv_report.json");
  ASSERT_EQ(run("drag " + asset("accordion.json") + " --point 0 --by=0,0,0.4 --mode chain -o " + bad + " --report " + report).code, 0);
  CliRun plain = run("fold " + bad);
  ASSERT_EQ(plain.code, 0) << plain.err;
  CliRun mv = run("fold " + bad + " --make-valid");
  ASSERT_EQ(mv.code, 0) << mv.err;
  const auto p = nlohmann::json::parse(plain.out), m = nlohmann::json::parse(mv.out);
  EXPECT_GT(p["max_rel_edge_error"].get<double>(), 0.05);
  EXPECT_LT(m["max_rel_edge_error"].get<double>(), 0.01);
  ASSERT_TRUE(m.contains("make_valid"));
  EXPECT_GT(m["make_valid"]["max_move"].get<double>(), 0);
  // `drag` with a zero move makes the contour valid and writes it.
  CliRun d = run("drag " + bad + " --point 0 --by=0,0,0 -o " + valid + " --report " + report);
  ASSERT_EQ(d.code, 0) << d.err;
  std::ifstream rin(report);
  const auto r = nlohmann::json::parse(rin);
  EXPECT_TRUE(r["made_valid"].get<bool>());
  EXPECT_LT(r["max_chord_stretch"].get<double>(), 1e-6);
  CliRun f = run("fold " + valid);
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_LT(nlohmann::json::parse(f.out)["max_rel_edge_error"].get<double>(), 0.01);
  for (const auto& x : {bad, valid, report}) std::remove(x.c_str());
}

TEST(Cli, AnimateWritesTheGlbFoldObjSequenceAndReport) {
  const std::string scene = tmp("pf_anim.json");
  ASSERT_EQ(run("example opening-fold -n 64 -o " + scene).code, 0);
  const std::string frames = tmp("pf_anim_frames") + "/f_%03d.obj";
  CliRun r = run("animate " + scene + " --fps 12 -o " + tmp("pf_anim.glb") + " -o " + tmp("pf_anim.fold") + " -o " + frames +
                 " --report " + tmp("pf_anim_report.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(tmp("pf_anim_report.json"));
  const auto j = nlohmann::ordered_json::parse(in);
  const std::vector<std::string> keys = {"frames", "fps", "topology_changes", "max_mean_rel_edge_error",
                                         "max_max_rel_edge_error", "max_vertex_step", "time_ms"};
  std::vector<std::string> first;
  for (auto it = j.begin(); it != j.end() && first.size() < keys.size(); ++it) first.push_back(it.key());
  EXPECT_EQ(first, keys) << "the contract keys first, in order";
  EXPECT_EQ(j["frames"].get<int>(), 13) << "round(1 s x 12) + 1";
  EXPECT_EQ(j["topology_changes"].get<int>(), 0);
  EXPECT_EQ(j["method"], "hinges");
  EXPECT_LT(j["max_max_rel_edge_error"].get<double>(), 1e-9);
  for (int k : {0, 12})
    EXPECT_TRUE(std::filesystem::exists(tmp("pf_anim_frames") + "/f_" + (k ? "012" : "000") + ".obj"));
  EXPECT_FALSE(std::filesystem::exists(tmp("pf_anim_frames") + "/f_013.obj"));
  std::ifstream fold(tmp("pf_anim.fold"));
  const auto f = nlohmann::json::parse(fold);
  EXPECT_EQ(f["file_frames"].size(), 13u);
  EXPECT_EQ(f["file_frames"][12]["vertices_coords"].size(), f["vertices_coords"].size());
  std::filesystem::remove_all(tmp("pf_anim_frames"));
}
