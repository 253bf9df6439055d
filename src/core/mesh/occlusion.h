// Ambient occlusion of points on a sheet: how much of the sky above a point (the hemisphere around
// its normal, cosine-weighted) no triangle of the mesh hides within a radius. Presentation renders
// bake it per vertex and per side of the paper, so the valleys of a fold and the inside of a roll
// darken the way paper does under soft light.
#pragma once
#include <vector>

#include "core/sheet/types.h"

namespace paperfold {

struct OcclusionOptions {
  int rays = 96;          // per point, a fixed cosine-weighted pattern turned about the normal per point
  double radius = 0.35;   // how far a ray looks, as a share of the mesh's bounding-box diagonal
  double offset = 1e-4;   // rays start this share of the diagonal off the surface (no self-hits)
};

// For each point (with its unit normal, the side of the paper it looks out of): the share of the
// cosine-weighted hemisphere that is open, in [0, 1] (1: nothing hides the sky). The mesh is given as
// positions and triangles; CGAL's AABB tree answers the rays.
std::vector<double> ambient_visibility(const std::vector<Vec3>& position, const std::vector<Tri>& triangles,
                                       const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                       const OcclusionOptions& options = {});

}  // namespace paperfold
