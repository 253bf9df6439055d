// Images for the sheet's texture: read through stb_image, rows bottom first, clear refusals.
#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/image.h"

using namespace paperfold;

namespace {
std::string tmp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pf_image_" + std::to_string(getpid()) + "_" + name)).string();
}
}  // namespace

TEST(Image, ReadsAPngWithTheBottomRowFirst) {
  // 2 x 3 pixels, top row red, the others blue.
  std::vector<unsigned char> rgb(2 * 3 * 3, 0);
  for (int x = 0; x < 2; ++x) rgb[x * 3] = 255;
  for (int i = 2; i < 6; ++i) rgb[i * 3 + 2] = 255;
  const std::string path = tmp("small.png");
  ASSERT_TRUE(stbi_write_png(path.c_str(), 2, 3, 3, rgb.data(), 2 * 3));
  io::Image img;
  ASSERT_EQ(io::read_image(path, img), "");
  EXPECT_EQ(img.width, 2);
  EXPECT_EQ(img.height, 3);
  ASSERT_EQ(img.rgba.size(), 2u * 3 * 4);
  const unsigned char* top = &img.rgba[2 * 2 * 4];  // last stored row = the file's first
  EXPECT_EQ(top[0], 255);
  EXPECT_EQ(top[2], 0);
  EXPECT_EQ(top[3], 255) << "opaque alpha added";
  EXPECT_EQ(img.rgba[0], 0);
  EXPECT_EQ(img.rgba[2], 255) << "the bottom row (blue) comes first";
}

TEST(Image, RefusalsNameTheFileAndTheProblemAndLeaveTheImage) {
  io::Image img;
  img.width = 7;
  const std::string missing = tmp("missing.png");
  std::string e = io::read_image(missing, img);
  EXPECT_NE(e.find(missing), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  const std::string text = tmp("text.png");
  std::ofstream(text) << "this is not an image";
  e = io::read_image(text, img);
  EXPECT_NE(e.find(text), std::string::npos) << e;
  EXPECT_NE(e.find("cannot read image"), std::string::npos) << e;
  const std::string dir = tmp("dir");
  std::filesystem::create_directories(dir);
  EXPECT_NE(io::read_image(dir, img), "");
  EXPECT_EQ(img.width, 7) << "a refused image leaves the output untouched";
}
