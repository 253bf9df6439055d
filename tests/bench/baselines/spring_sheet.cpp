// A stiff mass-spring sheet pinned to the contour (see baselines.h).
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "baselines/baselines.h"

namespace paperfold::baselines {
namespace {

struct Spring {
  int a, b;
  double rest, k;
};

// E = Σ ½ k (|xa − xb| − rest)²; gradient and the Hessian with each spring's block projected to be
// positive semi-definite (the compressed spring's transverse term dropped).
double energy(const std::vector<Spring>& springs, const std::vector<Vec3>& x) {
  double e = 0;
  for (const auto& s : springs) {
    const double d = (x[s.a] - x[s.b]).norm() - s.rest;
    e += 0.5 * s.k * d * d;
  }
  return e;
}

}  // namespace

SheetMesh spring_sheet(const Scene& scene, const SpringOptions& o, SpringStats* stats) {
  const int n = int(scene.pattern.size());
  double perimeter = 0;
  for (int i = 0; i < n; ++i) perimeter += (scene.pattern[(i + 1) % n] - scene.pattern[i]).norm();
  const PatternMesh P = mesh_pattern(scene.pattern, o.spacing * perimeter / n);
  const int V = int(P.points.size());
  SheetMesh out;
  out.pattern = P.points;
  out.triangles = P.triangles;
  // Pinned: the contour points, and refinement points on the border (on its straight edges).
  std::vector<Vec3> x(V, Vec3::Zero());
  std::vector<char> pinned(V, 0);
  for (int v = 0; v < V; ++v) {
    if (P.contour_point[v] >= 0) {
      x[v] = scene.contour[P.contour_point[v]];
      pinned[v] = 1;
    } else if (P.border_edge[v] >= 0) {
      const int i = P.border_edge[v];
      const double t = P.border_t[v];
      x[v] = (1 - t) * scene.contour[i] + t * scene.contour[(i + 1) % n];
      pinned[v] = 1;
    }
  }
  // Springs: stretch on every edge, bending between the far corners of the two triangles at an edge.
  std::map<std::pair<int, int>, std::vector<int>> opposite;  // edge -> far corners
  for (const Tri& t : P.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      opposite[{std::min(a, b), std::max(a, b)}].push_back(t[(k + 2) % 3]);
    }
  std::vector<Spring> springs;
  auto add = [&](int a, int b, double k) {
    const double rest = (P.points[a] - P.points[b]).norm();
    if (rest > 0) springs.push_back({a, b, rest, k / (rest * rest)});
  };
  for (const auto& [e, far] : opposite) {
    add(e.first, e.second, 1.0);
    if (far.size() == 2) add(far[0], far[1], o.bending);
  }
  // Free vertices as unknowns; a harmonic start (uniform weights) from the pinned border.
  std::vector<int> dof(V, -1);
  int F = 0;
  for (int v = 0; v < V; ++v)
    if (!pinned[v]) dof[v] = F++;
  if (F > 0) {
    std::vector<Eigen::Triplet<double>> L;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(F, 3);
    for (const auto& [e, far] : opposite) {
      for (auto [a, b] : {std::pair{e.first, e.second}, std::pair{e.second, e.first}}) {
        if (dof[a] < 0) continue;
        L.emplace_back(dof[a], dof[a], 1.0);
        if (dof[b] >= 0) L.emplace_back(dof[a], dof[b], -1.0);
        else rhs.row(dof[a]) += x[b].transpose();
      }
    }
    Eigen::SparseMatrix<double> A(F, F);
    A.setFromTriplets(L.begin(), L.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    const Eigen::MatrixXd start = ldlt.solve(rhs);
    for (int v = 0; v < V; ++v)
      if (dof[v] >= 0) x[v] = start.row(dof[v]).transpose();
  }
  // Newton with a backtracking line search.
  SpringStats s;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  double E = energy(springs, x);
  for (s.iterations = 0; F > 0 && s.iterations < o.max_iterations; ++s.iterations) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * F);
    std::vector<Eigen::Triplet<double>> H;
    H.reserve(springs.size() * 36);
    for (const auto& sp : springs) {
      const Vec3 d = x[sp.a] - x[sp.b];
      const double l = std::max(d.norm(), 1e-300);
      const Vec3 u = d / l;
      const Vec3 f = sp.k * (l - sp.rest) * u;
      const Eigen::Matrix3d uu = u * u.transpose();
      const Eigen::Matrix3d B = sp.k * (uu + std::max(0.0, 1 - sp.rest / l) * (Eigen::Matrix3d::Identity() - uu));
      const int ia = dof[sp.a], ib = dof[sp.b];
      if (ia >= 0) g.segment<3>(3 * ia) += f;
      if (ib >= 0) g.segment<3>(3 * ib) -= f;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          if (ia >= 0) H.emplace_back(3 * ia + r, 3 * ia + c, B(r, c));
          if (ib >= 0) H.emplace_back(3 * ib + r, 3 * ib + c, B(r, c));
          if (ia >= 0 && ib >= 0) {
            H.emplace_back(3 * ia + r, 3 * ib + c, -B(r, c));
            H.emplace_back(3 * ib + r, 3 * ia + c, -B(r, c));
          }
        }
    }
    const double gmax = g.lpNorm<Eigen::Infinity>();
    if (gmax < 1e-9) {  // in units of stiffness × relative strain: converged
      s.converged = true;
      break;
    }
    for (int i = 0; i < 3 * F; ++i) H.emplace_back(i, i, 1e-12);  // keeps a flat sheet's Hessian definite
    Eigen::SparseMatrix<double> Hm(3 * F, 3 * F);
    Hm.setFromTriplets(H.begin(), H.end());
    if (s.iterations == 0) solver.analyzePattern(Hm);
    solver.factorize(Hm);
    const Eigen::VectorXd step = solver.solve(-g);
    double t = 1;
    std::vector<Vec3> trial = x;
    for (; t > 1e-10; t *= 0.5) {
      for (int v = 0; v < V; ++v)
        if (dof[v] >= 0) trial[v] = x[v] + t * step.segment<3>(3 * dof[v]);
      if (energy(springs, trial) <= E) break;
    }
    const double E_new = energy(springs, trial);
    if (t <= 1e-10 || E - E_new <= 1e-16 * std::max(E, 1e-300)) {
      s.converged = E - E_new >= 0;
      x = trial;
      E = E_new;
      break;
    }
    x = trial;
    E = E_new;
  }
  if (F == 0) s.converged = true;
  if (stats) *stats = s;
  out.position = std::move(x);
  return out;
}

}  // namespace paperfold::baselines
