// Levenberg–Marquardt over Eigen's sparse Cholesky (LDLT), shared by the crease solvers: the fold
// over fold angles (core/creases/fold_angle_solver) and the drag over vertex positions
// (core/creases/crease_solver). A problem holds its own state and gives, at that state, its
// residuals and their Jacobian; it prices a trial step without taking it, and takes a step.
//
//   struct Problem {
//     int unknowns() const;
//     void evaluate(Eigen::VectorXd& r, std::vector<Eigen::Triplet<double>>* J);  // at the state
//     double trial_cost(const Eigen::VectorXd& dx) const;  // squared residual after dx (not taken)
//     void take(const Eigen::VectorXd& dx);
//   };
//
// The Jacobian's sparsity pattern must stay the same from call to call (a zero weight keeps its
// zero entries), so that the factor's ordering is analysed once per solver.
#pragma once
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

namespace paperfold {

// When a minimisation stops: the budget, a cost below `tolerance`, or a step that gains less than
// `rest` of the cost (at rest: a stationary point of goals that cannot all be met).
struct LmStop {
  int max_iterations = 200;
  double tolerance = 1e-28;
  double rest = 1e-3;
};

// What a minimisation keeps for the next one with the same sparsity pattern: the factor's analysis,
// and the normal matrix's pattern with, per pair of Jacobian entries in one row, the slot of the
// normal matrix they add to (its lower triangle, the part the LDLT reads).
class LmWorkspace {
 public:
  // Residuals and Jacobian at the problem's state, then the normal equations A = JᵀJ, g = Jᵀr.
  template <class Problem>
  void evaluate(Problem& p, int unknowns) {
    p.evaluate(r, &trip);
    if (!same_pattern(unknowns)) analyse(unknowns);
    double* values = A.valuePtr();
    std::fill(values, values + A.nonZeros(), 0.0);
    g.setZero(unknowns);
    for (size_t k = 0; k + 1 < row_start.size(); ++k) {
      size_t slot = row_slots[k];
      for (int i = row_start[k]; i < row_start[k + 1]; ++i) {
        const Eigen::Triplet<double>& a = trip[by_row[i]];
        g[a.col()] += a.value() * r[a.row()];
        for (int j = row_start[k]; j < row_start[k + 1]; ++j) {
          const Eigen::Triplet<double>& b = trip[by_row[j]];
          if (b.col() <= a.col()) values[pair_slot[slot++]] += a.value() * b.value();
        }
      }
    }
    for (int i = 0; i < unknowns; ++i) diagonal[i] = values[diagonal_slot[i]];
  }
  // Writes the damped diagonal into A and factorizes it; false when the factor failed.
  bool factorize(double lambda) {
    double* values = A.valuePtr();
    for (Eigen::Index i = 0; i < diagonal.size(); ++i) values[diagonal_slot[i]] = diagonal[i] + lambda * (diagonal[i] + 1e-9);
    if (!analysed) ldlt.analyzePattern(A), analysed = true;
    ldlt.factorize(A);
    return ldlt.info() == Eigen::Success;
  }

  Eigen::VectorXd r, g, diagonal;
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::SparseMatrix<double> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;

 private:
  bool analysed = false;
  std::vector<std::pair<int, int>> keys;  // the (row, col) of every Jacobian entry, in order
  std::vector<int> by_row, row_start;     // the entries grouped by row
  std::vector<int> pair_slot, diagonal_slot;
  std::vector<int> row_slots;  // per row: where its pairs' slots start (rows with the same columns share)

  bool same_pattern(int unknowns) const {
    if (keys.size() != trip.size() || A.cols() != unknowns) return false;
    for (size_t k = 0; k < trip.size(); ++k)
      if (keys[k].first != trip[k].row() || keys[k].second != trip[k].col()) return false;
    return true;
  }

  void analyse(int unknowns) {
    keys.resize(trip.size());
    for (size_t k = 0; k < trip.size(); ++k) keys[k] = {trip[k].row(), trip[k].col()};
    by_row.resize(trip.size());
    for (size_t k = 0; k < trip.size(); ++k) by_row[k] = int(k);
    if (!std::is_sorted(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; }))
      std::stable_sort(by_row.begin(), by_row.end(), [&](int a, int b) { return keys[a].first < keys[b].first; });
    row_start.assign(1, 0);
    for (size_t i = 1; i <= by_row.size(); ++i)
      if (i == by_row.size() || keys[by_row[i]].first != keys[by_row[i - 1]].first) row_start.push_back(int(i));
    if (by_row.empty()) row_start.assign(1, 0);
    // Rows whose columns repeat the row before's (the nine rows of one vertex's closure) share slots.
    const size_t rows = row_start.size() - 1;
    std::vector<char> repeats(rows, 0);
    for (size_t k = 1; k < rows; ++k) {
      const int n0 = row_start[k] - row_start[k - 1], n1 = row_start[k + 1] - row_start[k];
      bool same = n0 == n1;
      for (int i = 0; same && i < n1; ++i) same = keys[by_row[row_start[k] + i]].second == keys[by_row[row_start[k - 1] + i]].second;
      repeats[k] = same;
    }
    std::vector<Eigen::Triplet<double>> lower;
    for (int i = 0; i < unknowns; ++i) lower.emplace_back(i, i, 0.0);
    for (size_t k = 0; k < rows; ++k) {
      if (repeats[k]) continue;
      for (int i = row_start[k]; i < row_start[k + 1]; ++i)
        for (int j = row_start[k]; j < row_start[k + 1]; ++j) {
          const int a = keys[by_row[i]].second, b = keys[by_row[j]].second;
          if (b <= a) lower.emplace_back(a, b, 0.0);
        }
    }
    A.resize(unknowns, unknowns);
    A.setFromTriplets(lower.begin(), lower.end());
    A.makeCompressed();
    auto slot_of = [&](int row, int col) {
      const int* inner = A.innerIndexPtr();
      const int* begin = inner + A.outerIndexPtr()[col];
      const int* end = inner + A.outerIndexPtr()[col + 1];
      return int(std::lower_bound(begin, end, row) - inner);
    };
    pair_slot.clear();
    row_slots.assign(rows, 0);
    for (size_t k = 0; k < rows; ++k) {
      if (repeats[k]) {
        row_slots[k] = row_slots[k - 1];
        continue;
      }
      row_slots[k] = int(pair_slot.size());
      for (int i = row_start[k]; i < row_start[k + 1]; ++i)
        for (int j = row_start[k]; j < row_start[k + 1]; ++j) {
          const int a = keys[by_row[i]].second, b = keys[by_row[j]].second;
          if (b <= a) pair_slot.push_back(slot_of(a, b));
        }
    }
    diagonal_slot.resize(unknowns);
    for (int i = 0; i < unknowns; ++i) diagonal_slot[i] = slot_of(i, i);
    diagonal.resize(unknowns);
    analysed = false;
  }
};

// Minimises the problem's squared residual from its state; returns the iterations taken.
template <class Problem>
int levenberg_marquardt(Problem& p, const LmStop& stop, LmWorkspace& w) {
  const int n = p.unknowns();
  w.evaluate(p, n);
  double cost = w.r.squaredNorm();
  double lambda = 1e-6;
  int it = 0;
  for (; it < stop.max_iterations && cost > stop.tolerance; ++it) {
    if (w.g.lpNorm<Eigen::Infinity>() < 1e-15) break;
    bool accepted = false;
    for (int tries = 0; tries < 12 && !accepted; ++tries) {
      if (!w.factorize(lambda)) {
        lambda *= 10;
        continue;
      }
      const Eigen::VectorXd dx = w.ldlt.solve(-w.g);
      const double c2 = p.trial_cost(dx);
      if (std::isfinite(c2) && c2 < cost) {
        const double before = cost;
        p.take(dx);
        w.evaluate(p, n);
        cost = w.r.squaredNorm();
        lambda = std::max(lambda / 3, 1e-12);
        accepted = true;
        if (before - c2 <= stop.rest * before) return it + 1;
      } else {
        lambda *= 4;
      }
    }
    if (!accepted) break;
  }
  return it;
}

}  // namespace paperfold
