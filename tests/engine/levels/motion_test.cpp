// Levels 2 and 3: the robot's keyframes and full path for an action sequence and its level-1 end
// configuration. Each property of a built tower is measured on the trajectory itself: the held
// object rigid in the hand, every object at its level-1 pose at the end, the robot at rest at
// every pick and place, the path smooth, no constraint violated.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lgp/kin/features.hpp"
#include "lgp/levels/end_space.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::levels {
namespace {

std::string shipped(const std::string& name) {
  return std::string(LGP_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml";
}

// A scene, its logic problem, an action sequence and its level-1 end configuration.
struct Planned {
  scene::Scene scene;
  std::shared_ptr<const logic::Domain> domain;
  std::unique_ptr<logic::Problem> problem;
  std::vector<logic::GroundAction> actions;
  EndSpaceResult level1;
  std::vector<Manipulation> manips;
};

std::unique_ptr<Planned> plan(const std::string& sceneName, const std::vector<std::string>& texts) {
  auto p = std::make_unique<Planned>();
  p->scene = scene::loadScene(shipped(sceneName));
  p->domain = std::make_shared<const logic::Domain>(logic::loadDomain(p->scene.domain));
  p->problem = std::make_unique<logic::Problem>(towerProblem(p->scene, p->domain));
  logic::State s = p->problem->initialState();
  for (const std::string& t : texts) {
    p->actions.push_back(logic::parseGroundAction(*p->problem, t));
    s = logic::apply(*p->problem, p->actions.back(), s);
  }
  Rng rng(1);
  p->level1 = solveEndSpace(p->scene, structureFromState(p->scene, *p->problem, s),
                            defaultEndSpaceSolverOptions(), rng);
  EXPECT_TRUE(p->level1.feasible);
  p->manips = manipulations(p->scene, *p->problem, p->actions);
  return p;
}

const std::vector<std::string> kTower3 = {
    "(place-pillar-on-table cyl2 table build_table lvl0 lvl1)",
    "(place-board-on-1 board1 table cyl2 lvl1 lvl2)",
    "(place-pillar-on-board cyl1 table board1 lvl2 lvl3)",
};

double distance(const Pose& a, const Pose& b) {
  return std::max((a.pos - b.pos).norm(), kin::rotationVector((a.rot.conjugate() * b.rot)
                                                                  .toRotationMatrix())
                                              .norm());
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
