#include "io/files.h"

#include <filesystem>
#include <fstream>
#include <sstream>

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

bool read_file(const std::string& path, std::string& bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return false;  // opens, but reads nothing
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return false;
  bytes = std::move(s).str();
  return true;
}

}  // namespace paperfold::io
