// The banded reference problem: a KOMO-shaped path of a planar chain. Variables are the joint
// angles of `steps` time slices; acceleration sos terms couple three consecutive slices, so the
// Gauss-Newton matrix has half-bandwidth 3 dofs - 1 (44 for 15 dofs). Patterns of the Jacobian
// and of the term Hessian are built once and only their values are rewritten.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "lgp/optim/test_problems.hpp"

namespace lgp::optim {

namespace {

class TrajectoryProblem final : public Problem {
 public:
  TrajectoryProblem(int steps, int dofs) : T_(steps), d_(dofs) {
    link_ = 1.5 / d_;
    start_.setConstant(d_, 1.5 / d_);  // the chain curls by 1.5 rad in total
    // A keyframe ends every phase of 20 steps (the 2015 paper's micro-steps; shorter for tiny
    // test sizes), cycling through four targets; the obstacle lies between the first two.
    const double targets[4][2] = {{0.3, 1.2}, {-0.6, 1.0}, {-0.4, 0.7}, {0.9, 0.6}};
    const int phase = std::max(2, std::min(20, T_ / 4));
    targetOfStep_.assign(T_, -1);
    for (int k = 0; (k + 1) * phase - 1 < T_; ++k) {
      targetOfStep_[(k + 1) * phase - 1] = k % 4;
      ++keyframes_;
    }
    for (int k = 0; k < 4; ++k) targets_[k] = Vec2(targets[k][0], targets[k][1]);
    obstacle_ = Vec2(-0.15, 1.25);
    radius_ = 0.2;
    build();
  }

  int dimension() const override { return T_ * d_; }
  std::vector<TermType> termTypes() const override { return types_; }
  bool bounds(VecX& lower, VecX& upper) const override {
    lower.setConstant(dimension(), -std::numbers::pi);
    upper.setConstant(dimension(), std::numbers::pi);
    return true;
  }
  JacobianFormat jacobianFormat() const override { return JacobianFormat::kSparse; }
  bool hasTermHessian() const override { return true; }

  void evaluateSparse(const VecX& x, VecX& phi, SparseJacobian* J) override {
    phi.resize(static_cast<Eigen::Index>(types_.size()));
    if (J && (J->nonZeros() != jac_.nonZeros() || J->rows() != jac_.rows())) *J = jac_;
    double* v = J ? J->valuePtr() : nullptr;
    for (int t = 0; t < T_; ++t) kinematics(x.data() + t * d_, t);
    int row = 0;
    static constexpr double kCoef[3] = {1.0, -2.0, 1.0};  // slices t-2, t-1, t
    for (int t = 0; t < T_; ++t) {
      const double* q = x.data() + t * d_;
      for (int i = 0; i < d_; ++i) {
        const double q1 = t >= 1 ? x[(t - 1) * d_ + i] : start_[i];
        const double q2 = t >= 2 ? x[(t - 2) * d_ + i] : start_[i];
        phi[row++] = jointAcc_ * (q[i] - 2.0 * q1 + q2);
        if (v) {
          if (t >= 2) *v++ = jointAcc_;
          if (t >= 1) *v++ = -2.0 * jointAcc_;
          *v++ = jointAcc_;
        }
      }
      for (int c = 0; c < 2; ++c) {  // end-effector acceleration, x then y
        double a = 0.0;
        for (int back = 2; back >= 0; --back) a += kCoef[2 - back] * position(t - back)[c];
        phi[row++] = eeAcc_ * a;
        if (v)
          for (int back = 2; back >= 0; --back) {
            if (t - back < 0) continue;
            const double* g = (c == 0 ? gx_ : gy_).data() + (t - back) * d_;
            for (int j = 0; j < d_; ++j) *v++ = eeAcc_ * kCoef[2 - back] * g[j];
          }
      }
      const double* gx = gx_.data() + t * d_;
      const double* gy = gy_.data() + t * d_;
      const double dx = p_[t][0] - obstacle_[0], dy = p_[t][1] - obstacle_[1];
      phi[row++] = radius_ * radius_ - dx * dx - dy * dy;
      if (v)
        for (int j = 0; j < d_; ++j) *v++ = -2.0 * (dx * gx[j] + dy * gy[j]);
      const int k = keyframeIndex(t);
      if (k >= 0) {
        phi[row++] = p_[t][0] - targets_[k][0];
        if (v)
          for (int j = 0; j < d_; ++j) *v++ = gx[j];
        phi[row++] = p_[t][1] - targets_[k][1];
        if (v)
          for (int j = 0; j < d_; ++j) *v++ = gy[j];
      }
    }
    for (int i = 0; i < d_; ++i) {
      phi[row++] = x[(T_ - 1) * d_ + i] - x[(T_ - 2) * d_ + i];
      if (v) {
        *v++ = -1.0;
        *v++ = 1.0;
      }
    }
  }

  // Only the chain's forward kinematics is non-linear, so the weighted second derivatives are one
  // upper d x d block per slice: obstacle, keyframe and the end-effector accelerations of the
  // three rows (t = s, s + 1, s + 2) that use slice s.
  void termHessianSparse(const VecX& x, const VecX& w, SparseHessian& H) override {
    if (H.nonZeros() != hess_.nonZeros() || H.rows() != hess_.rows()) H = hess_;
    double* v = H.valuePtr();
    static constexpr double kCoef[3] = {1.0, -2.0, 1.0};
    for (int s = 0; s < T_; ++s) {
      kinematics(x.data() + s * d_, s);
      const double* gx = gx_.data() + s * d_;
      const double* gy = gy_.data() + s * d_;
      const double* sc = sc_.data() + s * d_;
      const double* ss = ss_.data() + s * d_;
      const int o = obstacleRow_[s];
      const double wo = w[o];
      double wx = 0.0, wy = 0.0;
      if (keyframeIndex(s) >= 0) {
        wx = w[o + 1];
        wy = w[o + 2];
      }
      for (int t = s; t < std::min(T_, s + 3); ++t) {
        const double c = eeAcc_ * kCoef[2 - (t - s)];
        wx += c * w[eeRow_[t]];
        wy += c * w[eeRow_[t] + 1];
      }
      const double dx = p_[s][0] - obstacle_[0], dy = p_[s][1] - obstacle_[1];
      for (int j = 0; j < d_; ++j) {
        // d^2 px / dqi dqj = -sc[max(i, j)], d^2 py = -ss[max(i, j)]; here i <= j.
        const double hx = -sc[j], hy = -ss[j];
        const double common = -2.0 * wo * (dx * hx + dy * hy) + wx * hx + wy * hy;
        for (int i = 0; i <= j; ++i) *v++ = common - 2.0 * wo * (gx[i] * gx[j] + gy[i] * gy[j]);
      }
    }
  }

 private:
  // Slice s: end-effector position p_[s] and suffix sums sc[j] = sum_{k >= j} l cos(theta_k)
  // (ss for sin), theta_k = q_0 + ... + q_k; then d px / d q_j = -ss[j], d py / d q_j = sc[j].
  void kinematics(const double* q, int s) {
    double* sc = sc_.data() + s * d_;
    double* ss = ss_.data() + s * d_;
    double theta = 0.0;
    for (int k = 0; k < d_; ++k) {
      theta += q[k];
      sc[k] = link_ * std::cos(theta);
      ss[k] = link_ * std::sin(theta);
    }
    for (int k = d_ - 2; k >= 0; --k) {
      sc[k] += sc[k + 1];
      ss[k] += ss[k + 1];
    }
    p_[s] = Vec2(sc[0], ss[0]);
    for (int j = 0; j < d_; ++j) {
      gx_[s * d_ + j] = -ss[j];
      gy_[s * d_ + j] = sc[j];
    }
  }
  // Position at slice t; before the first step the chain rests in the start posture.
  const Vec2& position(int t) const { return t >= 0 ? p_[t] : pStart_; }
  int keyframeIndex(int t) const { return targetOfStep_[t]; }  // target, or -1

  void build() {
    sc_.resize(static_cast<size_t>(T_) * d_);
    ss_.resize(sc_.size());
    gx_.resize(sc_.size());
    gy_.resize(sc_.size());
    p_.resize(T_);
    {
      // pStart_ from a scratch slice 0, which evaluate overwrites anyway.
      kinematics(start_.data(), 0);
      pStart_ = p_[0];
    }
    std::vector<Eigen::Triplet<double>> jt;
    obstacleRow_.resize(T_);
    eeRow_.resize(T_);
    int row = 0;
    for (int t = 0; t < T_; ++t) {
      for (int i = 0; i < d_; ++i, ++row) {
        types_.push_back(TermType::kSos);
        for (int back = 2; back >= 0; --back)
          if (t - back >= 0) jt.emplace_back(row, (t - back) * d_ + i, 0.0);
      }
      eeRow_[t] = row;
      for (int c = 0; c < 2; ++c, ++row) {
        types_.push_back(TermType::kSos);
        for (int back = 2; back >= 0; --back)
          if (t - back >= 0)
            for (int j = 0; j < d_; ++j) jt.emplace_back(row, (t - back) * d_ + j, 0.0);
      }
      obstacleRow_[t] = row;
      const int rows = keyframeIndex(t) >= 0 ? 3 : 1;
      for (int r = 0; r < rows; ++r, ++row) {
        types_.push_back(r == 0 ? TermType::kIneq : TermType::kEq);
        for (int j = 0; j < d_; ++j) jt.emplace_back(row, t * d_ + j, 0.0);
      }
    }
    for (int i = 0; i < d_; ++i, ++row) {
      types_.push_back(TermType::kEq);
      jt.emplace_back(row, (T_ - 2) * d_ + i, 0.0);
      jt.emplace_back(row, (T_ - 1) * d_ + i, 0.0);
    }
    jac_.resize(row, T_ * d_);
    jac_.setFromTriplets(jt.begin(), jt.end());
    jac_.makeCompressed();

    std::vector<Eigen::Triplet<double>> ht;
    for (int t = 0; t < T_; ++t)
      for (int j = 0; j < d_; ++j)
        for (int i = 0; i <= j; ++i) ht.emplace_back(t * d_ + i, t * d_ + j, 0.0);
    hess_.resize(T_ * d_, T_ * d_);
    hess_.setFromTriplets(ht.begin(), ht.end());
    hess_.makeCompressed();
  }

  int T_, d_;
  double link_ = 0.1;        // metres per link
  double jointAcc_ = 100.0;  // sos weight of a joint acceleration (rad per step^2)
  double eeAcc_ = 100.0;     // sos weight of an end-effector acceleration (m per step^2)
  VecX start_;               // joint angles before the first step (and the one before)
  Vec2 pStart_;
  std::vector<int> targetOfStep_;  // keyframe target index of each step, -1 for none
  Vec2 targets_[4];
  Vec2 obstacle_;  // disc the end effector must stay out of, metres
  double radius_ = 0.2;

 public:
  int keyframes_ = 0;  // number of keyframes (two position equalities each)
  std::vector<TermType> types_;
  std::vector<int> eeRow_;        // row of slice t's end-effector acceleration (x; y follows)
  std::vector<int> obstacleRow_;  // row of slice t's obstacle term; keyframe rows follow it
  SparseJacobian jac_;            // the Jacobian pattern (values zero)
  SparseHessian hess_;            // the term-Hessian pattern: one upper block per slice
  // Per-slice kinematics of the last evaluation.
  std::vector<double> sc_, ss_, gx_, gy_;
  std::vector<Vec2> p_;
};

}  // namespace

ReferenceProblem makeTrajectoryProblem(int steps, int dofs) {
  steps = std::max(steps, 8);
  dofs = std::max(dofs, 2);
  ReferenceProblem r;
  r.name = "trajectory";
  auto problem = std::make_unique<TrajectoryProblem>(steps, dofs);
  r.description = "planar " + std::to_string(dofs) + "-link chain, " + std::to_string(steps) +
                  " steps: sos joint and end-effector accelerations, " +
                  std::to_string(2 * problem->keyframes_) + " keyframe eq, " +
                  std::to_string(steps) + " obstacle ineq, " + std::to_string(dofs) +
                  " final-velocity eq, bounds";
  r.problem = std::move(problem);
  r.x0 = VecX::Constant(steps * dofs, 1.5 / dofs);  // at rest in the start posture
  r.optimalCost = std::numeric_limits<double>::quiet_NaN();
  return r;
}

}  // namespace lgp::optim
