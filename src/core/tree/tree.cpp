#include "core/tree/tree.h"

#include <algorithm>

namespace paperfold {

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::Split: return "split";
    case StopReason::Triangle: return "triangle";
    case StopReason::Planar: return "planar";
    case StopReason::Small: return "small";
    case StopReason::NoGain: return "no_gain";
    case StopReason::DepthLimit: return "depth_limit";
    case StopReason::SplitBudget: return "split_budget";
    case StopReason::NoChord: return "no_chord";
  }
  return "?";
}
const char* to_string(SplitKind k) {
  switch (k) {
    case SplitKind::Straight: return "straight";
    case SplitKind::Curved: return "curved";
    case SplitKind::Kinked: return "kinked";
    case SplitKind::Prescribed: return "prescribed";
    case SplitKind::Anchored: return "anchored";
    case SplitKind::CurvedCrease: return "curved_crease";
  }
  return "?";
}

int split_region(SubdivisionTree& T, int r, BorderEnd a, BorderEnd b, const std::vector<int>& interior, Split S) {
  const int split_index = int(T.splits.size());
  const Region R = T.regions[r];  // copy: the vector grows
  const int m = int(R.boundary.size());
  auto end_id = [&](const BorderEnd& e) {
    if (e.t == 0) return R.boundary[e.edge];
    const int u = R.boundary[e.edge], v = R.boundary[(e.edge + 1) % m];
    T.pattern.push_back((1 - e.t) * T.pattern[u] + e.t * T.pattern[v]);
    T.position.push_back((1 - e.t) * T.position[u] + e.t * T.position[v]);
    T.point_split.push_back(split_index);
    return int(T.pattern.size()) - 1;
  };
  const int ida = end_id(a), idb = end_id(b);
  S.region = r;
  S.level = R.level + 1;
  S.polyline = {ida};
  S.polyline.insert(S.polyline.end(), interior.begin(), interior.end());
  S.polyline.push_back(idb);
  // The two sides: boundary from a to b then the fold back to a, and from b to a then the fold on to b.
  auto walk = [&](const BorderEnd& from, int idfrom, const BorderEnd& to, int idto, std::vector<int>& ids,
                  std::vector<char>& flags) {
    ids = {idfrom};
    flags = {R.on_contour[from.edge]};
    for (int idx = (from.edge + 1) % m;; idx = (idx + 1) % m) {
      if (to.t == 0 && idx == to.edge) break;
      ids.push_back(R.boundary[idx]);
      flags.push_back(R.on_contour[idx]);
      if (idx == to.edge) break;
    }
    ids.push_back(idto);
    flags.push_back(0);
  };
  Region A, B;
  walk(a, ida, b, idb, A.boundary, A.on_contour);
  walk(b, idb, a, ida, B.boundary, B.on_contour);
  for (int k = int(interior.size()) - 1; k >= 0; --k) A.boundary.push_back(interior[k]), A.on_contour.push_back(0);
  for (int id : interior) B.boundary.push_back(id), B.on_contour.push_back(0);
  T.splits.push_back(std::move(S));
  Region* sides[2] = {&A, &B};
  for (int side = 0; side < 2; ++side) {
    sides[side]->level = R.level + 1;
    sides[side]->parent = r;
    T.regions[r].children[side] = int(T.regions.size());
    T.regions.push_back(std::move(*sides[side]));
  }
  T.regions[r].split = split_index;
  T.regions[r].stop = StopReason::Split;
  return split_index;
}

std::vector<int> tree_roots(const SubdivisionTree& tree) {
  std::vector<int> roots;
  if (tree.regions.empty()) return roots;
  roots.push_back(0);
  for (const auto& p : tree.pieces) roots.push_back(p.root);
  return roots;
}

void append_piece(SubdivisionTree& into, const SubdivisionTree& piece, const std::vector<int>& crease_index) {
  const int points = int(into.pattern.size()), regions = int(into.regions.size()), splits = int(into.splits.size());
  auto point = [&](int id) { return id >= 0 ? id + points : id; };
  auto region = [&](int id) { return id >= 0 ? id + regions : id; };
  auto split = [&](int id) { return id >= 0 ? id + splits : id; };
  into.pieces.push_back({regions, points, piece.contour_points});
  into.pattern.insert(into.pattern.end(), piece.pattern.begin(), piece.pattern.end());
  into.position.insert(into.position.end(), piece.position.begin(), piece.position.end());
  for (int s : piece.point_split) into.point_split.push_back(split(s));
  for (Region R : piece.regions) {
    for (int& id : R.boundary) id = point(id);
    R.parent = region(R.parent);
    R.split = split(R.split);
    for (int& c : R.children) c = region(c);
    into.regions.push_back(std::move(R));
  }
  for (Split S : piece.splits) {
    S.region = region(S.region);
    for (int& id : S.polyline) id = point(id);
    into.splits.push_back(std::move(S));
  }
  into.depth = std::max(into.depth, piece.depth);
  into.messages.insert(into.messages.end(), piece.messages.begin(), piece.messages.end());
  for (PrescribedEdge e : piece.prescribed) {
    e.a = point(e.a), e.b = point(e.b);
    e.crease = e.crease >= 0 && e.crease < int(crease_index.size()) ? crease_index[e.crease] : -1;
    into.prescribed.push_back(e);
  }
  for (auto b : piece.hole_bridges) into.hole_bridges.push_back({point(b[0]), point(b[1])});
}

std::vector<int> regions_at_level(const SubdivisionTree& tree, int level) {
  std::vector<int> out;
  if (tree.regions.empty()) return out;
  std::vector<int> roots = tree_roots(tree);
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    int r = stack.back();
    stack.pop_back();
    const Region& R = tree.regions[r];
    // A region shows at `level` when its split's fold is not there yet (a cut's first splits are of
    // level 0, there at every level).
    if (R.split < 0 || (level >= 0 && tree.splits[R.split].level > level)) {
      out.push_back(r);
      continue;
    }
    stack.push_back(R.children[1]);
    stack.push_back(R.children[0]);
  }
  return out;
}

}  // namespace paperfold
