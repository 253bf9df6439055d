#include "core/method/subdivision_memo.h"

#include <cstring>
#include <functional>

namespace paperfold {

namespace {

// The options as the chord search reads them: the bent folds set alike.
FoldOptions chord_options(FoldOptions o) {
  o.curved_folds = o.kinked_folds = o.curved_creases = o.sharp_creases = true;
  return o;
}

size_t polygon_hash(const std::vector<Vec2>& P2) {
  size_t h = P2.size();
  for (const Vec2& p : P2)
    for (int c = 0; c < 2; ++c) {
      uint64_t bits;
      const double x = p[c];
      std::memcpy(&bits, &x, sizeof bits);
      h ^= std::hash<uint64_t>{}(bits) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
  return h;
}

}  // namespace

const std::optional<StraightChordMemo::Chord>* StraightChordMemo::find(const FoldOptions& options, const std::vector<Vec2>& P2,
                                                                       const std::vector<Vec3>& P3,
                                                                       const std::vector<char>& on_contour) const {
  if (!options_ || !(*options_ == chord_options(options))) return nullptr;
  const auto [first, last] = entries_.equal_range(polygon_hash(P2));
  for (auto it = first; it != last; ++it) {
    const Entry& e = it->second;
    if (e.P2 == P2 && e.P3 == P3 && e.on_contour == on_contour) return &e.answer;
  }
  return nullptr;
}

void StraightChordMemo::store(const FoldOptions& options, const std::vector<Vec2>& P2, const std::vector<Vec3>& P3,
                              const std::vector<char>& on_contour, std::optional<Chord> answer) {
  const FoldOptions o = chord_options(options);
  if (!options_ || !(*options_ == o)) options_ = o, entries_.clear();
  entries_.emplace(polygon_hash(P2), Entry{P2, P3, on_contour, std::move(answer)});
}

}  // namespace paperfold
