#pragma once
// Small hand-built kinematic models shared by the kin tests.

#include "lgp/core/rng.hpp"
#include "lgp/kin/model.hpp"

namespace lgp::test {

inline Pose randomPose(Rng& rng, double scale = 0.3) {
  Vec3 p(rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale));
  Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  q.normalize();
  return Pose(p, q);
}

/// A tree using every joint type: a chain world - trans3 - ball - hinge - free - transXYPhi -
/// prismatic - fixed, and a second branch (hinge - ball) off the ball link, with random origins.
inline kin::Model allJointsModel(uint64_t seed = 7) {
  Rng rng(seed);
  kin::Model m;
  auto add = [&](const std::string& name, int parent, kin::JointType t, Vec3 axis = Vec3::UnitZ()) {
    kin::Frame f;
    f.name = name;
    f.parent = parent;
    f.origin = randomPose(rng);
    f.joint.type = t;
    f.joint.axis = axis;
    return m.addFrame(f);
  };
  const int base = add("base", -1, kin::JointType::kTrans3);
  const int ball = add("ball", base, kin::JointType::kBall);
  const int hinge = add("hinge", ball, kin::JointType::kHinge, Vec3(0.3, -0.5, 0.8));
  const int free = add("free", hinge, kin::JointType::kFree);
  const int txy = add("txyphi", free, kin::JointType::kTransXYPhi);
  const int pri = add("prismatic", txy, kin::JointType::kPrismatic, Vec3(1, 2, -0.5));
  add("tip", pri, kin::JointType::kFixed);
  const int b2 = add("branch_hinge", ball, kin::JointType::kHinge, Vec3::UnitX());
  add("branch_ball", b2, kin::JointType::kBall);
  return m;
}

/// A configuration with random values and random, non-unit quaternion coordinates.
inline VecX randomConfiguration(const kin::Model& m, Rng& rng) {
  VecX q(m.nq());
  for (int i = 0; i < m.nq(); ++i) q[i] = rng.uniform(-1.0, 1.0);
  return q;
}

}  // namespace lgp::test
