#include "io/fold_unfold.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>

namespace paperfold::io {
namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Strict overlap of two triangles' interiors (touching along an edge or at a corner is no overlap):
// separating axis test on the six edge normals, with a tolerance.
bool triangles_overlap(const Vec2* a, const Vec2* b, double eps) {
  for (const Vec2* t : {a, b}) {
    for (int k = 0; k < 3; ++k) {
      const Vec2 e = t[(k + 1) % 3] - t[k];
      const Vec2 n(-e.y(), e.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (int i = 0; i < 3; ++i) {
        amin = std::min(amin, n.dot(a[i])), amax = std::max(amax, n.dot(a[i]));
        bmin = std::min(bmin, n.dot(b[i])), bmax = std::max(bmax, n.dot(b[i]));
      }
      if (amax <= bmin + eps * n.norm() || bmax <= amin + eps * n.norm()) return false;
    }
  }
  return true;
}

}  // namespace

Unfolding unfold_faces(const std::vector<Vec3>& X, const std::vector<std::vector<int>>& faces) {
  Unfolding U;
  const int nv = int(X.size()), nf = int(faces.size());
  U.flat.assign(nv, Vec2::Zero());
  auto fail = [&](const char* code, const std::string& text, int index) {
    U.code = code;
    U.text = text;
    U.index = index;
    return U;
  };
  if (nf == 0) return fail("bad_face", "faces_vertices is empty: there is nothing to lay flat", -1);
  Eigen::AlignedBox3d box;
  for (const Vec3& p : X) box.extend(p);
  const double tol = 1e-6 * std::max(box.diagonal().norm(), 1e-300);
  // Each face in its own plane, counter-clockwise as seen from its Newell normal.
  std::vector<std::vector<Vec2>> local(nf);
  std::map<std::pair<int, int>, std::vector<int>> faces_of_edge;
  std::vector<double> angle_sum(nv, 0);
  for (int f = 0; f < nf; ++f) {
    const auto& F = faces[f];
    if (F.size() < 3) return fail("bad_face", "faces_vertices[" + std::to_string(f) + "] has fewer than 3 vertices", f);
    Vec3 n = Vec3::Zero();
    for (size_t i = 0; i < F.size(); ++i) n += X[F[i]].cross(X[F[(i + 1) % F.size()]]);
    if (n.norm() <= 0) return fail("bad_face", "faces_vertices[" + std::to_string(f) + "] has no area", f);
    n.normalize();
    const Vec3 e1 = (X[F[1]] - X[F[0]]).normalized(), e2 = n.cross(e1);
    for (size_t i = 0; i < F.size(); ++i) {
      const Vec3 d = X[F[i]] - X[F[0]];
      local[f].emplace_back(d.dot(e1), d.dot(e2));
      if (std::abs(d.dot(n)) > 1e-3 * box.diagonal().norm())
        return fail("bad_face", "faces_vertices[" + std::to_string(f) + "] is not planar", f);
      const int a = F[i], b = F[(i + 1) % F.size()], p = F[(i + F.size() - 1) % F.size()];
      faces_of_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
      const Vec3 u = (X[p] - X[a]).normalized(), v = (X[b] - X[a]).normalized();
      angle_sum[a] += std::acos(std::clamp(u.dot(v), -1.0, 1.0));
    }
  }
  // A vertex whose every edge has two faces is interior: a flat sheet has 360 degrees around it.
  std::vector<char> border(nv, 0), used(nv, 0);
  for (const auto& [e, fs] : faces_of_edge) {
    used[e.first] = used[e.second] = 1;
    if (fs.size() == 1) border[e.first] = border[e.second] = 1;
    if (fs.size() > 2) return fail("bad_face", "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                                                   " has " + std::to_string(fs.size()) + " faces", e.first);
  }
  // Off by up to 0.06 degrees is a file's last digits and passes silently; up to the rounding limit
  // it is laid flat with a warning, and the corners may then land apart by what the defects add up to.
  double worst = 0, total = 0;
  int worst_vertex = -1;
  for (int v = 0; v < nv; ++v) {
    if (!used[v] || border[v]) continue;
    const double defect = std::abs(angle_sum[v] - 2 * M_PI);
    if (defect > kMaxAngleDefectDegrees * M_PI / 180) {
      char degrees[32];
      std::snprintf(degrees, sizeof degrees, "%.2f", angle_sum[v] * 180 / M_PI);
      return fail("not_developable", "the faces around vertex " + std::to_string(v) + " have " + degrees +
                                         " degrees, not 360 (more than the " + std::to_string(kMaxAngleDefectDegrees).substr(0, 3) +
                                         " degrees rounding explains): no flat sheet folds to this",
                  v);
    }
    total += defect;
    if (defect > worst) worst = defect, worst_vertex = v;
  }
  const bool rounded = worst > 1e-3;
  const double land = rounded ? std::max(tol * 100, 2 * total * box.diagonal().norm()) : tol * 100;
  double gap = 0;  // the farthest a corner lands from where an earlier face put it
  // Breadth-first across shared edges, each face by the rigid motion that puts its shared edge on the
  // placed one. Faces no shared edge reaches are further pieces: each is laid flat the same way and
  // set beside the pieces before it (a tenth of their size apart), unless it shares a vertex with them.
  std::vector<char> placed_face(nf, 0), placed(nv, 0);
  int count = 0;
  Eigen::AlignedBox2d laid;  // the pieces so far
  for (int first = 0; first < nf; ++first) {
    if (placed_face[first]) continue;
    for (int v : faces[first])
      if (placed[v])
        return fail("several_pieces", "faces_vertices[" + std::to_string(first) + "] meets the faces before it at vertex " +
                                          std::to_string(v) + " but shares no edge with them", first);
    std::vector<int> piece_vertices;
    std::deque<int> queue{first};
    placed_face[first] = 1;
    for (size_t i = 0; i < faces[first].size(); ++i) {
      U.flat[faces[first][i]] = local[first][i], placed[faces[first][i]] = 1;
      piece_vertices.push_back(faces[first][i]);
    }
    ++count;
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      const auto& F = faces[f];
      for (size_t i = 0; i < F.size(); ++i) {
        const int a = F[i], b = F[(i + 1) % F.size()];
        for (int g : faces_of_edge[{std::min(a, b), std::max(a, b)}]) {
          if (placed_face[g]) continue;
          const auto& G = faces[g];
          const int ia = int(std::find(G.begin(), G.end(), a) - G.begin()), ib = int(std::find(G.begin(), G.end(), b) - G.begin());
          const Vec2 la = local[g][ia], lb = local[g][ib];
          const double turn = std::atan2(cross2(lb - la, U.flat[b] - U.flat[a]), (lb - la).dot(U.flat[b] - U.flat[a]));
          const Eigen::Rotation2Dd R(turn);
          for (size_t k = 0; k < G.size(); ++k) {
            const Vec2 p = U.flat[a] + R * (local[g][k] - la);
            if (placed[G[k]]) {
              gap = std::max(gap, (U.flat[G[k]] - p).norm());
              if ((U.flat[G[k]] - p).norm() > land)
                return fail("not_developable", "vertex " + std::to_string(G[k]) + " lands in two places when the faces are "
                                                   "laid flat: no flat sheet folds to this", G[k]);
            } else {
              U.flat[G[k]] = p;
              placed[G[k]] = 1;
              piece_vertices.push_back(G[k]);
            }
          }
          placed_face[g] = 1;
          ++count;
          queue.push_back(g);
        }
      }
    }
    Eigen::AlignedBox2d piece;
    for (int v : piece_vertices) piece.extend(U.flat[v]);
    if (!laid.isEmpty()) {
      const double apart = 0.1 * std::max(laid.sizes().maxCoeff(), piece.sizes().maxCoeff());
      const Vec2 shift(laid.max().x() + apart - piece.min().x(), laid.min().y() - piece.min().y());
      for (int v : piece_vertices) U.flat[v] += shift;
      piece.translate(shift);
    }
    laid.extend(piece);
  }
  if (rounded) {
    char text[240];
    std::snprintf(text, sizeof text,
                  "the faces around vertex %d have %.2f degrees, %.2f off 360 (rounding in the file): laid flat anyway, "
                  "their corners land up to %.2g of the diagonal apart",
                  worst_vertex, angle_sum[worst_vertex] * 180 / M_PI, worst * 180 / M_PI, gap / box.diagonal().norm());
    U.rounded = text;
    U.rounded_vertex = worst_vertex;
  }
  // No two faces may overlap in the plane (fans of triangles, interiors only).
  if (nf <= 4000) {
    std::vector<std::array<Vec2, 3>> tris;
    std::vector<int> face_of;
    for (int f = 0; f < nf; ++f)
      for (size_t k = 1; k + 1 < faces[f].size(); ++k) {
        tris.push_back({U.flat[faces[f][0]], U.flat[faces[f][k]], U.flat[faces[f][k + 1]]});
        face_of.push_back(f);
      }
    for (size_t i = 0; i < tris.size(); ++i)
      for (size_t j = i + 1; j < tris.size(); ++j)
        if (face_of[i] != face_of[j] && triangles_overlap(tris[i].data(), tris[j].data(), tol))
          return fail("overlapping_unfold", "faces " + std::to_string(face_of[i]) + " and " + std::to_string(face_of[j]) +
                                                " overlap when the sheet is laid flat",
                      face_of[i]);
  }
  return U;
}

}  // namespace paperfold::io
