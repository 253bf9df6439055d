#include "io/fold_format.h"

#include "core/sheet/pieces.h"
#include "core/sheet/polygon.h"
#include "io/fold_border.h"
#include "io/sheet_cuts.h"
#include "io/fold_unfold.h"
#include "io/json_read.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace paperfold::io {
namespace {

using json = nlohmann::json;

// Frame k: 0 is the key frame, k > 0 is file_frames[k-1]; frame_inherit pulls in the parent's fields.
bool resolve_frame(const json& file, int k, json& out, std::string& problem, int depth = 0) {
  if (depth > 32) {
    problem = "frame_parent chain is too long or cyclic";
    return false;
  }
  if (k == 0) {
    out = json::object();
    for (auto it = file.begin(); it != file.end(); ++it)
      if (it.key().rfind("file_", 0) != 0) out[it.key()] = it.value();
    return true;
  }
  const json& frames = file["file_frames"];
  const json& f = frames[k - 1];
  if (!f.is_object()) {
    problem = "file_frames[" + std::to_string(k - 1) + "] is not an object";
    return false;
  }
  out = json::object();
  if (f.contains("frame_inherit") && !f["frame_inherit"].is_boolean()) {
    problem = "file_frames[" + std::to_string(k - 1) + "].frame_inherit must be true or false";
    return false;
  }
  if (f.contains("frame_inherit") && f["frame_inherit"].get<bool>()) {
    const json& parent = f.contains("frame_parent") ? f["frame_parent"] : json(0);
    if (!parent.is_number_integer() || parent.get<int>() < 0 || parent.get<int>() > int(frames.size()) ||
        parent.get<int>() == k) {
      problem = "file_frames[" + std::to_string(k - 1) + "].frame_parent is not a valid frame index";
      return false;
    }
    if (!resolve_frame(file, parent.get<int>(), out, problem, depth + 1)) return false;
  }
  for (auto it = f.begin(); it != f.end(); ++it) out[it.key()] = it.value();
  return true;
}

// Reads vertices_coords; dim is 2 or 3 (2D coordinates read as z = 0).
// How a message names frame k: the key frame (0) or file_frames[k - 1].
std::string frame_name(int k) { return k == 0 ? "key frame" : "file_frames[" + std::to_string(k - 1) + "]"; }

bool read_coords(const json& frame, const std::string& where, std::vector<Vec3>& out, bool& planar, std::string& problem) {
  if (!frame.contains("vertices_coords") || !frame["vertices_coords"].is_array()) {
    problem = where + " has no vertices_coords";
    return false;
  }
  const json& V = frame["vertices_coords"];
  planar = true;
  out.clear();
  for (size_t i = 0; i < V.size(); ++i) {
    const json& p = V[i];
    if (!p.is_array() || p.size() < 2 || p.size() > 3) {
      problem = where + ".vertices_coords[" + std::to_string(i) + "] must be 2 or 3 numbers";
      return false;
    }
    Vec3 q(0, 0, 0);
    for (size_t d = 0; d < p.size(); ++d) {
      if (!p[d].is_number()) {
        problem = where + ".vertices_coords[" + std::to_string(i) + "] must be 2 or 3 numbers";
        return false;
      }
      q[d] = p[d].get<double>();
    }
    if (q.z() != 0) planar = false;
    out.push_back(q);
  }
  return true;
}

// faces_vertices as vertex lists (each of at least 3 valid vertices); the message when it is not.
std::string read_faces(const json& frame, int nv, std::vector<std::vector<int>>& faces) {
  const json& FV = frame["faces_vertices"];
  if (!FV.is_array()) return "faces_vertices must be an array";
  for (size_t i = 0; i < FV.size(); ++i) {
    const json& f = FV[i];
    if (!f.is_array() || f.size() < 3) return "faces_vertices[" + std::to_string(i) + "] must list at least 3 vertices";
    std::vector<int> face;
    for (const json& v : f) {
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= nv)
        return "faces_vertices[" + std::to_string(i) + "] names " + v.dump() + ", not a vertex of " + std::to_string(nv);
      face.push_back(v.get<int>());
    }
    faces.push_back(std::move(face));
  }
  return {};
}

// Vertices closer than `tolerance` (absolute) in the flat frame, and in the folded one where there is
// one (a cut's two lips coincide flat but part when folded), are one: each vertex's representative
// is the first vertex of its group.
std::vector<int> merge_near_vertices(const std::vector<Vec3>& flat, const std::vector<Vec3>* folded, double tolerance) {
  std::vector<int> rep(flat.size());
  for (size_t v = 0; v < flat.size(); ++v) rep[v] = int(v);
  if (!(tolerance > 0)) return rep;
  std::map<std::pair<long long, long long>, std::vector<int>> grid;
  auto cell = [&](double x) { return (long long)std::floor(x / tolerance); };
  for (size_t v = 0; v < flat.size(); ++v) {
    const long long cx = cell(flat[v].x()), cy = cell(flat[v].y());
    for (long long dx = -1; dx <= 1 && rep[v] == int(v); ++dx)
      for (long long dy = -1; dy <= 1 && rep[v] == int(v); ++dy) {
        auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (int w : it->second)
          if ((flat[w] - flat[v]).norm() <= tolerance && (!folded || ((*folded)[w] - (*folded)[v]).norm() <= 2 * tolerance)) {
            rep[v] = rep[w];
            break;
          }
      }
    grid[{cx, cy}].push_back(int(v));
  }
  return rep;
}

}  // namespace

namespace {
SceneLoad parse_fold_unguarded(const std::string& text, const std::string& source, FoldForm* form, double vertex_tolerance) {
  SceneLoad L;
  std::optional<json> parsed = parse_json(text, source, L.errors);
  if (!parsed) return L;
  json file = std::move(*parsed);
  if (!file.is_object()) {
    L.errors.push_back(file_error(source, "wrong_type", "a FOLD file is a JSON object"));
    return L;
  }
  const int frames = 1 + (file.contains("file_frames") && file["file_frames"].is_array() ? int(file["file_frames"].size()) : 0);
  // The flat frame: the first with planar coordinates and border edges; the folded frame: another
  // frame with as many vertices and non-planar 3D coordinates.
  int flat = -1, folded = -1;
  std::vector<Vec3> flat_coords, folded_coords;
  json flat_frame;
  std::string problem;
  // Frame k's vertices_coords; false (with the message in L) when they are malformed.
  auto coords_of = [&](int k, const json& f, std::vector<Vec3>& c, bool& planar) {
    if (read_coords(f, frame_name(k), c, planar, problem)) return true;
    L.errors.push_back(file_error(source, "wrong_type", problem));
    return false;
  };
  for (int k = 0; k < frames && flat < 0; ++k) {
    json f;
    if (!resolve_frame(file, k, f, problem)) {
      L.errors.push_back(file_error(source, "bad_frame", problem));
      return L;
    }
    std::vector<Vec3> c;
    bool planar = false;
    if (!f.contains("vertices_coords")) continue;
    if (!coords_of(k, f, c, planar)) return L;
    // A frame that says it is a folded form is not the crease pattern, even when it lies in a plane.
    bool folded_form = false;
    if (f.contains("frame_classes") && f["frame_classes"].is_array())
      for (const json& c2 : f["frame_classes"]) folded_form |= c2 == "foldedForm";
    if (planar && (f.contains("edges_vertices") || f.contains("faces_vertices")) && !folded_form) {
      flat = k;
      flat_coords = c;
      flat_frame = f;
    }
  }
  // A folded-only file: lay its faces flat (the first frame with coordinates and faces).
  bool unfolded = false;
  for (int k = 0; k < frames && flat < 0; ++k) {
    json f;
    if (!resolve_frame(file, k, f, problem)) continue;
    if (!f.contains("vertices_coords") || !f.contains("faces_vertices")) continue;  // edges may come from the faces
    std::vector<Vec3> c;
    bool planar = false;
    if (!coords_of(k, f, c, planar)) return L;
    std::vector<std::vector<int>> faces;
    if (std::string e = read_faces(f, int(c.size()), faces); !e.empty()) {
      L.errors.push_back(file_error(source, "wrong_type", e));
      return L;
    }
    const Unfolding U = unfold_faces(c, faces);
    if (!U.code.empty()) {
      L.errors.push_back(file_error(source, U.code, U.text, U.index));
      return L;
    }
    flat = folded = k;
    folded_coords = c;
    flat_coords.clear();
    for (const Vec2& p : U.flat) flat_coords.emplace_back(p.x(), p.y(), 0);
    flat_frame = f;
    unfolded = true;
    if (!U.rounded.empty())
      L.warnings.push_back({Message::Severity::Warning, "rounded_unfold", source + ": " + U.rounded, -1});
    L.warnings.push_back({Message::Severity::Warning, "unfolded",
                          source + ": a folded form only; its " + std::to_string(faces.size()) +
                              " faces were laid flat to make the pattern",
                          -1});
  }
  if (flat < 0) {
    L.errors.push_back(file_error(source, "no_flat_frame",
                           "no flat crease-pattern frame (2D vertices_coords with edges), and no frame with faces to "
                           "lay flat"));
    return L;
  }
  int mismatched = -1, mismatched_count = 0;
  if (!unfolded) {
    // The folded frame: a frame over the same vertices with 3D coordinates (a genuinely non-planar one
    // first, preferring a child of the flat frame). Frames with another vertex count are other patterns.
    int best_score = -1;
    for (int k = 0; k < frames; ++k) {
      if (k == flat) continue;
      json f;
      if (!resolve_frame(file, k, f, problem)) continue;
      if (!f.contains("vertices_coords")) continue;
      std::vector<Vec3> c;
      bool planar = false;
      if (!coords_of(k, f, c, planar)) return L;
      if (c.size() != flat_coords.size()) {
        if (mismatched < 0) { mismatched = k; mismatched_count = int(c.size()); }
        continue;
      }
      const int parent = f.contains("frame_parent") && f["frame_parent"].is_number_integer() ? f["frame_parent"].get<int>() : -1;
      const int score = (planar ? 0 : 2) + (parent == flat ? 1 : 0);
      if (score > best_score) {
        best_score = score;
        folded = k;
        folded_coords = c;
      }
    }
  }
  if (folded < 0 && mismatched >= 0)  // other patterns (a file of steps): the flat frame opens on its own
    L.warnings.push_back({Message::Severity::Warning, "frames_skipped",
                          source + ": " + frame_name(mismatched) + " has " + std::to_string(mismatched_count) +
                              " vertices_coords but the flat frame has " + std::to_string(flat_coords.size()) +
                              "; no frame folds the flat one, which is read alone",
                          -1});
  const int nv = int(flat_coords.size());
  if (const BorderRepair R = border_from_faces(flat_frame, nv); !R.code.empty())
    L.warnings.push_back({Message::Severity::Warning, R.code, source + ": " + R.text, -1});
  const json& F = flat_frame;
  if (!F.contains("edges_vertices")) {
    L.errors.push_back(file_error(source, "missing_field", "edges_vertices is missing, and the faces do not give the edges"));
    return L;
  }
  if (!F["edges_vertices"].is_array()) {
    L.errors.push_back(file_error(source, "wrong_type", "edges_vertices must be an array"));
    return L;
  }
  const json& E = F["edges_vertices"];
  if (!F.contains("edges_assignment") || !F["edges_assignment"].is_array()) {
    L.errors.push_back(file_error(source, "missing_field", "edges_assignment is missing: the border edges (B) cannot be found"));
    return L;
  }
  const json& A = F["edges_assignment"];
  if (A.size() != E.size()) {
    L.errors.push_back(file_error(source, "count_mismatch", "edges_assignment has " + std::to_string(A.size()) +
                                                        " entries but edges_vertices has " + std::to_string(E.size())));
    return L;
  }
  if (F.contains("edges_foldAngle") && F["edges_foldAngle"].is_array() && F["edges_foldAngle"].size() != E.size()) {
    L.errors.push_back(file_error(source, "count_mismatch", "edges_foldAngle has " + std::to_string(F["edges_foldAngle"].size()) +
                                                        " entries but edges_vertices has " + std::to_string(E.size())));
    return L;
  }
  // Faces are not needed (the border comes from the B edges); where a file has them they must be
  // faces of its vertices.
  if (F.contains("faces_vertices")) {
    std::vector<std::vector<int>> faces;
    if (std::string e = read_faces(F, nv, faces); !e.empty()) {
      L.errors.push_back(file_error(source, "wrong_type", e));
      return L;
    }
  }
  // Vertices a rounding error apart are one (as Origami Simulator merges them), in the flat frame's
  // share of its diagonal; an edge between two of them is dropped, and a repeated edge is read once
  // (a border edge before a crease).
  std::vector<int> rep;
  {
    Eigen::AlignedBox2d box;
    for (const Vec3& p : flat_coords) box.extend(Vec2(p.x(), p.y()));
    const double share = vertex_tolerance > 0 ? vertex_tolerance : kFoldVertexTolerance;
    rep = merge_near_vertices(flat_coords, folded >= 0 && !unfolded ? &folded_coords : nullptr,
                              box.isEmpty() ? 0.0 : share * box.diagonal().norm());
  }
  int merged = 0;
  for (int v = 0; v < nv; ++v) merged += rep[v] != v;
  std::map<std::pair<int, int>, size_t> edge_at;  // merged vertex pair -> its edge
  static const std::set<std::string> known{"B", "M", "V", "F", "U", "C", "J", "b", "m", "v", "f", "u", "c", "j"};
  std::map<int, std::vector<int>> border;  // vertex -> border neighbours
  int border_edges = 0;
  std::vector<std::array<int, 3>> crease_edges;  // u, v, edge index: the interior M, V, F, U (and J) edges
  std::map<int, std::vector<int>> cut_next;       // vertex -> its neighbours along C edges
  for (size_t e = 0; e < E.size(); ++e) {
    const json& ev = E[e];
    if (!ev.is_array() || ev.size() != 2 || !ev[0].is_number_integer() || !ev[1].is_number_integer()) {
      L.errors.push_back(file_error(source, "wrong_type", "edges_vertices[" + std::to_string(e) + "] must be two vertex indices", int(e)));
      return L;
    }
    const int u = ev[0].get<int>(), v = ev[1].get<int>();
    if (u < 0 || v < 0 || u >= nv || v >= nv || u == v) {
      L.errors.push_back(file_error(source, "bad_index", "edges_vertices[" + std::to_string(e) + "] names vertex " +
                                                      std::to_string(u < 0 || u >= nv ? u : v) + " of " + std::to_string(nv), int(e)));
      return L;
    }
    if (!A[e].is_string() || !known.count(A[e].get<std::string>())) {
      L.errors.push_back(file_error(source, "unknown_assignment", "edges_assignment[" + std::to_string(e) + "] = " + A[e].dump() +
                                                              " is not one of B, M, V, F, U, C, J", int(e)));
      return L;
    }
    const int ru = rep[u], rv = rep[v];
    if (ru == rv) continue;  // its ends merged
    const bool is_border = A[e] == "B" || A[e] == "b";
    const auto key = std::minmax(ru, rv);
    if (auto it = edge_at.find(key); it != edge_at.end()) {
      const bool first_border = A[it->second] == "B" || A[it->second] == "b";
      if (!is_border || first_border) continue;
      // A border edge repeats a crease: the border wins.
      for (size_t k = 0; k < crease_edges.size(); ++k)
        if (crease_edges[k][2] == int(it->second)) crease_edges.erase(crease_edges.begin() + long(k)), --k;
    }
    edge_at[key] = e;
    if (is_border) {
      border[ru].push_back(rv);
      border[rv].push_back(ru);
      ++border_edges;
    } else if (A[e] != "C" && A[e] != "c") {
      crease_edges.push_back({ru, rv, int(e)});
    } else {
      cut_next[ru].push_back(rv);
      cut_next[rv].push_back(ru);
    }
  }
  if (merged > 0)
    L.warnings.push_back({Message::Severity::Warning, "vertex_tolerance",
                          source + ": " + std::to_string(merged) + (merged == 1 ? " vertex" : " vertices") +
                              " within the vertex tolerance (" + std::to_string(100 * (vertex_tolerance > 0 ? vertex_tolerance : kFoldVertexTolerance)) +
                              " % of the diagonal) merged with a neighbour",
                          -1});
  if (border_edges == 0) {
    L.errors.push_back(file_error(source, "no_border", "no border edges (edges_assignment \"B\")"));
    return L;
  }
  for (const auto& [v, nb] : border) {
    if (nb.size() != 2) {
      L.errors.push_back(file_error(source, "bad_border", "border vertex " + std::to_string(v) + " has " +
                                                      std::to_string(nb.size()) + " border edges, not 2", v));
      return L;
    }
  }
  // Walk the loops.
  std::set<int> seen;
  std::vector<std::vector<int>> loops;
  for (const auto& [start, nb] : border) {
    if (seen.count(start)) continue;
    std::vector<int> loop{start};
    seen.insert(start);
    int prev = start, cur = nb[0];
    while (cur != start) {
      loop.push_back(cur);
      seen.insert(cur);
      const auto& n2 = border[cur];
      int next = n2[0] == prev ? n2[1] : n2[0];
      prev = cur;
      cur = next;
      if (loop.size() > border.size()) break;
    }
    loops.push_back(std::move(loop));
  }
  // A border along both lips of a cut touches itself: the lips are set a hair apart.
  {
    Eigen::AlignedBox2d box;
    for (const Vec3& p : flat_coords) box.extend(Vec2(p.x(), p.y()));
    std::vector<std::vector<int>> faces;
    if (F.contains("faces_vertices") && read_faces(F, nv, faces).empty())
      for (auto& f : faces)
        for (int& v : f) v = rep[v];  // merged vertices, as the loops hold them
    if (const int opened = open_cut_lips(loops, flat_coords, kCutLipGap * box.diagonal().norm(), faces); opened > 0)
      L.warnings.push_back({Message::Severity::Warning, "cut_lips_opened",
                            source + ": the border runs along both lips of a cut (" + std::to_string(opened) +
                                " vertices at the same flat place as another); each moved " + std::to_string(kCutLipGap) +
                                " of the diagonal into its own side, so that the pattern does not touch itself",
                            -1});
  }
  // Loops nested in others are holes, loops side by side pieces (core/sheet/pieces.h).
  std::vector<std::vector<Vec2>> polys(loops.size());
  for (size_t k = 0; k < loops.size(); ++k)
    for (int v : loops[k]) polys[k].emplace_back(flat_coords[v].x(), flat_coords[v].y());
  const LoopNesting nesting = nest_loops(polys);
  const std::vector<int>& outlines = nesting.outlines;
  Scene s;
  s.name = source;
  for (const char* key : {"frame_title", "file_title"})
    if (file.contains(key) && file[key].is_string()) s.name = file[key].get<std::string>();
  auto loop_of = [&](int k, std::vector<Vec2>& pattern, std::vector<Vec3>& contour) {
    for (int v : loops[k]) {
      pattern.emplace_back(flat_coords[v].x(), flat_coords[v].y());
      contour.push_back(folded >= 0 ? folded_coords[v] : flat_coords[v]);
    }
  };
  for (size_t p = 0; p < outlines.size(); ++p) {
    Piece piece;
    loop_of(outlines[p], piece.pattern, piece.contour);
    for (int k : nesting.holes[p]) {
      Hole h;
      loop_of(k, h.pattern, h.contour);
      piece.holes.push_back(std::move(h));
    }
    if (p == 0) {
      s.pattern = std::move(piece.pattern), s.contour = std::move(piece.contour), s.holes = std::move(piece.holes);
    } else {
      s.pieces.push_back(std::move(piece));
    }
  }
  if (!s.holes.empty() || !s.pieces.empty()) {
    size_t holes = s.holes.size();
    for (const Piece& p : s.pieces) holes += p.holes.size();
    L.warnings.push_back({Message::Severity::Warning, "border_loops",
                          source + ": the border has " + std::to_string(loops.size()) + " loops: " +
                              std::to_string(outlines.size()) + (outlines.size() == 1 ? " piece" : " pieces") + " and " +
                              std::to_string(holes) + (holes == 1 ? " hole" : " holes"),
                          -1});
  }
  if (folded < 0)
    L.warnings.push_back({Message::Severity::Warning, "flat_only", source + ": no folded frame; the crease pattern is folded by its crease angles", -1});
  // The file's interior creases are prescribed creases (the FOLD angle: valley positive, degrees),
  // and its folded frame's interior vertices anchors.
  const json* angles = F.contains("edges_foldAngle") && F["edges_foldAngle"].is_array() ? &F["edges_foldAngle"] : nullptr;
  std::set<int> on_border, anchored;
  for (const auto& loop : loops) on_border.insert(loop.begin(), loop.end());
  for (const auto& [u, v, e] : crease_edges) {
    Crease c;
    c.pattern = {Vec2(flat_coords[u].x(), flat_coords[u].y()), Vec2(flat_coords[v].x(), flat_coords[v].y())};
    const std::string a = A[e].get<std::string>();
    c.assignment = char(std::toupper(static_cast<unsigned char>(a[0])));
    if (c.assignment == 'J') c.assignment = 'F';
    if (angles && (*angles)[e].is_number()) c.angle = std::abs((*angles)[e].get<double>());
    s.creases.push_back(std::move(c));
    for (int w : {u, v})
      if (folded >= 0 && !on_border.count(w) && anchored.insert(w).second)
        s.anchors.push_back({Vec2(flat_coords[w].x(), flat_coords[w].y()), folded_coords[w]});
  }
  // A sheet with holes folds from its borders alone (core/sheet/holes.h). With a folded frame the
  // borders give its shape, so the file's creases and anchors are left out, and said; a crease
  // pattern with holes (no folded frame) is refused by the validation instead.
  bool holed = !s.holes.empty();
  for (const Piece& p : s.pieces) holed |= !p.holes.empty();
  if (holed && folded >= 0 && (!s.creases.empty() || !s.anchors.empty())) {
    L.warnings.push_back({Message::Severity::Warning, "creases_ignored",
                          source + ": a sheet with holes folds from its borders alone: the file's " +
                              std::to_string(s.creases.size()) + " creases and " + std::to_string(s.anchors.size()) +
                              " interior points are left out (the folded frame's borders give the shape)",
                          -1});
    s.creases.clear();
    s.anchors.clear();
  }
  // `C` edges are cuts: chains of them from an end (on the border, or where other than two meet) to
  // the next, the border end first; their lips lie at the shared vertices, flat or folded.
  if (!cut_next.empty()) {
    std::vector<std::vector<Vec2>> cut_patterns;
    std::vector<std::vector<Vec3>> cut_lips;
    const CutChains chains = chain_cut_edges(cut_next, on_border);
    for (const std::vector<int>& chain : chains.chains) {
      cut_patterns.emplace_back(), cut_lips.emplace_back();
      for (int w : chain) {
        cut_patterns.back().emplace_back(flat_coords[w].x(), flat_coords[w].y());
        cut_lips.back().push_back(folded >= 0 ? folded_coords[w] : flat_coords[w]);
      }
    }
    const int closed = chains.closed;
    if (closed > 0)
      L.warnings.push_back({Message::Severity::Warning, "cuts_ignored",
                            source + ": " + std::to_string(closed) + " C edges close around a part of the sheet, which "
                                "would fall out; they are left out", -1});
    // With creases and a folded frame, the frame folds as its crease sheet, laid out as it places
    // every point (core/creases/crease_pattern.h); the lips meet there, one vertex for both.
    add_cuts_if_taken(s, cut_patterns, cut_lips, source, "C-edge cut", L.warnings);
  }
  if (form) {
    form->flat.clear();
    for (const Vec3& p : flat_coords) form->flat.emplace_back(p.x(), p.y());
    form->folded = folded >= 0 ? folded_coords : flat_coords;
    form->faces.clear();
    if (F.contains("faces_vertices")) read_faces(F, nv, form->faces);
  }
  L.scene = std::move(s);
  return L;
}

}  // namespace

SceneLoad parse_fold(const std::string& text, const std::string& source, FoldForm* form, double vertex_tolerance) {
  try {
    return parse_fold_unguarded(text, source, form, vertex_tolerance);
  } catch (const nlohmann::json::exception& e) {
    // A field of an unexpected type that no check above names (found by fuzzing): still a message.
    SceneLoad L;
    L.errors.push_back(file_error(source, "wrong_type", std::string("a field has an unexpected type: ") + e.what()));
    return L;
  }
}

std::string mesh_to_fold(const FoldMesh& M, const SubdivisionTree& T, const std::string& name,
                         const FoldExportOptions& options) {
  using ojson = nlohmann::ordered_json;
  // Arrays are filled as locals and moved in: ordered_json keeps its keys in a vector, so references
  // into it do not survive adding the next key.
  ojson V = ojson::array(), EV = ojson::array(), EA = ojson::array(), EF = ojson::array(), FV = ojson::array();
  for (const auto& p : M.pattern) V.push_back({p.x(), p.y()});
  for (size_t e = 0; e < M.edges.size(); ++e) {
    EV.push_back({M.edges[e][0], M.edges[e][1]});
    switch (M.edge_class[e]) {
      case EdgeClass::Boundary: EA.push_back("B"); break;
      case EdgeClass::Mountain: EA.push_back("M"); break;
      case EdgeClass::Valley: EA.push_back("V"); break;
      case EdgeClass::Flat: EA.push_back(options.join_flat_edges ? "J" : "F"); break;
    }
    const bool crease = M.edge_class[e] == EdgeClass::Mountain || M.edge_class[e] == EdgeClass::Valley;
    EF.push_back(crease ? M.edge_dihedral[e] * 180.0 / M_PI : 0.0);
  }
  for (const auto& t : M.triangles) FV.push_back({t[0], t[1], t[2]});
  // Where each split's fold runs (mesh vertex ids) and, for cubics, the curve's coefficients.
  std::map<int, int> vertex_of_point;
  for (size_t v = 0; v < M.vertex_point.size(); ++v)
    if (M.vertex_point[v] >= 0) vertex_of_point[M.vertex_point[v]] = int(v);
  ojson splits = ojson::array();
  for (const auto& s : T.splits) {
    ojson poly = ojson::array();
    for (int p : s.polyline) {
      auto it = vertex_of_point.find(p);
      poly.push_back(it == vertex_of_point.end() ? -1 : it->second);
    }
    ojson entry = {{"level", s.level}, {"kind", to_string(s.kind)}, {"polyline", std::move(poly)}};
    if (s.kind == SplitKind::Curved || s.kind == SplitKind::CurvedCrease) {
      entry["cubic"] = {{"form", "c(s) = P0 + s (P1 - P0) + s (1 - s) (a + b s)"},
                        {"a", {s.cubic_a.x(), s.cubic_a.y(), s.cubic_a.z()}},
                        {"b", {s.cubic_b.x(), s.cubic_b.y(), s.cubic_b.z()}}};
    }
    if (s.kind == SplitKind::CurvedCrease)  // the pattern path, n the chord's left unit normal
      entry["pattern_cubic"] = {{"form", "p(s) = Q0 + s (Q1 - Q0) + s (1 - s) (alpha + beta s) n"},
                                {"alpha", s.crease_alpha},
                                {"beta", s.crease_beta}};
    splits.push_back(std::move(entry));
  }
  ojson folded_coords = ojson::array();
  for (const auto& p : M.position) folded_coords.push_back({p.x(), p.y(), p.z()});
  ojson folded;
  folded["frame_classes"] = {"foldedForm"};
  folded["frame_parent"] = 0;
  folded["frame_inherit"] = true;
  folded["vertices_coords"] = std::move(folded_coords);

  ojson j;
  j["file_spec"] = 1.2;
  j["file_creator"] = "paperfold";
  j["file_title"] = name;
  j["file_classes"] = {"singleModel"};
  j["frame_classes"] = {"creasePattern"};
  j["frame_title"] = "crease pattern";
  j["vertices_coords"] = std::move(V);
  j["edges_vertices"] = std::move(EV);
  j["edges_assignment"] = std::move(EA);
  j["edges_foldAngle"] = std::move(EF);
  j["faces_vertices"] = std::move(FV);
  j["paperfold:splits"] = std::move(splits);
  j["file_frames"] = ojson::array({std::move(folded)});
  return j.dump(1) + "\n";
}

}  // namespace paperfold::io
