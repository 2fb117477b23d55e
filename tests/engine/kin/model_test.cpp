// Model structure, forward kinematics values and kinematic switches (reparenting).
#include <gtest/gtest.h>

#include <stdexcept>

#include "kin_fixtures.hpp"
#include "lgp/kin/data.hpp"
#include "lgp/kin/features.hpp"
#include "support/finite_difference.hpp"

namespace lgp {
namespace {

kin::Frame makeFrame(const std::string& name, int parent, kin::JointType t,
                     const Pose& origin = Pose()) {
  kin::Frame f;
  f.name = name;
  f.parent = parent;
  f.origin = origin;
  f.joint.type = t;
  return f;
}

TEST(KinModel, ConfigurationLayoutFollowsFrameOrder) {
  const kin::Model m = test::allJointsModel();
  // trans3 3 + ball 4 + hinge 1 + free 7 + txyphi 3 + prismatic 1 + hinge 1 + ball 4
  EXPECT_EQ(m.nq(), 24);
  EXPECT_EQ(m.frame(m.findFrame("free")).joint.qIndex, 8);
  EXPECT_EQ(m.frame(m.findFrame("tip")).joint.qIndex, -1);
  EXPECT_EQ(m.frameOfCoordinate(10), m.findFrame("free"));
  const VecX q = m.neutralConfiguration();
  EXPECT_EQ(q[3], 1.0);   // ball w
  EXPECT_EQ(q[11], 1.0);  // free joint's quaternion w
  EXPECT_EQ(q.sum(), 3.0);
  EXPECT_EQ(m.findFrame("nope"), -1);
  EXPECT_TRUE(m.isAncestor(m.findFrame("ball"), m.findFrame("tip")));
  EXPECT_FALSE(m.isAncestor(m.findFrame("branch_hinge"), m.findFrame("tip")));
}

TEST(KinModel, RejectsProgrammerErrors) {
  kin::Model m;
  m.addFrame(makeFrame("a", -1, kin::JointType::kFixed));
  EXPECT_THROW(m.addFrame(makeFrame("a", -1, kin::JointType::kFixed)), std::invalid_argument);
  EXPECT_THROW(m.addFrame(makeFrame("b", 5, kin::JointType::kFixed)), std::invalid_argument);
  EXPECT_THROW(m.addFrame(makeFrame("", 0, kin::JointType::kFixed)), std::invalid_argument);
  kin::Frame h = makeFrame("h", 0, kin::JointType::kHinge);
  h.joint.axis = Vec3::Zero();
  EXPECT_THROW(m.addFrame(h), std::invalid_argument);
  kin::Frame l = makeFrame("l", 0, kin::JointType::kTrans3);
  l.joint.lower = VecX::Zero(2);
  l.joint.upper = VecX::Ones(2);
  EXPECT_THROW(m.addFrame(l), std::invalid_argument);
}

TEST(KinModel, LimitsDefaultToUnbounded) {
  kin::Model m;
  kin::Frame f = makeFrame("base", -1, kin::JointType::kTrans3);
  f.joint.lower = Vec3(-1, -2, 0);
  f.joint.upper = Vec3(1, 2, 0.5);
  m.addFrame(f);
  m.addFrame(makeFrame("arm", 0, kin::JointType::kHinge));
  EXPECT_EQ(m.lowerLimits()[1], -2);
  EXPECT_EQ(m.upperLimits()[2], 0.5);
  EXPECT_TRUE(std::isinf(m.lowerLimits()[3]));
}

TEST(KinForward, AnalyticPosesOfEachJoint) {
  kin::Model m;
  const int base =
      m.addFrame(makeFrame("base", -1, kin::JointType::kTrans3, Pose::translation(Vec3(0, 0, 1))));
  kin::Frame hinge =
      makeFrame("hinge", base, kin::JointType::kHinge, Pose::translation(Vec3(1, 0, 0)));
  hinge.joint.axis = Vec3::UnitZ();
  const int h = m.addFrame(hinge);
  const int tip =
      m.addFrame(makeFrame("tip", h, kin::JointType::kFixed, Pose::translation(Vec3(0.5, 0, 0))));
  const int obj = m.addFrame(makeFrame("obj", tip, kin::JointType::kTransXYPhi));
  kin::Data d(m);
  VecX q(7);
  q << 0.1, 0.2, 0.3, M_PI / 2, 0.2, -0.1, M_PI / 4;
  kin::forward(m, d, q);
  EXPECT_TRUE(d.pose[base].pos.isApprox(Vec3(0.1, 0.2, 1.3)));
  EXPECT_TRUE(d.pose[h].pos.isApprox(Vec3(1.1, 0.2, 1.3)));
  EXPECT_TRUE(d.pose[tip].pos.isApprox(Vec3(1.1, 0.7, 1.3)));  // rotated 90 deg about z
  // transXYPhi: (x, y) in the tip frame (rotated 90 deg), then yaw
  EXPECT_TRUE(d.pose[obj].pos.isApprox(Vec3(1.1 + 0.1, 0.7 + 0.2, 1.3)));
  const double yaw = Eigen::AngleAxisd(d.pose[obj].rot).angle();
  EXPECT_NEAR(yaw, M_PI / 2 + M_PI / 4, 1e-12);
}

TEST(KinForward, BallJointNormalizesItsQuaternion) {
  kin::Model m;
  m.addFrame(makeFrame("b", -1, kin::JointType::kBall));
  m.addFrame(makeFrame("t", 0, kin::JointType::kFixed, Pose::translation(Vec3(1, 0, 0))));
  kin::Data d(m);
  const Quat r(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  VecX q(4);
  q << 3 * r.w(), 3 * r.x(), 3 * r.y(), 3 * r.z();  // scaled: same rotation
  kin::forward(m, d, q);
  EXPECT_TRUE(d.pose[1].pos.isApprox(Vec3(0, 0, -1), 1e-12));
}

TEST(KinSwitch, ReparentKeepPoseAttachesWithoutMoving) {
  // A gripper on a hinge and an object on a table; grasp = reparent the object to the gripper.
  kin::Model m;
  kin::Frame arm = makeFrame("arm", -1, kin::JointType::kHinge, Pose::translation(Vec3(0, 0, 0.5)));
  arm.joint.axis = Vec3::UnitZ();
  const int a = m.addFrame(arm);
  m.addFrame(makeFrame("gripper", a, kin::JointType::kFixed, Pose::translation(Vec3(0.6, 0, 0))));
  const int table = m.addFrame(makeFrame("table", -1, kin::JointType::kFixed));
  const int obj = m.addFrame(
      makeFrame("obj", table, kin::JointType::kTransXYPhi, Pose::translation(Vec3(0, 0, 0.5))));
  VecX q(4);
  q << 0.3, 0.6, 0.05, 0.2;
  kin::Data d(m);
  kin::forward(m, d, q);
  const Pose before = d.pose[obj];

  const int gripper = m.findFrame("gripper");
  kin::Joint fixed;
  const kin::SwitchResult s = kin::reparentKeepPose(m, q, obj, gripper, fixed);
  EXPECT_EQ(s.model.nq(), 1);  // the object's transXYPhi is gone
  const int newObj = s.frameMap[obj];
  EXPECT_EQ(s.model.frame(newObj).parent, s.frameMap[gripper]);
  kin::Data d2(s.model);
  kin::forward(s.model, d2, s.q);
  EXPECT_TRUE(d2.pose[newObj].isApprox(before, 1e-12));
  // now the object moves with the arm
  VecX q2 = s.q;
  q2[0] += 0.5;
  kin::forward(s.model, d2, q2);
  EXPECT_FALSE(d2.pose[newObj].isApprox(before, 1e-3));
  EXPECT_NEAR((d2.pose[newObj].pos - Vec3(0, 0, 0.5)).head<2>().norm(),
              (before.pos - Vec3(0, 0, 0.5)).head<2>().norm(), 1e-12);
}

TEST(KinSwitch, ReparentPutsObjectOnSupportAndRenumbersForParentOrder) {
  // obj (frame 0) is placed on a support that comes later in the frame order.
  kin::Model m;
  const int obj = m.addFrame(makeFrame("obj", -1, kin::JointType::kFree));
  m.addFrame(makeFrame("obj_child", obj, kin::JointType::kHinge));
  const int support = m.addFrame(makeFrame("support", -1, kin::JointType::kTrans3));
  VecX q(11);
  q << 1, 2, 3, 1, 0, 0, 0, 0.7, 0.1, 0.2, 0.3;
  kin::Joint place;
  place.type = kin::JointType::kTransXYPhi;
  VecX value(3);
  value << 0.05, -0.05, 0.3;
  const kin::SwitchResult s =
      kin::reparent(m, q, obj, support, place, Pose::translation(Vec3(0, 0, 0.2)), value);
  ASSERT_EQ(s.model.numFrames(), 3);
  EXPECT_EQ(s.model.frame(0).name, "support");
  EXPECT_EQ(s.model.frame(1).name, "obj");
  EXPECT_EQ(s.model.frame(2).name, "obj_child");
  EXPECT_EQ(s.frameMap[obj], 1);
  EXPECT_EQ(s.model.nq(), 3 + 3 + 1);
  // support keeps (0.1, 0.2, 0.3), obj gets the given value, the child's hinge keeps 0.7
  VecX expected(7);
  expected << 0.1, 0.2, 0.3, 0.05, -0.05, 0.3, 0.7;
  EXPECT_TRUE(s.q.isApprox(expected));
  kin::Data d(s.model);
  kin::forward(s.model, d, s.q);
  EXPECT_TRUE(d.pose[1].pos.isApprox(Vec3(0.15, 0.15, 0.5)));
}

// reattach keeps every index: an object (index 0, with a block stacked on it) moves under the
// free joint of a later chain. Poses equal those of the renumbering reparent, forward runs in the
// new topological order, and the stacked block's Jacobian has the chain's columns and matches
// finite differences.
TEST(KinSwitch, ReattachKeepsIndicesAndRunsInTopologicalOrder) {
  kin::Model m;
  m.addFrame(makeFrame("object", -1, kin::JointType::kFixed, Pose::translation(Vec3(0.5, 0, 0))));
  m.addFrame(makeFrame("stacked", 0, kin::JointType::kFixed, Pose::translation(Vec3(0, 0, 0.1))));
  const int base = m.addFrame(makeFrame("base", -1, kin::JointType::kTrans3));
  kin::Frame hinge =
      makeFrame("hinge", base, kin::JointType::kHinge, Pose::translation(Vec3(0, 0, 1)));
  hinge.joint.axis = Vec3::UnitX();
  const int h = m.addFrame(hinge);
  const int grip = m.addFrame(makeFrame("grip", h, kin::JointType::kFree));
  const Pose origin(Vec3(0.1, 0.2, -0.3), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitY())));
  const kin::Model r = kin::reattach(m, 0, grip, origin);
  ASSERT_EQ(r.numFrames(), m.numFrames());
  for (int i = 0; i < m.numFrames(); ++i) EXPECT_EQ(r.frame(i).name, m.frame(i).name);
  EXPECT_EQ(r.nq(), m.nq());
  EXPECT_EQ(r.frame(0).parent, grip);
  EXPECT_TRUE(m.topologicalOrder() == std::vector<int>({0, 1, 2, 3, 4}));
  EXPECT_TRUE(r.topologicalOrder() == std::vector<int>({2, 3, 4, 0, 1}));
  EXPECT_EQ(r.dofsOf(1), r.dofsOf(grip));
  const kin::SwitchResult ref =
      kin::reparent(m, m.neutralConfiguration(), 0, grip, kin::Joint(), origin);
  Rng rng(4);
  const VecX q = test::randomConfiguration(r, rng);
  kin::Data d(r), dr(ref.model);
  kin::forward(r, d, q);
  kin::forward(ref.model, dr, q);  // the same layout: only fixed frames moved
  for (int i = 0; i < r.numFrames(); ++i)
    EXPECT_TRUE(d.pose[i].isApprox(dr.pose[ref.frameMap[i]], 1e-12)) << r.frame(i).name;
  kin::Jacobian J;
  kin::position(r, d, 1, Vec3(0.05, 0, 0), &J);
  auto f = [&](const VecX& x) -> VecX {
    kin::Data fd(r);
    kin::forward(r, fd, x);
    return kin::position(r, fd, 1, Vec3(0.05, 0, 0));
  };
  EXPECT_TRUE(test::jacobianNear(J.dense(r.nq()), test::numericJacobian(f, q), 2e-6));
  EXPECT_THROW(kin::reattach(m, base, -1, Pose()), std::invalid_argument);  // has coordinates
  EXPECT_THROW(kin::reattach(r, 0, 1, Pose()), std::invalid_argument);      // its own child
}

TEST(KinSwitch, RejectsCycles) {
  kin::Model m;
  const int a = m.addFrame(makeFrame("a", -1, kin::JointType::kFixed));
  const int b = m.addFrame(makeFrame("b", a, kin::JointType::kFixed));
  EXPECT_THROW(kin::reparent(m, VecX(), a, b, kin::Joint(), Pose()), std::invalid_argument);
}

}  // namespace
}  // namespace lgp
