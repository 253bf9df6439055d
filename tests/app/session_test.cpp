// The studio's session without a window: dirty state, messages and their wording, colours that mean
// one thing. (App holds no GL object until a window opens.)
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/studio.h"
#include "core/examples/examples.h"
#include "editor/gesture.h"

using namespace paperfold;
using namespace paperfold::app;

namespace {

void settle(App& a) {
  a.worker.wait_idle();
  collect(a);
}

Scene stretched_square() {
  Scene s;
  s.name = "stretched";
  s.pattern = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  s.contour = {{0, 0, 0}, {5, 0, 0}, {5, 5, 0}, {0, 1, 0}};
  return s;
}

TEST(Session, UndoBackToTheSavedStateIsClean) {
  App a;
  set_scene(a, make_example("accordion", 24).scene, "accordion.json");
  settle(a);
  EXPECT_FALSE(a.unsaved);
  const Scene before = a.scene;
  a.scene.contour[0] += Vec3(0, 0, 0.1);
  commit_edit(a, before, "drag");
  EXPECT_TRUE(a.unsaved);
  step_history(a, false);
  EXPECT_FALSE(a.unsaved) << "undo brought back the saved state";
  step_history(a, true);
  EXPECT_TRUE(a.unsaved);
  // A new edit after undo drops the redo tail; the saved state is then out of reach.
  step_history(a, false);
  const Scene b2 = a.scene;
  a.scene.contour[1] += Vec3(0, 0, 0.1);
  commit_edit(a, b2, "drag");
  step_history(a, false);
  EXPECT_FALSE(a.unsaved) << "back at the saved state again";
  settle(a);
}

TEST(Session, AFailedOpenKeepsTheSheetsWarningsAndSaysWhereItLooked) {
  App a;
  set_scene(a, stretched_square(), "stretched.json");
  settle(a);
  ASSERT_FALSE(a.messages.empty());
  const auto warnings = a.messages;
  open_scene(a, "no/such/scene.json");
  EXPECT_EQ(a.messages.size(), warnings.size()) << "the sheet still has its warnings";
  EXPECT_EQ(a.messages[0].text, warnings[0].text);
  EXPECT_TRUE(a.status_error);
  const std::string where = (std::filesystem::current_path() / "no/such/scene.json").lexically_normal().string();
  EXPECT_EQ(a.status.rfind("could not open " + where + ": ", 0), 0u) << a.status;
  EXPECT_EQ(a.status.find("scene.json"), a.status.rfind("scene.json")) << "the path said once: " << a.status;
  settle(a);
}

TEST(Session, OneProblemOneMessage) {
  App a;
  set_scene(a, stretched_square(), "stretched.json");
  settle(a);
  int stretched = -1;
  for (const auto& m : a.messages)
    if (m.code == "stretched_edge") stretched = m.index;
  ASSERT_GE(stretched, 0);
  const std::string name = "contour edge " + std::to_string(stretched) + "-" + std::to_string((stretched + 1) % 4) + " ";
  int naming = 0;
  for (const auto& m : a.messages) naming += m.text.find(name) != std::string::npos;
  EXPECT_EQ(naming, 1) << "the stretched edge is not named again as distorted";
  for (const auto& m : a.messages) EXPECT_EQ(m.text.find("error colours"), std::string::npos) << m.text;
}

TEST(Session, SavedAndMadeValidSayWhereAndWhat) {
  const auto dir = std::filesystem::temp_directory_path() / ("pf_session_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  App a;
  set_scene(a, make_example("accordion", 24).scene, "scene.json");
  settle(a);
  save_scene(a);
  EXPECT_EQ(a.status, "saved " + (dir / "scene.json").string());
  EXPECT_FALSE(a.status_error);
  // A chain drag leaves a contour no sheet has; Make valid says which point moved most.
  editor::DragGesture g = editor::DragGesture::press_sheet(a.scene, nullptr, {0}, 0, {}, editor::DragMode::Chain);
  g.move_by(Vec3(0, 0, 0.8));
  a.scene = g.scene();
  ASSERT_TRUE(make_contour_valid(a));
  EXPECT_EQ(a.status.rfind("made valid: contour point ", 0), 0u) << a.status;
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);
  settle(a);
}

TEST(Colours, LevelColoursAvoidTheColoursThatMeanSomethingElse) {
  for (int level = 0; level < 10; ++level) {
    const glm::vec3 c = level_color(level);
    for (const glm::vec3& other : {kMountain, kValley, kStretched, kNewFold, kHovered, kCrossing, glm::vec3(0.55f)})
      EXPECT_GT(glm::length(c - other), 0.25f) << "level " << level;
  }
  EXPECT_GT(glm::length(kHovered - kNewFold), 0.5f) << "a hovered point is not a new fold";
}

}  // namespace

namespace {

TEST(Session, AFoldFilesWarningsAreSaidAndStayAfterTheFoldAndItsCreasesAreKept) {
  const auto path = std::filesystem::temp_directory_path() / ("pf_session_" + std::to_string(::getpid()) + ".fold");
  std::ofstream(path) << R"({"vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"],
    "faces_vertices": [[0,1,2],[0,2,3]]})";
  App a;
  set_scene(a, make_example("accordion", 24).scene, "accordion.json");
  settle(a);
  open_scene(a, path.string());
  settle(a);
  bool said = false;
  for (const auto& m : a.messages) said |= m.code == "flat_only";
  EXPECT_TRUE(said) << "the panel says it after the fold arrived";
  ASSERT_EQ(a.scene.creases.size(), 1u);
  EXPECT_EQ(a.result.prescribed_creases, 1);
  std::filesystem::remove(path);
}

}  // namespace

namespace session_switch {

// Everything a user sees of a scene, to compare one opened after another with one opened fresh.
void expect_same_studio(const App& a, const App& b) {
  EXPECT_TRUE(same_geometry(a.scene, b.scene));
  EXPECT_EQ(a.scene.name, b.scene.name);
  EXPECT_TRUE(same_keyframes(a.scene.keyframes, b.scene.keyframes));
  EXPECT_TRUE(a.options == b.options);
  ASSERT_EQ(a.have_result, b.have_result);
  EXPECT_EQ(a.result.mesh.position.size(), b.result.mesh.position.size());
  EXPECT_EQ(a.result.mesh.triangles.size(), b.result.mesh.triangles.size());
  EXPECT_EQ(a.result.prescribed_creases, b.result.prescribed_creases);
  EXPECT_EQ(a.result.straight_folds, b.result.straight_folds);
  EXPECT_EQ(a.messages.size(), b.messages.size());
  EXPECT_EQ(a.selection.points, b.selection.points);
  EXPECT_EQ(a.pinned, b.pinned);
  EXPECT_EQ(a.history.size(), b.history.size());
  EXPECT_EQ(a.unsaved, b.unsaved);
  EXPECT_EQ(a.image_path, b.image_path);
  EXPECT_EQ(a.timeline.showing, b.timeline.showing);
}

TEST(Session, SwitchingScenesReplacesEverythingTheOldOneHad) {
  // A scene with creases, pins, a selection, an edit, an image and a shown animation frame, then
  // another example: the studio is as if that example had been opened first.
  for (const char* second : {"accordion.json", "rolling-cylinder.json", "miura-ori.json"}) {
    App a;
    open_example(a, "creased-accordion.json");
    settle(a);
    ASSERT_TRUE(a.have_result);
    a.pinned = {1, 2};
    a.selection.click(3, false);
    a.image_path = "paper.png";
    const Scene before = a.scene;
    a.scene.contour[0] += Vec3(0, 0, 0.05);
    commit_edit(a, before, "drag");
    request_fold(a);  // in flight when the next scene opens
    open_example(a, second);
    settle(a);
    App b;
    open_example(b, second);
    settle(b);
    SCOPED_TRACE(second);
    expect_same_studio(a, b);
  }
}

TEST(Session, SetKeyStoresTheFrameOnScreenAsOneUndoStep) {
  App a;
  open_example(a, "rolling-cylinder.json");
  settle(a);
  ASSERT_GE(a.scene.keyframes.size(), 2u);
  const std::vector<Keyframe> keys = a.scene.keyframes;
  const double t = 0.574 * (keys.back().time - keys.front().time) + keys.front().time;
  timeline_show(a, t);
  ASSERT_TRUE(a.timeline.showing);
  const std::vector<Vec3> shown = shown_contour(a);
  EXPECT_NE(shown, a.scene.contour) << "the frame at t is not the edited pose";
  set_key(a);
  auto at = std::find_if(a.scene.keyframes.begin(), a.scene.keyframes.end(), [&](const Keyframe& k) { return std::abs(k.time - t) < 1e-9; });
  ASSERT_NE(at, a.scene.keyframes.end());
  EXPECT_EQ(at->contour, shown) << "the key is the contour the user saw";
  EXPECT_EQ(a.scene.contour, shown) << "and the contour points stay on the sheet";
  EXPECT_TRUE(a.unsaved);
  EXPECT_EQ(a.history.size(), 1u);
  step_history(a, false);
  EXPECT_TRUE(same_keyframes(a.scene.keyframes, keys)) << "undo takes the key back";
  EXPECT_FALSE(a.unsaved);
  step_history(a, true);
  EXPECT_EQ(a.scene.keyframes.size(), keys.size() + 1);
  delete_key(a);
  EXPECT_EQ(a.scene.keyframes.size(), keys.size());
  EXPECT_EQ(a.history.size(), 2u);
  settle(a);
}

TEST(Session, AScreenshotNeverOverwritesAFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("pf_shots_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "paperfold-001.png") << "an earlier run's";
  std::ofstream(dir / "paperfold-002.png") << "another";
  int counter = 0;
  const std::string next = next_shot_path(dir.string(), counter);
  EXPECT_EQ(std::filesystem::path(next).filename(), "paperfold-003.png");
  std::filesystem::remove_all(dir);
}

}  // namespace session_switch
