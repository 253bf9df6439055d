// The fold engine on arbitrary polygons: bytes become pattern and contour coordinates (int16 / 256),
// often invalid, sometimes convex; the engine answers with a result or a message, in bounded time.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/fold.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  constexpr size_t kPoint = 5 * sizeof(int16_t);  // x y of the pattern, x y z of the contour
  if (size < 1 + 3 * kPoint) return 0;
  paperfold::Scene s;
  const uint8_t flags = data[0];
  for (size_t at = 1; at + kPoint <= size && s.pattern.size() < 64; at += kPoint) {
    int16_t v[5];
    std::memcpy(v, data + at, sizeof v);
    s.pattern.emplace_back(v[0] / 256.0, v[1] / 256.0);
    s.contour.emplace_back(v[2] / 256.0, v[3] / 256.0, v[4] / 256.0);
  }
  paperfold::FoldOptions o;
  o.curved_folds = flags & 1;
  o.kinked_folds = flags & 2;
  o.mesh_shape_bound = (flags & 4) ? 0.125 : 0.0;
  o.max_splits = 300;
  paperfold::FoldResult R = paperfold::fold(s, o);
  if (R.ok) {
    // The contour is interpolated: vertex i is contour point i.
    for (size_t i = 0; i < s.contour.size(); ++i)
      if (R.mesh.position[i] != s.contour[i]) __builtin_trap();
  } else if (R.errors.empty()) {
    __builtin_trap();  // a refusal always says why
  }
  return 0;
}
