#include <cassert>

#include "lgp/kin/data.hpp"

namespace lgp::kin {

Data::Data(const Model& model)
    : pose(model.numFrames()),
      dofAngular(Mat3X::Zero(3, model.nq())),
      dofLinear(Mat3X::Zero(3, model.nq())) {}

namespace {

// Normalized quaternion of q[k..k+3] = (w, x, y, z), and the world angular velocity columns of
// its four coordinates (through the normalization) for a joint whose reference frame has
// rotation Rpre and origin c.
Quat ballJoint(const VecX& q, int k, const Mat3& Rpre, const Vec3& c, Data& d) {
  Quat qr(q[k], q[k + 1], q[k + 2], q[k + 3]);
  double n = qr.norm();
  if (!(n > 1e-12)) {  // degenerate input: treat as identity, zero derivative
    for (int i = 0; i < 4; ++i) d.dofAngular.col(k + i).setZero(), d.dofLinear.col(k + i).setZero();
    return Quat::Identity();
  }
  const Quat qh(qr.coeffs() / n);
  const Vec4 qv(qh.w(), qh.x(), qh.y(), qh.z());
  for (int i = 0; i < 4; ++i) {
    Vec4 dq = -qv * qv[i];
    dq[i] += 1.0;
    dq /= n;
    const Quat dqq(dq[0], dq[1], dq[2], dq[3]);
    const Vec3 omega = 2.0 * (dqq * qh.conjugate()).vec();
    const Vec3 w = Rpre * omega;
    d.dofAngular.col(k + i) = w;
    d.dofLinear.col(k + i) = c.cross(w);
  }
  return qh;
}

}  // namespace

void forward(const Model& model, Data& d, const VecX& q) {
  assert(q.size() == model.nq());
  if (static_cast<int>(d.pose.size()) != model.numFrames() || d.dofAngular.cols() != model.nq())
    d = Data(model);
  for (const int i : model.topologicalOrder()) {
    const Frame& f = model.frame(i);
    const Pose pre = f.parent >= 0 ? d.pose[f.parent] * f.origin : f.origin;
    const int k = f.joint.qIndex;
    Pose& out = d.pose[i];
    switch (f.joint.type) {
      case JointType::kFixed:
        out = pre;
        break;
      case JointType::kHinge: {
        out = pre * Pose::rotation(Quat(Eigen::AngleAxisd(q[k], f.joint.axis)));
        const Vec3 w = pre.rot * f.joint.axis;
        d.dofAngular.col(k) = w;
        d.dofLinear.col(k) = pre.pos.cross(w);
        break;
      }
      case JointType::kPrismatic: {
        out = pre * Pose::translation(q[k] * f.joint.axis);
        d.dofAngular.col(k).setZero();
        d.dofLinear.col(k) = pre.rot * f.joint.axis;
        break;
      }
      case JointType::kTrans3: {
        out = pre * Pose::translation(q.segment<3>(k));
        const Mat3 R = pre.rotationMatrix();
        for (int j = 0; j < 3; ++j) {
          d.dofAngular.col(k + j).setZero();
          d.dofLinear.col(k + j) = R.col(j);
        }
        break;
      }
      case JointType::kTransXYPhi: {
        const Pose shifted = pre * Pose::translation(Vec3(q[k], q[k + 1], 0.0));
        out = shifted * Pose::rotation(Quat(Eigen::AngleAxisd(q[k + 2], Vec3::UnitZ())));
        const Mat3 R = pre.rotationMatrix();
        d.dofAngular.col(k).setZero();
        d.dofAngular.col(k + 1).setZero();
        d.dofLinear.col(k) = R.col(0);
        d.dofLinear.col(k + 1) = R.col(1);
        d.dofAngular.col(k + 2) = R.col(2);
        d.dofLinear.col(k + 2) = shifted.pos.cross(R.col(2));
        break;
      }
      case JointType::kBall: {
        const Quat qh = ballJoint(q, k, pre.rotationMatrix(), pre.pos, d);
        out = pre * Pose::rotation(qh);
        break;
      }
      case JointType::kFree: {
        const Pose shifted = pre * Pose::translation(q.segment<3>(k));
        const Mat3 R = pre.rotationMatrix();
        for (int j = 0; j < 3; ++j) {
          d.dofAngular.col(k + j).setZero();
          d.dofLinear.col(k + j) = R.col(j);
        }
        const Quat qh = ballJoint(q, k + 3, R, shifted.pos, d);
        out = shifted * Pose::rotation(qh);
        break;
      }
    }
  }
}

}  // namespace lgp::kin
