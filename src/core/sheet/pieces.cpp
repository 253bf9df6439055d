#include "core/sheet/pieces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"

namespace paperfold {
namespace {

Message piece_error(std::string code, std::string text) { return {Message::Severity::Error, std::move(code), std::move(text), -1}; }

Eigen::AlignedBox2d box_of(const std::vector<Vec2>& poly) {
  Eigen::AlignedBox2d b;
  for (const Vec2& p : poly) b.extend(p);
  return b;
}

// `text` with every "<field>[j]" naming a piece's own crease or anchor j renamed to its index in the
// whole scene.
std::string renumber(const std::string& text, const std::string& field, const std::vector<int>& global) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t k = text.find(field + "[", at);
    if (k == std::string::npos) break;
    size_t d = k + field.size() + 1, e = d;
    while (e < text.size() && std::isdigit(static_cast<unsigned char>(text[e]))) ++e;
    out += text.substr(at, d - at);
    if (e > d && e < text.size() && text[e] == ']') {
      const size_t j = std::stoul(text.substr(d, e - d));
      out += j < global.size() ? std::to_string(global[j]) : text.substr(d, e - d);
    } else {
      out += text.substr(d, e - d);
    }
    at = e;
  }
  return out + text.substr(at);
}

// Whether p lies on piece `s` (its outline, within tol, and not strictly inside one of its holes).
bool on_piece(const Scene& s, const Vec2& p, double tol) {
  if (point_in_polygon(s.pattern, p, tol) < 0) return false;
  for (const Hole& h : s.holes)
    if (point_in_polygon(h.pattern, p, tol) > 0) return false;
  return true;
}

}  // namespace

Scene rotate_pieces(const Scene& scene, int by) {
  if (scene.pieces.empty() || !scene.cuts.empty()) return scene;
  const int count = 1 + int(scene.pieces.size());
  Scene s = scene;
  for (int k = 0; k < ((by % count) + count) % count; ++k) {
    Piece first{std::move(s.pattern), std::move(s.contour), std::move(s.holes)};
    Piece& next = s.pieces.front();
    s.pattern = std::move(next.pattern), s.contour = std::move(next.contour), s.holes = std::move(next.holes);
    s.pieces.erase(s.pieces.begin());
    s.pieces.push_back(std::move(first));
  }
  return s;
}

Eigen::AlignedBox2d pattern_box(const Scene& scene) {
  Eigen::AlignedBox2d b = box_of(scene.pattern);
  for (const Piece& p : scene.pieces) b.extend(box_of(p.pattern));
  return b;
}

std::string piece_prefix(int k) { return k == 0 ? std::string() : "pieces[" + std::to_string(k - 1) + "]: "; }

PieceScenes split_pieces(const Scene& scene) {
  PieceScenes out;
  const size_t count = 1 + scene.pieces.size();
  out.scenes.resize(count);
  out.creases.resize(count);
  out.anchors.resize(count);
  for (size_t k = 0; k < count; ++k) {
    Scene& s = out.scenes[k];
    s.name = scene.name;
    s.settings = scene.settings;
    if (k == 0) {
      s.pattern = scene.pattern, s.contour = scene.contour, s.holes = scene.holes;
    } else {
      const Piece& p = scene.pieces[k - 1];
      s.pattern = p.pattern, s.contour = p.contour, s.holes = p.holes;
    }
  }
  Eigen::AlignedBox2d all;
  for (const Scene& s : out.scenes) all.extend(box_of(s.pattern));
  const double tol = all.isEmpty() ? 0.0 : 1e-6 * all.diagonal().norm();
  auto holder = [&](const Vec2& p) {
    for (size_t k = 0; k < count; ++k)
      if (out.scenes[k].pattern.size() >= 3 && on_piece(out.scenes[k], p, tol)) return k;
    return size_t(0);
  };
  for (size_t c = 0; c < scene.creases.size(); ++c) {
    const size_t k = scene.creases[c].pattern.empty() ? 0 : holder(scene.creases[c].pattern[0]);
    out.scenes[k].creases.push_back(scene.creases[c]);
    out.creases[k].push_back(int(c));
  }
  for (size_t a = 0; a < scene.anchors.size(); ++a) {
    const size_t k = holder(scene.anchors[a].pattern);
    out.scenes[k].anchors.push_back(scene.anchors[a]);
    out.anchors[k].push_back(int(a));
  }
  return out;
}

LoopNesting nest_loops(const std::vector<std::vector<Vec2>>& loops) {
  const size_t n = loops.size();
  std::vector<double> areas(n);
  for (size_t k = 0; k < n; ++k) areas[k] = std::abs(signed_area(loops[k]));
  std::vector<int> depth(n, 0), around(n, -1);  // around: the innermost loop holding it
  for (size_t k = 0; k < n; ++k)
    for (size_t o = 0; o < n; ++o)
      if (o != k && !loops[k].empty() && point_in_polygon(loops[o], loops[k][0], 0.0) > 0) {
        ++depth[k];
        if (around[k] < 0 || areas[o] < areas[around[k]]) around[k] = int(o);
      }
  LoopNesting out;
  for (size_t k = 0; k < n; ++k)
    if (depth[k] % 2 == 0) out.outlines.push_back(int(k));
  std::stable_sort(out.outlines.begin(), out.outlines.end(), [&](int a, int b) { return areas[a] > areas[b]; });
  out.holes.resize(out.outlines.size());
  for (size_t k = 0; k < n; ++k)
    if (depth[k] % 2 == 1)
      for (size_t p = 0; p < out.outlines.size(); ++p)
        if (around[k] == out.outlines[p]) out.holes[p].push_back(int(k));
  return out;
}

Validation validate_pieces(const Scene& scene, const FoldOptions& options) {
  Validation v;
  if (!scene.keyframes.empty()) {
    v.errors.push_back(piece_error("pieces_unsupported", "a scene of several pieces is not animated yet: its keyframes "
                                                         "would move the first piece alone"));
    return v;
  }
  size_t total = scene.pattern.size();
  for (const Hole& h : scene.holes) total += h.pattern.size();
  for (const Piece& p : scene.pieces) {
    total += p.pattern.size();
    for (const Hole& h : p.holes) total += h.pattern.size();
  }
  if (total > size_t(options.max_points)) {
    v.errors.push_back(piece_error("too_many_points", "the " + std::to_string(1 + scene.pieces.size()) + " pieces have " +
                                                          std::to_string(total) + " points; at most " +
                                                          std::to_string(options.max_points) +
                                                          " are accepted (option max_points)"));
    return v;
  }
  const PieceScenes parts = split_pieces(scene);
  for (size_t k = 0; k < parts.scenes.size(); ++k) {
    const Validation pv = validate_scene(parts.scenes[k], options);
    for (const bool errors : {true, false})
      for (const Message& m : errors ? pv.errors : pv.warnings) {
        Message out = m;
        out.text = piece_prefix(int(k)) + renumber(renumber(m.text, "creases", parts.creases[k]), "anchors", parts.anchors[k]);
        if (k > 0) out.index = -1;  // indices name the first piece's points
        (errors ? v.errors : v.warnings).push_back(std::move(out));
      }
    if (!v.ok()) return v;
  }
  // Apart in the pattern: no edges that cross, and no piece on another.
  const size_t count = parts.scenes.size();
  std::vector<Eigen::AlignedBox2d> boxes;
  for (const Scene& s : parts.scenes) boxes.push_back(box_of(s.pattern));
  auto name = [](size_t k) { return k == 0 ? std::string("the first piece") : "pieces[" + std::to_string(k - 1) + "]"; };
  for (size_t a = 0; a < count; ++a)
    for (size_t b = a + 1; b < count; ++b) {
      if (!boxes[a].intersects(boxes[b])) continue;
      const auto &A = parts.scenes[a].pattern, &B = parts.scenes[b].pattern;
      for (size_t i = 0; i < A.size(); ++i)
        for (size_t j = 0; j < B.size(); ++j)
          if (segments_intersect(A[i], A[(i + 1) % A.size()], B[j], B[(j + 1) % B.size()], 0.0)) {
            v.errors.push_back(piece_error("pieces_overlap", name(a) + " and " + name(b) + " overlap in the pattern: edge " +
                                                                 std::to_string(i) + "-" + std::to_string((i + 1) % A.size()) +
                                                                 " of the one crosses edge " + std::to_string(j) + "-" +
                                                                 std::to_string((j + 1) % B.size()) + " of the other"));
            return v;
          }
      const bool b_on_a = on_piece(parts.scenes[a], B[0], 0.0), a_on_b = on_piece(parts.scenes[b], A[0], 0.0);
      if (b_on_a || a_on_b) {
        v.errors.push_back(piece_error("pieces_overlap", (b_on_a ? name(b) + " lies on " + name(a) : name(a) + " lies on " + name(b)) +
                                                             " in the pattern; pieces lie apart (one may lie in another's hole)"));
        return v;
      }
    }
  return v;
}

}  // namespace paperfold
