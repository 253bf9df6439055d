// What one run of the recursion finds that a later run on the same scene may reuse. fold() runs the
// recursion again with straight folds only (to compare), and without sharp creases (when the sheet
// passes through itself); until their trees part from the first run's, those runs ask the same
// questions of the same regions. Two are kept: the sharp-crease step's answers (SharpCreaseMemo)
// and each region's straight chord, the vertex or edge chord that keeps its pattern length, whose
// search reads none of the bent folds' options.
#pragma once
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/method/sharp_crease.h"
#include "core/sheet/options.h"
#include "core/sheet/types.h"
#include "core/tree/tree.h"

namespace paperfold {

// A region's straight chord (or that it has none), by its polygon and which of its edges lie on the
// contour. Reused under options that differ only in the bent folds (curved_folds, kinked_folds,
// curved_creases, sharp_creases).
class StraightChordMemo {
 public:
  struct Chord {
    BorderEnd a, b;
    double rel_error = 0;  // (L3 - L2) / L2
    int balance = 0;       // points on the smaller side
  };
  // The stored answer, or nullptr when this region was not searched under these options.
  const std::optional<Chord>* find(const FoldOptions& options, const std::vector<Vec2>& P2, const std::vector<Vec3>& P3,
                                   const std::vector<char>& on_contour) const;
  // Keeps an answer; answers under other options are forgotten.
  void store(const FoldOptions& options, const std::vector<Vec2>& P2, const std::vector<Vec3>& P3,
             const std::vector<char>& on_contour, std::optional<Chord> answer);

 private:
  struct Entry {
    std::vector<Vec2> P2;
    std::vector<Vec3> P3;
    std::vector<char> on_contour;
    std::optional<Chord> answer;
  };
  std::optional<FoldOptions> options_;               // with the bent folds' options set alike
  std::unordered_multimap<size_t, Entry> entries_;   // by a hash of the polygon
};

struct SubdivisionMemo {
  SharpCreaseMemo sharp;
  StraightChordMemo chords;
};

}  // namespace paperfold
