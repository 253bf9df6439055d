// Any bytes as a scene file: a scene or messages, never a crash; a parsed scene then folds or says why.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/fold.h"
#include "io/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  paperfold::io::SceneLoad L = paperfold::io::parse_scene_json(text, "fuzz");
  if (L.ok() == L.errors.empty() && L.ok() && L.scene->pattern.size() <= 256) {
    paperfold::FoldOptions o = L.scene->settings;
    o.max_splits = std::min(o.max_splits, 200);
    paperfold::fold(*L.scene, o);
  }
  return 0;
}
