#include "io/files.h"

#include <filesystem>
#include <fstream>

namespace paperfold::io {

std::string write_file_atomic(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot write " + path;
    out << bytes;
    out.flush();
    if (!out) return "writing " + path + " failed";
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return "cannot replace " + path + ": " + ec.message();
  }
  return {};
}

}  // namespace paperfold::io
