#pragma once
// Per-evaluation kinematic state: one Data per thread, made from a Model and preallocated.

#include <vector>

#include "lgp/kin/model.hpp"

namespace lgp::kin {

struct Data {
  Data() = default;
  explicit Data(const Model& model);

  std::vector<Pose> pose;  // world pose of each frame (after its joint), metres
  // Per configuration coordinate k, the instantaneous motion it causes, as a world twist about
  // the world origin: a point p moved by coordinate k moves with
  //   dp/dq_k = dofLinear.col(k) + dofAngular.col(k).cross(p).
  Mat3X dofAngular;  // 3 x nq, rad per unit of q_k, world frame
  Mat3X dofLinear;   // 3 x nq, world frame
};

/// Forward kinematics: frame poses and the per-coordinate twists for configuration q (size nq).
void forward(const Model& model, Data& data, const VecX& q);

}  // namespace lgp::kin
