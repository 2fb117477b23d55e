// Every kinematic feature against central finite differences, through every joint type, at
// several random configurations: one generic check run over the whole feature table.
#include <gtest/gtest.h>

#include <functional>

#include "kin_fixtures.hpp"
#include "lgp/kin/features.hpp"
#include "support/finite_difference.hpp"

namespace lgp {
namespace {

using kin::Jacobian;

struct Feature {
  std::string name;
  // Evaluates the feature at the current forward kinematics; fills J when non-null.
  std::function<VecX(const kin::Model&, const kin::Data&, Jacobian*)> eval;
};

std::vector<Feature> featureTable(const kin::Model& m) {
  const int tip = m.findFrame("tip"), branch = m.findFrame("branch_ball");
  const int freeF = m.findFrame("free"), ball = m.findFrame("ball");
  const Vec3 local(0.1, -0.2, 0.05);
  const Quat target = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 1, 0).normalized()));
  std::vector<Feature> t;
  for (int f : {tip, branch, freeF, ball}) {
    const std::string n = m.frame(f).name;
    t.push_back({"position/" + n, [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                   return kin::position(mm, d, f, local, J);
                 }});
    t.push_back({"quaternion/" + n, [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                   return kin::quaternion(mm, d, f, J);
                 }});
    t.push_back({"rotationError/" + n, [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                   return kin::rotationError(mm, d, f, target, J);
                 }});
  }
  t.push_back({"relativePosition/tip-in-branch", [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                 return kin::relativePosition(mm, d, branch, tip, local, J);
               }});
  t.push_back({"relativePosition/branch-in-world", [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                 return kin::relativePosition(mm, d, -1, branch, local, J);
               }});
  t.push_back({"relativePosition/tip-in-ancestor", [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                 return kin::relativePosition(mm, d, freeF, tip, local, J);
               }});
  t.push_back({"relativePose/tip-in-branch", [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                 return kin::relativePose(mm, d, branch, tip, J);
               }});
  t.push_back({"relativePose/branch-in-free", [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                 return kin::relativePose(mm, d, freeF, branch, J);
               }});
  t.push_back({"relativeQuaternion/tip-in-branch", [=](auto& mm, auto& d, Jacobian* J) -> VecX {
                 return kin::relativeQuaternion(mm, d, branch, tip, J);
               }});
  return t;
}

TEST(KinJacobian, EveryFeatureMatchesFiniteDifferencesThroughEveryJointType) {
  const kin::Model m = test::allJointsModel();
  kin::Data data(m);
  Rng rng(42);
  int checked = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const VecX q0 = test::randomConfiguration(m, rng);
    for (const Feature& f : featureTable(m)) {
      kin::forward(m, data, q0);
      Jacobian J;
      const VecX y0 = f.eval(m, data, &J);
      ASSERT_EQ(J.J.rows(), y0.size()) << f.name;
      ASSERT_EQ(J.J.cols(), static_cast<Eigen::Index>(J.cols.size())) << f.name;
      kin::Data fd(m);
      auto fun = [&](const VecX& q) -> VecX {
        kin::forward(m, fd, q);
        VecX y = f.eval(m, fd, nullptr);
        // rotation-vector features are continuous away from |e| = pi; quaternions keep their sign
        return y;
      };
      EXPECT_TRUE(test::jacobianNear(J.dense(m.nq()), test::numericJacobian(fun, q0), 2e-6))
          << f.name << " trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6 * 18);
}

TEST(KinJacobian, CompactColumnsAreExactlyTheMovingCoordinates) {
  const kin::Model m = test::allJointsModel();
  kin::Data data(m);
  Rng rng(3);
  kin::forward(m, data, test::randomConfiguration(m, rng));
  Jacobian J;
  kin::position(m, data, m.findFrame("branch_ball"), Vec3(0.1, 0, 0), &J);
  // trans3 (3) + ball (4) + branch hinge (1) + branch ball (4): never the other branch.
  EXPECT_EQ(J.cols.size(), 12u);
  for (int c : J.cols) {
    const std::string owner = m.frame(m.frameOfCoordinate(c)).name;
    EXPECT_TRUE(owner == "base" || owner == "ball" || owner == "branch_hinge" ||
                owner == "branch_ball")
        << owner;
  }
}

TEST(KinJacobian, RotationErrorIsZeroAtTargetAndBoundedByPi) {
  kin::Model m;
  kin::Frame f;
  f.name = "r";
  f.joint.type = kin::JointType::kHinge;
  f.joint.axis = Vec3::UnitZ();
  m.addFrame(f);
  kin::Data d(m);
  VecX q(1);
  q << 0.4;
  kin::forward(m, d, q);
  const Quat target(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  EXPECT_LT(kin::rotationError(m, d, 0, target).norm(), 1e-12);
  q << 0.4 + 3.0;
  kin::forward(m, d, q);
  const Vec3 e = kin::rotationError(m, d, 0, target);
  EXPECT_NEAR(e.z(), 3.0, 1e-9);
  q << 0.4 + 3.5;  // beyond pi wraps to the short way round
  kin::forward(m, d, q);
  EXPECT_NEAR(kin::rotationError(m, d, 0, target).z(), 3.5 - 2 * M_PI, 1e-9);
}

TEST(KinSO3, ExpLogRoundTripAndInverseLeftJacobian) {
  Rng rng(5);
  for (int i = 0; i < 50; ++i) {
    Vec3 v(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    if (i == 0) v = Vec3(1e-9, -2e-9, 0);
    const Mat3 R = kin::rotationFromVector(v);
    EXPECT_TRUE(kin::rotationVector(R).isApprox(v, 1e-9) || v.norm() < 1e-8);
    // d/dt log(exp(w t) exp(v)) at t = 0 equals Jl^{-1}(v) w
    const Vec3 w(0.3, -0.2, 0.5);
    const double h = 1e-6;
    const Vec3 num = (kin::rotationVector(kin::rotationFromVector(h * w) * R) -
                      kin::rotationVector(kin::rotationFromVector(-h * w) * R)) /
                     (2 * h);
    EXPECT_TRUE(num.isApprox(kin::leftJacobianInverse(v) * w, 1e-6)) << i;
  }
}

}  // namespace
}  // namespace lgp
