#include "core/animation/animation.h"

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "core/sheet/geometry.h"
#include "core/sheet/polygon.h"

namespace paperfold {
namespace {

// The animation's own folds: their trees and meshes are used, not their self-intersection check
// (the frames are not the keyframes' meshes).
FoldOptions inner_options(FoldOptions o) {
  o.check_self_intersections = false;
  return o;
}

double diagonal(const std::vector<Vec2>& P) {
  Eigen::AlignedBox2d box;
  for (const auto& p : P) box.extend(p);
  return std::max(box.diagonal().norm(), 1e-300);
}

// Border key of a pattern point on the outline: edge + t along contour edge edge -> edge + 1.
double border_key(const std::vector<Vec2>& P, const Vec2& p) {
  const int n = int(P.size());
  double best = 1e300, key = 0;
  for (int i = 0; i < n; ++i) {
    double t = 0;
    const double d = segment_distance(p, P[i], P[(i + 1) % n], &t);
    if (d < best) best = d, key = i + std::clamp(t, 0.0, 1.0);
  }
  return key >= n - 1e-12 ? 0 : key;
}

template <typename V>
V along(const std::vector<V>& X, double key) {
  const int n = int(X.size());
  const int i = std::min(int(std::floor(key)), n - 1);
  const double t = key - i;
  return V((1 - t) * X[i] + t * X[(i + 1) % n]);
}

// Cubic Hermite through (T[k], X[k]) with Catmull–Rom tangents (one-sided at the ends): smooth in time,
// exact at the keys.
template <typename V>
V hermite(const std::vector<double>& T, const std::vector<V>& X, double t) {
  const int m = int(T.size());
  t = std::clamp(t, T.front(), T.back());
  int k = int(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
  k = std::clamp(k, 0, m - 2);
  auto tangent = [&](int i) -> V {
    const int a = std::max(i - 1, 0), b = std::min(i + 1, m - 1);
    return V((X[b] - X[a]) / (T[b] - T[a]));
  };
  const double h = T[k + 1] - T[k], s = (t - T[k]) / h;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s,
               h11 = s * s * s - s * s;
  return V(h00 * X[k] + h10 * h * tangent(k) + h01 * X[k + 1] + h11 * h * tangent(k + 1));
}

struct Rigid {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 apply(const Vec2& p) const { return R * Vec3(p.x(), p.y(), 0) + t; }
};

// The hinge model of a set of non-crossing border-to-border chords over a border of `B` positions.
struct Hinges {
  std::vector<Vec2> border;                 // pattern of each border position
  std::vector<std::vector<int>> pieces;     // border positions, cyclic
  struct Hinge {
    int parent = -1, child = -1;
    Vec2 a, b;                               // the fold line in the pattern
  };
  std::vector<Hinge> hinges;                // parents before children
  int root = 0;

  // Piece placements for the root's placement and hinge angles.
  std::vector<Rigid> place(const Rigid& root_place, const std::vector<double>& theta) const {
    std::vector<Rigid> out(pieces.size());
    out[root] = root_place;
    for (size_t h = 0; h < hinges.size(); ++h) {
      const Hinge& H = hinges[h];
      const Vec3 a3(H.a.x(), H.a.y(), 0), d = Vec3(H.b.x() - H.a.x(), H.b.y() - H.a.y(), 0).normalized();
      const Eigen::Matrix3d Rd = Eigen::AngleAxisd(theta[h], d).toRotationMatrix();
      const Rigid& P = out[H.parent];
      out[H.child].R = P.R * Rd;
      out[H.child].t = P.R * (a3 - Rd * a3) + P.t;
    }
    return out;
  }
};

std::vector<Vec2> piece_polygon(const Hinges& M, int p) {
  std::vector<Vec2> poly;
  for (int b : M.pieces[p]) poly.push_back(M.border[b]);
  return poly;
}

// The keyframes' creases merged onto one set of chords: every straight fold that turns at its key
// (its two sides not coplanar), the sharpest first; a chord that crosses one already taken is left out (the check
// at the keys says whether the sheet still meets them). Empty reason when that works.
std::string merge_chords(const Scene& scene, const FoldOptions& options, std::vector<std::array<double, 2>>& chords,
                         std::vector<Message>& warnings, std::vector<std::array<double, 2>>* every = nullptr) {
  const double diag = diagonal(scene.pattern);
  struct Candidate {
    std::array<double, 2> keys;
    double sharpness;
  };
  std::vector<Candidate> candidates;
  // Folds between coplanar pieces need no hinge; a gentle one (a ruling of a wide cylinder, below the
  // flat-angle class) does, or the pieces would not be planar.
  constexpr double flat = 1e-6;
  for (size_t k = 0; k < scene.keyframes.size(); ++k) {
    Scene s = scene;
    s.contour = scene.keyframes[k].contour;
    s.keyframes.clear();
    s.anchors.clear();
    FoldResult R = fold(s, inner_options(options));
    if (!R.ok) return "keyframe " + std::to_string(k) + " does not fold: " + (R.errors.empty() ? "" : R.errors[0].text);
    for (const auto& w : R.warnings)
      if (w.code == "distorted") {
        Message m = w;
        m.text = "keyframes[" + std::to_string(k) + "]: " + w.text;
        warnings.push_back(m);
      }
    std::vector<double> sharp(R.tree.splits.size(), 0);
    for (size_t e = 0; e < R.mesh.edges.size(); ++e)
      if (R.mesh.edge_split[e] >= 0)
        sharp[R.mesh.edge_split[e]] = std::max(sharp[R.mesh.edge_split[e]], std::abs(R.mesh.edge_dihedral[e]));
    for (size_t i = 0; i < R.tree.splits.size(); ++i) {
      const Split& sp = R.tree.splits[i];
      if (sharp[i] < flat) continue;  // flat at this key: no hinge needed
      if (sp.polyline.size() != 2 || (sp.kind != SplitKind::Straight && sp.kind != SplitKind::Prescribed))
        return "keyframe " + std::to_string(k) + " has a bent fold";
      std::array<double, 2> c{border_key(scene.pattern, R.tree.pattern[sp.polyline[0]]),
                              border_key(scene.pattern, R.tree.pattern[sp.polyline[1]])};
      if (c[0] > c[1]) std::swap(c[0], c[1]);
      candidates.push_back({c, sharp[i]});
      if (every) every->push_back(c);
    }
    for (const Region& r : R.tree.regions)
      if (r.stop == StopReason::DepthLimit || r.stop == StopReason::SplitBudget)
        return "keyframe " + std::to_string(k) + " hit a subdivision bound";
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.sharpness > y.sharpness; });
  auto crosses = [](const std::array<double, 2>& x, const std::array<double, 2>& y) {
    const double a = x[0], b = x[1], c = y[0], d = y[1], e = 1e-9;
    return (a + e < c && c < b - e && b + e < d) || (c + e < a && a < d - e && d + e < b);
  };
  for (const Candidate& c : candidates) {
    bool keep = true;
    for (const auto& o : chords) {
      const bool same = (along(scene.pattern, o[0]) - along(scene.pattern, c.keys[0])).norm() < 1e-7 * diag &&
                        (along(scene.pattern, o[1]) - along(scene.pattern, c.keys[1])).norm() < 1e-7 * diag;
      keep &= !same && !crosses(o, c.keys);
    }
    if (keep) chords.push_back(c.keys);
  }
  return {};
}

// Splits the border into pieces along the chords and finds the tree of hinges from the root piece.
std::string build_hinges(const std::vector<int>& ends_a, const std::vector<int>& ends_b, int B, int root_border, Hinges& M) {
  std::vector<int> all(B);
  for (int i = 0; i < B; ++i) all[i] = i;
  M.pieces = {all};
  for (size_t c = 0; c < ends_a.size(); ++c) {
    const int a = ends_a[c], b = ends_b[c];
    bool split = false;
    for (size_t p = 0; p < M.pieces.size() && !split; ++p) {
      auto& poly = M.pieces[p];
      auto ia = std::find(poly.begin(), poly.end(), a), ib = std::find(poly.begin(), poly.end(), b);
      if (ia == poly.end() || ib == poly.end()) continue;
      const int i = int(ia - poly.begin()), j = int(ib - poly.begin()), m = int(poly.size());
      const int lo = std::min(i, j), hi = std::max(i, j);
      if (hi - lo < 2 && !(lo == 0 && hi == m - 1 && m > 2)) continue;  // already an edge of this piece
      if (lo == 0 && hi == m - 1) continue;
      std::vector<int> first(poly.begin() + lo, poly.begin() + hi + 1), second(poly.begin() + hi, poly.end());
      second.insert(second.end(), poly.begin(), poly.begin() + lo + 1);
      poly = first;
      M.pieces.push_back(second);
      split = true;
    }
    if (!split) return "a fold does not split a piece";
  }
  // Adjacency across chords: pieces sharing the chord as an edge.
  auto has_edge = [&](int p, int a, int b) {
    const auto& poly = M.pieces[p];
    const int m = int(poly.size());
    for (int i = 0; i < m; ++i)
      if ((poly[i] == a && poly[(i + 1) % m] == b) || (poly[i] == b && poly[(i + 1) % m] == a)) return true;
    return false;
  };
  std::vector<std::vector<std::pair<int, int>>> adj(M.pieces.size());  // (piece, chord)
  for (size_t c = 0; c < ends_a.size(); ++c) {
    std::vector<int> two;
    for (size_t p = 0; p < M.pieces.size(); ++p)
      if (has_edge(int(p), ends_a[c], ends_b[c])) two.push_back(int(p));
    if (two.size() != 2) return "a fold is not between two pieces";
    adj[two[0]].push_back({two[1], int(c)});
    adj[two[1]].push_back({two[0], int(c)});
  }
  M.root = 0;
  for (size_t p = 0; p < M.pieces.size(); ++p)
    if (has_edge(int(p), root_border, (root_border + 1) % B)) M.root = int(p);
  std::vector<char> seen(M.pieces.size(), 0);
  std::vector<int> queue{M.root};
  seen[M.root] = 1;
  for (size_t q = 0; q < queue.size(); ++q)
    for (auto [p, c] : adj[queue[q]])
      if (!seen[p]) {
        seen[p] = 1;
        queue.push_back(p);
        M.hinges.push_back({queue[q], p, M.border[ends_a[c]], M.border[ends_b[c]]});
      }
  if (queue.size() != M.pieces.size()) return "the pieces are not connected";
  return {};
}

void finish_stats(AnimatedFold& A) {
  const FoldMesh& M = A.base.mesh;
  const double diag = diagonal(M.pattern);
  std::vector<double> steps;
  for (size_t f = 0; f < A.frames.size(); ++f) {
    const auto& x = A.frames[f];
    double sum = 0, mx = 0;
    for (size_t e = 0; e < M.edges.size(); ++e) {
      const double L = M.edge_pattern_length[e];
      const double err = std::abs((x[M.edges[e][0]] - x[M.edges[e][1]]).norm() - L) / L;
      sum += err;
      mx = std::max(mx, err);
    }
    A.max_mean_rel_edge_error = std::max(A.max_mean_rel_edge_error, M.edges.empty() ? 0 : sum / double(M.edges.size()));
    A.max_max_rel_edge_error = std::max(A.max_max_rel_edge_error, mx);
    if (f == 0) continue;
    double step = 0;
    for (size_t v = 0; v < x.size(); ++v) step = std::max(step, (x[v] - A.frames[f - 1][v]).norm());
    steps.push_back(step / diag);
  }
  if (!steps.empty()) {
    A.max_vertex_step = *std::max_element(steps.begin(), steps.end());
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    A.median_vertex_step = steps[steps.size() / 2];
  }
}

// The frames of the hinge path; false (with the reason) where the keyframes do not share hinges.
bool animate_hinges(const Scene& scene, const FoldOptions& options, AnimatedFold& A,
                    std::vector<std::array<double, 2>>& every_crease) {
  std::vector<std::array<double, 2>> chords;
  std::string why = merge_chords(scene, options, chords, A.warnings, &every_crease);
  if (!why.empty()) return A.fallback_reason = why, false;
  // The border: the contour points and every chord end, in border order.
  const int n = int(scene.pattern.size());
  std::vector<double> keys;
  for (int i = 0; i < n; ++i) keys.push_back(i);
  for (const auto& c : chords)
    for (double k : c) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  std::vector<double> border_keys;
  const double diag = diagonal(scene.pattern);
  for (double k : keys)
    if (border_keys.empty() || (along(scene.pattern, k) - along(scene.pattern, border_keys.back())).norm() > 1e-7 * diag)
      border_keys.push_back(k);
  if (border_keys.size() > 1 && (along(scene.pattern, border_keys.back()) - scene.pattern[0]).norm() <= 1e-7 * diag)
    border_keys.pop_back();
  const int B = int(border_keys.size());
  auto position_of = [&](double k) {
    int best = 0;
    double d = 1e300;
    for (int b = 0; b < B; ++b) {
      const double e = (along(scene.pattern, border_keys[b]) - along(scene.pattern, k)).norm();
      if (e < d) d = e, best = b;
    }
    return best;
  };
  Hinges M;
  for (double k : border_keys) M.border.push_back(along(scene.pattern, k));
  std::vector<int> ea, eb;
  for (const auto& c : chords) ea.push_back(position_of(c[0])), eb.push_back(position_of(c[1]));
  why = build_hinges(ea, eb, B, position_of(0), M);
  if (!why.empty()) return A.fallback_reason = why, false;
  // Each keyframe: every piece's rigid fit, the hinge angles between them, the root's placement.
  const int K = int(scene.keyframes.size());
  std::vector<double> T;
  std::vector<std::vector<double>> theta(M.hinges.size());  // [hinge][key]
  std::vector<Eigen::Vector4d> root_q;
  std::vector<Vec3> root_c;
  Vec2 c2 = Vec2::Zero();
  for (int b : M.pieces[M.root]) c2 += M.border[b];
  c2 /= double(M.pieces[M.root].size());
  for (int k = 0; k < K; ++k) {
    T.push_back(scene.keyframes[k].time);
    std::vector<Rigid> fit(M.pieces.size());
    for (size_t p = 0; p < M.pieces.size(); ++p) {
      std::vector<Vec3> x;
      for (int b : M.pieces[p]) x.push_back(along(scene.keyframes[k].contour, border_keys[b]));
      const RigidFit f = fit_rigid(piece_polygon(M, int(p)), x);
      fit[p] = {f.rotation, f.translation};
    }
    for (size_t h = 0; h < M.hinges.size(); ++h) {
      const auto& H = M.hinges[h];
      const Eigen::Quaterniond q(Eigen::Matrix3d(fit[H.parent].R.transpose() * fit[H.child].R));
      const Vec3 d = Vec3(H.b.x() - H.a.x(), H.b.y() - H.a.y(), 0).normalized();
      double th = 2 * std::atan2(q.vec().dot(d), q.w());
      if (k > 0)  // the turn nearest the previous key's: no spin through a full turn
        while (th - theta[h].back() > M_PI) th -= 2 * M_PI;
      if (k > 0)
        while (th - theta[h].back() < -M_PI) th += 2 * M_PI;
      theta[h].push_back(th);
    }
    Eigen::Quaterniond q(fit[M.root].R);
    Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
    if (!root_q.empty() && v.dot(root_q.back()) < 0) v = -v;
    root_q.push_back(v);
    root_c.push_back(fit[M.root].apply(c2));
  }
  auto placement = [&](double t) {
    Eigen::Vector4d v = hermite(T, root_q, t).normalized();
    Rigid r;
    r.R = Eigen::Quaterniond(v[0], v[1], v[2], v[3]).toRotationMatrix();
    r.t = hermite(T, root_c, t) - r.R * Vec3(c2.x(), c2.y(), 0);
    std::vector<double> th(M.hinges.size());
    for (size_t h = 0; h < M.hinges.size(); ++h) th[h] = hermite(T, theta[h], t);
    return M.place(r, th);
  };
  // At each key, the hinged sheet must give the keyframe's contour (its pieces planar).
  auto border_at = [&](const std::vector<Rigid>& place, std::vector<Vec3>& x) {
    x.assign(B, Vec3::Zero());
    for (size_t p = 0; p < M.pieces.size(); ++p)
      for (int b : M.pieces[p]) x[b] = place[p].apply(M.border[b]);
  };
  for (int k = 0; k < K; ++k) {
    std::vector<Vec3> x;
    border_at(placement(T[k]), x);
    double worst = 0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, (x[position_of(i)] - scene.keyframes[k].contour[i]).norm());
    if (worst > 0.01 * diag)
      return A.fallback_reason = "keyframe " + std::to_string(k) + " is not a hinged sheet (a piece is not planar)", false;
  }
  // The one topology: the scene with the hinge ends in its border and the hinges as creases, folded once.
  Scene s;
  s.name = scene.name;
  s.settings = options;
  for (int b = 0; b < B; ++b) s.pattern.push_back(M.border[b]);
  std::vector<Vec3> x0;
  border_at(placement(T[0]), x0);
  s.contour = x0;
  for (size_t c = 0; c < chords.size(); ++c) s.creases.push_back({{M.border[ea[c]], M.border[eb[c]]}, 'U', std::nan("")});
  for (const auto& key : scene.keyframes) {
    Keyframe kf{key.time, {}};
    for (int b = 0; b < B; ++b) kf.contour.push_back(along(key.contour, border_keys[b]));
    s.keyframes.push_back(std::move(kf));
  }
  Scene flat = s;
  flat.keyframes.clear();
  A.base = fold(flat, inner_options(options));
  if (!A.base.ok) return A.fallback_reason = "the hinged sheet does not fold", false;
  A.scene = s;
  const FoldMesh& mesh = A.base.mesh;
  // Each vertex with a piece holding it.
  std::vector<int> piece_of(mesh.position.size(), -1);
  std::vector<std::vector<Vec2>> polys;
  for (size_t p = 0; p < M.pieces.size(); ++p) polys.push_back(piece_polygon(M, int(p)));
  for (const Tri& t : mesh.triangles) {
    const Vec2 c = (mesh.pattern[t[0]] + mesh.pattern[t[1]] + mesh.pattern[t[2]]) / 3;
    int piece = -1;
    for (size_t p = 0; p < polys.size() && piece < 0; ++p)
      if (point_in_polygon(polys[p], c, 1e-9 * diag) > 0) piece = int(p);
    if (piece < 0) return A.fallback_reason = "a triangle lies in no piece", false;
    for (int v : t)
      if (piece_of[v] < 0) piece_of[v] = piece;
  }
  for (double t : A.times) {
    const auto place = placement(t);
    std::vector<Vec3> x(mesh.position.size());
    for (size_t v = 0; v < x.size(); ++v) x[v] = place[piece_of[v]].apply(mesh.pattern[v]);
    A.frames.push_back(std::move(x));
  }
  A.hinges = int(M.hinges.size());
  for (int i = 0; i < n; ++i) A.contour_vertex.push_back(position_of(i));  // border position b is mesh vertex b
  A.hinge_edge.assign(mesh.edges.size(), 0);
  for (size_t e = 0; e < mesh.edges.size(); ++e) A.hinge_edge[e] = mesh.edge_split[e] >= 0;
  A.method = "hinges";
  return true;
}

// The fallback: contour points interpolated, keyframe 0's mesh relaxed towards its pattern lengths.
// The mesh holds every keyframe's creases (`creases`: border keys), crossing or not, as prescribed
// creases of keyframe 0's fold: one topology that can bend along each of them.
void animate_points(const Scene& scene, const FoldOptions& options, const AnimationOptions& ao,
                    const std::vector<std::array<double, 2>>& creases, AnimatedFold& A) {
  Scene s = scene;
  s.contour = scene.keyframes[0].contour;
  for (const auto& c : creases) {
    const Vec2 a = along(scene.pattern, c[0]), b = along(scene.pattern, c[1]);
    bool same = false;
    for (const auto& k : s.creases) same |= k.pattern.size() == 2 && (k.pattern[0] - a).norm() + (k.pattern[1] - b).norm() < 1e-9;
    if (!same) s.creases.push_back({{a, b}, 'U', std::nan("")});
  }
  Scene flat = s;
  flat.keyframes.clear();
  A.base = fold(flat, inner_options(options));
  A.scene = s;
  A.method = "points";
  if (!A.base.ok) return;
  const FoldMesh& M = A.base.mesh;
  const int n = int(scene.pattern.size()), V = int(M.position.size());
  std::vector<double> T;
  for (const auto& k : scene.keyframes) T.push_back(k.time);
  // Pinned: vertices on the border, as shares of their contour edge.
  std::vector<double> key(V, -1);
  const double diag = diagonal(scene.pattern);
  for (int v = 0; v < V; ++v) {
    if (v < n) { key[v] = v; continue; }
    const double k = border_key(scene.pattern, M.pattern[v]);
    if ((along(scene.pattern, k) - M.pattern[v]).norm() < 1e-9 * diag) key[v] = k;
  }
  std::vector<int> dof(V, -1);
  int F = 0;
  for (int v = 0; v < V; ++v)
    if (key[v] < 0) dof[v] = F++;
  std::vector<Vec3> x = M.position;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  for (double t : A.times) {
    std::vector<Vec3> contour(n);
    for (int i = 0; i < n; ++i) {
      std::vector<Vec3> X;
      for (const auto& k : scene.keyframes) X.push_back(k.contour[i]);
      contour[i] = hermite(T, X, t);
    }
    if (ao.make_valid) {  // the nearest contour a simple sheet has
      Scene frame = scene;
      frame.keyframes.clear();
      frame.contour = contour;
      std::vector<Vec3> valid = ao.make_valid(frame);
      if (valid.size() == contour.size()) {
        double moved = 0;
        for (int i = 0; i < n; ++i) moved = std::max(moved, (valid[i] - contour[i]).norm());
        A.made_valid_frames += moved > 1e-9 * diag;
        contour = std::move(valid);
      }
    }
    for (int v = 0; v < V; ++v)
      if (key[v] >= 0) x[v] = along(contour, key[v]);
    // Gauss–Newton on Σ ((|xa − xb| − L̄) / L̄)², from the previous frame.
    for (int it = 0; it < 8 && F > 0; ++it) {
      std::vector<Eigen::Triplet<double>> J;
      Eigen::VectorXd r(M.edges.size());
      for (size_t e = 0; e < M.edges.size(); ++e) {
        const int a = M.edges[e][0], b = M.edges[e][1];
        const double L = M.edge_pattern_length[e];
        const Vec3 d = x[a] - x[b];
        const double l = std::max(d.norm(), 1e-300);
        r[e] = (l - L) / L;
        const Vec3 g = d / (l * L);
        for (int c = 0; c < 3; ++c) {
          if (dof[a] >= 0) J.emplace_back(int(e), 3 * dof[a] + c, g[c]);
          if (dof[b] >= 0) J.emplace_back(int(e), 3 * dof[b] + c, -g[c]);
        }
      }
      Eigen::SparseMatrix<double> Jm(M.edges.size(), 3 * F);
      Jm.setFromTriplets(J.begin(), J.end());
      Eigen::SparseMatrix<double> H = Jm.transpose() * Jm;
      for (int i = 0; i < 3 * F; ++i) H.coeffRef(i, i) += 1e-6;
      if (!analysed) solver.analyzePattern(H), analysed = true;
      solver.factorize(H);
      const Eigen::VectorXd step = solver.solve(-(Jm.transpose() * r));
      // Backtracking: a step is taken only where it lowers the sum of squares.
      auto cost = [&](const std::vector<Vec3>& y) {
        double c = 0;
        for (size_t e = 0; e < M.edges.size(); ++e) {
          const double L = M.edge_pattern_length[e];
          const double q = ((y[M.edges[e][0]] - y[M.edges[e][1]]).norm() - L) / L;
          c += q * q;
        }
        return c;
      };
      const double before = r.squaredNorm();
      bool taken = false;
      for (double h = 1; h > 1e-3 && !taken; h *= 0.5) {
        std::vector<Vec3> y = x;
        for (int v = 0; v < V; ++v)
          if (dof[v] >= 0) y[v] += h * step.segment<3>(3 * dof[v]);
        if (cost(y) < before) x = std::move(y), taken = true;
      }
      if (!taken || step.lpNorm<Eigen::Infinity>() < 1e-12 * diag) break;
    }
    A.frames.push_back(x);
  }
  for (int i = 0; i < n; ++i) A.contour_vertex.push_back(i);
  A.hinge_edge.assign(M.edges.size(), 0);
  for (size_t e = 0; e < M.edges.size(); ++e) A.hinge_edge[e] = M.edge_class[e] == EdgeClass::Mountain || M.edge_class[e] == EdgeClass::Valley;
}

}  // namespace

AnimatedFold animate(const Scene& scene, const FoldOptions& options, const AnimationOptions& animation) {
  const auto t0 = std::chrono::steady_clock::now();
  AnimatedFold A;
  if (scene.keyframes.empty()) {
    A.errors.push_back({Message::Severity::Error, "no_keyframes", "the scene has no \"keyframes\" to animate", -1});
    return A;
  }
  Validation v = validate_scene(scene, options);
  if (!v.ok()) return A.errors = v.errors, A;
  if (!(animation.fps > 0 && animation.fps <= 1000)) {
    A.errors.push_back({Message::Severity::Error, "bad_fps", "--fps must be in (0, 1000]", -1});
    return A;
  }
  const double first = scene.keyframes.front().time, last = scene.keyframes.back().time;
  const long frames = std::lround((last - first) * animation.fps) + 1;
  if (frames > 100000) {
    A.errors.push_back({Message::Severity::Error, "too_many_frames",
                        std::to_string(frames) + " frames; at most 100000 (duration × fps)", -1});
    return A;
  }
  for (long k = 0; k < frames; ++k) A.times.push_back(std::min(first + double(k) / animation.fps, last));
  if (!scene.anchors.empty())
    A.warnings.push_back({Message::Severity::Warning, "anchors_not_animated",
                          "anchors hold one position, not one per keyframe: the animation leaves them out", -1});
  Scene s = scene;
  s.anchors.clear();
  std::vector<std::array<double, 2>> every_crease;
  if (!animate_hinges(s, options, A, every_crease)) {
    A.frames.clear();
    A.warnings.push_back({Message::Severity::Warning, "interpolated_points",
                          "the keyframes share no hinges (" + A.fallback_reason +
                              "): contour points are interpolated and the sheet relaxed each frame", -1});
    animate_points(s, options, animation, every_crease, A);
    A.interpolated_frames = int(A.frames.size());
    if (!A.base.ok) return A.errors = A.base.errors, A;
  }
  finish_stats(A);
  if (A.max_max_rel_edge_error > 0.02)
    A.warnings.push_back({Message::Severity::Warning, "distorted_frames",
                          "a frame's mesh edge is off its pattern length by " +
                              std::to_string(100 * A.max_max_rel_edge_error) + " %", -1});
  A.ok = true;
  A.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return A;
}

std::vector<Vec3> resample_contour(const std::vector<Vec2>& pattern, const std::vector<Vec3>& contour,
                                   const std::vector<Vec2>& new_pattern) {
  std::vector<Vec3> out;
  out.reserve(new_pattern.size());
  for (const Vec2& p : new_pattern) out.push_back(along(contour, border_key(pattern, p)));
  return out;
}

std::vector<Vec3> frame_at(const AnimatedFold& a, double t) {
  if (a.frames.empty()) return a.base.mesh.position;
  if (t <= a.times.front()) return a.frames.front();
  if (t >= a.times.back()) return a.frames.back();
  const size_t k = size_t(std::upper_bound(a.times.begin(), a.times.end(), t) - a.times.begin()) - 1;
  const double h = a.times[k + 1] - a.times[k], s = h > 0 ? (t - a.times[k]) / h : 0;
  std::vector<Vec3> x(a.frames[k].size());
  for (size_t v = 0; v < x.size(); ++v) x[v] = (1 - s) * a.frames[k][v] + s * a.frames[k + 1][v];
  return x;
}

}  // namespace paperfold
