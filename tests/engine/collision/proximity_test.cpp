// The proximity query: broad phase against brute force on random 100-object scenes, the number
// of narrow-phase calls, margin semantics, the pair filter, and one Model shared by threads.
#include <gtest/gtest.h>

#include <thread>

#include "collision_fixtures.hpp"
#include "support/finite_difference.hpp"

namespace lgp {
namespace {

using collision::Proximity;
using collision::ProximityOptions;
using geom::Shape;

Shape randomShape(Rng& rng, double scale) {
  switch (rng.integer(4)) {
    case 0:
      return Shape::box(rng.uniform(0.3, 1) * scale, rng.uniform(0.3, 1) * scale,
                        rng.uniform(0.3, 1) * scale);
    case 1:
      return Shape::cylinder(rng.uniform(0.2, 0.5) * scale, rng.uniform(0.3, 1) * scale);
    case 2:
      return Shape::sphere(rng.uniform(0.2, 0.5) * scale);
    default:
      return Shape::capsule(rng.uniform(0.15, 0.4) * scale, rng.uniform(0.2, 0.6) * scale);
  }
}

// n objects, each a shape on its own free frame attached to the world.
struct Scene {
  kin::Model kin;
  kin::Data kd;
  std::unique_ptr<collision::Model> cm;
  VecX q;

  Scene(int n, Rng& rng, double extent, double scale) {
    for (int i = 0; i < n; ++i) {
      kin::Frame f;
      f.name = "obj" + std::to_string(i);
      f.joint.type = kin::JointType::kFree;
      f.shapes.push_back({randomShape(rng, scale), Pose()});
      kin.addFrame(f);
    }
    kd = kin::Data(kin);
    cm = std::make_unique<collision::Model>(kin);
    q.resize(kin.nq());
    for (int i = 0; i < n; ++i) {
      q.segment<3>(7 * i) =
          Vec3(rng.uniform(0, extent), rng.uniform(0, extent), rng.uniform(0, 0.3 * extent));
      q.segment<4>(7 * i + 3) = quatToWxyz(test::randomRotation(rng));
    }
    kin::forward(kin, kd, q);
  }

  collision::QueryStats query(collision::Data& cd, const ProximityOptions& o,
                              std::vector<Proximity>& out) {
    collision::update(*cm, cd, kin, kd);
    return collision::proximities(*cm, cd, kin, kd, o, out);
  }
};

void expectSameProximities(const std::vector<Proximity>& a, const std::vector<Proximity>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].shapeA, b[i].shapeA);
    EXPECT_EQ(a[i].shapeB, b[i].shapeB);
    EXPECT_EQ(a[i].result.distance, b[i].result.distance);
    EXPECT_EQ(a[i].jacobian.cols, b[i].jacobian.cols);
    EXPECT_TRUE(a[i].jacobian.J.isApprox(b[i].jacobian.J));
  }
}

TEST(Proximities, BroadPhaseEqualsBruteForceOnRandomScenes) {
  for (uint64_t seed : {1, 2, 3}) {
    Rng rng(seed);
    Scene s(100, rng, 3.0, 0.4);  // dense enough for contacts and near misses
    collision::Data cd(*s.cm);
    for (double margin : {0.0, 0.05, 0.3}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " margin " + std::to_string(margin));
      ProximityOptions o;
      o.margin = margin;
      o.jacobians = true;
      std::vector<Proximity> broad, brute;
      const auto sb = s.query(cd, o, broad);
      o.bruteForce = true;
      const auto sf = s.query(cd, o, brute);
      expectSameProximities(broad, brute);
      EXPECT_EQ(sf.narrowPhaseCalls, 100 * 99 / 2);
      EXPECT_EQ(sb.narrowPhaseCalls, sb.candidatePairs);
      EXPECT_LT(sb.narrowPhaseCalls, sf.narrowPhaseCalls / 5);
      EXPECT_EQ(sb.reported, static_cast<int>(broad.size()));
      for (const Proximity& p : broad) {
        EXPECT_LT(p.shapeA, p.shapeB);
        EXPECT_LT(p.result.distance, margin);
      }
      if (margin == 0.3) {
        EXPECT_GT(broad.size(), 10u);  // the scene has something to find
      }
    }
  }
}

TEST(Proximities, WellSeparatedObjectsCostAlmostNoNarrowPhaseCalls) {
  Rng rng(9);
  Scene s(100, rng, 1.0, 0.2);
  for (int i = 0; i < 100; ++i)  // a 10 x 10 grid, 0.5 m apart; shapes at most 0.2 m
    s.q.segment<3>(7 * i) = Vec3(0.5 * (i % 10), 0.5 * (i / 10), 0.0);
  kin::forward(s.kin, s.kd, s.q);
  collision::Data cd(*s.cm);
  ProximityOptions o;
  o.margin = 0.05;
  std::vector<Proximity> out;
  const auto stats = s.query(cd, o, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(stats.narrowPhaseCalls, 0);  // no two inflated AABBs overlap
  o.bruteForce = true;
  EXPECT_EQ(s.query(cd, o, out).narrowPhaseCalls, 4950);
  EXPECT_TRUE(out.empty());
}

TEST(Proximities, ProximityJacobianIsTheDistanceJacobian) {
  Rng rng(4);
  Scene s(30, rng, 1.2, 0.4);
  collision::Data cd(*s.cm);
  ProximityOptions o;
  o.margin = 0.1;
  o.jacobians = true;
  std::vector<Proximity> out;
  s.query(cd, o, out);
  ASSERT_FALSE(out.empty());
  int checked = 0;
  for (const Proximity& p : out) {
    if (std::abs(p.result.distance) < 1e-3) continue;  // away from contact
    const auto f = [&](const VecX& x) {
      kin::forward(s.kin, s.kd, x);
      collision::update(*s.cm, cd, s.kin, s.kd);
      collision::DistanceResult r;
      return VecX::Constant(1, collision::signedDistance(*s.cm, cd, p.shapeA, p.shapeB, &r));
    };
    const MatX numeric = test::numericJacobian(f, s.q);
    EXPECT_TRUE(test::jacobianNear(p.jacobian.dense(s.kin.nq()), numeric, 1e-5))
        << p.shapeA << "-" << p.shapeB;
    EXPECT_EQ(p.jacobian.cols.size(), 14u);  // two free joints
    if (++checked == 5) break;
  }
  EXPECT_GT(checked, 0);
}

// Two spheres 0.2 m apart along x: their AABBs are 0.2 m apart too, so only the margin's
// inflation lets the broad phase find them.
TEST(Proximities, MarginSemantics) {
  kin::Model kin;
  for (const char* name : {"a", "b"}) {
    kin::Frame f;
    f.name = name;
    f.origin = Pose::translation(Vec3(name[0] == 'a' ? 0.0 : 0.5, 0, 0));
    f.shapes.push_back({Shape::sphere(0.15), Pose()});
    kin.addFrame(f);
  }
  kin::Data kd(kin);
  kin::forward(kin, kd, VecX());
  collision::Model cm(kin);
  collision::Data cd(cm);
  collision::update(cm, cd, kin, kd);
  std::vector<Proximity> out;
  for (bool brute : {false, true}) {
    ProximityOptions o;
    o.bruteForce = brute;
    for (double margin : {0.0, 0.1, 0.199}) {
      o.margin = margin;
      collision::proximities(cm, cd, kin, kd, o, out);
      EXPECT_TRUE(out.empty()) << margin;
    }
    o.margin = 0.21;
    collision::proximities(cm, cd, kin, kd, o, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NEAR(out[0].result.distance, 0.2, 1e-12);
    EXPECT_TRUE(out[0].jacobian.cols.empty());  // not requested
  }
  ProximityOptions bad;
  bad.margin = -0.1;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("margin"), std::string::npos);
}

// Three frames: a base with two overlapping shapes, a link (child of the base) overlapping
// both, and a free object overlapping everything.
struct FilterScene {
  kin::Model kin;
  kin::Data kd;
  FilterScene() {
    kin::Frame base;
    base.name = "base";
    base.shapes.push_back({Shape::box(0.4, 0.4, 0.4), Pose()});
    base.shapes.push_back({Shape::sphere(0.2), Pose::translation(Vec3(0.1, 0, 0))});
    const int b = kin.addFrame(base);
    kin::Frame link;
    link.name = "link";
    link.parent = b;
    link.joint.type = kin::JointType::kHinge;
    link.shapes.push_back({Shape::cylinder(0.1, 0.5), Pose::translation(Vec3(0.05, 0, 0))});
    kin.addFrame(link);
    kin::Frame obj;
    obj.name = "object";
    obj.origin = Pose::translation(Vec3(0.0, 0.1, 0.0));
    obj.shapes.push_back({Shape::capsule(0.1, 0.3), Pose()});
    kin.addFrame(obj);
    kd = kin::Data(kin);
    kin::forward(kin, kd, VecX::Zero(kin.nq()));
  }
  std::vector<std::pair<int, int>> reported(const collision::Model& cm) {
    collision::Data cd(cm);
    collision::update(cm, cd, kin, kd);
    std::vector<Proximity> out;
    collision::proximities(cm, cd, kin, kd, ProximityOptions(), out);
    std::vector<std::pair<int, int>> pairs;
    for (const Proximity& p : out) pairs.emplace_back(p.shapeA, p.shapeB);
    return pairs;
  }
};

using Pairs = std::vector<std::pair<int, int>>;

TEST(PairFilter, ShapeIndexFollowsFramesThenShapes) {
  FilterScene s;
  collision::Model cm(s.kin);
  ASSERT_EQ(cm.numShapes(), 4);
  EXPECT_EQ(cm.shapeIndex(0, 1), 1);
  EXPECT_EQ(cm.shapeIndex(1, 0), 2);
  EXPECT_EQ(cm.shapeIndex(2, 0), 3);
  EXPECT_EQ(cm.shapeIndex(2, 1), -1);
  EXPECT_EQ(cm.shapeId(2).frame, 1);
  EXPECT_EQ(cm.shapesOfFrame(0), (std::vector<int>{0, 1}));
}

TEST(PairFilter, SameFrameExcludedByDefault) {
  FilterScene s;
  collision::Model cm(s.kin);
  EXPECT_EQ(s.reported(cm), (Pairs{{0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(cm.numAllowedPairs(), 5);
}

TEST(PairFilter, ExcludePairsFramesAndParents) {
  FilterScene s;
  {
    collision::Model cm(s.kin);
    cm.excludePair(3, 1);
    EXPECT_EQ(s.reported(cm), (Pairs{{0, 2}, {0, 3}, {1, 2}, {2, 3}}));
  }
  {
    collision::Model cm(s.kin);
    cm.excludeFramePair(2, 0);  // the object against both base shapes
    EXPECT_EQ(s.reported(cm), (Pairs{{0, 2}, {1, 2}, {2, 3}}));
  }
  {
    collision::Model cm(s.kin);
    cm.excludeAdjacentFrames();  // the link against its parent, the base
    EXPECT_EQ(s.reported(cm), (Pairs{{0, 3}, {1, 3}, {2, 3}}));
    EXPECT_FALSE(cm.isPairAllowed(0, 2));
    EXPECT_TRUE(cm.isPairAllowed(2, 3));
  }
}

TEST(PairFilter, ActiveSubset) {
  FilterScene s;
  collision::Model cm(s.kin);
  cm.setActiveShapes({1, 2, 3});
  EXPECT_EQ(s.reported(cm), (Pairs{{1, 2}, {1, 3}, {2, 3}}));
  EXPECT_FALSE(cm.isActive(0));
  cm.activateAllShapes();
  EXPECT_EQ(s.reported(cm).size(), 5u);
}

TEST(CollisionModel, RejectsDegenerateShapes) {
  kin::Model kin;
  kin::Frame f;
  f.name = "flat";
  f.shapes.push_back({Shape::box(0.1, 0.0, 0.1), Pose()});
  kin.addFrame(f);
  try {
    collision::Model cm(kin);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'flat'"), std::string::npos) << e.what();
  }
}

// One Model, one Data per thread: the same answers as one thread.
TEST(Proximities, OneModelManyThreads) {
  Rng rng(21);
  Scene s(60, rng, 2.0, 0.4);
  ProximityOptions o;
  o.margin = 0.1;
  o.jacobians = true;
  collision::Data serialData(*s.cm);
  std::vector<Proximity> expected;
  s.query(serialData, o, expected);
  ASSERT_FALSE(expected.empty());
  std::vector<std::vector<Proximity>> results(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      kin::Data kd(s.kin);
      kin::forward(s.kin, kd, s.q);
      collision::Data cd(*s.cm);  // made concurrently on purpose
      for (int rep = 0; rep < 20; ++rep) {
        collision::update(*s.cm, cd, s.kin, kd);
        collision::proximities(*s.cm, cd, s.kin, kd, o, results[t]);
      }
    });
  for (auto& th : threads) th.join();
  for (const auto& r : results) expectSameProximities(r, expected);
}

}  // namespace
}  // namespace lgp
