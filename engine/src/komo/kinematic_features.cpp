// Features of frame poses at slice t (order 0) and of a point's displacement over a slice (order
// 1), through each slice's mode kinematics: their columns are the coordinates that move the
// frames in that mode (after a grasp the object's include the robot's and the manipulation
// joint's).
#include <algorithm>
#include <stdexcept>
#include <string>

#include "lgp/komo/feature.hpp"

namespace lgp::komo {

namespace {

void checkFrame(const kin::Model& m, int frame, bool worldAllowed, const std::string& name) {
  if (frame < (worldAllowed ? -1 : 0) || frame >= m.numFrames())
    throw std::invalid_argument("komo::" + name + ": frame " + std::to_string(frame) +
                                " outside the model");
}

const std::vector<int>& dofs(const kin::Model& m, int frame) {
  static const std::vector<int> kNone;
  return frame >= 0 ? m.dofsOf(frame) : kNone;
}

// Writes the rows of a compact kin::Jacobian whose columns are exactly `cols` (pattern order).
double* writeRows(const MatX& J, double* jac) {
  for (Eigen::Index r = 0; r < J.rows(); ++r)
    for (Eigen::Index c = 0; c < J.cols(); ++c) *jac++ = J(r, c);
  return jac;
}

// Scatters a compact Jacobian with columns `from` (ascending) into a block of columns `to`
// (ascending superset): out is rows x to.size(), zero elsewhere.
void scatter(const kin::Jacobian& J, const std::vector<int>& to, MatX& out, Eigen::Index row0) {
  size_t c = 0;
  for (size_t i = 0; i < J.cols.size(); ++i) {
    while (to[c] != J.cols[i]) ++c;
    out.block(row0, static_cast<Eigen::Index>(c), J.J.rows(), 1) += J.J.col(i);
  }
}

class Position final : public Feature {
 public:
  Position(int frame, Vec3 point, Vec3 target) : frame_(frame), point_(point), target_(target) {}
  std::string name() const override { return "position(" + std::to_string(frame_) + ")"; }
  int order() const override { return 0; }
  void pattern(const SliceView& v, Pattern& p) const override {
    checkFrame(v.modelAt(0), frame_, false, "position");
    for (int r = 0; r < 3; ++r) {
      p.beginRow();
      p.add(0, dofs(v.modelAt(0), frame_));
    }
  }
  void evaluate(const SliceView& v, const Pattern&, double* phi, double* jac) const override {
    kin::Jacobian* J = jac ? &v.scratch->jac[0] : nullptr;
    const Vec3 e = kin::position(v.modelAt(0), v.dataAt(0), frame_, point_, J) - target_;
    for (int r = 0; r < 3; ++r) phi[r] = e[r];
    if (jac) writeRows(J->J, jac);
  }

 private:
  int frame_;
  Vec3 point_, target_;
};

class FramePose final : public Feature {
 public:
  FramePose(int frame, Pose target) : frame_(frame), target_(target) {}
  std::string name() const override { return "pose(" + std::to_string(frame_) + ")"; }
  int order() const override { return 0; }
  void pattern(const SliceView& v, Pattern& p) const override {
    checkFrame(v.modelAt(0), frame_, false, "pose");
    for (int r = 0; r < 6; ++r) {
      p.beginRow();
      p.add(0, dofs(v.modelAt(0), frame_));
    }
  }
  void evaluate(const SliceView& v, const Pattern&, double* phi, double* jac) const override {
    const kin::Model& m = v.modelAt(0);
    const kin::Data& d = v.dataAt(0);
    kin::Jacobian* Jp = jac ? &v.scratch->jac[0] : nullptr;
    kin::Jacobian* Jr = jac ? &v.scratch->jac[1] : nullptr;
    const Vec3 ep = kin::position(m, d, frame_, Vec3::Zero(), Jp) - target_.pos;
    const Vec3 er = kin::rotationError(m, d, frame_, target_.rot, Jr);
    for (int r = 0; r < 3; ++r) phi[r] = ep[r], phi[3 + r] = er[r];
    if (jac) writeRows(Jr->J, writeRows(Jp->J, jac));
  }

 private:
  int frame_;
  Pose target_;
};

// [R_a^T (p_b - p_a) - c.pos; log(R_a^T R_b c.R^T)]. The rotation error's Jacobian: the
// relative rotation R_a^T R_b turns with R_a^T (w_b - w_a) (left perturbation), and so does
// R_a^T R_b c.R^T, so d e = Jl^{-1}(e) R_a^T (J_wb - J_wa) dq, as in kin::rotationError.
class RelativePose final : public Feature {
 public:
  RelativePose(int a, int b, Pose rel) : a_(a), b_(b), rel_(rel) {
    if (a == b) throw std::invalid_argument("komo::relativePose: a and b are the same frame");
  }
  std::string name() const override {
    return "relativePose(" + std::to_string(a_) + "," + std::to_string(b_) + ")";
  }
  int order() const override { return 0; }
  void pattern(const SliceView& v, Pattern& p) const override {
    const kin::Model& m = v.modelAt(0);
    checkFrame(m, a_, true, "relativePose");
    checkFrame(m, b_, false, "relativePose");
    const std::vector<int> cols = unionCols(m);
    for (int r = 0; r < 6; ++r) {
      p.beginRow();
      p.add(0, cols);
    }
  }
  void evaluate(const SliceView& v, const Pattern& p, double* phi, double* jac) const override {
    const kin::Model& m = v.modelAt(0);
    const kin::Data& d = v.dataAt(0);
    const Pose Ta = a_ >= 0 ? d.pose[a_] : Pose();
    const Mat3 RaT = Ta.rotationMatrix().transpose();
    const Vec3 pos = RaT * (d.pose[b_].pos - Ta.pos) - rel_.pos;
    const Mat3 Rrel = RaT * d.pose[b_].rotationMatrix();
    const Vec3 e = kin::rotationVector(Rrel * rel_.rot.toRotationMatrix().transpose());
    for (int r = 0; r < 3; ++r) phi[r] = pos[r], phi[3 + r] = e[r];
    if (!jac) return;
    Scratch& s = *v.scratch;
    kin::relativePosition(m, d, a_, b_, Vec3::Zero(), &s.jac[0]);
    const int n = p.rows() > 0 ? p.rowEnd(0) - p.rowBegin(0) : 0;
    std::vector<int>& cols = colsScratch(s, p);
    MatX& block = blockScratch(s);
    block.setZero(6, n);
    scatter(s.jac[0], cols, block, 0);
    kin::angularJacobian(m, d, b_, &s.jac[1]);
    s.jac[1].J = RaT * s.jac[1].J;
    scatter(s.jac[1], cols, block, 3);
    if (a_ >= 0) {
      kin::angularJacobian(m, d, a_, &s.jac[2]);
      s.jac[2].J = -RaT * s.jac[2].J;
      scatter(s.jac[2], cols, block, 3);
    }
    block.bottomRows<3>() = kin::leftJacobianInverse(e) * block.bottomRows<3>();
    writeRows(block, jac);
  }

 private:
  std::vector<int> unionCols(const kin::Model& m) const {
    std::vector<int> cols = dofs(m, a_);
    const std::vector<int>& cb = dofs(m, b_);
    cols.insert(cols.end(), cb.begin(), cb.end());
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    return cols;
  }
  // The pattern's first row as coordinates (slice 0: the entry is the coordinate itself).
  static std::vector<int>& colsScratch(Scratch& s, const Pattern& p) {
    s.jac[3].cols.assign(p.cols().begin() + p.rowBegin(0), p.cols().begin() + p.rowEnd(0));
    return s.jac[3].cols;
  }
  static MatX& blockScratch(Scratch& s) { return s.jac[3].J; }

  int a_, b_;
  Pose rel_;
};

// A (p_t - p_{t-1}) - b (order 1) or A p_t - b (order 0) for the world position p of a point fixed
// in a frame: bounds on where the point is and how it moves, in metres. Each slice's position
// is taken in that slice's mode kinematics, so the rows are exact across a switch.
class PositionBound final : public Feature {
 public:
  PositionBound(int order, int frame, Vec3 point, MatX A, VecX b)
      : order_(order), frame_(frame), point_(point), A_(std::move(A)), b_(std::move(b)) {}
  std::string name() const override {
    return std::string(order_ == 0 ? "positionBound(" : "displacementBound(") +
           std::to_string(frame_) + ")";
  }
  int order() const override { return order_; }
  void pattern(const SliceView& v, Pattern& p) const override {
    for (int j = 0; j <= order_; ++j)
      checkFrame(v.modelAt(j), frame_, false, order_ == 0 ? "positionBound" : "displacementBound");
    for (Eigen::Index r = 0; r < A_.rows(); ++r) {
      p.beginRow();
      for (int j = 0; j <= order_; ++j) p.add(j, dofs(v.modelAt(j), frame_));
    }
  }
  void evaluate(const SliceView& v, const Pattern&, double* phi, double* jac) const override {
    // Slice t is clique index `order_`; the displacement subtracts clique index 0 (slice t-1).
    kin::Jacobian* Jt = jac ? &v.scratch->jac[0] : nullptr;
    kin::Jacobian* Jp = jac ? &v.scratch->jac[1] : nullptr;
    Vec3 d = kin::position(v.modelAt(order_), v.dataAt(order_), frame_, point_, Jt);
    if (order_ == 1) d -= kin::position(v.modelAt(0), v.dataAt(0), frame_, point_, Jp);
    const VecX e = A_ * d - b_;
    for (Eigen::Index r = 0; r < e.size(); ++r) phi[r] = e[r];
    if (!jac) return;
    for (Eigen::Index r = 0; r < A_.rows(); ++r) {
      if (order_ == 1) {
        const Eigen::RowVectorXd before = -A_.row(r) * Jp->J;
        for (Eigen::Index c = 0; c < before.size(); ++c) *jac++ = before[c];
      }
      const Eigen::RowVectorXd now = A_.row(r) * Jt->J;
      for (Eigen::Index c = 0; c < now.size(); ++c) *jac++ = now[c];
    }
  }

 private:
  int order_;
  int frame_;
  Vec3 point_;
  MatX A_;
  VecX b_;
};

// (R e_z)_{x,y}; its derivative along a coordinate with angular Jacobian column w is w x (R e_z).
class Upright final : public Feature {
 public:
  explicit Upright(int frame) : frame_(frame) {}
  std::string name() const override { return "upright(" + std::to_string(frame_) + ")"; }
  int order() const override { return 0; }
  void pattern(const SliceView& v, Pattern& p) const override {
    checkFrame(v.modelAt(0), frame_, false, "upright");
    for (int r = 0; r < 2; ++r) {
      p.beginRow();
      p.add(0, dofs(v.modelAt(0), frame_));
    }
  }
  void evaluate(const SliceView& v, const Pattern&, double* phi, double* jac) const override {
    const Vec3 z = v.dataAt(0).pose[frame_].rot * Vec3::UnitZ();
    phi[0] = z.x();
    phi[1] = z.y();
    if (!jac) return;
    kin::Jacobian& J = v.scratch->jac[0];
    kin::angularJacobian(v.modelAt(0), v.dataAt(0), frame_, &J);
    const Eigen::Index n = J.J.cols();
    for (int r = 0; r < 2; ++r)
      for (Eigen::Index c = 0; c < n; ++c) {
        const Vec3 w = J.J.col(c);
        *jac++ = w.cross(z)[r];
      }
  }

 private:
  int frame_;
};

}  // namespace

FeaturePtr upright(int frame) { return std::make_shared<Upright>(frame); }

FeaturePtr position(int frame, Vec3 point, Vec3 target) {
  if (!point.allFinite() || !target.allFinite())
    throw std::invalid_argument("komo::position: point and target must be finite");
  return std::make_shared<Position>(frame, point, target);
}

FeaturePtr pose(int frame, Pose target) {
  if (!target.pos.allFinite() || !target.rot.coeffs().allFinite())
    throw std::invalid_argument("komo::pose: target must be finite");
  target.rot.normalize();
  return std::make_shared<FramePose>(frame, target);
}

FeaturePtr relativePose(int a, int b, Pose relative) {
  if (!relative.pos.allFinite() || !relative.rot.coeffs().allFinite())
    throw std::invalid_argument("komo::relativePose: relative pose must be finite");
  relative.rot.normalize();
  return std::make_shared<RelativePose>(a, b, relative);
}

namespace {
FeaturePtr positionBoundFeature(int order, int frame, const Vec3& point, MatX A, VecX b,
                                const char* name) {
  if (A.cols() != 3 || A.rows() < 1 || b.size() != A.rows())
    throw std::invalid_argument(std::string("komo::") + name +
                                ": A must be m x 3 (m >= 1) and b of size m");
  if (!point.allFinite() || !A.allFinite() || !b.allFinite())
    throw std::invalid_argument(std::string("komo::") + name + ": values must be finite");
  return std::make_shared<PositionBound>(order, frame, point, std::move(A), std::move(b));
}
}  // namespace

FeaturePtr positionBound(int frame, Vec3 point, MatX A, VecX b) {
  return positionBoundFeature(0, frame, point, std::move(A), std::move(b), "positionBound");
}

FeaturePtr displacementBound(int frame, Vec3 point, MatX A, VecX b) {
  return positionBoundFeature(1, frame, point, std::move(A), std::move(b), "displacementBound");
}

}  // namespace lgp::komo
