// The signed-distance Jacobian against central finite differences of the signed distance,
// through Free (quaternion), TransXYPhi and Hinge joints, for every pair of shape types,
// separated and penetrating, at generic configurations (unique witness points).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "collision_fixtures.hpp"
#include "support/finite_difference.hpp"

namespace lgp {
namespace {

using geom::Shape;

struct NamedShape {
  std::string name;
  Shape shape;
};

std::vector<NamedShape> shapeTable() {
  return {{"box", Shape::box(0.3, 0.2, 0.25)},
          {"cylinder", Shape::cylinder(0.1, 0.3)},
          {"sphere", Shape::sphere(0.12)},
          {"capsule", Shape::capsule(0.08, 0.25)},
          {"mesh", Shape::fromMesh(test::boxMesh(Vec3(0.25, 0.3, 0.15)))}};
}

// A mobile base (TransXYPhi) carrying a hinge link with shape A, and a free object with shape
// B. With `chain`, B sits on a second hinge link below the first instead (shared columns).
class ArmScene {
 public:
  ArmScene(const Shape& a, const Shape& b, bool chain) {
    kin::Frame base;
    base.name = "base";
    base.origin = Pose(Vec3(0.1, -0.2, 0.3), test::axisAngle(0.3, Vec3(0, 0, 1)));
    base.joint.type = kin::JointType::kTransXYPhi;
    const int baseIdx = kin_.addFrame(base);

    kin::Frame link;
    link.name = "link";
    link.parent = baseIdx;
    link.origin = Pose(Vec3(0.2, 0.1, 0.4), test::axisAngle(0.5, Vec3(1, -1, 0)));
    link.joint.type = kin::JointType::kHinge;
    link.joint.axis = Vec3(0.2, 1.0, 0.3);
    link.shapes.push_back({a, Pose(Vec3(0.3, 0.0, 0.05), test::axisAngle(0.4, Vec3(1, 2, 3)))});
    const int linkIdx = kin_.addFrame(link);

    kin::Frame obj;
    obj.name = "object";
    if (chain) {
      obj.parent = linkIdx;
      obj.origin = Pose(Vec3(0.5, 0.1, 0.0), test::axisAngle(-0.7, Vec3(0, 1, 1)));
      obj.joint.type = kin::JointType::kHinge;
      obj.joint.axis = Vec3(1.0, 0.2, -0.4);
    } else {
      obj.joint.type = kin::JointType::kFree;
    }
    obj.shapes.push_back({b, Pose(Vec3(0.02, -0.03, 0.04), test::axisAngle(1.1, Vec3(3, 1, 2)))});
    kin_.addFrame(obj);

    kd_ = kin::Data(kin_);
    cm_ = collision::Model(kin_);
    cd_ = collision::Data(cm_);
  }
  ArmScene(const ArmScene&) = delete;
  ArmScene& operator=(const ArmScene&) = delete;

  const kin::Model& kin() const { return kin_; }

  double distance(const VecX& q, collision::DistanceResult* r = nullptr) {
    kin::forward(kin_, kd_, q);
    collision::update(cm_, cd_, kin_, kd_);
    collision::DistanceResult tmp;
    return collision::signedDistance(cm_, cd_, 0, 1, r ? r : &tmp);
  }

  kin::Jacobian jacobian(const VecX& q) {
    collision::DistanceResult r;
    distance(q, &r);
    kin::Jacobian J;
    collision::distanceJacobian(cm_, cd_, kin_, kd_, 0, 1, r, &J);
    return J;
  }

  /// World centre of shape A / B at q.
  Vec3 centre(const VecX& q, int shape) {
    kin::forward(kin_, kd_, q);
    collision::update(cm_, cd_, kin_, kd_);
    return cd_.worldPose(shape).pos;
  }

 private:
  kin::Model kin_;
  kin::Data kd_;
  collision::Model cm_;
  collision::Data cd_;
};

// A generic free-object configuration whose signed distance is `target`: B's position is
// chosen on a random ray from A's centre, by bisection along it.
VecX freeConfiguration(ArmScene& s, Rng& rng, double target) {
  VecX q(11);
  q << rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1, 1),  // base
      rng.uniform(-1, 1),                                                   // hinge
      0, 0, 0, rng.normal(), rng.normal(), rng.normal(), rng.normal();      // object
  q.segment<4>(7) *= 1.3 / q.segment<4>(7).norm();  // a non-unit quaternion on purpose
  const Vec3 u = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
  const Vec3 ca = s.centre(q, 0);
  double lo = 0.0, hi = 2.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    q.segment<3>(4) = ca + mid * u;
    (s.distance(q) > target ? hi : lo) = mid;
  }
  q.segment<3>(4) = ca + 0.5 * (lo + hi) * u;
  return q;
}

::testing::AssertionResult checkJacobian(ArmScene& s, const VecX& q) {
  const kin::Jacobian J = s.jacobian(q);
  // The compact columns are exactly the coordinates that move either frame.
  for (size_t i = 1; i < J.cols.size(); ++i)
    if (J.cols[i] <= J.cols[i - 1]) return ::testing::AssertionFailure() << "cols not ascending";
  const MatX numeric = test::numericJacobian(
      [&](const VecX& x) { return VecX::Constant(1, s.distance(x)); }, q, 1e-6);
  return test::jacobianNear(J.dense(s.kin().nq()), numeric, 1e-5);
}

class DistanceJacobian : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(DistanceJacobian, MatchesFiniteDifferencesSeparatedAndPenetrating) {
  const auto shapes = shapeTable();
  const auto [ia, ib] = GetParam();
  ArmScene s(shapes[ia].shape, shapes[ib].shape, false);
  Rng rng(100 + 10 * ia + ib);
  for (double target : {0.07, 0.01, -0.02, -0.04}) {
    for (int trial = 0; trial < 2; ++trial) {
      const VecX q = freeConfiguration(s, rng, target);
      SCOPED_TRACE("target " + std::to_string(target) + " q " +
                   ::testing::PrintToString(std::vector<double>(q.data(), q.data() + q.size())));
      ASSERT_NEAR(s.distance(q), target, 1e-6);
      EXPECT_TRUE(checkJacobian(s, q));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllShapePairs, DistanceJacobian,
                         ::testing::Combine(::testing::Range(0, 5), ::testing::Range(0, 5)),
                         [](const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
                           const auto shapes = shapeTable();
                           return shapes[std::get<0>(info.param)].name + "_" +
                                  shapes[std::get<1>(info.param)].name;
                         });

TEST(DistanceJacobianChain, SharedAncestorColumnsAreMerged) {
  const auto shapes = shapeTable();
  ArmScene s(shapes[0].shape, shapes[1].shape, true);  // box on link 1, cylinder on link 2
  ASSERT_EQ(s.kin().nq(), 5);
  Rng rng(5);
  int checked = 0;
  for (int trial = 0; trial < 40 && checked < 6; ++trial) {
    VecX q(5);
    for (int i = 0; i < 5; ++i) q[i] = rng.uniform(-1.5, 1.5);
    const double d = s.distance(q);
    if (std::abs(d) < 1e-3 || d > 0.3) continue;  // keep near, non-touching configurations
    SCOPED_TRACE(d);
    const kin::Jacobian J = s.jacobian(q);
    EXPECT_EQ(J.cols, (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_TRUE(checkJacobian(s, q));
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace lgp
