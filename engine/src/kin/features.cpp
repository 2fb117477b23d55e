#include "lgp/kin/features.hpp"

#include <cmath>

namespace lgp::kin {

MatX Jacobian::dense(int nq) const {
  MatX D = MatX::Zero(J.rows(), nq);
  for (size_t c = 0; c < cols.size(); ++c) D.col(cols[c]) = J.col(static_cast<Eigen::Index>(c));
  return D;
}

namespace {

const std::vector<int> kNoCols;

const std::vector<int>& colsOf(const Model& model, int frame) {
  return frame >= 0 ? model.dofsOf(frame) : kNoCols;
}

// Sorted union of two ascending column lists, and where each input column lands in it.
void mergeCols(const std::vector<int>& a, const std::vector<int>& b, std::vector<int>& out,
               std::vector<int>& posA, std::vector<int>& posB) {
  out.clear();
  posA.resize(a.size());
  posB.resize(b.size());
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    const int k = static_cast<int>(out.size());
    if (j == b.size() || (i < a.size() && a[i] < b[j])) {
      posA[i++] = k;
      out.push_back(a[i - 1]);
    } else if (i == a.size() || b[j] < a[i]) {
      posB[j++] = k;
      out.push_back(b[j - 1]);
    } else {
      posA[i++] = k;
      posB[j++] = k;
      out.push_back(a[i - 1]);
    }
  }
}

// Linear velocity Jacobian column of a world point p for coordinate k.
inline Vec3 pointColumn(const Data& d, int k, const Vec3& p) {
  return d.dofLinear.col(k) + d.dofAngular.col(k).cross(p);
}

// 0.5 * [0, w] (x) q, in (w, x, y, z): the quaternion rate for world angular velocity w.
inline Vec4 quatRate(const Vec3& w, const Quat& q) {
  const Vec3 qv = q.vec();
  const Vec3 v = q.w() * w + w.cross(qv);
  return 0.5 * Vec4(-w.dot(qv), v.x(), v.y(), v.z());
}

}  // namespace

Vec3 pointJacobianWorld(const Model& model, const Data& data, int frame, const Vec3& p,
                        Jacobian* J) {
  if (J) {
    const std::vector<int>& cols = colsOf(model, frame);
    J->cols = cols;
    J->J.resize(3, static_cast<Eigen::Index>(cols.size()));
    for (size_t c = 0; c < cols.size(); ++c) J->J.col(c) = pointColumn(data, cols[c], p);
  }
  return p;
}

Vec3 position(const Model& model, const Data& data, int frame, const Vec3& local, Jacobian* J) {
  const Vec3 p = data.pose[frame] * local;
  return pointJacobianWorld(model, data, frame, p, J);
}

void angularJacobian(const Model& model, const Data& data, int frame, Jacobian* J) {
  const std::vector<int>& cols = colsOf(model, frame);
  J->cols = cols;
  J->J.resize(3, static_cast<Eigen::Index>(cols.size()));
  for (size_t c = 0; c < cols.size(); ++c) J->J.col(c) = data.dofAngular.col(cols[c]);
}

Vec4 quaternion(const Model& model, const Data& data, int frame, Jacobian* J) {
  const Quat& q = data.pose[frame].rot;
  if (J) {
    const std::vector<int>& cols = colsOf(model, frame);
    J->cols = cols;
    J->J.resize(4, static_cast<Eigen::Index>(cols.size()));
    for (size_t c = 0; c < cols.size(); ++c)
      J->J.col(c) = quatRate(data.dofAngular.col(cols[c]), q);
  }
  return quatToWxyz(q);
}

Vec3 rotationVector(const Mat3& R) {
  Quat q(R);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec() / q.w();
  const double angle = 2.0 * std::atan2(s, q.w());
  return angle / s * q.vec();
}

Mat3 rotationFromVector(const Vec3& v) {
  const double a = v.norm();
  if (a < 1e-15) return Mat3::Identity() + skew(v);
  return Eigen::AngleAxisd(a, v / a).toRotationMatrix();
}

Mat3 leftJacobianInverse(const Vec3& v) {
  const double t = v.norm();
  const Mat3 S = skew(v);
  double c;
  if (t < 1e-4) {
    c = 1.0 / 12.0 + t * t / 720.0;
  } else {
    c = 1.0 / (t * t) - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t));
  }
  return Mat3::Identity() - 0.5 * S + c * S * S;
}

Vec3 rotationError(const Model& model, const Data& data, int frame, const Quat& target,
                   Jacobian* J) {
  const Mat3 R = data.pose[frame].rotationMatrix();
  const Vec3 e = rotationVector(R * target.toRotationMatrix().transpose());
  if (J) {
    angularJacobian(model, data, frame, J);
    J->J = leftJacobianInverse(e) * J->J;
  }
  return e;
}

namespace {

// Shared by the relative features: w' = R_a^T (w_b - w_a) per merged column (3 x k), and, if
// requested, the relative position Jacobian of world point pb (fixed in b) in a's coordinates.
struct RelativeJacobians {
  std::vector<int> cols;
  MatX Jpos, Jrot;
};

void relativeJacobians(const Model& model, const Data& d, int a, int b, const Vec3& pb,
                       bool wantPos, RelativeJacobians& out) {
  const std::vector<int>& ca = colsOf(model, a);
  const std::vector<int>& cb = colsOf(model, b);
  std::vector<int> posA, posB;
  mergeCols(ca, cb, out.cols, posA, posB);
  const Eigen::Index k = static_cast<Eigen::Index>(out.cols.size());
  const Mat3 RaT = a >= 0 ? Mat3(d.pose[a].rotationMatrix().transpose()) : Mat3(Mat3::Identity());
  const Vec3 pa = a >= 0 ? d.pose[a].pos : Vec3::Zero();
  const Vec3 v = pb - pa;
  MatX dv = MatX::Zero(3, k), dw = MatX::Zero(3, k), wa = MatX::Zero(3, k);
  for (size_t i = 0; i < cb.size(); ++i) {
    if (wantPos) dv.col(posB[i]) += pointColumn(d, cb[i], pb);
    dw.col(posB[i]) += d.dofAngular.col(cb[i]);
  }
  for (size_t i = 0; i < ca.size(); ++i) {
    if (wantPos) dv.col(posA[i]) -= pointColumn(d, ca[i], pa);
    dw.col(posA[i]) -= d.dofAngular.col(ca[i]);
    wa.col(posA[i]) = d.dofAngular.col(ca[i]);
  }
  out.Jrot = RaT * dw;
  // d(R_a^T v) = R_a^T (dv - w_a x v) = R_a^T (dv + [v]x w_a)
  if (wantPos) out.Jpos = RaT * (dv + skew(v) * wa);
}

}  // namespace

Vec3 relativePosition(const Model& model, const Data& data, int a, int b, const Vec3& localB,
                      Jacobian* J) {
  const Vec3 pb = data.pose[b] * localB;
  const Pose Ta = a >= 0 ? data.pose[a] : Pose();
  const Vec3 rel = Ta.rot.conjugate() * (pb - Ta.pos);
  if (J) {
    RelativeJacobians r;
    relativeJacobians(model, data, a, b, pb, true, r);
    J->cols = std::move(r.cols);
    J->J = std::move(r.Jpos);
  }
  return rel;
}

Eigen::Matrix<double, 6, 1> relativePose(const Model& model, const Data& data, int a, int b,
                                         Jacobian* J) {
  const Pose Ta = a >= 0 ? data.pose[a] : Pose();
  const Pose rel = Ta.inverse() * data.pose[b];
  const Vec3 e = rotationVector(rel.rotationMatrix());
  Eigen::Matrix<double, 6, 1> out;
  out << rel.pos, e;
  if (J) {
    RelativeJacobians r;
    relativeJacobians(model, data, a, b, data.pose[b].pos, true, r);
    J->cols = std::move(r.cols);
    J->J.resize(6, r.Jrot.cols());
    J->J.topRows<3>() = r.Jpos;
    J->J.bottomRows<3>() = leftJacobianInverse(e) * r.Jrot;
  }
  return out;
}

Vec4 relativeQuaternion(const Model& model, const Data& data, int a, int b, Jacobian* J) {
  const Quat qa = a >= 0 ? data.pose[a].rot : Quat::Identity();
  const Quat qrel = qa.conjugate() * data.pose[b].rot;
  if (J) {
    RelativeJacobians r;
    relativeJacobians(model, data, a, b, data.pose[b].pos, false, r);
    J->cols = std::move(r.cols);
    J->J.resize(4, r.Jrot.cols());
    for (Eigen::Index c = 0; c < r.Jrot.cols(); ++c) J->J.col(c) = quatRate(r.Jrot.col(c), qrel);
  }
  return quatToWxyz(qrel);
}

}  // namespace lgp::kin
