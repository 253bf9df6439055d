// Runs `paperfold view` in a real window under Xvfb and asserts on the pixels of the screenshot.
#include <gtest/gtest.h>

#include "view_support.h"

#include <cmath>
#include <stb_image.h>
#include <stb_image_write.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int kPanel = 410;  // the studio panel's width (src/app/studio.h kPanelWidth)

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[(size_t(y) * w + x) * 3]; }
};

// Renders `scene` (asset name) with extra args; fails the test if the window could not be used.
Image view(const std::string& scene, const std::string& extra, const std::string& png) {
  std::string out = tmp(png);
  std::filesystem::remove(out);
  std::string cmd = std::string("timeout 90 ") + XVFB_RUN + " -a -s '-screen 0 1400x900x24' " + PAPERFOLD_BIN +
                    " view " + std::string(PAPERFOLD_ASSETS) + "/" + scene + " --screenshot " + out +
                    " --size 1200x700 " + extra + " > " + out + ".log 2>&1";
  int rc = shell(cmd);
  EXPECT_EQ(rc, 0) << cmd;
  Image img;
  int n = 0;
  unsigned char* data = stbi_load(out.c_str(), &img.w, &img.h, &n, 3);
  EXPECT_NE(data, nullptr) << "no screenshot at " << out;
  if (data) {
    img.rgb.assign(data, data + size_t(img.w) * img.h * 3);
    stbi_image_free(data);
  }
  return img;
}

// Counts pixels in the sheet (3D) view, right of the panel and the pattern view.
template <class Pred>
long count_in_sheet_view(const Image& img, Pred pred) {
  long c = 0;
  const int x0 = kPanel + (img.w - kPanel) / 2 + 4;
  for (int y = 0; y < img.h; ++y)
    for (int x = x0; x < img.w; ++x)
      if (pred(img.at(x, y))) ++c;
  return c;
}

bool paper(const unsigned char* p) { return p[0] > 120 && p[0] >= p[2] + 8 && p[1] >= p[2] + 4 && p[0] - p[1] < 40; }
bool red(const unsigned char* p) { return p[0] > 150 && p[1] < 110 && p[2] < 110; }
bool blue(const unsigned char* p) { return p[2] > 150 && p[0] < 110 && p[1] < 150; }
bool yellow(const unsigned char* p) { return p[0] > 200 && p[1] > 160 && p[2] < 80; }

// Counts pixels in the pattern (2D) view, between the panel and the sheet view.
template <class Pred>
long count_in_pattern_view(const Image& img, Pred pred) {
  long c = 0;
  const int x1 = kPanel + (img.w - kPanel) / 2 - 4;
  for (int y = 0; y < img.h; ++y)
    for (int x = 344; x < x1; ++x)
      if (pred(img.at(x, y))) ++c;
  return c;
}

}  // namespace

TEST(View, SheetIsDrawnWithCreasesOnAFoldedScene) {
  Image img = view("accordion.json", "--camera iso", "accordion.png");
  ASSERT_EQ(img.w, 1200);
  ASSERT_EQ(img.h, 700);
  const long sheet_area = (img.w - kPanel) / 2 * img.h;
  EXPECT_GT(count_in_sheet_view(img, paper), sheet_area / 20) << "the paper sheet is visible in the 3D view";
  EXPECT_GT(count_in_sheet_view(img, red) + count_in_sheet_view(img, blue), 50) << "mountain/valley creases drawn";
}

TEST(View, FlatSheetHasNoCreaseColours) {
  Image img = view("flat-rigid.json", "--camera iso", "flat.png");
  ASSERT_GT(img.w, 0);
  EXPECT_GT(count_in_sheet_view(img, paper), 1000);
  EXPECT_EQ(count_in_sheet_view(img, red) + count_in_sheet_view(img, blue), 0);
}

TEST(View, LevelStepThroughChangesTheImage) {
  Image full = view("oblique-fold.json", "--camera iso", "full.png");
  Image l0 = view("oblique-fold.json", "--camera iso --level 0", "level0.png");
  ASSERT_EQ(full.rgb.size(), l0.rgb.size());
  long diff = 0;
  for (size_t i = 0; i < full.rgb.size(); ++i) diff += full.rgb[i] != l0.rgb[i];
  EXPECT_GT(diff, 1000) << "level 0 (no folds) must look different from the folded sheet";
}

TEST(View, ErrorColourMapReplacesThePaperInBothViews) {
  Image plain = view("curved-fold.json", "--camera iso", "cf_plain.png");
  Image err = view("curved-fold.json", "--camera iso --error", "cf_error.png");
  ASSERT_GT(plain.w, 0);
  ASSERT_GT(err.w, 0);
  // Errors are small on this scene: the map's low end (blue) covers both sheets instead of paper.
  EXPECT_GT(count_in_pattern_view(plain, paper), 20000);
  EXPECT_LT(count_in_pattern_view(err, paper), count_in_pattern_view(plain, paper) / 20);
  EXPECT_GT(count_in_pattern_view(err, blue), 20000) << "error colours in the pattern view";
  EXPECT_GT(count_in_sheet_view(err, blue), 5000) << "error colours in the sheet view";
}

TEST(View, ALevelsNewFoldsAreYellowInTheSheetView) {
  Image full = view("accordion.json", "--camera iso", "acc_full.png");
  Image l2 = view("accordion.json", "--camera iso --level 2", "acc_l2.png");
  ASSERT_GT(full.w, 0);
  ASSERT_GT(l2.w, 0);
  EXPECT_EQ(count_in_sheet_view(full, yellow), 0);
  EXPECT_GT(count_in_sheet_view(l2, yellow), 50) << "the folds of level 2 highlighted on the sheet";
  EXPECT_GT(count_in_pattern_view(l2, yellow), 50) << "and in the pattern";
}

TEST(View, AnImageOnTheSheetReplacesThePaperAndABadOneIsRefused) {
  const std::string png = tmp("green.png");
  std::vector<unsigned char> rgb(16 * 16 * 3);
  for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = 30, rgb[i + 1] = 200, rgb[i + 2] = 60;
  ASSERT_TRUE(stbi_write_png(png.c_str(), 16, 16, 3, rgb.data(), 16 * 3));
  auto green = [](const unsigned char* p) { return p[1] > 120 && p[1] > p[0] + 60 && p[1] > p[2] + 60; };
  Image img = view("curved-fold.json", "--camera iso --texture " + png, "textured.png");
  ASSERT_GT(img.w, 0);
  EXPECT_GT(count_in_pattern_view(img, green), 20000) << "the image in the pattern view";
  EXPECT_GT(count_in_sheet_view(img, green), 5000) << "and on the folded sheet";
  EXPECT_LT(count_in_pattern_view(img, paper), count_in_pattern_view(img, green) / 5) << "little paper left";
  const std::string fake = tmp("fake.png");
  std::ofstream(fake) << "not an image";
  BinaryRun r = run_binary("view --texture " + fake + " --screenshot " + tmp("never2.png"), "fake");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("[bad_image]"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp("never2.png")));
}

TEST(View, DoubleScaleScreenshotHasBothViewsAtTwiceTheirPixels) {
  Image img = view("accordion.json", "--camera iso --scale 2", "accordion_2x.png");
  ASSERT_EQ(img.w, (1200 - kPanel) * 2) << "both views, without the panel";
  ASSERT_EQ(img.h, 700 * 2);
  long paper_px = 0, crease_px = 0;
  for (int y = 0; y < img.h; ++y)
    for (int x = img.w / 2; x < img.w; ++x) {
      paper_px += paper(img.at(x, y));
      crease_px += red(img.at(x, y)) || blue(img.at(x, y));
    }
  EXPECT_GT(paper_px, 40000) << "the sheet in the right half";
  EXPECT_GT(crease_px, 200) << "creases drawn at the doubled width";
}

TEST(View, BadSceneFailsWithAMessageNotACrash) {
  std::string bad = tmp("bad.json");
  std::ofstream(bad) << "{\"pattern\": [[0,0],[1,0]]";
  BinaryRun r = run_binary("view " + bad + " --screenshot " + tmp("never.png"), "bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp("never.png")));
}

TEST(View, WithoutADisplayTheStudioPointsToXvfbAndTheCli) {
  BinaryRun r = run_binary("", "nodisplay", false);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("paperfold fold"), std::string::npos) << r.err;
}

// The real studio driven by xdotool (tests/app/drag_e2e.sh): press on contour point 0 in the 3D view,
// drag it, F12, Ctrl+Q. The studio asks about the unsaved change instead of quitting; S saves and quits.
// The saved scene has the point moved; the screenshot after differs from before.
TEST(Studio, DraggingAContourPointWithTheMouseRefoldsAndSaves) {
  const std::string work = tmp("e2e");
  std::filesystem::remove_all(work);
  const std::string scene = std::string(PAPERFOLD_ASSETS) + "/oblique-fold.json";
  std::string cmd = std::string("timeout 90 ") + XVFB_RUN + " -a -s '-screen 0 1600x1000x24' " + PAPERFOLD_E2E + " " +
                    PAPERFOLD_BIN + " " + scene + " " + work + " > " + work + ".log 2>&1";
  ASSERT_EQ(shell(cmd), 0) << cmd;
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  auto first_contour_point = [](const std::string& s) {
    auto at = s.find("\"contour\"");
    if (at == std::string::npos) return std::string();
    auto open = s.find('[', s.find('[', at) + 1);
    return s.substr(open, s.find(']', open) - open);
  };
  const std::string before = slurp(scene), after = slurp(work + "/scene.json");
  EXPECT_TRUE(std::filesystem::exists(work + "/asked")) << "Ctrl+Q with unsaved changes did not quit at once";
  EXPECT_EQ(slurp(work + "/exit_code"), "0\n") << "S in the prompt saved and quit";
  ASSERT_NE(first_contour_point(after), "") << "the prompt's save wrote a scene";
  EXPECT_NE(first_contour_point(before), first_contour_point(after)) << "contour point 0 moved";
  Image a, b;
  int n = 0;
  unsigned char* p1 = stbi_load((work + "/paperfold-001.png").c_str(), &a.w, &a.h, &n, 3);
  unsigned char* p2 = stbi_load((work + "/paperfold-002.png").c_str(), &b.w, &b.h, &n, 3);
  ASSERT_TRUE(p1 && p2) << "F12 wrote a screenshot before and after the drag";
  ASSERT_EQ(a.w * a.h, b.w * b.h);
  long diff = 0;
  for (long i = 0; i < long(a.w) * a.h * 3; ++i) diff += p1[i] != p2[i];
  stbi_image_free(p1);
  stbi_image_free(p2);
  EXPECT_GT(diff, 2000) << "the sheet was refolded on screen";
  // One camera: `view` at the studio's size shows the sheet view as the studio's first frame did
  // (F12 before the drag), within 2 % of its pixels (the hovered point and text aside).
  const std::string shot = tmp("same_camera.png");
  ASSERT_EQ(shell(std::string("timeout 90 ") + XVFB_RUN + " -a -s '-screen 0 1400x900x24' " + PAPERFOLD_BIN + " view " +
                  scene + " --screenshot " + shot + " > " + shot + ".log 2>&1"),
            0);
  Image v;
  p1 = stbi_load((work + "/paperfold-001.png").c_str(), &a.w, &a.h, &n, 3);
  p2 = stbi_load(shot.c_str(), &v.w, &v.h, &n, 3);
  ASSERT_TRUE(p1 && p2);
  ASSERT_EQ(a.w, v.w);
  ASSERT_EQ(a.h, v.h);
  const int x0 = 410 + (a.w - 410) / 2 + 2;  // the sheet view: right of the panel and the pattern view
  long differ = 0, pixels = 0;
  for (int y = 0; y < a.h; ++y)
    for (int x = x0; x < a.w; ++x, ++pixels) {
      const unsigned char *q1 = p1 + (size_t(y) * a.w + x) * 3, *q2 = p2 + (size_t(y) * a.w + x) * 3;
      differ += std::abs(q1[0] - q2[0]) + std::abs(q1[1] - q2[1]) + std::abs(q1[2] - q2[2]) > 40;
    }
  stbi_image_free(p1);
  stbi_image_free(p2);
  EXPECT_LT(double(differ) / double(pixels), 0.02) << differ << " of " << pixels << " pixels differ";
  // A second run in the same folder numbers its screenshots past the first run's, which stay.
  const auto first_size = std::filesystem::file_size(work + "/paperfold-001.png");
  ASSERT_EQ(shell(cmd), 0) << cmd;
  EXPECT_TRUE(std::filesystem::exists(work + "/paperfold-003.png"));
  EXPECT_TRUE(std::filesystem::exists(work + "/paperfold-004.png"));
  EXPECT_EQ(std::filesystem::file_size(work + "/paperfold-001.png"), first_size);
}

// The default size of `view` shows the whole panel (the studio's own size: nothing to scroll).
TEST(View, TheDefaultSizeShowsTheWholePanel) {
  const std::string out = tmp("default_size.png");
  const std::string cmd = std::string("timeout 90 ") + XVFB_RUN + " -a -s '-screen 0 1600x1000x24' " + PAPERFOLD_BIN +
                          " view --screenshot " + out + " > " + out + ".log 2>&1";
  ASSERT_EQ(shell(cmd), 0) << cmd;
  std::ifstream in(out + ".log");
  std::stringstream log;
  log << in.rdbuf();
  EXPECT_NE(log.str().find("(fits)"), std::string::npos) << log.str();
  int w = 0, h = 0, n = 0;
  unsigned char* p = stbi_load(out.c_str(), &w, &h, &n, 3);
  ASSERT_NE(p, nullptr);
  stbi_image_free(p);
  EXPECT_EQ(w, 1400);
  EXPECT_EQ(h, 900);
}

// With the error colours on, creases stay as thin grey lines in the pattern view (a flat sheet has
// none), apart from the outline's darker brown.
TEST(View, CreasesStayVisibleInTheErrorView) {
  auto grey = [](const unsigned char* p) {
    return std::abs(p[0] - 77) < 12 && std::abs(p[1] - 77) < 12 && std::abs(p[2] - 77) < 12;
  };
  Image folded = view("accordion.json", "--error", "accordion_error_creases.png");
  Image flat = view("flat-rigid.json", "--error", "flat_error_creases.png");
  EXPECT_GT(count_in_pattern_view(folded, grey), count_in_pattern_view(flat, grey) + 400) << "the accordion's creases";
}

// The point under the cursor is cyan, not the yellow of a level's new folds.
TEST(Studio, AHoveredPointIsCyanNotTheLevelsYellow) {
  const std::string work = tmp("hover");
  std::filesystem::remove_all(work);
  const std::string scene = std::string(PAPERFOLD_ASSETS) + "/flat-rigid.json";
  std::string cmd = std::string("timeout 90 ") + XVFB_RUN + " -a -s '-screen 0 1600x1000x24' " + PAPERFOLD_HOVER_E2E +
                    " " + PAPERFOLD_BIN + " " + scene + " " + work + " > " + work + ".log 2>&1";
  ASSERT_EQ(shell(cmd), 0) << cmd;
  std::ifstream pt(work + "/point.txt");
  int px = -1, py = -1;
  pt >> px >> py;
  Image img;
  int n = 0;
  unsigned char* data = stbi_load((work + "/paperfold-001.png").c_str(), &img.w, &img.h, &n, 3);
  ASSERT_NE(data, nullptr) << "F12 wrote a screenshot";
  img.rgb.assign(data, data + size_t(img.w) * img.h * 3);
  stbi_image_free(data);
  ASSERT_TRUE(px >= 3 && py >= 3 && px + 3 < img.w && py + 3 < img.h) << px << " " << py;
  int cyan = 0, yellowish = 0;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const unsigned char* p = img.at(px + dx, py + dy);
      cyan += p[0] < 60 && p[1] > 150 && p[2] > 170;
      yellowish += yellow(p);
    }
  EXPECT_GT(cyan, 10) << "the hovered point is drawn in the hover colour";
  EXPECT_EQ(yellowish, 0);
}

TEST(View, AnAnimatedSceneShowsItsFrameAtTheGivenTime) {
  Image start = view("rolling-cylinder.json", "--camera iso --time 0", "roll0.png");
  Image end = view("rolling-cylinder.json", "--camera iso --time 2", "roll2.png");
  ASSERT_EQ(start.rgb.size(), end.rgb.size());
  ASSERT_GT(start.w, 0);
  long diff = 0;
  for (int y = 0; y < start.h; ++y)
    for (int x = kPanel + (start.w - kPanel) / 2 + 4; x < start.w; ++x)
      diff += std::memcmp(start.at(x, y), end.at(x, y), 3) != 0;
  EXPECT_GT(diff, 2000) << "the sheet view shows the sheet rolled tighter at 2 s";
  EXPECT_GT(count_in_sheet_view(end, paper), 1000) << "the frame is drawn as paper";
  const BinaryRun r = run_binary("view " + std::string(PAPERFOLD_ASSETS) + "/accordion.json --time 1 --screenshot " +
                                     tmp("never.png"), "notime");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("[no_keyframes]"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp("never.png")));
}

// `view` takes the fold option flags `fold` takes: without the sharp creases and least-error leaves
// the curved fold's pattern view shows other fold lines; a bad value is refused with its [code],
// exit 2 and no screenshot.
TEST(View, FoldOptionFlagsApplyAndBadOnesAreRefused) {
  Image a = view("curved-fold.json", "--camera iso", "cf_flags_default.png");
  Image b = view("curved-fold.json", "--camera iso --sharp-creases false --min-error-leaves=false", "cf_flags_paper.png");
  ASSERT_EQ(a.w, b.w);
  ASSERT_EQ(a.h, b.h);
  long differ = 0;
  const int x1 = kPanel + (a.w - kPanel) / 2 - 4;
  for (int y = 0; y < a.h; ++y)
    for (int x = 344; x < x1; ++x) {
      const unsigned char *p = a.at(x, y), *q = b.at(x, y);
      differ += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 60;
    }
  EXPECT_GT(differ, 300) << "the pattern view's fold lines";
  BinaryRun r = run_binary("view " + std::string(PAPERFOLD_ASSETS) + "/curved-fold.json --polish-splits -1 --screenshot " +
                               tmp("never3.png"),
                           "bad_flag");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("[bad_option]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--polish-splits"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp("never3.png")));
}

// The panel fits at 1400x900 for the scenes with the most to say: an animation, a crease pattern, a
// FOLD crease pattern with warnings, and crease-pattern SVGs in Origami Simulator's style (border
// gaps closed by the vertex tolerance, undriven and facet strokes, angles by opacity, a dangling
// crease): messages scroll in their own area instead of lengthening the panel.
TEST(View, ThePanelFitsForScenesWithTheMostToSay) {
  auto line = [](double x1, double y1, double x2, double y2, const char* colour, double opacity = 1) {
    char s[200];
    std::snprintf(s, sizeof s, "<line x1='%g' y1='%g' x2='%g' y2='%g' stroke='%s' stroke-opacity='%g'/>", x1, y1, x2, y2,
                  colour, opacity);
    return std::string(s);
  };
  auto border = [&](double gap) {
    return line(0, 0, 100, 0, "#000") + line(100, gap, 100, 100, "#000") + line(100, 100, 0, 100, "#000") +
           line(0, 100, 0, gap, "#000");
  };
  std::vector<std::string> svgs;
  {  // a waterbomb base: eight creases at the centre
    std::string s = border(0);
    for (int k = 0; k < 8; ++k) {
      const double a = k * 3.14159265358979 / 4, r = k % 2 ? 50 * std::sqrt(2.0) : 50;
      s += line(50, 50, 50 + r * std::cos(a), 50 + r * std::sin(a), k % 2 ? "#ff0000" : "#0000ff", 0.8);
    }
    svgs.push_back(s);
  }
  {  // a grid of pleats with a border drawn with 0.1-unit gaps
    std::string s = border(0.1);
    for (int k = 1; k < 5; ++k) s += line(20 * k, 0.05, 20 * k, 99.95, k % 2 ? "#f00" : "#00f", 0.5);
    for (int k = 1; k < 5; ++k) s += line(0.05, 20 * k, 99.95, 20 * k, k % 2 ? "#00f" : "#f00", 0.5);
    svgs.push_back(s);
  }
  {  // undriven and facet strokes
    std::string s = border(0);
    s += line(0, 0, 100, 100, "#ff00ff") + line(100, 0, 0, 100, "#ff0000", 0.4) + line(50, 0, 50, 100, "#ffff00");
    svgs.push_back(s);
  }
  {  // a crease that ends inside a facet, and one that crosses the others
    std::string s = border(0);
    s += line(0, 30, 60, 30, "#0000ff", 0.6) + line(30, 0, 30, 100, "#ff0000", 0.6) + line(0, 70, 100, 70, "#0000ff", 0.3);
    svgs.push_back(s);
  }
  {  // a square twist, with no rigid state at half way
    std::string s = border(0);
    s += line(35, 35, 65, 35, "#f00", 0.5) + line(65, 35, 65, 65, "#f00", 0.5) + line(65, 65, 35, 65, "#f00", 0.5) +
         line(35, 65, 35, 35, "#f00", 0.5);
    s += line(35, 35, 35, 0, "#00f", 0.5) + line(65, 35, 100, 35, "#00f", 0.5) + line(65, 65, 65, 100, "#00f", 0.5) +
         line(35, 65, 0, 65, "#00f", 0.5);
    svgs.push_back(s);
  }
  std::vector<std::string> scenes{std::string(PAPERFOLD_ASSETS) + "/rolling-cylinder.json",
                                  std::string(PAPERFOLD_ASSETS) + "/miura-ori.json"};
  for (size_t k = 0; k < svgs.size(); ++k) {
    const std::string path = tmp("os_style_" + std::to_string(k) + ".svg");
    std::ofstream(path) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='-1 -1 102 102'>" << svgs[k] << "</svg>";
    scenes.push_back(path);
  }
  for (const std::string& scene : scenes) {
    const std::string out = tmp("fits.png");
    const std::string cmd = std::string("timeout 90 ") + XVFB_RUN + " -a -s '-screen 0 1400x900x24' " + PAPERFOLD_BIN + " view " + scene +
                            " --screenshot " + out + " > " + out + ".log 2>&1";
    ASSERT_EQ(shell(cmd), 0) << cmd;
    std::ifstream in(out + ".log");
    std::stringstream log;
    log << in.rdbuf();
    EXPECT_NE(log.str().find("(fits)"), std::string::npos) << scene << "\n" << log.str();
  }
}
