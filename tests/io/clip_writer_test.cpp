// Clips read back by FFmpeg's own reader (ffprobe): the frame count, the length, frames that differ,
// and nothing left behind by a clip that is abandoned or refused.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "io/clip_writer.h"

namespace paperfold::io {
namespace {

namespace fs = std::filesystem;

std::string clip_tmp(const std::string& name) {
  return (fs::temp_directory_path() / ("pf_clip_" + std::to_string(getpid()) + "_" + name)).string();
}

std::string output_of(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return out;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), p.get())) out.append(buf.data(), n);
  return out;
}

// A square that moves across a gradient: every frame differs from the others.
std::vector<unsigned char> moving_square(int w, int h, int k) {
  std::vector<unsigned char> px(size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      unsigned char* p = &px[(size_t(y) * w + x) * 4];
      const bool in = x >= 4 * k && x < 4 * k + 16 && y >= 8 && y < 24;
      p[0] = in ? 220 : (unsigned char)(x * 255 / w);
      p[1] = in ? 40 : (unsigned char)(y * 255 / h);
      p[2] = in ? 30 : 128;
      p[3] = 255;
    }
  return px;
}

struct Probe {
  int frames = 0;
  double duration = 0;
  int distinct = 0;  // frames with a checksum of their own
};

Probe probe(const std::string& path) {
  Probe p;
  const std::string info = output_of("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                     "stream=nb_read_frames -show_entries format=duration -of default=nw=1 '" + path + "'");
  std::sscanf(info.c_str() + info.find("nb_read_frames=") + 15, "%d", &p.frames);
  std::sscanf(info.c_str() + info.find("duration=") + 9, "%lf", &p.duration);
  const std::string md5 = output_of("ffmpeg -v error -i '" + path + "' -f framemd5 -");
  std::set<std::string> sums;
  for (size_t at = 0; (at = md5.find('\n', at)) != std::string::npos; ++at) {
    const size_t line = at + 1, end = md5.find('\n', line);
    const std::string row = md5.substr(line, end == std::string::npos ? std::string::npos : end - line);
    if (!row.empty() && row[0] != '#') sums.insert(row.substr(row.rfind(',') + 1));
  }
  p.distinct = int(sums.size());
  return p;
}

void write_clip(const std::string& path, ClipFormat f, int frames, double fps) {
  ClipWriter w;
  ASSERT_EQ(w.open(path, f, 64, 48, fps), "");
  for (int k = 0; k < frames; ++k) ASSERT_EQ(w.add_frame(moving_square(64, 48, k).data()), "") << k;
  ASSERT_EQ(w.close(), "");
}

TEST(ClipWriter, AGifHasEveryFrameAndItsLengthAtAnyFrameRate) {
  // 24 fps is not a whole number of GIF hundredths (4.17): the delays alternate so the length holds.
  for (double fps : {24.0, 10.0}) {
    const std::string path = clip_tmp("sweep.gif");
    write_clip(path, ClipFormat::Gif, 13, fps);
    const Probe p = probe(path);
    EXPECT_EQ(p.frames, 13) << fps;
    EXPECT_NEAR(p.duration, 13 / fps, 1 / fps) << fps;
    EXPECT_EQ(p.distinct, 13) << fps;
    fs::remove(path);
  }
}

TEST(ClipWriter, AnMp4HasEveryFrameAndItsLength) {
  const std::string path = clip_tmp("sweep.mp4");
  write_clip(path, ClipFormat::Mp4, 13, 24);
  const Probe p = probe(path);
  EXPECT_EQ(p.frames, 13);
  EXPECT_NEAR(p.duration, 13 / 24.0, 1 / 24.0);
  EXPECT_EQ(p.distinct, 13);
  fs::remove(path);
}

TEST(ClipWriter, APngFolderHoldsOneNumberedFilePerFrame) {
  const std::string dir = clip_tmp("frames") + "/";
  write_clip(dir, ClipFormat::PngFolder, 5, 24);
  for (int k = 1; k <= 5; ++k) EXPECT_TRUE(fs::exists(dir + "frame_000" + std::to_string(k) + ".png")) << k;
  EXPECT_FALSE(fs::exists(dir + "frame_0006.png"));
  fs::remove_all(dir);
}

TEST(ClipWriter, AnAbandonedOrRefusedClipLeavesNothing) {
  const std::string path = clip_tmp("abandoned.mp4");
  {
    ClipWriter w;
    ASSERT_EQ(w.open(path, ClipFormat::Mp4, 64, 48, 24), "");
    ASSERT_EQ(w.add_frame(moving_square(64, 48, 0).data()), "");
  }  // never closed
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
  ClipWriter odd;
  EXPECT_NE(odd.open(path, ClipFormat::Mp4, 63, 48, 24), "");  // H.264 in yuv420p needs even sides
  EXPECT_FALSE(fs::exists(path));
}

TEST(ClipWriter, APathNamesItsFormat) {
  ClipFormat f;
  std::string why;
  EXPECT_TRUE(clip_format_of("a/b.gif", f, why));
  EXPECT_EQ(f, ClipFormat::Gif);
  EXPECT_TRUE(clip_format_of("b.mp4", f, why));
  EXPECT_EQ(f, ClipFormat::Mp4);
  EXPECT_TRUE(clip_format_of("frames/", f, why));
  EXPECT_EQ(f, ClipFormat::PngFolder);
  EXPECT_TRUE(clip_format_of("frames", f, why));
  EXPECT_EQ(f, ClipFormat::PngFolder);
  EXPECT_FALSE(clip_format_of("clip.avi", f, why));
  EXPECT_NE(why.find("clip.avi"), std::string::npos);
}

}  // namespace
}  // namespace paperfold::io
