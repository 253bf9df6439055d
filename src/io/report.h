// The JSON report of a fold: the fixed keys of the CLI contract, then more detail.
#pragma once
#include <string>

#include "core/fold.h"

namespace paperfold::io {

// Keys: vertices, triangles, depth, straight_folds, curved_folds, mean_rel_edge_error,
// max_rel_edge_error, rms_edge_error, area_ratio, time_ms, warnings; then level, splits, edge_classes.
// `mesh` is the mesh written (the full one, or the one of `level`).
std::string report_json(const FoldResult& result, const FoldMesh& mesh, int level);

}  // namespace paperfold::io
