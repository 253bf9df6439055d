// Scene files (JSON): {"name", "pattern": [[x,y],...], "contour": [[x,y,z],...], "settings": {...}}.
// Every problem becomes a Message naming the field, the index and, for syntax errors, line/column.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/sheet/scene.h"

namespace paperfold::io {

struct SceneLoad {
  std::optional<Scene> scene;
  std::vector<Message> errors;
  std::vector<Message> warnings;  // e.g. unknown settings keys
  bool ok() const { return scene.has_value(); }
};

// Parses a scene; `source` names the file in messages. Options not in "settings" keep `defaults`.
SceneLoad parse_scene_json(const std::string& text, const std::string& source = "scene",
                           const FoldOptions& defaults = {});
SceneLoad load_scene_file(const std::string& path, const FoldOptions& defaults = {});

std::string scene_to_json(const Scene& scene);
// Writes to a temporary file next to `path` and renames it over, so a failed save keeps the old file.
// Returns an empty string on success, otherwise the reason.
std::string save_scene_file(const std::string& path, const Scene& scene);

// The embedded default scene (assets/default.json, compiled into the binary).
Scene default_scene();
std::string default_scene_json();

// Deepest [ / { nesting outside strings; inputs deeper than kMaxJsonNesting are refused unparsed.
inline constexpr int kMaxJsonNesting = 64;
int json_nesting_depth(const std::string& text);


}  // namespace paperfold::io
