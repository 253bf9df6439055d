// Laying a folded-only FOLD frame flat: its faces placed one by one across shared edges, in a
// breadth-first order, each isometrically from its own 3D shape; faces that no shared edge joins are
// further pieces, laid side by side. The result is a sheet only when the
// corner angles around every interior vertex sum to 360 degrees and no two faces overlap in the plane.
// Files keep a few digits, so a vertex up to kMaxAngleDefectDegrees off 360 is laid flat anyway, with a
// warning that says how far off it was and how far the faces' corners then land from one another.
#pragma once
#include <string>
#include <vector>

#include "core/sheet/types.h"

namespace paperfold::io {

inline constexpr double kMaxAngleDefectDegrees = 0.5;

struct Unfolding {
  std::vector<Vec2> flat;  // per vertex (vertices in no face keep (0, 0))
  std::string code;        // empty on success; else not_developable, overlapping_unfold, bad_face, several_pieces
                           // (pieces that meet at a vertex only)
  std::string text;        // names the vertex or the faces
  int index = -1;
  std::string rounded;     // on success with vertices off 360 by rounding: the worst of them, and the gap
  int rounded_vertex = -1;
};

Unfolding unfold_faces(const std::vector<Vec3>& coords, const std::vector<std::vector<int>>& faces);

}  // namespace paperfold::io
