// The presentation render and clips, from the real window under Xvfb: the pixels of its pictures
// (the contact shadow, antialiased edges, a transparent background), clips read back by ffprobe,
// and the refusals of their arguments.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "view_support.h"

namespace {

struct Picture {
  int w = 0, h = 0;
  std::vector<unsigned char> rgba;
  const unsigned char* at(int x, int y) const { return &rgba[(size_t(y) * w + x) * 4]; }
};

const std::string kAssets = PAPERFOLD_ASSETS;

// `view SCENE --presentation ARGS` at 600x400: the picture, or an empty one (and a failure).
Picture presentation(const std::string& scene, const std::string& args, const std::string& name) {
  const std::string out = tmp(name);
  std::filesystem::remove(out);
  const std::string cmd = std::string("timeout 90 ") + XVFB_RUN + " -a -s '-screen 0 1400x900x24' " + PAPERFOLD_BIN + " view " +
                          kAssets + "/" + scene + " --presentation --size 600x400 --screenshot " + out + " " + args + " > " +
                          out + ".log 2>&1";
  EXPECT_EQ(shell(cmd), 0) << cmd;
  Picture p;
  int n = 0;
  unsigned char* data = stbi_load(out.c_str(), &p.w, &p.h, &n, 4);
  EXPECT_NE(data, nullptr) << out;
  if (data) {
    p.rgba.assign(data, data + size_t(p.w) * p.h * 4);
    stbi_image_free(data);
  }
  return p;
}

// Pixels of the sheet (alpha > 0 in a transparent picture), grown by `r` pixels.
std::vector<char> grown_mask(const Picture& t, int r) {
  std::vector<char> m(size_t(t.w) * t.h, 0);
  for (int y = 0; y < t.h; ++y)
    for (int x = 0; x < t.w; ++x)
      if (t.at(x, y)[3] > 0)
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u >= 0 && v >= 0 && u < t.w && v < t.h && dx * dx + dy * dy <= r * r) m[size_t(v) * t.w + u] = 1;
          }
  return m;
}

TEST(Presentation, TheShadowDarkensTheGroundUnderTheSheetAndNowhereElse) {
  // Seen from straight above, the ground under the sheet is around its outline: the picture with the
  // shadow and the one without differ only there, and only darker.
  const std::string top = "--camera top --occlusion 0";
  const Picture lit = presentation("accordion.json", top, "shadow.png");
  const Picture none = presentation("accordion.json", top + " --shadow 0", "noshadow.png");
  const Picture sheet = presentation("accordion.json", top + " --transparent", "mask.png");
  ASSERT_EQ(lit.rgba.size(), none.rgba.size());
  ASSERT_EQ(lit.rgba.size(), sheet.rgba.size());
  const std::vector<char> near = grown_mask(sheet, 40);
  // Inside the sheet: opaque with every neighbour opaque (outline pixels blend with the ground).
  std::vector<char> on(near.size(), 0);
  for (int y = 1; y + 1 < sheet.h; ++y)
    for (int x = 1; x + 1 < sheet.w; ++x) {
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inside = inside && sheet.at(x + dx, y + dy)[3] == 255;
      on[size_t(y) * sheet.w + x] = inside;
    }
  long darker = 0, elsewhere = 0, brighter = 0, on_sheet = 0;
  for (int y = 0; y < lit.h; ++y)
    for (int x = 0; x < lit.w; ++x) {
      const size_t i = size_t(y) * lit.w + x;
      const int d = int(none.at(x, y)[0]) + none.at(x, y)[1] + none.at(x, y)[2] - lit.at(x, y)[0] - lit.at(x, y)[1] - lit.at(x, y)[2];
      if (d < -3) ++brighter;
      if (on[i]) {
        if (std::abs(d) > 3) ++on_sheet;
        continue;
      }
      if (sheet.at(x, y)[3] > 0) continue;  // the outline
      if (d > 3 && near[i]) ++darker;
      if (d > 3 && !near[i]) ++elsewhere;
    }
  EXPECT_GT(darker, 500) << "the ground beside the sheet is darker with the shadow";
  EXPECT_EQ(elsewhere, 0) << "the shadow reaches more than 40 px past the sheet";
  EXPECT_EQ(brighter, 0) << "the shadow only darkens";
  EXPECT_EQ(on_sheet, 0) << "the sheet itself is the same with or without the shadow";
}

TEST(Presentation, ATransparentBackgroundIsAlphaZeroAroundTheSheetAndItsEdgesAreAntialiased) {
  const Picture t = presentation("accordion.json", "--transparent --occlusion 0", "transparent.png");
  ASSERT_GT(t.w, 0);
  long opaque = 0, clear = 0, between = 0, stray = 0;
  for (int y = 0; y < t.h; ++y)
    for (int x = 0; x < t.w; ++x) {
      const int a = t.at(x, y)[3];
      if (a == 255) ++opaque;
      else if (a == 0) ++clear;
      else {
        ++between;
        // A partly covered pixel is on the sheet's outline: an opaque pixel within two pixels.
        bool near = false;
        for (int dy = -2; dy <= 2 && !near; ++dy)
          for (int dx = -2; dx <= 2 && !near; ++dx) {
            const int u = x + dx, v = y + dy;
            near = u >= 0 && v >= 0 && u < t.w && v < t.h && t.at(u, v)[3] == 255;
          }
        if (!near) ++stray;
      }
    }
  for (int x = 0; x < t.w; ++x) {  // the border rows: no ground, no shadow
    EXPECT_EQ(t.at(x, 0)[3], 0);
    EXPECT_EQ(t.at(x, t.h - 1)[3], 0);
  }
  EXPECT_GT(opaque, long(t.w) * t.h / 5) << "the sheet fills the picture";
  EXPECT_GT(clear, long(t.w) * t.h / 10);
  EXPECT_GT(between, 300) << "multisampled outline pixels are partly covered";
  EXPECT_EQ(stray, 0) << "nothing but the sheet's outline is partly transparent";
  // Without multisampling every pixel is either the sheet or not.
  const Picture hard = presentation("accordion.json", "--transparent --samples 1 --occlusion 0", "hard.png");
  long hard_between = 0;
  for (size_t i = 3; i < hard.rgba.size(); i += 4) hard_between += hard.rgba[i] > 0 && hard.rgba[i] < 255;
  EXPECT_EQ(hard_between, 0);
}

TEST(Presentation, CreaseLinesAreAntialiasedAcrossTheirWidth) {
  // Across a crease line the colour goes from the paper's to the line's and back through
  // intermediate values (the line's coverage from screen-space derivatives), at 1x and at 2x.
  for (const std::string scale : {"1", "2"}) {
    const Picture p = presentation("accordion.json", "--shadow 0 --occlusion 0 --scale " + scale, "crease" + scale + ".png");
    ASSERT_GT(p.w, 0);
    std::set<int> levels;
    for (int y = p.h / 3; y < 2 * p.h / 3; y += 7) {
      for (int x = 1; x + 1 < p.w; ++x) {
        const int l = p.at(x - 1, y)[0], c = p.at(x, y)[0], r = p.at(x + 1, y)[0];
        // On a line's flank: darker than one neighbour, lighter than the other, by a clear step.
        if ((l - c > 8 && c - r > 8) || (r - c > 8 && c - l > 8)) levels.insert(c / 8);
      }
    }
    EXPECT_GE(levels.size(), 4u) << "scale " << scale;
  }
}

std::string output_of(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::array<char, 4096> buf{};
  while (p && fread(buf.data(), 1, 1, p.get()) == 1) out.push_back(buf[0]);
  return out;
}

struct Clip {
  int frames = 0, distinct = 0;
  double duration = 0;
};
Clip probe(const std::string& path) {
  Clip c;
  const std::string info = output_of("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
                                     "-show_entries format=duration -of default=nw=1 '" + path + "'");
  if (info.find("nb_read_frames=") != std::string::npos) std::sscanf(info.c_str() + info.find("nb_read_frames=") + 15, "%d", &c.frames);
  if (info.find("duration=") != std::string::npos) std::sscanf(info.c_str() + info.find("duration=") + 9, "%lf", &c.duration);
  std::set<std::string> sums;
  std::string md5 = output_of("ffmpeg -v error -i '" + path + "' -f framemd5 -");
  for (size_t at = 0, end; at < md5.size(); at = end + 1) {
    end = md5.find('\n', at);
    if (end == std::string::npos) end = md5.size();
    const std::string row = md5.substr(at, end - at);
    if (!row.empty() && row[0] != '#') sums.insert(row.substr(row.rfind(',') + 1));
  }
  c.distinct = int(sums.size());
  return c;
}

int record(const std::string& scene, const std::string& out, const std::string& args) {
  const std::string log = tmp("record.log");  // beside, not inside: a PNG folder does not exist yet
  const std::string cmd = std::string("timeout 120 ") + XVFB_RUN + " -a -s '-screen 0 1400x900x24' " + PAPERFOLD_BIN + " view " +
                          kAssets + "/" + scene + " --size 160x100 --record " + out + " " + args + " > " + log + " 2>&1";
  return shell(cmd);
}

TEST(Record, AFoldSweepGifHasRoundDurationTimesFpsPlusOneFramesThatDiffer) {
  const std::string out = tmp("sweep.gif");
  ASSERT_EQ(record("miura-ori.json", out, "--fold-sweep 0.1,0.9 --duration 0.4 --fps 10"), 0);
  const Clip c = probe(out);
  EXPECT_EQ(c.frames, 5);  // round(0.4 * 10) + 1
  EXPECT_NEAR(c.duration, 0.4, 1.0 / 10 + 1e-9);
  EXPECT_EQ(c.distinct, 5);
}

TEST(Record, AKeyframedTimeRangeAsAnMp4AndATurntableAsPngs) {
  const std::string mp4 = tmp("range.mp4");
  ASSERT_EQ(record("rolling-cylinder.json", mp4, "--time-range 0,0.3 --fps 10 --occlusion 0"), 0);
  const Clip c = probe(mp4);
  EXPECT_EQ(c.frames, 4);  // round(0.3 * 10) + 1
  EXPECT_NEAR(c.duration, 0.3, 0.1 + 1e-9);
  EXPECT_EQ(c.distinct, 4);
  // A turntable alone loops: round(duration * fps) frames, the last one step before the first.
  const std::string dir = tmp("turn") + "/";
  ASSERT_EQ(record("accordion.json", dir, "--turntable --duration 0.5 --fps 8 --occlusion 0"), 0);
  const Clip t = probe(dir + "frame_%04d.png");
  EXPECT_EQ(t.frames, 4);
  EXPECT_EQ(t.distinct, 4);
  EXPECT_FALSE(std::filesystem::exists(dir + "frame_0005.png"));
}

TEST(Record, BadClipArgumentsAreRefusedAndNothingIsWritten) {
  const std::string out = tmp("never.gif");
  struct Row {
    std::string args, code;
    bool window;  // refused only once the scene is folded
  };
  const std::string accordion = kAssets + "/accordion.json ", miura = kAssets + "/miura-ori.json ";
  const std::vector<Row> rows = {
      {accordion + "--record " + tmp("never.avi") + " --turntable", "[unknown_extension]", false},
      {accordion + "--record " + out, "[nothing_to_record]", false},
      {miura + "--record " + out + " --fold-sweep 0.2,1.5", "[bad_sweep]", false},
      {accordion + "--record " + out + " --time-range 2,1", "[bad_range]", false},
      {accordion + "--record " + out + " --turntable --fps 0", "[bad_fps]", false},
      {accordion + "--record " + out + " --turntable --duration -1", "[bad_duration]", false},
      {accordion + "--record " + out + " --turntable --transparent --presentation", "[bad_option]", false},
      {accordion + "--turntable --screenshot " + tmp("never.png"), "[needs_record]", false},
      {accordion, "[nothing_to_write]", false},
      {accordion + "--presentation --views top --screenshot " + tmp("never.png"), "[bad_views]", false},
      {accordion + "--transparent --screenshot " + tmp("never.png"), "[needs_presentation]", false},
      {accordion + "--presentation --samples 3 --screenshot " + tmp("never.png"), "[bad_option]", false},
      {accordion + "--presentation --shadow 2 --screenshot " + tmp("never.png"), "[bad_option]", false},
      {accordion + "--presentation --occlusion -0.5 --screenshot " + tmp("never.png"), "[bad_option]", false},
      {accordion + "--record " + out + " --time-range 0,1", "[no_keyframes]", true},
      {accordion + "--record " + out + " --fold-sweep 0,1", "[not_a_crease_pattern]", true},
  };
  for (const Row& r : rows) {
    const BinaryRun run = run_binary("view " + r.args, "badclip", r.window);
    EXPECT_EQ(run.code, 2) << r.args << "\n" << run.err;
    EXPECT_NE(run.err.find(r.code), std::string::npos) << r.args << "\n" << run.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
  EXPECT_FALSE(std::filesystem::exists(tmp("never.avi")));
  EXPECT_FALSE(std::filesystem::exists(tmp("never.png")));
}

}  // namespace
