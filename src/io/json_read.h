// Internal to src/io: what the JSON readers (scene files, FOLD files) share. Too-deep input is refused
// unparsed, and every nlohmann exception becomes a message naming the problem (with line and column
// for syntax errors), so no exception leaves the reader.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/sheet/types.h"

namespace paperfold::io {

// An error about `source` (a file name), with its stable code.
Message file_error(const std::string& source, const std::string& code, const std::string& text, int index = -1);

// The parsed document, or nothing with the reason added to `errors`.
std::optional<nlohmann::json> parse_json(const std::string& text, const std::string& source, std::vector<Message>& errors);

}  // namespace paperfold::io
