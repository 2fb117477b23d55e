// Level 1's reach bound: what levels::reachOf derives from a robot chain, and the reach rows of
// the end space (exact Jacobians; towers out of reach are infeasible, within it untouched).
#include "lgp/levels/reach.hpp"

#include <gtest/gtest.h>

#include "levels_fixtures.hpp"
#include "lgp/levels/end_space.hpp"
#include "lgp/optim/solver.hpp"

namespace lgp::levels {
namespace {

using fixtures::expectJacobianMatches;
using fixtures::object;
using fixtures::place;
using fixtures::towerScene;
using scene::ObjectKind;

const Vec3 kCyl(0.05, 0.2, 0);

int countKind(const EndSpaceProblem& p, TermKind k) {
  int n = 0;
  for (const TermInfo& t : p.terms()) n += t.kind == k;
  return n;
}

// The paper's robot over the fixture's tables: carriage at (0, 0.6, 1.6), reaching +-ry in y and
// up to zUp above its position.
scene::Scene withRobot(scene::Scene s, double ry, double zUp) {
  s.robot = scene::paperRobot(Vec3(0, 0.6, 1.6), Vec3(-1, -ry, -0.8), Vec3(1, ry, zUp));
  return s;
}

TEST(Reach, OfThePaperRobot) {
  const Reach r = reachOf(withRobot(towerScene({}), 0.8, 0.6));
  ASSERT_TRUE(r.bounded) << r.why;
  // The carriage box, the first ball joint 0.05 below it, the end effector 0.17 below the hand
  // joint under a top grasp; the two 0.3 m links between.
  EXPECT_TRUE(r.lower.isApprox(Vec3(-1, -0.2, 0.8 - 0.05 - 0.17), 1e-12)) << r.lower.transpose();
  EXPECT_TRUE(r.upper.isApprox(Vec3(1, 1.4, 2.2 - 0.05 - 0.17), 1e-12)) << r.upper.transpose();
  EXPECT_NEAR(r.radius, 0.6, 1e-12);
  EXPECT_LE(r.excess(Vec3(0, 0.6, 1.0)), -0.6 + 1e-12);
  EXPECT_NEAR(r.excess(Vec3(0, 0.6, 1.98 + 1.0)), 0.4, 1e-12);
}

TEST(Reach, UnboundedWithoutARobotOrLimits) {
  EXPECT_FALSE(reachOf(towerScene({})).bounded);
  scene::Scene s = withRobot(towerScene({}), 0.8, 0.6);
  s.robot[0].lower.resize(0);
  s.robot[0].upper.resize(0);
  const Reach r = reachOf(s);
  EXPECT_FALSE(r.bounded);
  EXPECT_NE(r.why.find("without limits"), std::string::npos) << r.why;
}

TEST(Reach, AHingeChainSumsItsOffsets) {
  // A stem and two hinges: no translation, so the box is the first joint's position. The first
  // hinge turns about the vertical: b's offset keeps its height (0.4 up) and adds its 0.3 to the
  // horizontal radius; b turns about x, but under the top grasp the end effector's link is
  // upright, so the point hangs 0.3 below b's joint, 0.1 aside.
  scene::Scene s = towerScene({});
  scene::RobotLink stem;
  stem.name = "stem";
  stem.origin = Pose::translation(Vec3(0, 0, 1));
  scene::RobotLink a = stem, b = stem;
  a.name = "a";
  a.parent = "stem";
  a.joint = kin::JointType::kHinge;
  a.origin = Pose::translation(Vec3(0, 0, 0.2));
  b.name = "b";
  b.parent = "a";
  b.joint = kin::JointType::kHinge;
  b.axis = Vec3::UnitX();
  b.origin = Pose::translation(Vec3(0, 0.3, 0.4));
  s.robot = {stem, a, b};
  s.endEffector = {"b", Vec3(0.1, 0, -0.3)};
  const Reach r = reachOf(s);
  ASSERT_TRUE(r.bounded);
  EXPECT_TRUE(r.lower.isApprox(Vec3(0, 0, 1.2 + 0.4 - 0.3), 1e-12)) << r.lower.transpose();
  EXPECT_TRUE(r.upper.isApprox(r.lower, 1e-12));
  EXPECT_NEAR(r.horizontal, 0.3 + 0.1, 1e-12);
  EXPECT_NEAR(r.radius, 0.0, 1e-12);
  EXPECT_NEAR(r.excess(Vec3(0.4, 0, 1.3)), 0.0, 1e-12);
  EXPECT_NEAR(r.excess(Vec3(0, 0.7, 1.3)), 0.3, 1e-12);
  EXPECT_NEAR(r.excess(Vec3(0.6, 0, 1.0)), std::hypot(0.2, 0.3), 1e-12);
  // The second hinge about the vertical too: its offset's height is kept, no ball at all; about
  // a horizontal axis first, everything after it turns freely (a ball of the offsets).
  s.robot[2].axis = Vec3::UnitZ();
  EXPECT_NEAR(reachOf(s).radius, 0.0, 1e-12);
  s.robot[1].axis = Vec3::UnitY();
  const Reach free = reachOf(s);
  EXPECT_NEAR(free.radius, 0.5, 1e-12);  // |(0, 0.3, 0.4)|
  EXPECT_NEAR(free.horizontal, 0.1, 1e-12);
  EXPECT_TRUE(free.lower.isApprox(Vec3(0, 0, 1.2 - 0.3), 1e-12));
}

// The Panda on its mobile base (panda_mobile.urdf, tower6-panda.yaml): the base's x and y travel
// is the box; its yaw, the lift and the arm's first joint turn about or slide along the vertical
// (heights exact: the lift's 0.6-1.1 m and the shoulder's 0.333 m; the mount 0.25 m ahead of the
// base's centre in the horizontal radius); from joint 2 on a ball of the arm's offsets (1.09 m).
TEST(Reach, OfThePandaOnItsMobileBase) {
  const scene::Scene s =
      scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6-panda.yaml");
  const Reach r = reachOf(s);
  ASSERT_TRUE(r.bounded) << r.why;
  EXPECT_TRUE(r.lower.isApprox(Vec3(-0.5, -0.5, 0.6 + 0.333 - 0.0095), 1e-9))
      << r.lower.transpose();
  EXPECT_TRUE(r.upper.isApprox(Vec3(0.5, 0.5, 1.1 + 0.333 - 0.0095), 1e-9)) << r.upper.transpose();
  EXPECT_NEAR(r.horizontal, 0.25, 1e-9);
  // joints 3-7, the flange and the hand's TCP: 0.316 + 0.0825 + |(-0.0825, 0.384)| + 0.088 +
  // 0.107 + 0.1034
  EXPECT_NEAR(r.radius, 0.316 + 0.0825 + std::hypot(0.0825, 0.384) + 0.088 + 0.107 + 0.1034, 1e-9);
  // Every piece of the scene lies within it; a point 2 m beyond the base's range does not.
  for (const scene::Object& o : s.objects)
    EXPECT_LE(r.excess(o.pose.pos + Vec3(0, 0, o.height() / 2)), 0.0) << o.name;
  EXPECT_GT(r.excess(Vec3(2.5, 0, 0.8)), 0.0);
}

// A column of cylinders and boards on the build table: a row per placed object, exact.
TEST(Reach, RowsAndTheirJacobian) {
  const scene::Scene sc = withRobot(
      towerScene({
          object("cyl1", ObjectKind::kCylinder, kCyl, Vec3(-0.5, 0, 0.7), "table"),
          object("board1", ObjectKind::kBoard, Vec3(0.3, 0.4, 0.02), Vec3(0.3, 0, 0.61), "table"),
          object("cyl2", ObjectKind::kCylinder, kCyl, Vec3(-0.2, 0, 0.7), "table"),
      }),
      // The build table's centre (y = 1.2) lies 0.1 beyond the box (y <= 1.1): the rows are
      // active around the solution, in y.
      0.5, 0.6);
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "board1", {"cyl1"});
  place(sc, st, "cyl2", {"board1"});
  EndSpaceProblem p(sc, st);
  EXPECT_EQ(countKind(p, TermKind::kReach), 3);
  expectJacobianMatches(p, 7);
  EndSpaceOptions off;
  off.reach = false;
  EXPECT_EQ(countKind(EndSpaceProblem(sc, st, off), TermKind::kReach), 0);
}

// The same column with the carriage's rise limited: two levels fit below the bound, three do not.
TEST(Reach, AColumnAboveTheReachIsInfeasible) {
  // Tops of the column: 0.8 (cyl1), 0.82 (board1), 1.02 (cyl2), 1.04 (board2), 1.24 (cyl3).
  // The bound's top: 1.6 + zUp - 0.05 - 0.17, plus the radius 0.6 straight up, plus the
  // cylinder's radius 0.05 (the end effector may hold it off its centre): 1.98 + zUp.
  const std::vector<scene::Object> objects = {
      object("cyl1", ObjectKind::kCylinder, kCyl, Vec3(-0.5, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.2, 0.2, 0.02), Vec3(0.3, 0, 0.61), "table"),
      object("cyl2", ObjectKind::kCylinder, kCyl, Vec3(-0.2, 0, 0.7), "table"),
      object("board2", ObjectKind::kBoard, Vec3(0.2, 0.2, 0.02), Vec3(0.6, 0, 0.61), "table"),
      object("cyl3", ObjectKind::kCylinder, kCyl, Vec3(0.1, 0.3, 0.7), "table"),
  };
  auto solve = [&](double zUp, bool third) {
    const scene::Scene sc = withRobot(towerScene(objects), 0.8, zUp);
    Structure st = initialStructure(sc);
    place(sc, st, "cyl1", {"build"});
    place(sc, st, "board1", {"cyl1"});
    place(sc, st, "cyl2", {"board1"});
    if (third) {
      place(sc, st, "board2", {"cyl2"});
      place(sc, st, "cyl3", {"board2"});
    }
    Rng rng(3);
    return solveEndSpace(sc, st, defaultEndSpaceSolverOptions(), rng);
  };
  // zUp = -0.8: the carriage cannot rise; the bound reaches 1.18 + 0.05 (held off-centre).
  EXPECT_TRUE(solve(-0.8, false).feasible);
  const EndSpaceResult high = solve(-0.8, true);
  EXPECT_FALSE(high.feasible);
  double worst = 0;
  TermKind kind = TermKind::kSpread;
  for (size_t i = 0; i < high.terms.size(); ++i)
    if (high.terms[i].type == optim::TermType::kIneq && high.termValues[i] > worst) {
      worst = high.termValues[i];
      kind = high.terms[i].kind;
    }
  EXPECT_EQ(kind, TermKind::kReach);
  // With the carriage free to rise, the same column is feasible.
  EXPECT_TRUE(solve(0.6, true).feasible);
}

}  // namespace
}  // namespace lgp::levels
