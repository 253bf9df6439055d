#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/mesh_formats.h"
#include "io/scene_json.h"

using namespace paperfold;

namespace {
std::string first(const io::SceneLoad& L) { return L.errors.empty() ? "" : L.errors[0].text; }
const char* kGood = R"({"name": "sq", "pattern": [[0,0],[1,0],[1,1],[0,1]],
  "contour": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "settings": {"length_tolerance": 0.001, "curved_folds": false}})";
}  // namespace

TEST(SceneJson, ReadsPointsAndSettings) {
  io::SceneLoad L = io::parse_scene_json(kGood);
  ASSERT_TRUE(L.ok()) << first(L);
  EXPECT_EQ(L.scene->name, "sq");
  EXPECT_EQ(L.scene->pattern.size(), 4u);
  EXPECT_EQ(L.scene->contour[2], Vec3(1, 1, 0));
  EXPECT_DOUBLE_EQ(L.scene->settings.length_tolerance, 0.001);
  EXPECT_FALSE(L.scene->settings.curved_folds);
}

TEST(SceneJson, RoundTripsThroughText) {
  io::SceneLoad L = io::parse_scene_json(kGood);
  ASSERT_TRUE(L.ok());
  io::SceneLoad L2 = io::parse_scene_json(io::scene_to_json(*L.scene));
  ASSERT_TRUE(L2.ok()) << first(L2);
  EXPECT_EQ(L2.scene->pattern, L.scene->pattern);
  EXPECT_EQ(L2.scene->contour, L.scene->contour);
  EXPECT_EQ(L2.scene->settings.curved_folds, false);
}

TEST(SceneJson, MalformedJsonNamesLineAndColumn) {
  io::SceneLoad L = io::parse_scene_json("{\n  \"pattern\": [[0,0],\n  [1,0]\n  \"contour\": []\n}", "bad.json");
  ASSERT_FALSE(L.ok());
  EXPECT_EQ(L.errors[0].code, "malformed_json");
  EXPECT_NE(first(L).find("bad.json: malformed JSON at line 4"), std::string::npos) << first(L);
}

TEST(SceneJson, EmptyAndTruncatedFiles) {
  EXPECT_EQ(io::parse_scene_json("").errors[0].code, "empty_file");
  EXPECT_EQ(io::parse_scene_json("  \n").errors[0].code, "empty_file");
  EXPECT_EQ(io::parse_scene_json(std::string(kGood).substr(0, 40)).errors[0].code, "malformed_json");
}

TEST(SceneJson, WrongTypesNameTheField) {
  auto L = io::parse_scene_json(R"({"pattern": [[0,0],[1,"x"],[1,1]], "contour": [[0,0,0],[1,0,0],[1,1,0]]})");
  EXPECT_NE(first(L).find("pattern[1] must be [x, y] numbers"), std::string::npos) << first(L);
  L = io::parse_scene_json(R"({"pattern": [[0,0],[1,0],[1,1]], "contour": [[0,0,0],[1,0],[1,1,0]]})");
  EXPECT_NE(first(L).find("contour[1] must be [x, y, z] numbers"), std::string::npos) << first(L);
  L = io::parse_scene_json(R"({"pattern": 3, "contour": []})");
  EXPECT_NE(first(L).find("\"pattern\" must be an array"), std::string::npos) << first(L);
  L = io::parse_scene_json(R"({"contour": []})");
  EXPECT_NE(first(L).find("missing \"pattern\""), std::string::npos) << first(L);
  L = io::parse_scene_json(R"([1, 2])");
  EXPECT_EQ(L.errors[0].code, "wrong_type");
}

TEST(SceneJson, BadSettingsAreNamed) {
  auto L = io::parse_scene_json(R"({"pattern": [[0,0],[1,0],[1,1]], "contour": [[0,0,0],[1,0,0],[1,1,0]],
    "settings": {"max_depth": "deep"}})");
  EXPECT_NE(first(L).find("settings.max_depth must be an integer"), std::string::npos) << first(L);
  L = io::parse_scene_json(R"({"pattern": [[0,0],[1,0],[1,1]], "contour": [[0,0,0],[1,0,0],[1,1,0]],
    "settings": {"max_depth": 1000000000000}})");
  EXPECT_NE(first(L).find("settings.max_depth"), std::string::npos) << first(L);
  L = io::parse_scene_json(R"({"pattern": [[0,0],[1,0],[1,1]], "contour": [[0,0,0],[1,0,0],[1,1,0]],
    "settings": {"colour": 3}})");
  ASSERT_TRUE(L.ok());
  ASSERT_EQ(L.warnings.size(), 1u);
  EXPECT_NE(L.warnings[0].text.find("unknown setting \"colour\""), std::string::npos);
}

TEST(SceneJson, DeeplyNestedInputIsRefused) {
  std::string deep(100000, '[');
  auto L = io::parse_scene_json(deep);
  ASSERT_FALSE(L.ok());
  EXPECT_EQ(L.errors[0].code, "too_deep");
}

TEST(SceneJson, MissingFileIsNamed) {
  auto L = io::load_scene_file("/nonexistent/scene.json");
  ASSERT_FALSE(L.ok());
  EXPECT_NE(first(L).find("/nonexistent/scene.json: cannot open"), std::string::npos);
}

TEST(SceneJson, ADirectoryIsNotAnEmptyFile) {
  const auto dir = std::filesystem::temp_directory_path() / "paperfold_io_test_dir.json";
  std::filesystem::create_directories(dir);
  for (const io::SceneLoad& L : {io::load_scene_file(dir.string()), io::load_any_scene(dir.string())}) {
    ASSERT_FALSE(L.ok());
    EXPECT_EQ(L.errors[0].code, "cannot_open") << L.errors[0].text;
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneJson, SaveReplacesAtomically) {
  auto dir = std::filesystem::temp_directory_path() / "paperfold_io_test";
  std::filesystem::create_directories(dir);
  auto path = (dir / "s.json").string();
  Scene s = *io::parse_scene_json(kGood).scene;
  ASSERT_EQ(io::save_scene_file(path, s), "");
  auto L = io::load_scene_file(path);
  ASSERT_TRUE(L.ok());
  EXPECT_EQ(L.scene->contour, s.contour);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_NE(io::save_scene_file("/nonexistent/dir/s.json", s), "");
}

TEST(SceneJson, EmbeddedDefaultSceneFolds) {
  Scene s = io::default_scene();
  EXPECT_GE(s.pattern.size(), 3u);
  EXPECT_EQ(s.pattern.size(), s.contour.size());
}
