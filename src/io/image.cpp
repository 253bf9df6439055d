#include "io/image.h"

#include <stb_image.h>

#include <cstring>
#include <filesystem>

namespace paperfold::io {

std::string read_image(const std::string& path, Image& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "cannot read image '" + path + "': no such file";
  int w = 0, h = 0, n = 0;
  if (!stbi_info(path.c_str(), &w, &h, &n))
    return "cannot read image '" + path + "': " + (stbi_failure_reason() ? stbi_failure_reason() : "not an image");
  if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide)
    return "cannot use image '" + path + "': " + std::to_string(w) + "x" + std::to_string(h) + " pixels (at most " +
           std::to_string(kMaxImageSide) + " on a side)";
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) return "cannot read image '" + path + "': " + (stbi_failure_reason() ? stbi_failure_reason() : "decoding failed");
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)  // files store the top row first
    std::memcpy(&img.rgba[size_t(h - 1 - y) * w * 4], data + size_t(y) * w * 4, size_t(w) * 4);
  stbi_image_free(data);
  out = std::move(img);
  return {};
}

}  // namespace paperfold::io
