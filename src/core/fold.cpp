#include "core/fold.h"
#include "core/creases/crease_pattern.h"
#include "core/polish/polish.h"
#include "core/checks/self_intersection.h"
#include "core/sheet/pieces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "core/sheet/geometry.h"
#include "core/mesh/mesh_edges.h"
#include "core/method/min_error_triangulation.h"
#include "core/sheet/triangulation.h"

namespace paperfold {

namespace {
bool rigid_region(const Region& r) { return r.stop == StopReason::Planar || r.stop == StopReason::Triangle; }

// The leaves that are not flat, left unrefined, triangulated by least edge error instead of Delaunay
// in the pattern (min_error_triangulation), when their triangles use exactly their own points.
void retriangulate_bent_regions(const SubdivisionTree& T, const std::vector<int>& regions,
                                const std::vector<std::vector<int>>& polygons, const std::vector<char>& refine,
                                double shape_bound, PlanarMesh& P) {
  std::vector<std::vector<int>> of_region(regions.size());
  for (size_t t = 0; t < P.triangles.size(); ++t) of_region[P.triangle_region[t]].push_back(int(t));
  std::unordered_map<int, int> vertex_of_point;
  for (size_t i = 0; i < P.source_point.size(); ++i)
    if (P.source_point[i] >= 0) vertex_of_point[P.source_point[i]] = int(i);
  std::vector<char> drop(P.triangles.size(), 0);
  std::vector<Tri> added;
  std::vector<int> added_region;
  for (size_t k = 0; k < regions.size(); ++k) {
    const Region& R = T.regions[regions[k]];
    const std::vector<int>& poly = polygons[k];
    const int m = int(poly.size());
    // Leaves only: a region the recursion goes on to split shows its coarse triangulation at its level.
    if (m < 4 || R.split >= 0 || rigid_region(R) || (shape_bound > 0 && refine[k])) continue;
    if (int(of_region[k].size()) != m - 2) continue;  // a point of another region on its border
    std::vector<Vec2> p2(m);
    std::vector<Vec3> p3(m);
    std::vector<int> vid(m);
    bool ok = true;
    for (int i = 0; i < m && ok; ++i) {
      p2[i] = T.pattern[poly[i]];
      p3[i] = T.position[poly[i]];
      const auto it = vertex_of_point.find(poly[i]);
      ok = it != vertex_of_point.end();
      if (ok) vid[i] = it->second;
    }
    if (!ok) continue;
    const std::vector<Tri> tris = min_error_triangulation(p2, p3);
    if (tris.empty()) continue;
    for (int t : of_region[k]) drop[t] = 1;
    for (const Tri& tr : tris) {
      added.push_back({vid[tr[0]], vid[tr[1]], vid[tr[2]]});
      added_region.push_back(int(k));
    }
  }
  if (added.empty()) return;
  std::vector<Tri> tris;
  std::vector<int> tri_region;
  for (size_t t = 0; t < P.triangles.size(); ++t)
    if (!drop[t]) tris.push_back(P.triangles[t]), tri_region.push_back(P.triangle_region[t]);
  tris.insert(tris.end(), added.begin(), added.end());
  tri_region.insert(tri_region.end(), added_region.begin(), added_region.end());
  P.triangles = std::move(tris);
  P.triangle_region = std::move(tri_region);
}

// The mesh of the given regions. Regions for which `refine_region` holds are refined by CGAL's
// Delaunay mesher (shape bound and longest edge in pattern units) when shape_bound > 0.
template <class RefinePredicate>
FoldMesh build_mesh(const SubdivisionTree& T, int level, const FoldOptions& options, RefinePredicate refine_region,
                    double shape_bound, double max_edge) {
  FoldMesh M;
  std::vector<int> regions = regions_at_level(T, level);
  std::vector<std::vector<int>> polygons;
  polygons.reserve(regions.size());
  for (int r : regions) polygons.push_back(T.regions[r].boundary);
  std::vector<char> refine;
  for (int r : regions) refine.push_back(refine_region(T.regions[r]));
  PlanarMesh P = triangulate_regions(T.pattern, polygons, refine, shape_bound, max_edge);
  if (options.min_error_leaves) retriangulate_bent_regions(T, regions, polygons, refine, shape_bound, P);

  // Vertex order: scene points first (input order), then other tree points, then Steiner points.
  const int nv = int(P.pattern.size());
  std::vector<int> order(nv), slot(nv);
  for (int i = 0; i < nv; ++i) order[i] = i;
  auto rank = [&](int i) -> long long {
    int s = P.source_point[i];
    return s >= 0 ? s : (1LL << 40) + i;
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return rank(a) < rank(b); });
  for (int k = 0; k < nv; ++k) slot[order[k]] = k;
  M.position.resize(nv);
  M.pattern.resize(nv);
  M.vertex_point.resize(nv);
  // Mean value coordinates per region, for interior Steiner points.
  std::vector<double> w;
  for (int k = 0; k < nv; ++k) {
    int i = order[k];
    M.pattern[k] = P.pattern[i];
    M.vertex_point[k] = P.source_point[i];
    if (P.source_point[i] >= 0) {
      M.position[k] = T.position[P.source_point[i]];
    } else if (P.on_segment[i][0] >= 0) {
      double t = P.segment_t[i];
      M.position[k] = (1 - t) * T.position[P.on_segment[i][0]] + t * T.position[P.on_segment[i][1]];
    } else {
      // MVC reproduce affine maps, so on a planar (rigid) region this is the rigid fit exactly,
      // and elsewhere a smooth interpolation of the region's 3D boundary.
      const auto& poly = polygons[std::max(0, P.region_of_vertex[i])];
      std::vector<Vec2> p2;
      p2.reserve(poly.size());
      for (int id : poly) p2.push_back(T.pattern[id]);
      mean_value_weights(p2, P.pattern[i], w);
      Vec3 x = Vec3::Zero();
      for (size_t j = 0; j < poly.size(); ++j) x += w[j] * T.position[poly[j]];
      M.position[k] = x;
    }
  }
  M.triangles.reserve(P.triangles.size());
  for (size_t t = 0; t < P.triangles.size(); ++t) {
    const Tri& tr = P.triangles[t];
    M.triangles.push_back({slot[tr[0]], slot[tr[1]], slot[tr[2]]});
    M.triangle_region.push_back(regions[P.triangle_region[t]]);
  }
  // Fold membership: tree segments of the fold polylines present at this level.
  std::unordered_map<long long, int> fold_segment;
  for (int s = 0; s < int(T.splits.size()); ++s) {
    if (level >= 0 && T.splits[s].level > level) continue;
    const auto& pl = T.splits[s].polyline;
    for (size_t k = 0; k + 1 < pl.size(); ++k) fold_segment[edge_key(pl[k], pl[k + 1])] = s;
  }
  auto segment_of = [&](int i) -> std::pair<int, int> {  // tree segment a mesh vertex lies on
    if (P.on_segment[i][0] >= 0) return {P.on_segment[i][0], P.on_segment[i][1]};
    return {P.source_point[i], P.source_point[i]};
  };
  std::unordered_map<long long, int> fold_of_edge;
  for (const Tri& tr : P.triangles) {
    for (int k = 0; k < 3; ++k) {
      int a = tr[k], b = tr[(k + 1) % 3];
      auto sa = segment_of(a), sb = segment_of(b);
      int u = -1, v = -1;
      if (P.source_point[a] >= 0 && P.source_point[b] >= 0) { u = sa.first; v = sb.first; }
      else if (P.source_point[a] < 0 && P.on_segment[a][0] >= 0) { u = sa.first; v = sa.second; }
      else if (P.source_point[b] < 0 && P.on_segment[b][0] >= 0) { u = sb.first; v = sb.second; }
      if (u < 0 || v < 0) continue;
      // Both ends must lie on that segment.
      auto on = [&](int i, std::pair<int, int> s) {
        if (P.source_point[i] >= 0) return P.source_point[i] == u || P.source_point[i] == v;
        return std::minmax(s.first, s.second) == std::minmax(u, v);
      };
      if (!on(a, sa) || !on(b, sb)) continue;
      if (auto it = fold_segment.find(edge_key(u, v)); it != fold_segment.end())
        fold_of_edge[edge_key(slot[a], slot[b])] = it->second;
    }
  }
  build_edges(M, fold_of_edge, options.flat_angle_degrees);
  // Prescribed creases keep their assignment (a flat-folded crease's 180° is ambiguous in the
  // geometry) and, where given, their angle; unassigned ones keep what the geometry says.
  if (!T.prescribed.empty()) {
    std::unordered_map<long long, const PrescribedEdge*> given;
    for (const PrescribedEdge& e : T.prescribed) given[edge_key(e.a, e.b)] = &e;
    std::unordered_map<long long, char> assignment;  // by mesh edge, for apply_assignments
    for (size_t e = 0; e < M.edges.size(); ++e) {
      const int a = M.vertex_point[M.edges[e][0]], b = M.vertex_point[M.edges[e][1]];
      if (a < 0 || b < 0 || M.edge_split[e] < 0 || M.edge_class[e] == EdgeClass::Boundary) continue;
      const auto it = given.find(edge_key(a, b));
      if (it == given.end()) continue;
      const PrescribedEdge& p = *it->second;
      if (p.assignment != 'M' && p.assignment != 'V' && p.assignment != 'F') continue;
      if (p.assignment != 'F' && !std::isnan(p.angle)) M.edge_dihedral[e] = std::abs(p.angle) * M_PI / 180.0;
      assignment[edge_key(M.edges[e][0], M.edges[e][1])] = p.assignment;
    }
    apply_assignments(M, assignment);
  }
  return M;
}

double pattern_diagonal(const SubdivisionTree& T) {
  Eigen::AlignedBox2d box;
  for (int i = 0; i < T.contour_points; ++i) box.extend(T.pattern[i]);
  for (const auto& p : T.pieces)
    for (int i = p.first_point; i < p.first_point + p.outline_points; ++i) box.extend(T.pattern[i]);
  return box.diagonal().norm();
}
}  // namespace

FoldMesh mesh_at_level(const SubdivisionTree& T, int level, const FoldOptions& options) {
  // Refinement only where the sheet is planar: there the Steiner points map exactly to 3D.
  return build_mesh(T, level, options, rigid_region, options.mesh_shape_bound, options.mesh_max_edge * pattern_diagonal(T));
}

FoldMesh refined_mesh(const SubdivisionTree& T, const FoldMesh& surface, double max_edge, const FoldOptions& options) {
  // The rigid regions keep their own triangulation (or the mesh options' refinement): they are exact.
  const double diag = pattern_diagonal(T);
  const double shape = options.mesh_shape_bound > 0 ? options.mesh_shape_bound : 0.125;
  const double edge = options.mesh_max_edge > 0 ? std::min(options.mesh_max_edge * diag, max_edge) : max_edge;
  FoldMesh M = build_mesh(T, -1, options, [&](const Region& r) { return !rigid_region(r) || options.mesh_shape_bound > 0; }, shape, edge);
  // Interior Steiner points onto `surface`: the triangle holding the pattern point (the nearest when
  // rounding leaves it outside all), by barycentric coordinates.
  std::vector<Eigen::AlignedBox2d> boxes(surface.triangles.size());
  for (size_t t = 0; t < surface.triangles.size(); ++t)
    for (int v : surface.triangles[t]) boxes[t].extend(surface.pattern[v]);
  bool moved = false;
  for (size_t v = 0; v < M.position.size(); ++v) {
    if (M.vertex_point[v] >= 0) continue;
    const Vec2 p = M.pattern[v];
    double best = -std::numeric_limits<double>::infinity();
    Vec3 x = M.position[v];
    for (size_t t = 0; t < surface.triangles.size(); ++t) {
      if (best >= 0 && !boxes[t].contains(p)) continue;
      const Tri& tr = surface.triangles[t];
      const Vec2 a = surface.pattern[tr[0]], b = surface.pattern[tr[1]], c = surface.pattern[tr[2]];
      const double area = cross2(b - a, c - a);
      if (!(std::abs(area) > 0)) continue;
      const double l1 = cross2(c - b, p - b) / area, l2 = cross2(a - c, p - c) / area, l3 = 1 - l1 - l2;
      const double inside = std::min({l1, l2, l3});
      if (inside > best) {
        best = inside;
        x = l1 * surface.position[tr[0]] + l2 * surface.position[tr[1]] + l3 * surface.position[tr[2]];
      }
    }
    if (std::isfinite(best)) M.position[v] = x, moved = true;
  }
  if (moved) reposition(M, M.position, options.flat_angle_degrees);
  return M;
}

namespace {
// Where the mesh is furthest from isometric: the worst edge, named by its contour points (or the
// nearest one), how far off, and how many edges are beyond the threshold. The mesh edges of contour
// edge `reported` (already named by a stretched_edge warning, -1 if none) are left out: one problem,
// one message. Returns a message with an empty code when nothing is left to say.
Message distortion_message(const FoldMesh& M, int contour_points, double threshold, int reported) {
  // The stretched contour edges have their own warning (stretched_edge): the outline's stretched
  // edges are left to it (a compressed one is still this warning's).
  auto on_reported = [&](size_t e) {
    if (reported < 0 || M.edge_class[e] != EdgeClass::Boundary) return false;
    const auto [u, v] = M.edges[e];
    return (M.position[u] - M.position[v]).norm() > (M.pattern[u] - M.pattern[v]).norm();
  };
  size_t worst = M.edges.size();
  int over = 0;
  for (size_t e = 0; e < M.edges.size(); ++e) {
    if (on_reported(e)) continue;
    if (worst == M.edges.size()) worst = e;
    if (M.edge_rel_error[e] > M.edge_rel_error[worst]) worst = e;
    over += M.edge_rel_error[e] > threshold;
  }
  if (worst == M.edges.size() || M.edge_rel_error[worst] <= threshold) return {Message::Severity::Warning, "", "", -1};
  const auto [u, v] = M.edges[worst];
  const Vec2 mid = 0.5 * (M.pattern[u] + M.pattern[v]);
  int near = 0;
  for (int k = 1; k < contour_points; ++k)
    if ((M.pattern[k] - mid).squaredNorm() < (M.pattern[near] - mid).squaredNorm()) near = k;
  std::ostringstream s;
  s.precision(3);
  int index = u < contour_points ? u : near;
  if (M.edge_class[worst] == EdgeClass::Boundary) {  // on the outline: the contour edge it lies on
    int k = 0;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < contour_points; ++i) {
      const Vec2 a = M.pattern[i], b = M.pattern[(i + 1) % contour_points];
      const double t = std::clamp((mid - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
      const double d = (a + t * (b - a) - mid).squaredNorm();
      if (d < best) best = d, k = i;
    }
    const bool whole = (u == k && v == (k + 1) % contour_points) || (v == k && u == (k + 1) % contour_points);
    s << (whole ? "contour edge " : "a piece of contour edge ") << k << "-" << (k + 1) % contour_points;
    index = k;
  } else if (u < contour_points && v < contour_points) {
    s << "the mesh edge between contour points " << u << " and " << v;
  } else {
    s << "a mesh edge near contour point " << near;
  }
  s << " is " << 100 * M.edge_rel_error[worst] << "% "
    << (M.edge_length[worst] > M.edge_pattern_length[worst] ? "longer" : "shorter") << " than in the pattern ("
    << over << (over == 1 ? " edge" : " edges") << " off by more than " << 100 * threshold
    << "%): this contour may have no isometric sheet";
  return {Message::Severity::Warning, "distorted", s.str(), index};
}
}  // namespace

FoldResult fold(const Scene& scene, const FoldOptions& options) { return fold(scene, options, nullptr); }

namespace {
// The self-intersection check's findings into the result, and a warning when the sheet passes
// through itself.
void record_crossings(FoldResult& R, SelfIntersections si) {
  R.self_intersections = si.pairs;
  R.stacked_layer_pairs = si.stacked_layer_pairs;
  R.triangle_layer = std::move(si.layer);
  R.self_intersecting_triangles = std::move(si.triangles);
  if (si.pairs > 0)
    R.warnings.push_back({Message::Severity::Warning, "self_intersecting_sheet",
                          "the folded sheet passes through itself: " + std::to_string(si.pairs) +
                              " pairs of triangles intersect (" + std::to_string(R.self_intersecting_triangles.size()) +
                              " triangles)", -1});
}

// A scene of several pieces (core/sheet/pieces.h), already validated: each piece folded by fold() on
// its own (the first with `warm`), then one tree (the pieces' trees one after the other,
// core/tree/tree.h) and one mesh (the first piece's vertices first). Counts are summed, the
// statistics and the self-intersection check taken over the whole sheet; a piece's messages are
// prefixed with it. The crease-pattern record is the first piece's, its folded frame holding the
// other pieces' folded frames as its pieces.
FoldResult fold_pieces(const Scene& scene, const FoldOptions& options, const CreaseState* warm) {
  const auto t0 = std::chrono::steady_clock::now();
  const PieceScenes parts = split_pieces(scene);
  FoldOptions each = options;
  each.check_self_intersections = false;  // checked once over the whole sheet: pieces may pass through each other
  FoldResult R;
  R.anchor_error = 0;
  R.tree.anchor_point.assign(scene.anchors.size(), -1);
  double weighted_greedy = 0, weight = 0;  // the pieces' greedy rms, weighted by Σ L̄²
  std::map<std::string, int> repeats;      // per warning code: the further pieces that gave it again
  for (size_t k = 0; k < parts.scenes.size(); ++k) {
    FoldResult P = fold(parts.scenes[k], each, k == 0 ? warm : nullptr);
    const std::string prefix = piece_prefix(int(k));
    if (!P.ok) {
      for (Message m : P.errors) {
        m.text = prefix + m.text;
        if (k > 0) m.index = -1;
        R.errors.push_back(std::move(m));
      }
      R.tree = {};
      return R;
    }
    for (Message m : P.warnings) {
      // A warning another piece gave already is counted there, not repeated (nine square twists
      // side by side would say the same nine times).
      const auto said = std::find_if(R.warnings.begin(), R.warnings.end(), [&](const Message& w) { return w.code == m.code; });
      if (said != R.warnings.end()) {
        ++repeats[m.code];
        continue;
      }
      m.text = prefix + m.text;
      if (k > 0) m.index = -1;
      R.warnings.push_back(std::move(m));
    }
    const int points = int(R.tree.pattern.size()), regions = int(R.tree.regions.size()), splits = int(R.tree.splits.size());
    if (k == 0) {
      std::vector<int> anchors = std::move(R.tree.anchor_point);
      R.tree = std::move(P.tree);
      for (PrescribedEdge& e : R.tree.prescribed)
        e.crease = e.crease >= 0 && e.crease < int(parts.creases[0].size()) ? parts.creases[0][e.crease] : -1;
      R.tree.anchor_point = std::move(anchors);
      R.mesh = std::move(P.mesh);
      R.crease_pattern = std::move(P.crease_pattern);
    } else {
      append_piece(R.tree, P.tree, parts.creases[k]);
      append_mesh(R.mesh, P.mesh, points, regions, splits);
      if (R.crease_pattern.solved) {
        const Scene& F = P.crease_pattern.solved ? P.crease_pattern.folded_frame : parts.scenes[k];
        R.crease_pattern.folded_frame.pieces.push_back({F.pattern, F.contour, F.holes});
      }
    }
    for (size_t a = 0; a < parts.anchors[k].size(); ++a) {
      const int id = a < P.tree.anchor_point.size() ? P.tree.anchor_point[a] : -1;
      R.tree.anchor_point[parts.anchors[k][a]] = id >= 0 ? id + (k == 0 ? 0 : points) : -1;
    }
    R.straight_folds += P.straight_folds, R.curved_folds += P.curved_folds, R.kinked_folds += P.kinked_folds;
    R.curved_creases += P.curved_creases, R.prescribed_creases += P.prescribed_creases;
    R.polished = R.polished || P.polished;
    R.polish_iterations += P.polish_iterations, R.polish_added_points += P.polish_added_points;
    R.preferred_intersection_free = R.preferred_intersection_free || P.preferred_intersection_free;
    R.anchor_error = std::isnan(P.anchor_error) || std::isnan(R.anchor_error) ? std::numeric_limits<double>::quiet_NaN()
                                                                              : std::max(R.anchor_error, P.anchor_error);
    double w = 0;
    for (double L : P.mesh.edge_pattern_length) w += L * L;
    weighted_greedy += w * P.greedy_rms_edge_error * P.greedy_rms_edge_error, weight += w;
  }
  for (Message& w : R.warnings)
    if (const auto it = repeats.find(w.code); it != repeats.end())
      w.text += " (and the like on " + std::to_string(it->second) + (it->second == 1 ? " more piece)" : " more pieces)");
  R.greedy_rms_edge_error = weight > 0 ? std::sqrt(weighted_greedy / weight) : 0;
  R.depth = R.tree.depth;
  R.stats = compute_stats(R.mesh);
  R.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (options.check_self_intersections) record_crossings(R, find_self_intersections(R.mesh, R.polished ? nullptr : &R.tree));
  R.ok = true;
  return R;
}

// A sheet shaped by sharp creases that passes through itself is folded again without them (the
// curved folds and their cubics stay). The other sheet is kept when it does not pass through itself
// and its edges keep their lengths nearly as well: two near-isometric sheets on one contour, and only
// one of them can be paper. `kept_si` holds the kept sheet's crossings once they are found.
void prefer_without_sharp_creases(const Scene& scene, const FoldOptions& options, FoldResult& R,
                                  std::optional<SelfIntersections>& kept_si, SubdivisionMemo& memo) {
  if (!options.sharp_creases || !options.check_self_intersections || options.intersection_free_ratio <= 1) return;
  if (std::none_of(R.tree.splits.begin(), R.tree.splits.end(), [](const Split& s) { return s.kind == SplitKind::CurvedCrease; }))
    return;
  if (!kept_si) kept_si = find_self_intersections(R.mesh, &R.tree);
  if (kept_si->pairs == 0) return;
  FoldOptions plain = options;
  plain.sharp_creases = false;
  SubdivisionTree t = build_subdivision(scene, plain, &memo);
  FoldMesh m = mesh_at_level(t, -1, plain);
  // Near-isometric both: within the ratio of the kept sheet's rms and largest edge error, or within
  // stretch_tolerance (paper, by the measure that warns of a stretched contour).
  const MeshStats a = compute_stats(m), b = compute_stats(R.mesh);
  const double ratio = options.intersection_free_ratio, paper = options.stretch_tolerance;
  if (a.rms_edge_error > std::max(ratio * b.rms_edge_error, paper) || a.max_rel_edge_error > std::max(ratio * b.max_rel_edge_error, paper))
    return;
  if (find_self_intersections(m, &t).pairs > 0) return;
  R.tree = std::move(t);
  R.mesh = std::move(m);
  R.preferred_intersection_free = true;
  kept_si.reset();
}

}  // namespace


FoldResult fold(const Scene& scene, const FoldOptions& options, const CreaseState* warm) {
  FoldResult R;
  const auto t0 = std::chrono::steady_clock::now();
  if (std::string bad = validate_options(options); !bad.empty()) {
    R.errors.push_back({Message::Severity::Error, "bad_option", bad, -1});
    return R;
  }
  Validation v = validate_scene(scene, options);
  R.warnings = v.warnings;
  if (!v.ok()) {
    R.errors = v.errors;
    return R;
  }
  // Several sheets: each folds on its own (and says its own warnings again, with its name).
  if (!scene.pieces.empty()) return fold_pieces(scene, options, warm);
  std::optional<SelfIntersections> kept_si;  // of the kept greedy mesh, when the comparison found it
  const bool placed_cut_frame = !options.ignore_creases && !scene.cuts.empty() && !scene.creases.empty() && !lies_flat(scene);
  if (!options.ignore_creases && (is_unfolded_crease_pattern(scene) || placed_cut_frame)) {
    // A crease pattern: the crease solver folds it, and its solved sheet is the mesh. A cut sheet's
    // folded frame (a crease drag's) is that sheet laid out as the frame places it.
    CreasePatternFold F;
    try {
      F = placed_cut_frame ? fold_placed_crease_pattern(scene, options) : fold_crease_pattern(scene, options, warm);
    } catch (const std::exception& e) {
      R.errors.push_back({Message::Severity::Error, "internal", std::string("internal failure: ") + e.what(), -1});
      return R;
    }
    if (!F.errors.empty()) {
      R.errors = F.errors;
      return R;
    }
    R.warnings.insert(R.warnings.end(), F.warnings.begin(), F.warnings.end());
    R.mesh = std::move(F.mesh);
    R.tree = std::move(F.tree);
    R.prescribed_creases = F.creases_used;
    R.greedy_rms_edge_error = compute_stats(R.mesh).rms_edge_error;
    R.crease_pattern.solved = true;
    R.crease_pattern.fold_amount = options.fold_amount;
    R.crease_pattern.report = F.report;
    R.crease_pattern.state = std::move(F.state);
    R.crease_pattern.folded_frame = std::move(F.scene);
  } else {
    try {
      // The comparison below folds again with straight folds only, and the preference without sharp
      // creases: until their trees part from this one, their chords and creases are the ones found here.
      SubdivisionMemo memo;
      R.tree = build_subdivision(scene, options, &memo);
      R.mesh = mesh_at_level(R.tree, -1, options);
      const bool bent = std::any_of(R.tree.splits.begin(), R.tree.splits.end(), [](const Split& s) {
        return s.kind == SplitKind::Curved || s.kind == SplitKind::Kinked || s.kind == SplitKind::CurvedCrease;
      });
      if (bent && options.compare_straight) {
        // A bent fold has to earn its place: fold again with straight folds only and keep the run
        // whose edges keep their pattern lengths better (lower rms edge error).
        FoldOptions straight = options;
        straight.curved_folds = straight.kinked_folds = false;
        SubdivisionTree t = build_subdivision(scene, straight, &memo);
        FoldMesh m = mesh_at_level(t, -1, straight);
        const double bent_rms = compute_stats(R.mesh).rms_edge_error, straight_rms = compute_stats(m).rms_edge_error;
        bool take = straight_rms < bent_rms;
        // A sheet that does not pass through itself is preferred to one that does, when its error
        // is within the option's ratio of the other's.
        if (!take && options.check_self_intersections && options.intersection_free_ratio > 1 &&
            straight_rms <= options.intersection_free_ratio * bent_rms) {
          SelfIntersections bent_si = find_self_intersections(R.mesh, &R.tree);
          if (bent_si.pairs > 0 && find_self_intersections(m, &t).pairs == 0) take = true, R.preferred_intersection_free = true;
          else kept_si = std::move(bent_si);  // the check below would find the same
        }
        if (take) {
          R.tree = std::move(t);
          R.mesh = std::move(m);
        }
      }
      prefer_without_sharp_creases(scene, options, R, kept_si, memo);
    } catch (const std::exception& e) {
      R.errors.push_back({Message::Severity::Error, "internal", std::string("internal failure: ") + e.what(), -1});
      return R;
    }
    for (const auto& m : R.tree.messages) R.warnings.push_back(m);
    for (const auto& s : R.tree.splits) {
      if (s.kind == SplitKind::Straight) ++R.straight_folds;
      else if (s.kind == SplitKind::Curved) ++R.curved_folds;
      else if (s.kind == SplitKind::Kinked) ++R.kinked_folds;
      else if (s.kind == SplitKind::CurvedCrease) ++R.curved_creases;
    }
    const MeshStats greedy = compute_stats(R.mesh);
    R.greedy_rms_edge_error = greedy.rms_edge_error;
    const double greedy_max_edge_error = greedy.max_rel_edge_error;
    if (options.polish) {
      try {
        FoldMesh m = options.polish_max_edge > 0
                         ? refined_mesh(R.tree, R.mesh, options.polish_max_edge * pattern_diagonal(R.tree), options)
                         : R.mesh;
        // Anchors are placed points: they stay.
        std::vector<int> pinned;
        for (size_t v = 0; v < m.vertex_point.size(); ++v)
          if (m.vertex_point[v] >= 0 &&
              std::find(R.tree.anchor_point.begin(), R.tree.anchor_point.end(), m.vertex_point[v]) != R.tree.anchor_point.end())
            pinned.push_back(int(v));
        const PolishStats P = polish_mesh(m, options, pinned);
        R.polish_iterations = P.iterations;
        R.polish_added_points = P.added_points;
        // The polish has to beat the greedy mesh, with no edge worse off than the greedy mesh's worst
        // (a refined start is measured against the greedy mesh, not against itself).
        if (P.rms_edge_error < R.greedy_rms_edge_error &&
            compute_stats(m).max_rel_edge_error <= std::max(greedy_max_edge_error, 1e-9)) {
          R.mesh = std::move(m);
          R.polished = true;
        }
      } catch (const std::exception& e) {
        R.warnings.push_back({Message::Severity::Warning, "polish_failed", std::string("the polish failed: ") + e.what(), -1});
      }
    }
    std::vector<char> used(scene.creases.size(), 0);
    for (const PrescribedEdge& e : R.tree.prescribed)
      if (e.crease >= 0 && e.crease < int(used.size())) used[e.crease] = 1;
    R.prescribed_creases = int(std::count(used.begin(), used.end(), 1));
    // Anchors are mesh vertices: how far each is from its position (0 unless one could not be placed,
    // then its distance to the nearest mesh vertex at its pattern point's place is not defined: NaN).
    for (size_t k = 0; k < scene.anchors.size(); ++k) {
      const int id = k < R.tree.anchor_point.size() ? R.tree.anchor_point[k] : -1;
      double d = std::numeric_limits<double>::quiet_NaN();
      for (size_t v = 0; v < R.mesh.vertex_point.size() && id >= 0; ++v)
        if (R.mesh.vertex_point[v] == id) d = (R.mesh.position[v] - scene.anchors[k].position).norm();
      R.anchor_error = std::isnan(d) || std::isnan(R.anchor_error) ? std::numeric_limits<double>::quiet_NaN() : std::max(R.anchor_error, d);
    }
  }
  R.depth = R.tree.depth;
  R.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  R.stats = compute_stats(R.mesh);
  if (options.check_self_intersections) {  // a sheet that passes through itself is named, not hidden
    // A polished mesh is searched whole: its split points may take a rigid region off its plane.
    record_crossings(R, kept_si && !R.polished ? std::move(*kept_si)
                                               : find_self_intersections(R.mesh, R.polished ? nullptr : &R.tree));
  }
  if (options.distortion_warning > 0 && R.stats.max_rel_edge_error > options.distortion_warning) {
    int reported = -1;  // a stretched contour edge is already its own warning
    for (const auto& w : R.warnings)
      if (w.code == "stretched_edge") reported = w.index;
    Message m = distortion_message(R.mesh, int(scene.pattern.size()), options.distortion_warning, reported);
    if (!m.code.empty()) R.warnings.push_back(std::move(m));
  }
  R.ok = true;
  return R;
}

}  // namespace paperfold
