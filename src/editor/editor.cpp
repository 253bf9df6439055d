#include "editor/editor.h"

#include "core/sheet/cuts.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paperfold::editor {

int pick_point(const std::vector<Vec2>& screen, const Vec2& mouse, double radius) {
  int best = -1;
  double bd = radius * radius;
  for (size_t i = 0; i < screen.size(); ++i) {
    double d = (screen[i] - mouse).squaredNorm();
    if (d <= bd) {
      bd = d;
      best = int(i);
    }
  }
  return best;
}

std::vector<int> box_select(const std::vector<Vec2>& screen, const Vec2& a, const Vec2& b) {
  Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  std::vector<int> out;
  for (size_t i = 0; i < screen.size(); ++i)
    if ((screen[i].array() >= lo.array()).all() && (screen[i].array() <= hi.array()).all()) out.push_back(int(i));
  return out;
}

void Selection::click(int point, bool shift) {
  if (point < 0) {
    if (!shift) points.clear();
    return;
  }
  if (shift) {
    if (!points.erase(point)) points.insert(point);
  } else if (!contains(point)) {
    points = {point};
  }
}

std::vector<double> pattern_edge_lengths(const Scene& s) {
  const size_t n = s.pattern.size();
  std::vector<double> rest(n);
  for (size_t i = 0; i < n; ++i) rest[i] = (s.pattern[(i + 1) % n] - s.pattern[i]).norm();
  return rest;
}

double solve_inextensible(std::vector<Vec3>& C, const std::vector<double>& rest, const std::vector<char>& fixed,
                          int iterations) {
  const int n = int(C.size());
  std::vector<int> anchors;
  for (int i = 0; i < n; ++i)
    if (fixed[i]) anchors.push_back(i);
  auto place = [&](int from, int to, double len) {  // put C[to] at distance len from C[from]
    Vec3 d = C[to] - C[from];
    double l = d.norm();
    C[to] = C[from] + (l > 1e-300 ? d / l : Vec3(1, 0, 0)) * len;
  };
  auto worst_error = [&] {
    double w = 0;
    for (int i = 0; i < n; ++i)
      if (rest[i] > 0) w = std::max(w, std::abs((C[(i + 1) % n] - C[i]).norm() - rest[i]) / rest[i]);
    return w;
  };
  if (anchors.empty() || n < 3) return worst_error();
  // FABRIK on each arc of the closed chain between consecutive anchors (follow-the-leader passes
  // from both ends), which propagates a drag along the whole arc in one pass.
  for (size_t a = 0; a < anchors.size(); ++a) {
    const int fa = anchors[a];
    int fb = anchors[(a + 1) % anchors.size()];
    if (fb <= fa) fb += n;  // walk forward around the cycle (one anchor: the whole loop)
    if (fb - fa < 2) continue;
    for (int it = 0; it < iterations; ++it) {
      for (int k = fa + 1; k < fb; ++k) place((k - 1) % n, k % n, rest[(k - 1) % n]);
      for (int k = fb - 1; k > fa; --k) place((k + 1) % n, k % n, rest[k % n]);
      const double gap = std::abs((C[(fa + 1) % n] - C[fa]).norm() - rest[fa]) / std::max(rest[fa], 1e-300);
      if (gap < 1e-9) break;
    }
  }
  return worst_error();
}

std::vector<int> mismatched_edges(const Scene& s, double tolerance) {
  std::vector<int> out;
  const size_t n = s.pattern.size();
  if (s.contour.size() != n) return out;
  std::vector<char> mouth(n, 0);  // an edge a cut opens on is two pieces, with the lips between
  for (const CutPoints& c : cut_points(s))
    if (c.mouth_edge >= 0) mouth[c.mouth_edge] = 1;
  for (size_t i = 0; i < n; ++i) {
    if (mouth[i]) continue;
    size_t j = (i + 1) % n;
    double l2 = (s.pattern[j] - s.pattern[i]).norm(), l3 = (s.contour[j] - s.contour[i]).norm();
    if (l2 > 0 && std::abs(l3 - l2) > tolerance * l2) out.push_back(int(i));
  }
  return out;
}

const char* to_string(DragMode m) {
  switch (m) {
    case DragMode::Paper: return "paper";
    case DragMode::Chain: return "chain";
    case DragMode::Free: return "free";
  }
  return "?";
}

EditCommand diff_command(const std::string& label, const Scene& before, const Scene& after) {
  EditCommand c;
  c.label = label;
  if (!same_creases(before.creases, after.creases)) {
    c.creases = true;
    c.creases_before = before.creases;
    c.creases_after = after.creases;
  }
  if (before.settings.fold_amount != after.settings.fold_amount) {
    c.fold_amount = true;
    c.fold_amount_before = before.settings.fold_amount;
    c.fold_amount_after = after.settings.fold_amount;
  }
  if (!same_keyframes(before.keyframes, after.keyframes)) {
    c.keyframes = true;
    c.keyframes_before = before.keyframes;
    c.keyframes_after = after.keyframes;
  }
  if (!same_holes(before.holes, after.holes)) {
    c.holes = true;
    c.holes_before = before.holes;
    c.holes_after = after.holes;
  }
  if (!same_cuts(before.cuts, after.cuts)) {
    c.cuts = true;
    c.cuts_before = before.cuts;
    c.cuts_after = after.cuts;
  }
  if (!same_pieces(before.pieces, after.pieces)) {
    c.pieces = true;
    c.pieces_before = before.pieces;
    c.pieces_after = after.pieces;
  }
  if (!same_anchors(before.anchors, after.anchors)) {
    c.anchors = true;
    c.anchors_before = before.anchors;
    c.anchors_after = after.anchors;
  }
  if (before.pattern.size() != after.pattern.size() || before.contour.size() != after.contour.size()) {
    c.whole = true;
    c.pattern_before = before.pattern;
    c.pattern_after = after.pattern;
    c.contour_before = before.contour;
    c.contour_after = after.contour;
    return c;
  }
  const size_t n = std::min(before.pattern.size(), after.pattern.size());
  for (size_t i = 0; i < n; ++i) {
    if (before.pattern[i] != after.pattern[i] || before.contour[i] != after.contour[i]) {
      c.ids.push_back(int(i));
      c.pattern_before.push_back(before.pattern[i]);
      c.pattern_after.push_back(after.pattern[i]);
      c.contour_before.push_back(before.contour[i]);
      c.contour_after.push_back(after.contour[i]);
    }
  }
  return c;
}

void History::push(EditCommand c) {
  if (c.empty()) return;
  commands_.resize(cursor_);
  commands_.push_back(std::move(c));
  cursor_ = commands_.size();
}

bool History::undo(Scene& s) {
  if (!can_undo()) return false;
  const EditCommand& c = commands_[--cursor_];
  if (c.anchors) s.anchors = c.anchors_before;
  if (c.holes) s.holes = c.holes_before;
  if (c.pieces) s.pieces = c.pieces_before;
  if (c.cuts) s.cuts = c.cuts_before;
  if (c.creases) s.creases = c.creases_before;
  if (c.keyframes) s.keyframes = c.keyframes_before;
  if (c.fold_amount) s.settings.fold_amount = c.fold_amount_before;
  if (c.whole) {
    s.pattern = c.pattern_before;
    s.contour = c.contour_before;
    return true;
  }
  for (size_t k = 0; k < c.ids.size(); ++k) {
    s.pattern[c.ids[k]] = c.pattern_before[k];
    s.contour[c.ids[k]] = c.contour_before[k];
  }
  return true;
}

bool History::redo(Scene& s) {
  if (!can_redo()) return false;
  const EditCommand& c = commands_[cursor_++];
  if (c.anchors) s.anchors = c.anchors_after;
  if (c.holes) s.holes = c.holes_after;
  if (c.pieces) s.pieces = c.pieces_after;
  if (c.cuts) s.cuts = c.cuts_after;
  if (c.creases) s.creases = c.creases_after;
  if (c.keyframes) s.keyframes = c.keyframes_after;
  if (c.fold_amount) s.settings.fold_amount = c.fold_amount_after;
  if (c.whole) {
    s.pattern = c.pattern_after;
    s.contour = c.contour_after;
    return true;
  }
  for (size_t k = 0; k < c.ids.size(); ++k) {
    s.pattern[c.ids[k]] = c.pattern_after[k];
    s.contour[c.ids[k]] = c.contour_after[k];
  }
  return true;
}

ContourDrag::ContourDrag(const Scene& start, std::vector<int> grabbed, DragMode mode, std::set<int> pinned)
    : start_(start), grabbed_(std::move(grabbed)), mode_(mode), pinned_(std::move(pinned)),
      rest_(pattern_edge_lengths(start)) {}

Scene ContourDrag::moved(const Vec3& offset) const {
  Scene s = start_;
  std::vector<char> fixed(s.contour.size(), 0);
  for (int g : grabbed_) {
    s.contour[g] += offset;
    fixed[g] = 1;
  }
  if (mode_ == DragMode::Chain) {
    for (int p : pinned_)
      if (p >= 0 && p < int(fixed.size())) fixed[p] = 1;
    solve_inextensible(s.contour, rest_, fixed);
  }
  return s;
}

Scene move_pattern(const Scene& start, const std::vector<int>& grabbed, const Vec2& offset) {
  Scene s = start;
  for (int g : grabbed) s.pattern[g] += offset;
  return s;
}

void LevelStepper::set_depth(int d) {
  const bool at_full = level >= depth;
  depth = std::max(0, d);
  if (at_full || level > depth) level = depth;
}

void LevelStepper::tick(double dt, double period) {
  if (!playing) return;
  accumulator += dt;
  while (accumulator >= period) {
    accumulator -= period;
    level = level >= depth ? 0 : level + 1;
  }
}

}  // namespace paperfold::editor
