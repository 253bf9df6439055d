// Whole-file reads, and writes so a failure never destroys what was there: a temporary file next to
// the target, renamed over it once complete.
#pragma once
#include <string>

namespace paperfold::io {

// Returns an empty string on success, otherwise the reason (naming the path).
std::string write_file_atomic(const std::string& path, const std::string& bytes);

// The whole file in `bytes`; false when it cannot be opened or read.
bool read_file(const std::string& path, std::string& bytes);

}  // namespace paperfold::io
