#pragma once
// Kinematic features and their exact Jacobians w.r.t. q. Call kin::forward first.
//
// Jacobians are returned compactly: only the configuration coordinates that can move the feature
// (ascending `cols`) with a dense rows x cols.size() block, so a feature of one object in a
// 300-coordinate end space costs 3 x 3, not 3 x 300. `dense(nq)` expands it for tests.

#include <vector>

#include "lgp/kin/data.hpp"

namespace lgp::kin {

struct Jacobian {
  std::vector<int> cols;  // configuration coordinates, ascending
  MatX J;                 // rows x cols.size()

  /// rows x nq matrix with zeros in the columns not listed.
  MatX dense(int nq) const;
};

/// World position of a point fixed in `frame` (local coordinates, metres). Jacobian 3 x k.
Vec3 position(const Model& model, const Data& data, int frame, const Vec3& local,
              Jacobian* J = nullptr);

/// Jacobian of a world point p that moves rigidly with `frame` (p given in world coordinates,
/// e.g. an FCL witness point). Returns p.
Vec3 pointJacobianWorld(const Model& model, const Data& data, int frame, const Vec3& p,
                        Jacobian* J);

/// World angular velocity Jacobian of a frame (3 x k): omega = J * qdot.
void angularJacobian(const Model& model, const Data& data, int frame, Jacobian* J);

/// Orientation of a frame as a quaternion (w, x, y, z). Jacobian 4 x k of those four numbers
/// (with the sign of the quaternion that forward kinematics produced).
Vec4 quaternion(const Model& model, const Data& data, int frame, Jacobian* J = nullptr);

/// Rotation-vector error of a frame against a target orientation, in the world frame:
/// e = log(R * R_target^T), |e| <= pi. Jacobian 3 x k (exact, via the inverse left Jacobian of
/// SO(3)).
Vec3 rotationError(const Model& model, const Data& data, int frame, const Quat& target,
                   Jacobian* J = nullptr);

/// Position of a point fixed in frame b (local coordinates), expressed in frame a's coordinates:
/// R_a^T (p_b - p_a). Jacobian 3 x k. a == -1 means the world.
Vec3 relativePosition(const Model& model, const Data& data, int a, int b, const Vec3& localB,
                      Jacobian* J = nullptr);

/// Relative pose of frame b in frame a, as 6 numbers: [position of b's origin in a (3);
/// rotation vector of R_a^T R_b (3)]. Jacobian 6 x k.
Eigen::Matrix<double, 6, 1> relativePose(const Model& model, const Data& data, int a, int b,
                                         Jacobian* J = nullptr);

/// Relative orientation quaternion q_a^* q_b (w, x, y, z). Jacobian 4 x k.
Vec4 relativeQuaternion(const Model& model, const Data& data, int a, int b, Jacobian* J = nullptr);

/// SO(3) helpers: rotation vector (log map, |v| <= pi) and exponential.
Vec3 rotationVector(const Mat3& R);
Mat3 rotationFromVector(const Vec3& v);
/// Inverse of the left Jacobian of SO(3) at rotation vector v: d(log(exp(w dt) exp(v)))/dt =
/// Jl^{-1}(v) w.
Mat3 leftJacobianInverse(const Vec3& v);

}  // namespace lgp::kin
