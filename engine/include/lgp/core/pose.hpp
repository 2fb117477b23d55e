#pragma once
// A rigid transform: rotation then translation, x_parent = rot * x_child + pos.

#include "lgp/core/types.hpp"

namespace lgp {

struct Pose {
  Vec3 pos = Vec3::Zero();      // metres, in the parent frame
  Quat rot = Quat::Identity();  // unit quaternion, child-to-parent rotation

  Pose() = default;
  Pose(const Vec3& p, const Quat& q) : pos(p), rot(q) {}

  static Pose translation(const Vec3& p) { return Pose(p, Quat::Identity()); }
  static Pose rotation(const Quat& q) { return Pose(Vec3::Zero(), q); }
  /// Rotation about the z axis by yaw (radians), then translation.
  static Pose fromXYZYaw(const Vec3& p, double yaw) {
    return Pose(p, Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())));
  }

  /// this * other: first other, then this.
  Pose operator*(const Pose& b) const { return Pose(pos + rot * b.pos, rot * b.rot); }
  Vec3 operator*(const Vec3& x) const { return pos + rot * x; }
  Pose inverse() const {
    Quat ri = rot.conjugate();
    return Pose(-(ri * pos), ri);
  }
  Mat3 rotationMatrix() const { return rot.toRotationMatrix(); }
  bool isApprox(const Pose& o, double tol = 1e-9) const {
    // q and -q are the same rotation
    return (pos - o.pos).norm() <= tol && std::abs(std::abs(rot.dot(o.rot)) - 1.0) <= tol;
  }
};

}  // namespace lgp
