// The paper drag's solver: forward kinematics of the hinge tree (every border point and anchor for
// given hinge angles and rigid move) and the Levenberg–Marquardt fit of those angles to the targets.
#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "editor/paper_drag.h"

namespace paperfold::editor {
namespace {

Eigen::Matrix3d rotation(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

}  // namespace

void PaperDrag::forward(const std::vector<double>& theta, const Eigen::Matrix3d& Rg, const Vec3& tg,
                        std::vector<Vec3>& x, std::vector<Vec3>& wq, std::vector<Vec3>& ww,
                        std::vector<Vec3>* anchors) const {
  // Each hinge's transform: its parent's, then the turn about its own press-time axis.
  const int H = int(hinges_.size());
  std::vector<Eigen::Matrix3d> L(H);
  std::vector<Vec3> o(H);
  const Eigen::Matrix3d L0 = Rg;
  const Vec3 o0 = rigid_center_ + tg - Rg * rigid_center_;
  wq.resize(H);
  ww.resize(H);
  for (int hi : order_) {
    const Hinge& h = hinges_[hi];
    const Eigen::Matrix3d& Lp = h.parent >= 0 ? L[h.parent] : L0;
    const Vec3& op = h.parent >= 0 ? o[h.parent] : o0;
    const Eigen::Matrix3d R = rotation(h.w, theta[hi]);
    L[hi] = Lp * R;
    o[hi] = Lp * (h.q - R * h.q) + op;
    wq[hi] = L[hi] * h.q + o[hi];
    ww[hi] = L[hi] * h.w;
  }
  x.resize(border_.size());
  for (size_t p = 0; p < border_.size(); ++p) {
    const int hi = chain_[p].empty() ? -1 : chain_[p].back();
    x[p] = hi >= 0 ? Vec3(L[hi] * border_[p].position + o[hi]) : Vec3(L0 * border_[p].position + o0);
  }
  if (anchors) {
    anchors->resize(start_.anchors.size());
    for (size_t k = 0; k < start_.anchors.size(); ++k) {
      const int hi = anchor_hinge_[k];
      const Vec3& a = start_.anchors[k].position;
      (*anchors)[k] = hi >= 0 ? Vec3(L[hi] * a + o[hi]) : Vec3(L0 * a + o0);
    }
  }
}

double PaperDrag::run(std::vector<double>& theta, Eigen::Matrix3d& Rg, Vec3& tg, const std::vector<Vec3>& targets,
                      const std::vector<double>& theta_prev, int& iterations, int max_iterations) const {
  const int H = int(hinges_.size());
  std::vector<int> dof(H, -1);
  int D = 0;
  for (int h = 0; h < H; ++h)
    if (hinges_[h].active) dof[h] = D++;
  const int rigid0 = D;
  D += rigid_dofs_;
  const double inv = 1 / diag_, wm = 1 / std::sqrt(double(std::max<size_t>(1, motion_points_.size())));
  const double wr = opt_.reach_weight, wd = opt_.damping;
  std::vector<Vec3> x, wq, ww;
  auto cost = [&](const std::vector<double>& th, const Eigen::Matrix3d& R, const Vec3& t) {
    forward(th, R, t, x, wq, ww);
    double c = 0;
    for (size_t k = 0; k < grabbed_.size(); ++k)
      c += (wr * inv) * (wr * inv) * (x[border_of_start_[grabbed_[k]]] - targets[k]).squaredNorm();
    for (int i : motion_points_) c += (wm * inv) * (wm * inv) * (x[border_of_start_[i]] - start_.contour[i]).squaredNorm();
    for (int h = 0; h < H; ++h)
      if (dof[h] >= 0) c += wd * wd * (th[h] - theta_prev[h]) * (th[h] - theta_prev[h]);
    return c;
  };
  double c = cost(theta, Rg, tg);
  double mu = 1e-3;
  Eigen::MatrixXd A(D, D);
  Eigen::VectorXd b(D);
  std::vector<int> idx;
  std::vector<Vec3> col;
  for (iterations = 0; iterations < max_iterations && D > 0; ++iterations) {
    forward(theta, Rg, tg, x, wq, ww);
    A.setZero();
    b.setZero();
    const Vec3 center = rigid_center_ + tg;
    // One point's 3 residuals w (x_p - target): its Jacobian columns are the turns of the hinges on its
    // chain and the rigid move; the normal equations gather their dot products (upper triangle).
    auto accumulate = [&](int p, const Vec3& r, double w) {
      idx.clear();
      col.clear();
      for (int h : chain_[p])
        if (dof[h] >= 0) idx.push_back(dof[h]), col.push_back(w * ww[h].cross(x[p] - wq[h]));
      for (int k = 0; k < 3 && rigid_dofs_ > 0; ++k) idx.push_back(rigid0 + k), col.push_back(w * Vec3::Unit(k).cross(x[p] - center));
      for (int k = 0; k < 3 && rigid_dofs_ == 6; ++k) idx.push_back(rigid0 + 3 + k), col.push_back(w * Vec3::Unit(k));
      const Vec3 wr3 = w * r;
      for (size_t i = 0; i < idx.size(); ++i) {
        b[idx[i]] += col[i].dot(wr3);
        for (size_t j = i; j < idx.size(); ++j) A(std::min(idx[i], idx[j]), std::max(idx[i], idx[j])) += col[i].dot(col[j]);
      }
    };
    for (size_t k = 0; k < grabbed_.size(); ++k) {
      const int p = border_of_start_[grabbed_[k]];
      accumulate(p, x[p] - targets[k], wr * inv);
    }
    for (int i : motion_points_) accumulate(border_of_start_[i], x[border_of_start_[i]] - start_.contour[i], wm * inv);
    for (int h = 0; h < H; ++h)
      if (dof[h] >= 0) {
        A(dof[h], dof[h]) += wd * wd;
        b[dof[h]] += wd * wd * (theta[h] - theta_prev[h]);
      }
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < i; ++j) A(i, j) = A(j, i);  // gathered in the upper triangle
    bool accepted = false;
    for (int tries = 0; tries < 8 && !accepted; ++tries) {
      Eigen::MatrixXd M = A;
      for (int i = 0; i < D; ++i) M(i, i) += mu * (A(i, i) + 1e-9);
      const Eigen::VectorXd step = -M.ldlt().solve(b);
      if (!step.allFinite()) break;
      std::vector<double> th = theta;
      for (int h = 0; h < H; ++h)
        if (dof[h] >= 0) th[h] += step[dof[h]];
      Eigen::Matrix3d R = Rg;
      Vec3 t = tg;
      if (rigid_dofs_ > 0) {
        const Vec3 dw = step.segment<3>(rigid0);
        if (dw.norm() > 0) R = rotation(dw.normalized(), dw.norm()) * Rg;
        if (rigid_dofs_ == 6) t += step.segment<3>(rigid0 + 3);
      }
      const double c2 = cost(th, R, t);
      if (c2 < c) {
        const bool tiny = step.lpNorm<Eigen::Infinity>() < 1e-8 || c - c2 < 1e-9 * c;
        theta = std::move(th), Rg = R, tg = t, c = c2;
        mu = std::max(mu / 3, 1e-9);
        accepted = true;
        if (tiny) return c;
      } else {
        mu *= 4;
      }
    }
    if (!accepted) break;
  }
  return c;
}

}  // namespace paperfold::editor
