// Any bytes as an SVG crease pattern: a scene (one loop, as many contour as pattern points) and
// creases, or messages naming the stroke, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/svg_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  paperfold::io::SvgCreasePattern P = paperfold::io::parse_svg_crease_pattern(text, "fuzz.svg");
  if (P.load.ok() && P.load.scene->pattern.size() != P.load.scene->contour.size()) __builtin_trap();
  if (!P.load.ok() && P.load.errors.empty()) __builtin_trap();
  return 0;
}
