// Raster images for the sheet's texture (PNG, JPEG, BMP, TGA, ... through stb_image).
#pragma once
#include <string>
#include <vector>

namespace paperfold::io {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;  // bottom row first (texture coordinates: v = 0 at the bottom)
};

inline constexpr int kMaxImageSide = 8192;

// Reads an image file; on failure returns a message naming the file and the problem (and `out` is
// untouched).
std::string read_image(const std::string& path, Image& out);

}  // namespace paperfold::io
