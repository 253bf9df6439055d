#include "io/report.h"

#include "core/checks/self_intersection.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

namespace paperfold::io {

std::string report_json(const FoldResult& R, const FoldMesh& mesh, int level) {
  const MeshStats S = compute_stats(mesh);
  nlohmann::ordered_json j;
  j["vertices"] = S.vertices;
  j["triangles"] = S.triangles;
  j["depth"] = R.depth;
  j["straight_folds"] = R.straight_folds;
  j["curved_folds"] = R.curved_folds;
  j["mean_rel_edge_error"] = S.mean_rel_edge_error;
  j["max_rel_edge_error"] = S.max_rel_edge_error;
  j["rms_edge_error"] = S.rms_edge_error;
  // The error before the polish (the greedy subdivision's mesh): the same as rms_edge_error without it.
  const bool full = &mesh == &R.mesh;
  j["greedy_rms_edge_error"] = full ? R.greedy_rms_edge_error : S.rms_edge_error;
  j["area_ratio"] = S.area_ratio;
  j["time_ms"] = R.time_ms;
  j["warnings"] = nlohmann::json::array();
  for (const auto& w : R.warnings) j["warnings"].push_back(w.text);
  j["kinked_folds"] = R.kinked_folds;
  j["prescribed_creases"] = R.prescribed_creases;
  j["anchor_error"] = std::isnan(R.anchor_error) ? nlohmann::json(nullptr) : nlohmann::json(R.anchor_error);
  j["curved_creases"] = R.curved_creases;
  j["polished"] = full && R.polished;
  j["preferred_intersection_free"] = full && R.preferred_intersection_free;
  if (full) {
    j["self_intersections"] = R.self_intersections;
    j["stacked_layer_pairs"] = R.stacked_layer_pairs;
  } else {
    const SelfIntersections si = find_self_intersections(mesh, &R.tree);
    j["self_intersections"] = si.pairs;
    j["stacked_layer_pairs"] = si.stacked_layer_pairs;
  }
  // A crease pattern folded by the crease solver (null otherwise): the fold amount, how far the
  // driven creases are from fold_amount × their angles (degrees, rms), the largest bend of a facet
  // (degrees; 0 for a rigid state) and whether the hard constraints were met.
  const auto& C = R.crease_pattern;
  const nlohmann::json none(nullptr);
  j["fold_amount"] = C.solved ? nlohmann::json(C.fold_amount) : none;
  j["crease_angle_rms_error"] = C.solved ? nlohmann::json(C.report.crease_angle_rms_error) : none;
  j["facet_bending_max"] = C.solved ? nlohmann::json(C.report.facet_bending_max) : none;
  j["converged"] = C.solved ? nlohmann::json(C.report.converged) : none;
  j["crease_solve_ms"] = C.solved ? nlohmann::json(C.report.time_ms) : none;
  j["level"] = level;
  j["edges"] = S.edges;
  std::map<std::string, int> classes;
  for (auto c : mesh.edge_class) classes[to_string(c)]++;
  j["edge_classes"] = classes;
  auto& splits = j["splits"] = nlohmann::json::array();
  for (const auto& s : R.tree.splits) {
    splits.push_back({{"level", s.level},
                      {"kind", to_string(s.kind)},
                      {"points", s.polyline.size()},
                      {"chord_error", s.chord_error},
                      {"error_before", s.error_before},
                      {"error_after", s.error_after}});
  }
  return j.dump(2) + "\n";
}

}  // namespace paperfold::io
