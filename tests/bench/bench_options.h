// A benchmark's `name=value` arguments: fold options (snake_case field names), set by the code the
// CLI's flags use, so a bad name or value is refused with the same message.
#pragma once
#include <cstdio>
#include <map>
#include <string>

#include "core/sheet/options.h"

namespace paperfold::bench {

// 1 when `arg` was an option and is set, 0 when it is no `name=value`, -1 (after printing why) when
// it names no option or gives a bad value.
inline int take_option(const std::string& arg, FoldOptions& options) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos) return 0;
  const std::string bad = apply_option_texts({{arg.substr(0, eq), arg.substr(eq + 1)}}, options);
  if (bad.empty()) return 1;
  std::fprintf(stderr, "%s\n", bad.c_str());
  return -1;
}

}  // namespace paperfold::bench
