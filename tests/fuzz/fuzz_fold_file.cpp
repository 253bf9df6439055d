// Any bytes as a FOLD file: a scene or messages naming the field, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/fold_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  paperfold::io::SceneLoad L = paperfold::io::parse_fold(text, "fuzz.fold");
  if (L.ok() && L.scene->pattern.size() != L.scene->contour.size()) __builtin_trap();
  return 0;
}
