#include "core/method/subdivision_memo.h"

#include <cstdint>
#include <cstring>
#include <functional>

namespace paperfold {

size_t polygon_hash(const std::vector<Vec2>& polygon) {
  size_t h = polygon.size();
  for (const Vec2& p : polygon)
    for (int c = 0; c < 2; ++c) {
      uint64_t bits;
      const double x = p[c];
      std::memcpy(&bits, &x, sizeof bits);
      h ^= std::hash<uint64_t>{}(bits) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
  return h;
}

FoldOptions sharp_crease_options(FoldOptions o) {
  o.curved_folds = o.kinked_folds = true;
  return o;
}

FoldOptions chord_search_options(FoldOptions o) {
  o.curved_folds = o.kinked_folds = o.curved_creases = o.sharp_creases = true;
  return o;
}

}  // namespace paperfold
