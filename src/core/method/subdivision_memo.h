// What one run of the recursion finds that a later run on the same scene may reuse. fold() runs the
// recursion again with straight folds only (to compare), and without sharp creases (when the sheet
// passes through itself); until their trees part from the first run's, those runs ask the same
// questions of the same regions. Two are kept: the sharp-crease step's answers, and each region's
// straight chord (the vertex or edge chord that keeps its pattern length).
#pragma once
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/method/sharp_crease.h"
#include "core/sheet/options.h"
#include "core/sheet/types.h"
#include "core/tree/tree.h"

namespace paperfold {

// A chord that keeps its pattern length, from one end on the region's boundary to another.
struct StraightChord {
  BorderEnd a, b;
  double rel_error = 0;  // (L3 - L2) / L2 (negative: compressed)
  int balance = 0;       // points on the smaller side
};

// A hash of a polygon's exact coordinates.
size_t polygon_hash(const std::vector<Vec2>& polygon);

// Answers by question, under one set of options. A Question holds the region's polygon P2 and what
// else the search reads, and compares whole. Asked under other options, it finds nothing; stored
// under other options, the answers kept before are forgotten.
template <class Question, class Answer>
class RegionAnswers {
 public:
  const Answer* find(const FoldOptions& options, const Question& q) const {
    if (!options_ || !(*options_ == options)) return nullptr;
    const auto [first, last] = known_.equal_range(polygon_hash(q.P2));
    for (auto it = first; it != last; ++it)
      if (it->second.first == q) return &it->second.second;
    return nullptr;
  }
  void store(const FoldOptions& options, Question q, Answer answer) {
    if (!options_ || !(*options_ == options)) options_ = options, known_.clear();
    const size_t h = polygon_hash(q.P2);
    known_.emplace(h, std::make_pair(std::move(q), std::move(answer)));
  }

 private:
  std::optional<FoldOptions> options_;
  std::unordered_multimap<size_t, std::pair<Question, Answer>> known_;
};

// A question of the sharp-crease step (find_sharp_crease's inputs that vary by region).
struct SharpCreaseQuestion {
  std::vector<Vec2> P2;
  std::vector<Vec3> P3;
  bool kinks_only = false;
  std::vector<double> kink;
  bool below_crease = false;
  bool operator==(const SharpCreaseQuestion&) const = default;
};

// A question of the chord search: the region and which of its edges lie on the contour.
struct StraightChordQuestion {
  std::vector<Vec2> P2;
  std::vector<Vec3> P3;
  std::vector<char> on_contour;
  bool operator==(const StraightChordQuestion&) const = default;
};

struct SubdivisionMemo {
  // Under the options as the sharp-crease step reads them (sharp_crease_options).
  RegionAnswers<SharpCreaseQuestion, std::optional<SharpCrease>> sharp;
  // Under the options as the chord search reads them (chord_search_options).
  RegionAnswers<StraightChordQuestion, std::optional<StraightChord>> chords;
};

// The options with those a search does not read set alike: the sharp-crease step does not read the
// bent folds tried after it (curved_folds, kinked_folds); the chord search reads no bent fold's
// (those and curved_creases, sharp_creases).
FoldOptions sharp_crease_options(FoldOptions options);
FoldOptions chord_search_options(FoldOptions options);

}  // namespace paperfold
