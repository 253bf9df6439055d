#include "core/polish/polish.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "core/sheet/geometry.h"
#include "core/mesh/mesh_edges.h"
#include "core/checks/self_intersection.h"

namespace paperfold {
namespace {

// One affine-deviation term: x_d - (α x_u + β x_v + γ x_c), times `scale`.
struct Hinge {
  int d, u, v, c;
  double alpha, beta, gamma, scale;
};

// Residuals and their Jacobian over the free vertices' coordinates.
struct PolishProblem {
  using JacobianType = Eigen::SparseMatrix<double>;
  const FoldMesh& mesh;
  std::vector<int> column;       // per vertex: its first unknown, -1 when fixed
  std::vector<int> edges;        // edges with a free end
  std::vector<Hinge> hinges;

  int unknowns;

  int inputs() const { return unknowns; }
  int values() const { return int(edges.size() + 3 * hinges.size()); }

  Vec3 at(const Eigen::VectorXd& x, int v) const {
    return column[v] < 0 ? mesh.position[v] : Vec3(x.segment<3>(column[v]));
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    for (size_t k = 0; k < edges.size(); ++k) {
      const auto [u, v] = mesh.edges[edges[k]];
      f[k] = (at(x, u) - at(x, v)).norm() - mesh.edge_pattern_length[edges[k]];
    }
    const int base = int(edges.size());
    for (size_t k = 0; k < hinges.size(); ++k) {
      const Hinge& h = hinges[k];
      const Vec3 r = h.scale * (at(x, h.d) - h.alpha * at(x, h.u) - h.beta * at(x, h.v) - h.gamma * at(x, h.c));
      f.segment<3>(base + 3 * k) = r;
    }
    return 0;
  }

  int df(const Eigen::VectorXd& x, JacobianType& J) const {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(edges.size() * 6 + hinges.size() * 12);
    for (size_t k = 0; k < edges.size(); ++k) {
      const auto [u, v] = mesh.edges[edges[k]];
      Vec3 g = at(x, u) - at(x, v);
      const double L = g.norm();
      g = L > 0 ? Vec3(g / L) : Vec3::Zero();
      for (int a = 0; a < 3; ++a) {
        if (column[u] >= 0) t.emplace_back(int(k), column[u] + a, g[a]);
        if (column[v] >= 0) t.emplace_back(int(k), column[v] + a, -g[a]);
      }
    }
    const int base = int(edges.size());
    for (size_t k = 0; k < hinges.size(); ++k) {
      const Hinge& h = hinges[k];
      const std::pair<int, double> terms[4] = {{h.d, 1.0}, {h.u, -h.alpha}, {h.v, -h.beta}, {h.c, -h.gamma}};
      for (const auto& [vertex, w] : terms)
        if (column[vertex] >= 0)
          for (int a = 0; a < 3; ++a) t.emplace_back(base + 3 * int(k) + a, column[vertex] + a, h.scale * w);
    }
    J.resize(values(), inputs());
    J.setFromTriplets(t.begin(), t.end());
    J.makeCompressed();
    return 0;
  }
};

// Levenberg-Marquardt on the normal equations (J^T J + λ diag(J^T J)) δ = -J^T r, solved by Eigen's
// sparse Cholesky (SimplicialLDLT; the pattern is analysed once). A step is kept when it lowers
// Σ r²; λ shrinks after a kept step and grows after a refused one. Returns the iterations used.
// (Eigen's unsupported LevenbergMarquardt with a SparseFunctor factors J by SparseQR and took
// seconds per step here; Ceres would be a dependency the core may not have.)
int levenberg_marquardt(const PolishProblem& problem, Eigen::VectorXd& x, int max_iterations) {
  Eigen::VectorXd r(problem.values()), trial_r(problem.values());
  problem(x, r);
  double cost = r.squaredNorm();
  Eigen::SparseMatrix<double> J, H;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  double lambda = 1e-4;
  int it = 0;
  for (; it < max_iterations && cost > 0; ++it) {
    problem.df(x, J);
    const Eigen::SparseMatrix<double> Jt = J.transpose();
    H = Jt * J;
    const Eigen::VectorXd g = Jt * r;
    if (g.lpNorm<Eigen::Infinity>() < 1e-15) break;
    const Eigen::VectorXd d = H.diagonal().cwiseMax(1e-12);
    if (!analysed) solver.analyzePattern(H), analysed = true;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::SparseMatrix<double> A = H;
      for (int k = 0; k < A.outerSize(); ++k) A.coeffRef(k, k) += lambda * d[k];
      solver.factorize(A);
      if (solver.info() != Eigen::Success) {
        lambda *= 10;
        continue;
      }
      const Eigen::VectorXd step = solver.solve(-g);
      const Eigen::VectorXd trial = x + step;
      problem(trial, trial_r);
      const double trial_cost = trial_r.squaredNorm();
      if (std::isfinite(trial_cost) && trial_cost < cost) {
        const double gain = (cost - trial_cost) / cost;
        x = trial, r = trial_r, cost = trial_cost, improved = true;
        lambda = std::max(lambda / 3, 1e-12);
        if (gain < 1e-10) return it + 1;
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;
  }
  return it;
}

}  // namespace

namespace {

// One solve: every vertex that is not a tree point on the boundary (the contour and the fold ends on
// it) nor pinned moves. Returns the iterations; `M` is repositioned when the positions stay finite.
int solve(FoldMesh& M, const FoldOptions& options, const std::vector<int>& pinned, int& free_vertices) {
  const int nv = int(M.position.size());
  std::vector<char> fixed(nv, 0);
  for (size_t e = 0; e < M.edges.size(); ++e)
    if (M.edge_class[e] == EdgeClass::Boundary)
      for (int v : M.edges[e])
        if (M.vertex_point[v] >= 0) fixed[v] = 1;
  for (int v : pinned)
    if (v >= 0 && v < nv) fixed[v] = 1;
  std::vector<int> column(nv, -1);
  int unknowns = 0;
  free_vertices = 0;
  for (int v = 0; v < nv; ++v)
    if (!fixed[v]) column[v] = unknowns, unknowns += 3, ++free_vertices;
  if (unknowns == 0) return 0;
  std::vector<int> edges;
  for (size_t e = 0; e < M.edges.size(); ++e)
    if (!fixed[M.edges[e][0]] || !fixed[M.edges[e][1]]) edges.push_back(int(e));
  // Hinges: interior edges that are not folds, from the two triangles beside them.
  std::unordered_map<long long, std::array<int, 2>> beside;  // opposite vertices
  for (const Tri& t : M.triangles)
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = beside.try_emplace(edge_key(t[k], t[(k + 1) % 3]), std::array<int, 2>{-1, -1});
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = t[(k + 2) % 3];
    }
  std::vector<Hinge> hinges;
  const double weight = std::sqrt(options.polish_bending);
  for (size_t e = 0; e < M.edges.size() && weight > 0; ++e) {
    if (M.edge_class[e] == EdgeClass::Boundary || M.edge_split[e] >= 0) continue;
    const auto [u, v] = M.edges[e];
    const auto& [c, d] = beside[edge_key(u, v)];
    if (c < 0 || d < 0 || (fixed[u] && fixed[v] && fixed[c] && fixed[d])) continue;
    // d̄ = α ū + β v̄ + γ c̄ with α + β + γ = 1.
    Eigen::Matrix2d P;
    P.col(0) = M.pattern[u] - M.pattern[c];
    P.col(1) = M.pattern[v] - M.pattern[c];
    if (!(std::abs(P.determinant()) > 1e-300)) continue;
    const Eigen::Vector2d ab = P.inverse() * (M.pattern[d] - M.pattern[c]);
    const double alpha = ab[0], beta = ab[1], gamma = 1 - alpha - beta;
    if (!std::isfinite(alpha) || !std::isfinite(beta)) continue;
    hinges.push_back({d, u, v, c, alpha, beta, gamma, weight / (1 + std::abs(alpha) + std::abs(beta) + std::abs(gamma))});
  }
  PolishProblem problem{M, column, std::move(edges), std::move(hinges), unknowns};
  Eigen::VectorXd x(unknowns);
  for (int v = 0; v < nv; ++v)
    if (column[v] >= 0) x.segment<3>(column[v]) = M.position[v];
  const int iterations = levenberg_marquardt(problem, x, options.polish_iterations);
  std::vector<Vec3> position = M.position;
  for (int v = 0; v < nv; ++v)
    if (column[v] >= 0) position[v] = x.segment<3>(column[v]);
  bool finite = true;
  for (const Vec3& p : position) finite &= p.allFinite();
  if (finite) reposition(M, position, options.flat_angle_degrees);
  return iterations;
}

}  // namespace

PolishStats polish_mesh(FoldMesh& M, const FoldOptions& options, const std::vector<int>& pinned) {
  const auto t0 = std::chrono::steady_clock::now();
  PolishStats S;
  for (int p : M.vertex_point) S.added_points += p < 0;
  const MeshStats start_stats = compute_stats(M);
  S.greedy_rms_edge_error = S.rms_edge_error = start_stats.rms_edge_error;
  // Solve; then, for each round of splits, split the most compressed edges (their new middle lifted so
  // its halves keep their lengths) and solve again. The best mesh is kept, if it beats the start.
  FoldMesh work = M;
  const double greedy_max = start_stats.max_rel_edge_error;
  // The whole search (no tree): a split point may take a rigid region's triangle off its plane.
  const int greedy_pairs = options.check_self_intersections ? find_self_intersections(M).pairs : 0;
  const int before = int(M.position.size());
  EdgeSplitOptions split;
  split.min_strain = options.polish_split_strain;
  {  // Edges shorter than a quarter of the mean border edge are not split: slivers stay as they are.
    double sum = 0;
    int count = 0;
    for (size_t e = 0; e < M.edges.size(); ++e)
      if (M.edge_class[e] == EdgeClass::Boundary) sum += M.edge_pattern_length[e], ++count;
    split.min_length = count ? 0.25 * sum / count : 0;
  }
  for (int round = 0; round <= options.polish_splits; ++round) {
    if (round > 0) {
      split.max_edges = std::max(8, int(work.edges.size()) / 10);
      if (split_compressed_edges(work, split, options.flat_angle_degrees) == 0) break;
    }
    int free_vertices = 0;
    const std::vector<Vec3> start = work.position;
    S.iterations += solve(work, options, pinned, free_vertices);
    // When intersections are looked for: where the solve made the sheet pass through itself, the
    // vertices of the crossing triangles and a ring around them (growing over up to four tries) go
    // back to where this solve found them. A round that still crosses itself more than the greedy
    // sheet is refused. (Solving again with them held cost 2x the time for little.)
    bool crosses = false;
    if (options.check_self_intersections) {
      SelfIntersections si = find_self_intersections(work);
      for (int attempt = 0; attempt < 4 && si.pairs > greedy_pairs; ++attempt) {
        std::vector<char> back(work.position.size(), 0);
        for (int t : si.triangles)
          for (int v : work.triangles[t]) back[v] = 1;
        for (int ring = 0; ring <= attempt; ++ring) {
          std::vector<char> grown = back;
          for (const EdgeIds& e : work.edges)
            if (back[e[0]] || back[e[1]]) grown[e[0]] = grown[e[1]] = 1;
          back.swap(grown);
        }
        std::vector<Vec3> p = work.position;
        for (size_t v = 0; v < p.size(); ++v)
          if (back[v]) p[v] = start[v];
        reposition(work, p, options.flat_angle_degrees);
        si = find_self_intersections(work);
      }
      crosses = si.pairs > greedy_pairs;
    }
    const MeshStats stats = compute_stats(work);
    const double rms = stats.rms_edge_error;
    // Kept when it lowers the rms error without any edge ending farther off than the greedy mesh's worst.
    if (!crosses && rms < S.rms_edge_error && stats.max_rel_edge_error <= std::max(greedy_max, 1e-9)) {
      S.rms_edge_error = rms;
      S.free_vertices = free_vertices;
      S.rounds = round;
      M = work;
    }
  }
  S.added_points += int(M.position.size()) - before;
  S.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return S;
}

}  // namespace paperfold
