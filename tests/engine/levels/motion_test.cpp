// Levels 2 and 3: the robot's keyframes and full path for an action sequence and its level-1 end
// configuration. Each property of a built tower is measured on the trajectory itself: the held
// object rigid in the hand, every object at its level-1 pose at the end, the robot at rest at
// every pick and place, the path smooth, no constraint violated.
#include "lgp/levels/motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "lgp/kin/features.hpp"
#include "lgp/komo/problem.hpp"
#include "lgp/levels/end_space.hpp"
#include "lgp/levels/motion_check.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/planner/refine.hpp"
#include "lgp/scene/scene.hpp"
#include "motion_fixtures.hpp"
#include "support/finite_difference.hpp"

namespace lgp::levels {
namespace {

using motion_fixtures::kTower3;
using motion_fixtures::plan;
using motion_fixtures::planFile;
using motion_fixtures::Planned;

double distance(const Pose& a, const Pose& b) {
  return std::max((a.pos - b.pos).norm(),
                  kin::rotationVector((a.rot.conjugate() * b.rot).toRotationMatrix()).norm());
}

// The properties of a built tower, measured on a level-3 result.
void expectBuildsTheTower(const Planned& p, const MotionResult& r, double dt) {
  ASSERT_EQ(r.slices, static_cast<int>(r.bodies.size()));
  const int n = static_cast<int>(p.level1.poses.size());
  // Every object ends at its level-1 pose (< 1 mm).
  for (int b = 0; b < n; ++b)
    EXPECT_LT(distance(r.bodies.back()[b], p.level1.poses[b]), 1e-3) << bodyName(p.scene, b);
  for (const MotionPhase& ph : r.phases) {
    if (!ph.carry) continue;
    // Rigid in the hand: the object's pose relative to the end effector does not change while
    // carried (< 1 mm), and it is where the manipulation frame is.
    const Pose grip = r.endEffector[ph.first - 1].inverse() * r.bodies[ph.first - 1][ph.held];
    for (int t = ph.first - 1; t <= ph.last; ++t) {
      EXPECT_LT(distance(r.endEffector[t].inverse() * r.bodies[t][ph.held], grip), 1e-3)
          << ph.action << " slice " << t;
      EXPECT_LT(distance(r.manipulationFrame[t], r.bodies[t][ph.held]), 1e-9);
    }
    // The end effector on the object's top: the object's centre below it, z axes aligned.
    EXPECT_LT(grip.pos.z(), 0.0);
    EXPECT_LT((grip.rot * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-3);
  }
  // At rest at every keyframe: zero velocity and acceleration of the robot (< 1 mm/s).
  for (int t : r.keyframes) {
    ASSERT_GE(t, 2);
    EXPECT_LT((r.robot[t] - r.robot[t - 1]).cwiseAbs().maxCoeff() / dt, 1e-3) << t;
    EXPECT_LT((r.robot[t] - 2 * r.robot[t - 1] + r.robot[t - 2]).cwiseAbs().maxCoeff() / (dt * dt),
              1e-2)
        << t;
  }
  // Smooth: within each phase, no slice-to-slice step of the end effector beyond four times the
  // phase's mean step (a jump, not a motion).
  for (const MotionPhase& ph : r.phases) {
    double sum = 0, most = 0;
    for (int t = std::max(1, ph.first); t <= ph.last; ++t) {
      const double d = (r.endEffector[t].pos - r.endEffector[t - 1].pos).norm();
      sum += d;
      most = std::max(most, d);
    }
    const double mean = sum / std::max(1, ph.last - std::max(1, ph.first) + 1);
    EXPECT_LE(most, 4 * mean + 1e-3) << ph.action << (ph.carry ? " carry" : " reach");
  }
}

TEST(Manipulations, OneObjectPerActionAndItsLastPlace) {
  const auto p = plan("tower3", kTower3);
  ASSERT_EQ(p->manips.size(), 3u);
  EXPECT_EQ(bodyName(p->scene, p->manips[0].body), "cyl2");
  EXPECT_EQ(bodyName(p->scene, p->manips[0].to[0]), "build_table");
  EXPECT_EQ(bodyName(p->scene, p->manips[1].body), "board1");
  EXPECT_EQ(bodyName(p->scene, p->manips[1].from[0]), "table");
  EXPECT_TRUE(p->manips[0].last && p->manips[1].last && p->manips[2].last);
}

TEST(Keyframes, Tower3IsFeasibleAndEndsAtTheLevel1Poses) {
  const auto p = plan("tower3", kTower3);
  const MotionResult r = solveKeyframes(p->scene, p->manips, p->level1.poses);
  EXPECT_TRUE(r.feasible) << r.reason << " (" << r.termination << ")";
  EXPECT_EQ(r.slices, 6);
  for (int b = 0; b < static_cast<int>(p->level1.poses.size()); ++b)
    EXPECT_LT(distance(r.bodies.back()[b], p->level1.poses[b]), 1e-3) << bodyName(p->scene, b);
}

TEST(Path, Tower3BuildsTheTower) {
  const auto p = plan("tower3", kTower3);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const MotionResult r = solvePath(p->scene, p->manips, p->level1.poses, k, o);
  EXPECT_TRUE(r.feasible) << r.reason << " (" << r.termination << ")";
  EXPECT_EQ(r.slices, 3 * 2 * o.stepsPerPhase);
  expectBuildsTheTower(*p, r, o.dt);
}

// The robot's rate limits (issue 24): with the base's velocity and acceleration limited to 60 %
// of what the unlimited path uses, the path keeps them (to the tolerance: 0.01 m/s and
// 0.1 m/s^2 at dt = 0.1 s), stays feasible and still builds the tower.
TEST(Path, Tower3KeepsTheRobotsRateLimits) {
  const auto p = plan("tower3", kTower3);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const MotionResult free = solvePath(p->scene, p->manips, p->level1.poses, k, o);
  ASSERT_TRUE(free.feasible) << free.reason;
  // The base is the first link (trans3): its peak speed and acceleration per coordinate.
  ASSERT_EQ(p->scene.robot.front().joint, kin::JointType::kTrans3);
  auto peaks = [&](const MotionResult& r) {
    Vec3 v = Vec3::Zero(), a = Vec3::Zero();
    for (int t = 1; t < r.slices; ++t)
      for (int c = 0; c < 3; ++c) {
        v[c] = std::max(v[c], std::abs(r.robot[t][c] - r.robot[t - 1][c]) / o.dt);
        if (t >= 2)
          a[c] =
              std::max(a[c], std::abs(r.robot[t][c] - 2 * r.robot[t - 1][c] + r.robot[t - 2][c]) /
                                 (o.dt * o.dt));
      }
    return std::pair{v, a};
  };
  const auto [v0, a0] = peaks(free);
  scene::Scene limited = p->scene;
  scene::RobotLink& base = limited.robot.front();
  base.maxVelocity = (0.6 * v0).cwiseMax(0.05);
  base.maxAcceleration = (0.6 * a0).cwiseMax(0.2);
  scene::validateScene(limited);
  const MotionResult r = solvePath(limited, p->manips, p->level1.poses, k, o);
  ASSERT_TRUE(r.feasible) << r.reason << " (" << r.termination << ")";
  const auto [v, a] = peaks(r);
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(v[c], base.maxVelocity[c] + 0.011) << "coordinate " << c;
    EXPECT_LE(a[c], base.maxAcceleration[c] + 0.11) << "coordinate " << c;
  }
  EXPECT_LT(v.maxCoeff(), v0.maxCoeff());
  expectBuildsTheTower(*p, r, o.dt);
}

// Approach and retreat (issue 24): next to every pick and place the moving point goes straight
// up or down: the held object over the first 3 slices after its pick and the last 5 before its
// place (checkMotion), the hand likewise before each pick and after each place, and each is
// 5 cm above its keyframe where that motion begins or ends. Without the rows (approachSlices 0)
// tower3's path moves held objects sideways there, so the rows are what makes it vertical.
TEST(Path, Tower3ApproachesAndRetreatsVertically) {
  const auto p = plan("tower3", kTower3);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const MotionResult r = solvePath(p->scene, p->manips, p->level1.poses, k, o);
  ASSERT_TRUE(r.feasible) << r.reason;
  expectBuildsTheTower(*p, r, o.dt);
  const MotionRules rules = motionRules(p->scene, o);
  const MotionCheck c = checkMotion(planner::toTrajectory(r), rules);
  EXPECT_TRUE(c.ok()) << c.breachCount << " breaches, first: "
                      << (c.breaches.empty() ? "" : c.breaches.front().text);
  EXPECT_EQ(c.windows, 2 * static_cast<int>(p->manips.size()));
  EXPECT_LE(c.maxLateral, o.approachLateral * 1.001);
  const int n = o.approachSlices;
  for (size_t m = 0; m < p->manips.size(); ++m) {
    const int tp = r.keyframes[2 * m], tq = r.keyframes[2 * m + 1];
    const int body = p->manips[m].body;
    // The hand coming down onto the object, and leaving it upward after the place.
    for (int t = tp - n - 1; t <= tp; ++t) {
      const Vec3 d = r.endEffector[t].pos - r.endEffector[t - 1].pos;
      EXPECT_LE(d.head<2>().norm(), o.approachLateral * 1.001) << "slice " << t;
      EXPECT_LE(d.z(), 1e-6) << "slice " << t;
    }
    const int after = std::min(tq + n, r.slices - 1);
    for (int t = tq + 1; t <= after; ++t) {
      const Vec3 d = r.endEffector[t].pos - r.endEffector[t - 1].pos;
      EXPECT_LE(d.head<2>().norm(), o.approachLateral * 1.001) << "slice " << t;
      EXPECT_GE(d.z(), -1e-6) << "slice " << t;
    }
    // The heights where the vertical motion begins and ends.
    EXPECT_GE(r.endEffector[tp - n - 2].pos.z(), r.endEffector[tp].pos.z() + 0.05 - 1e-4);
    EXPECT_GE(r.bodies[tp + n][body].pos.z(), r.bodies[tp][body].pos.z() + 0.05 - 1e-4);
    EXPECT_GE(r.bodies[tq - n - 2][body].pos.z(), r.bodies[tq][body].pos.z() + 0.05 - 1e-4);
    if (tq + n < r.slices) {
      EXPECT_GE(r.endEffector[tq + n].pos.z(), r.endEffector[tq].pos.z() + 0.05 - 1e-4);
    }
  }
  // Without the rows the same path breaks the rule (the test would pass vacuously otherwise).
  MotionOptions none = o;
  none.approachSlices = 0;
  const MotionResult loose = solvePath(p->scene, p->manips, p->level1.poses, k, none);
  ASSERT_TRUE(loose.feasible) << loose.reason;
  EXPECT_GT(checkMotion(planner::toTrajectory(loose), rules).breachCount, 0);
}

// The largest tilt (degrees) of a held object between its pick and its place.
double maxHeldTilt(const Planned& p, const MotionResult& r) {
  double most = 0;
  for (size_t m = 0; m < p.manips.size(); ++m)
    for (int t = r.keyframes[2 * m]; t <= r.keyframes[2 * m + 1]; ++t) {
      const Vec3 z = r.bodies[t][p.manips[m].body].rot * Vec3::UnitZ();
      most = std::max(most, std::acos(std::clamp(z.z(), -1.0, 1.0)) * 180 / std::numbers::pi);
    }
  return most;
}

TEST(Path, Tower3KeepsHeldObjectsUpright) {
  const auto p = plan("tower3", kTower3);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const MotionResult r = solvePath(p->scene, p->manips, p->level1.poses, k, o);
  ASSERT_TRUE(r.feasible) << r.reason;
  expectBuildsTheTower(*p, r, o.dt);
  MotionOptions free = o;
  free.uprightWeight = 0;
  const MotionResult loose = solvePath(p->scene, p->manips, p->level1.poses, k, free);
  ASSERT_TRUE(loose.feasible) << loose.reason;
  // Measured: 0.7 degrees at most with the cost, 23 without it.
  const double kept = maxHeldTilt(*p, r), tilted = maxHeldTilt(*p, loose);
  EXPECT_LT(kept, 0.2 * tilted) << kept << " against " << tilted << " degrees";
  EXPECT_LT(kept, 2.0);
}

// A hand's fingers below the end-effector point (tests/data/urdf/paper_fingers.urdf: 5 mm down,
// 3 cm to either side, inside the top of what the hand takes) are the gripper's
// (World::gripperFrames: the end-effector link, what is fixed to it and what hangs below): they
// do not count against the object the hand takes, reaching, holding or leaving it (they still
// count against everything else). Counted, they would stand 5 mm inside it at every pick, 15 mm
// short of the robot's 1 cm margin: neither level would be feasible.
TEST(Keyframes, AGrippersFingersMayEnterWhatItTakes) {
  const auto p =
      planFile(std::string(LGP_SOURCE_DIR) + "/tests/data/urdf/tower3_fingers.yaml", kTower3);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const MotionResult r = solvePath(p->scene, p->manips, p->level1.poses, k, o);
  ASSERT_TRUE(r.feasible) << r.reason;
  expectBuildsTheTower(*p, r, o.dt);
}

TEST(Keyframes, AnUnreachablePlaceIsInfeasible) {
  auto p = plan("tower3", kTower3);
  // The carriage cannot descend: held 1.6 m above the table tops, its 0.82 m arm (0.65 m of
  // links to the hand) cannot get down to the pieces.
  p->scene.robot[0].lower.z() = p->scene.robot[0].upper.z() = 0.6;
  const MotionResult r = solveKeyframes(p->scene, p->manips, p->level1.poses);
  EXPECT_FALSE(r.feasible);
  EXPECT_FALSE(r.reason.empty());
}

}  // namespace
}  // namespace lgp::levels

namespace lgp::levels {
namespace {

const std::vector<std::string> kTower12 = {
    "(place-pillar-on-table cyl3 table build_table lvl0 lvl1)",
    "(place-board-on-1 board4 table cyl3 lvl1 lvl2)",
    "(place-pillar-on-board cyl2 table board4 lvl2 lvl3)",
    "(place-board-on-1 board2 table cyl2 lvl3 lvl4)",
    "(place-pillar-on-board cyl4 table board2 lvl4 lvl5)",
    "(place-board-on-1 board1 table cyl4 lvl5 lvl6)",
    "(place-pillar-on-board block1 table board1 lvl6 lvl7)",
    "(place-cup-on-block cup board3 block1 lvl7 lvl8)",
};

TEST(Path, Tower12BuildsTheTower) {
  const auto p = plan("tower12", kTower12);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const MotionResult r = solvePath(p->scene, p->manips, p->level1.poses, k, o);
  EXPECT_TRUE(r.feasible) << r.reason << " (" << r.termination << ")";
  expectBuildsTheTower(*p, r, o.dt);
}

}  // namespace
}  // namespace lgp::levels

namespace lgp::levels {
namespace {

// cyl1 to the build table and back to a spot on the large table: its first place is not its
// last, so it parks on the build table (a parking joint) and is picked from there again.
std::vector<Manipulation> parkAndReturn(const Planned& p, std::vector<Pose>* end) {
  const int cyl = bodyIndex(p.scene, "cyl1");
  const int table = bodyIndex(p.scene, "table"), site = bodyIndex(p.scene, "build_table");
  std::vector<Manipulation> m(2);
  m[0] = {0, "(park cyl1)", cyl, {table}, {site}, false};
  m[1] = {1, "(return cyl1)", cyl, {site}, {table}, true};
  *end = p.level1.poses;
  (*end)[cyl] = p.scene.objects[cyl - 2].pose;  // where it started: free again once picked
  return m;
}

TEST(Keyframes, AParkedObjectIsPickedAgainFromWhereItWasParked) {
  const auto p = plan("tower3", kTower3);
  std::vector<Pose> end;
  const std::vector<Manipulation> m = parkAndReturn(*p, &end);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, m, end, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const int cyl = m[0].body;
  // Placed on the build table's top (0.6), upright, and picked again from there.
  const Pose placed = k.bodies[1][cyl];
  EXPECT_NEAR(placed.pos.z(), 0.6 + 0.1, 1e-4);
  EXPECT_LT((placed.rot * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-3);
  EXPECT_LT(distance(k.bodies[2][cyl], placed), 1e-3);
  const MotionResult r = solvePath(p->scene, m, end, k, o);
  EXPECT_TRUE(r.feasible) << r.reason;
  EXPECT_LT(distance(r.bodies.back()[cyl], end[cyl]), 1e-3);
  // Where the path parks it, it stays until it is picked again.
  const int put = r.keyframes[1], picked = r.keyframes[2];
  EXPECT_NEAR(r.bodies[put + 1][cyl].pos.z(), 0.6 + 0.1, 1e-6);
  for (int t = put + 1; t < picked; ++t)
    EXPECT_LT(distance(r.bodies[t][cyl], r.bodies[put + 1][cyl]), 1e-3) << t;
}

// The Jacobian of the whole level-2 and level-3 problems against central differences, across
// every switch (picks, places, a park and a re-pick), at a perturbed start.
TEST(MotionPath, JacobianMatchesFiniteDifferences) {
  const auto p = plan("tower3", kTower3);
  std::vector<Pose> end;
  const std::vector<Manipulation> parked = parkAndReturn(*p, &end);
  MotionOptions o;
  // The smallest phases that hold every level-3 row: one slice of approach and retreat on each
  // side of a keyframe (2 x 1 + 3 slices).
  o.stepsPerPhase = 5;
  o.approachSlices = 1;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  for (int level : {2, 3})
    for (int variant = 0; variant < 2; ++variant) {
      const MotionPath mp =
          variant == 0
              ? buildMotionPath(p->scene, p->manips, p->level1.poses, o, level, &k)
              : buildMotionPath(
                    p->scene, parked, end, o, level,
                    &static_cast<const MotionResult&>(solveKeyframes(p->scene, parked, end, o)));
      komo::PathProblem prob(*mp.path);
      Rng rng(3 + level);
      VecX x = mp.start;
      for (int i = 0; i < x.size(); ++i) x[i] += rng.normal(0, 0.02);
      VecX phi;
      optim::SparseJacobian J;
      prob.evaluateSparse(x, phi, &J);
      auto f = [&](const VecX& y) {
        VecX v;
        prob.evaluateSparse(y, v, nullptr);
        return v;
      };
      EXPECT_TRUE(lgp::test::jacobianNear(MatX(J), lgp::test::numericJacobian(f, x, 1e-6), 1e-4))
          << "level " << level << " variant " << variant;
    }
}

// No row of the level-3 problem couples slices more than k = 2 apart: the Newton matrix stays
// banded (docs/komo.md).
TEST(MotionPath, Level3RowsSpanAtMostThreeSlices) {
  const auto p = plan("tower12", kTower12);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  const MotionPath mp = buildMotionPath(p->scene, p->manips, p->level1.poses, o, 3, &k);
  komo::PathProblem prob(*mp.path);
  const optim::SparseJacobian& J = prob.pattern();
  const int nq = mp.path->nq();
  int widest = 0;
  for (int r = 0; r < J.outerSize(); ++r) {
    int lo = 1 << 30, hi = -1;
    for (optim::SparseJacobian::InnerIterator it(J, r); it; ++it) {
      lo = std::min(lo, static_cast<int>(it.col()) / nq);
      hi = std::max(hi, static_cast<int>(it.col()) / nq);
    }
    if (hi >= 0) widest = std::max(widest, hi - lo);
  }
  EXPECT_LE(widest, 2);
  EXPECT_EQ(mp.path->slices(), 8 * 2 * o.stepsPerPhase);
}

}  // namespace
}  // namespace lgp::levels

#include "lgp/planner/evaluators.hpp"
#include "lgp/scene/generator.hpp"

namespace lgp::levels {
namespace {

// Generated problems of 6 to 10 objects (boards, cylinders, blocks, a cup), planned by the
// default search: the best plan's keyframes and path build the tower.
class GeneratedTower : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(GeneratedTower, BestPlanIsBuiltByTheRobot) {
  const auto [objects, seed] = GetParam();
  scene::GeneratorOptions g;
  g.objects = objects;
  g.seed = static_cast<uint64_t>(seed);
  g.blockFraction = 0.2;
  g.cup = seed % 2 == 0;
  g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
  auto p = std::make_unique<Planned>();
  p->scene = scene::generateTowerProblem(g);
  p->domain = std::make_shared<const logic::Domain>(logic::loadDomain(p->scene.domain));
  p->problem = std::make_unique<logic::Problem>(towerProblem(p->scene, p->domain));
  const search::Report report =
      planner::planScene(p->scene, planner::searchOptionsFromScene(p->scene));
  const search::Candidate* best = report.best();
  ASSERT_TRUE(best && best->levels.level1.feasible());
  p->actions = bottomUpOrder(p->scene, *p->problem, best->actions);
  p->manips = manipulations(p->scene, *p->problem, p->actions);
  p->level1.poses = best->levels.level1.poses;
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const MotionResult r = solvePath(p->scene, p->manips, p->level1.poses, k, o);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.slices, 2 * o.stepsPerPhase * static_cast<int>(p->manips.size()));
  expectBuildsTheTower(*p, r, o.dt);
}

INSTANTIATE_TEST_SUITE_P(Seeds, GeneratedTower,
                         ::testing::Values(std::make_tuple(6, 11), std::make_tuple(8, 12),
                                           std::make_tuple(10, 13)));

}  // namespace
}  // namespace lgp::levels
