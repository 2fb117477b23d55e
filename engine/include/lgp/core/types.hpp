#pragma once
// Math aliases used across the engine. Units: metres, radians, seconds; world frame z up.
// Quaternions are Eigen::Quaterniond; wherever they are read or written as four numbers the
// order is (w, x, y, z).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lgp {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Mat4X = Eigen::Matrix<double, 4, Eigen::Dynamic>;

/// Skew-symmetric matrix: skew(a) * b == a.cross(b).
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

/// (w, x, y, z) as a 4-vector.
inline Vec4 quatToWxyz(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }
inline Quat quatFromWxyz(const Vec4& v) { return Quat(v[0], v[1], v[2], v[3]); }

}  // namespace lgp
