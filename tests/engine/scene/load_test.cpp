// Loading: the shipped scenes and the fixture read back as the values they spell out, and the
// semantic rules hold for text variants (parsed from memory).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lgp/core/timer.hpp"
#include "lgp/kin/model.hpp"
#include "lgp/scene/overlap.hpp"
#include "lgp/scene/scene.hpp"
#include "scene_test_util.hpp"

namespace lgp::scene {
namespace {

using test::expectInputError;
using test::fixture;
using test::replaceLine;
using test::shippedScene;
using test::sourcePath;

// The fixture's text with one line replaced, parsed as a file in tests/data/scenes/.
Scene parseVariant(int line, const std::string& replacement) {
  return parseScene(replaceLine(readFile(fixture("valid")), line, replacement), fixture("inline"));
}

InputError variantError(int line, const std::string& replacement) {
  return expectInputError([&] { parseVariant(line, replacement); });
}

TEST(LoadScene, Tower3IsABoardAndTwoCylinders) {
  const Scene s = loadScene(shippedScene("tower3"));
  EXPECT_EQ(s.name, "tower3");
  EXPECT_EQ(s.domain, sourcePath("assets/domains/tower.pddl"));
  ASSERT_EQ(s.tables.size(), 2u);
  EXPECT_EQ(s.buildSite().name, "build_table");
  EXPECT_EQ(s.tables[0].size, Vec3(1.2, 0.8, 0.05));
  EXPECT_DOUBLE_EQ(s.tables[0].topZ(), 0.6);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objectsOfKind(ObjectKind::kCylinder).size(), 2u);
  ASSERT_EQ(s.objectsOfKind(ObjectKind::kBoard).size(), 1u);
  const Object& board = *s.findObject("board1");
  EXPECT_EQ(board.size, Vec3(0.3, 0.5, 0.02));
  EXPECT_EQ(board.pose.pos, Vec3(0.2, 0, 0.61));
  EXPECT_EQ(board.on, "table");
  const Object& cyl = *s.findObject("cyl1");
  EXPECT_DOUBLE_EQ(cyl.radius(), 0.05);
  EXPECT_DOUBLE_EQ(cyl.height(), 0.2);
  EXPECT_EQ(s.objective, Objective());  // the file spells out the defaults
  EXPECT_EQ(s.robotCoordinates(), 15);
  EXPECT_EQ(s.planner, PlannerOptions());
}

TEST(LoadScene, ObjectiveDefaultsAreThePapers) {
  const Objective o;
  EXPECT_EQ(o.type, ObjectiveType::kTower);
  EXPECT_EQ(o.supportPrecision, 10);
  EXPECT_EQ(o.spreadWeight, 0.3);
  EXPECT_EQ(o.centringWeightSingle, 1);
  EXPECT_EQ(o.centringWeightSeveral, 0.1);
  EXPECT_EQ(o.depthReward, 10);
  EXPECT_EQ(o.supportReward, 0.2);
}

TEST(LoadScene, Tower6HasABlockOnABoardAndAYaw) {
  const Scene s = loadScene(shippedScene("tower6"));
  EXPECT_EQ(s.objects.size(), 6u);
  EXPECT_EQ(s.findObject("block1")->on, "board2");
  const Quat expected(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  EXPECT_TRUE(s.findObject("board2")->pose.rot.isApprox(expected, 1e-15));
}

TEST(LoadScene, Tower12HasEveryKindAndTheCupMesh) {
  const Scene s = loadScene(shippedScene("tower12"));
  EXPECT_EQ(s.objects.size(), 12u);
  EXPECT_EQ(s.objectsOfKind(ObjectKind::kCylinder).size(), 4u);
  EXPECT_EQ(s.objectsOfKind(ObjectKind::kBoard).size(), 4u);
  EXPECT_EQ(s.objectsOfKind(ObjectKind::kBlock).size(), 3u);
  ASSERT_EQ(s.objectsOfKind(ObjectKind::kCup).size(), 1u);
  const Object& cup = *s.findObject("cup");
  EXPECT_EQ(cup.mesh, sourcePath("assets/meshes/cup.obj"));
  ASSERT_TRUE(cup.meshData);
  EXPECT_EQ(cup.meshData->triangles.size(), 256u);     // 32 segments x (2 + 2 + 2 + 1 + 1)
  EXPECT_NEAR(cup.meshData->upper().z(), 0.05, 1e-9);  // centred, as tall as the cup
  EXPECT_NEAR(cup.meshData->lower().z(), -0.05, 1e-9);
  EXPECT_NEAR(cup.meshData->upper().x(), cup.radius(), 1e-9);
  EXPECT_EQ(cup.on, "board3");
  EXPECT_EQ(s.objective.type, ObjectiveType::kCupHeight);
  EXPECT_EQ(s.objective.cup, "cup");
  EXPECT_EQ(s.objective.heightReward, 50);
}

TEST(LoadScene, Random100IsTheGeneratorsMix) {
  const Scene s = loadScene(shippedScene("random100"));
  EXPECT_EQ(s.objects.size(), 100u);
  EXPECT_EQ(s.objectsOfKind(ObjectKind::kCylinder).size(), 60u);
  EXPECT_EQ(s.objectsOfKind(ObjectKind::kBoard).size(), 40u);
  EXPECT_EQ(s.robotCoordinates(), 15);
}

TEST(LoadScene, FixtureRobotAndPlanner) {
  const Scene s = loadScene(fixture("valid"));
  ASSERT_EQ(s.robot.size(), 2u);
  const RobotLink& base = s.robot[0];
  EXPECT_EQ(base.parent, "world");
  EXPECT_EQ(base.joint, kin::JointType::kTrans3);
  EXPECT_EQ(base.origin.pos, Vec3(0.5, 0, 1.6));
  EXPECT_EQ(base.lower, Vec3(-1, -1, -0.8));
  EXPECT_EQ(base.upper, Vec3(1, 1, 0.6));
  const RobotLink& arm = s.robot[1];
  EXPECT_EQ(arm.joint, kin::JointType::kHinge);
  EXPECT_EQ(arm.axis, Vec3(0, 1, 0));
  EXPECT_EQ(arm.lower.size(), 0);
  ASSERT_EQ(arm.shapes.size(), 2u);
  EXPECT_EQ(arm.shapes[0].type, geom::ShapeType::kSphere);
  EXPECT_EQ(arm.shapes[0].size.x(), 0.05);
  EXPECT_EQ(arm.shapes[1].type, geom::ShapeType::kMesh);
  ASSERT_TRUE(arm.shapes[1].meshData);
  EXPECT_EQ(arm.shapes[1].meshData->triangles.size(), 4u);
  EXPECT_EQ(arm.shapes[1].local.pos, Vec3(0, 0, -0.2));
  EXPECT_EQ(s.planner.rollouts, 10);
  EXPECT_EQ(s.planner.seed, 3u);
  EXPECT_EQ(s.planner.threads, PlannerOptions().threads);  // not given: default
}

TEST(LoadScene, QuaternionsAreNormalizedAndYawIsAboutZ) {
  Scene s = parseVariant(24, "    position: [0.1, 0, 0.61]\n    quat: [2, 0, 0, 0]");
  EXPECT_EQ(s.findObject("board1")->pose.rot.coeffs(), Quat::Identity().coeffs());
  s = parseVariant(24,
                   "    position: [0.1, 0, 0.61]\n    quat: [0.7071067811865476, 0, 0, "
                   "0.7071067811865476]");
  EXPECT_TRUE((s.findObject("board1")->pose.rot * Vec3::UnitX()).isApprox(Vec3::UnitY()));
  s = parseVariant(24, "    position: [0.1, 0, 0.61]\n    yaw: 1.5707963267948966");
  EXPECT_TRUE((s.findObject("board1")->pose.rot * Vec3::UnitX()).isApprox(Vec3::UnitY()));
  const InputError e =
      variantError(24, "    position: [0.1, 0, 0.61]\n    yaw: 1\n    quat: [1, 0, 0, 0]");
  EXPECT_EQ(e.field(), "objects[1].quat");
  EXPECT_CONTAINS(e.message(), "either 'yaw' or 'quat', not both");
  EXPECT_EQ(variantError(24, "    position: [0.1, 0, 0.61]\n    quat: [0, 0, 0, 0]").message(),
            "the quaternion [w, x, y, z] must not be zero");
}

TEST(LoadScene, SupportToleranceIsOneMillimetre) {
  EXPECT_NO_THROW(parseVariant(19, "    position: [-0.3, 0.2, 0.7009]"));
  EXPECT_NO_THROW(parseVariant(19, "    position: [-0.3, 0.2, 0.6991]"));
  EXPECT_EQ(variantError(19, "    position: [-0.3, 0.2, 0.7011]").field(),
            "objects[0].position[2]");
  // A centre exactly on the table's edge is still over it.
  EXPECT_NO_THROW(parseVariant(19, "    position: [-0.5, 0.2, 0.7]"));
}

TEST(LoadScene, ObjectsOnRoundSupportersAreCheckedAgainstTheDisc) {
  // block1 onto cyl1 (top at 0.8): centre within the cylinder's radius, bottom on its top.
  std::string text = readFile(fixture("valid"));
  text = replaceLine(text, 29, "    position: [-0.27, 0.23, 0.85]");
  text = replaceLine(text, 30, "    on: cyl1");
  EXPECT_NO_THROW(parseScene(text, fixture("inline")));
  text = replaceLine(text, 29, "    position: [-0.26, 0.24, 0.85]");  // 0.057 m off the axis
  const InputError e = expectInputError([&] { parseScene(text, fixture("inline")); });
  EXPECT_CONTAINS(e.message(), "whose top face is a disc of radius 0.05");
}

TEST(LoadScene, NamesAreIdentifiersUniqueIgnoringCase) {
  InputError e = variantError(26, "  - name: Cyl1");
  EXPECT_EQ(e.field(), "objects[2].name");
  EXPECT_CONTAINS(e.message(), "duplicate name 'Cyl1'");
  e = variantError(26, "  - name: block 1");
  EXPECT_CONTAINS(e.message(), "starts with a letter and has only letters, digits, '_' and '-'");
  e = variantError(26, "  - name: world");
  EXPECT_EQ(e.message(), "'world' is reserved for the world frame");
  e = variantError(43, "    - name: table");  // a link named like a table
  EXPECT_EQ(e.field(), "robot.links[1].name");
}

TEST(LoadScene, ObjectiveFieldsBelongToTheirType) {
  InputError e = variantError(5, "  type: tower\n  height_reward: 3");
  EXPECT_EQ(e.field(), "objective.height_reward");
  EXPECT_CONTAINS(e.message(), "belongs to objective type cup_height");
  e = variantError(5, "  type: cup_height");  // the fixture has no cup
  EXPECT_EQ(e.field(), "objective.type");
  EXPECT_CONTAINS(e.message(), "needs a cup: the scene has 0 objects of kind cup");
  e = variantError(5, "  type: cup_height\n  cup: board1");
  EXPECT_EQ(e.field(), "objective.cup");
  EXPECT_EQ(e.message(), "'board1' is a board, not a cup");
  const Scene s = parseVariant(5, "  type: tower\n  spread_weight: 0.5\n  depth_reward: 7");
  EXPECT_EQ(s.objective.spreadWeight, 0.5);
  EXPECT_EQ(s.objective.depthReward, 7);
  EXPECT_EQ(s.objective.supportPrecision, 10);
  e = variantError(5, "  type: tower\n  support_precision: 0");
  EXPECT_EQ(e.field(), "objective.support_precision");
}

TEST(LoadScene, RobotParentsComeFirstAndLimitsAreOrdered) {
  std::string text = readFile(fixture("valid"));
  text = replaceLine(text, 34, "      parent: arm");  // base's parent is the next link
  InputError e = expectInputError([&] { parseScene(text, fixture("inline")); });
  EXPECT_EQ(e.field(), "robot.links[0].parent");
  EXPECT_CONTAINS(e.message(),
                  "link 'arm' is listed after this link: list each link after its parent");
  e = variantError(38, "        lower: [-1, 2, -0.8]");
  EXPECT_EQ(e.field(), "robot.links[0].limits.lower[1]");
  EXPECT_EQ(e.message(), "lower[1] = 2 exceeds upper[1] = 1");
  e = variantError(46, "      axis: [0, 0, 0]");
  EXPECT_EQ(e.field(), "robot.links[1].axis");
  e = variantError(45, "      joint: ball");  // a ball joint has no axis
  EXPECT_EQ(e.field(), "robot.links[1].axis");
  EXPECT_EQ(e.message(), "'axis' applies to hinge and prismatic joints only");
  e = variantError(34, "      parent: table");
  EXPECT_CONTAINS(e.message(), "'table' is a table or object, not a robot link");
}

TEST(LoadScene, EndEffectorDefaultsToTheLowestPointOfTheLastLink) {
  // The paper's robot: the bottom face of the gripper box, 0.17 m below the hand's joint.
  const Scene tower = loadScene(shippedScene("tower3"));
  EXPECT_TRUE(tower.endEffector.link.empty());
  const EndEffector e = tower.effector();
  EXPECT_EQ(e.link, "hand");
  EXPECT_NEAR(e.point.z(), -0.17, 1e-12);
  EXPECT_NEAR(e.point.head<2>().norm(), 0.0, 1e-12);
  // The fixture's last link: a sphere of radius 0.05 at the origin and a mesh 0.2 below.
  const Scene fx = loadScene(fixture("valid"));
  EXPECT_EQ(fx.effector().link, "arm");
  EXPECT_LT(fx.effector().point.z(), -0.2);
}

TEST(LoadScene, EndEffectorIsReadAndValidated) {
  const std::string text = readFile(fixture("valid"));
  const std::string with = replaceLine(text, 53,
                                       "          position: [0, 0, -0.2]\n  end_effector:\n    "
                                       "link: base\n    point: [0, 0, -0.05]");
  const Scene s = parseScene(with, fixture("inline"));
  EXPECT_EQ(s.endEffector.link, "base");
  EXPECT_EQ(s.effector().point, Vec3(0, 0, -0.05));
  EXPECT_TRUE(parseScene(writeScene(s, fixture("inline")), fixture("inline")) == s);
  InputError e = expectInputError([&] {
    parseScene(replaceLine(text, 53,
                           "          position: [0, 0, -0.2]\n  end_effector:\n    link: bse\n"
                           "    point: [0, 0, 0]"),
               fixture("inline"));
  });
  EXPECT_EQ(e.field(), "robot.end_effector.link");
  EXPECT_CONTAINS(e.message(), "no link named 'bse' (did you mean 'base'?)");
  e = expectInputError([&] {
    parseScene(replaceLine(text, 53,
                           "          position: [0, 0, -0.2]\n  end_effector:\n    link: arm\n"
                           "    point: [0, 0]"),
               fixture("inline"));
  });
  EXPECT_EQ(e.field(), "robot.end_effector.point");
  // The manipulation frame's orientation: a unit quaternion [w, x, y, z], written only when
  // not the identity, and read back equal.
  const Scene turned = parseScene(replaceLine(text, 53,
                                              "          position: [0, 0, -0.2]\n  end_effector:\n"
                                              "    link: arm\n    point: [0, 0, 0.01]\n"
                                              "    quat: [0, 1, 0, 0]"),
                                  fixture("inline"));
  EXPECT_TRUE(turned.endEffector.rotation.isApprox(Quat(0, 1, 0, 0)));
  const std::string written = writeScene(turned, fixture("inline"));
  EXPECT_CONTAINS(written, "    quat: [0, 1, 0, 0]");
  EXPECT_TRUE(parseScene(written, fixture("inline")) == turned);
  EXPECT_FALSE(parseScene(written, fixture("inline")) == s);
  EXPECT_EQ(writeScene(s, fixture("inline")).find("    quat:"), std::string::npos);
  e = expectInputError([&] {
    parseScene(replaceLine(text, 53,
                           "          position: [0, 0, -0.2]\n  end_effector:\n    link: arm\n"
                           "    point: [0, 0, 0]\n    quat: [0, 0, 0, 0]"),
               fixture("inline"));
  });
  EXPECT_CONTAINS(e.message(), "must not be zero");
}

// reach7.yaml: a motion scene without objects, with an obstacle fixed in the world, and the
// 7-link chain of hinge joints turned by 45 degrees about z against each other.
TEST(LoadScene, Reach7HasAnObstacleAndNoObjects) {
  const Scene s = loadScene(shippedScene("reach7"));
  EXPECT_TRUE(s.objects.empty());
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].shape.type, geom::ShapeType::kSphere);
  EXPECT_EQ(s.obstacles[0].shape.size.x(), 0.5);
  EXPECT_EQ(s.obstacles[0].shape.local.pos, Vec3(1, -1.5, 0.8));
  EXPECT_EQ(s.robotCoordinates(), 7);
  EXPECT_EQ(s.effector().link, "link7");
  EXPECT_EQ(s.effector().point, Vec3(0, 0, 0.5));
  const kin::Model m = buildKinematics(s);
  const int obstacle = m.findFrame("obstacle");
  ASSERT_GE(obstacle, 0);
  EXPECT_EQ(m.frame(obstacle).parent, -1);
  EXPECT_TRUE(m.frame(obstacle).origin.isApprox(s.obstacles[0].shape.local));
  EXPECT_TRUE(m.frame(m.findFrame("link3"))
                  .origin.rot.isApprox(Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()))));
  EXPECT_TRUE(parseScene(writeScene(s, fixture("inline")), fixture("inline")) == s);
  EXPECT_CONTAINS(writeScene(s), "\nobjects: []\n");
}

TEST(LoadScene, ObstaclesAreValidatedWithTheirField) {
  const std::string text = readFile(fixture("valid"));
  auto withObstacle = [&](const std::string& entry) { return text + "obstacles:\n" + entry; };
  const Scene s = parseScene(
      withObstacle("  - name: rock\n    type: capsule\n    radius: 0.1\n    length: 0.3\n"
                   "    position: [1, 2, 3]\n    yaw: 0.5\n"),
      fixture("inline"));
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].shape.size, Vec3(0.1, 0.3, 0));
  InputError e = expectInputError([&] {
    parseScene(withObstacle("  - name: rock\n    type: sphere\n    radius: -1\n"
                            "    position: [1, 2, 3]\n"),
               fixture("inline"));
  });
  EXPECT_EQ(e.field(), "obstacles[0].radius");
  EXPECT_EQ(e.line(), 60);
  EXPECT_CONTAINS(e.message(), "radius must be a positive number of metres");
  e = expectInputError([&] {
    parseScene(withObstacle("  - name: rock\n    type: sphere\n    radius: 1\n"),
               fixture("inline"));
  });
  EXPECT_EQ(e.field(), "obstacles[0].position");
  EXPECT_CONTAINS(e.message(), "missing required field 'position'");
  e = expectInputError([&] {
    parseScene(withObstacle("  - name: site\n    type: sphere\n    radius: 1\n"
                            "    position: [1, 2, 3]\n"),
               fixture("inline"));
  });
  EXPECT_EQ(e.field(), "obstacles[0].name");
  EXPECT_CONTAINS(e.message(), "duplicate name 'site'");
  e = expectInputError([&] {
    parseScene(withObstacle("  - name: rock\n    type: sphere\n    radius: 1\n"
                            "    position: [1, 2, 3]\n    on: site\n"),
               fixture("inline"));
  });
  EXPECT_EQ(e.field(), "obstacles[0].on");
  EXPECT_CONTAINS(e.message(), "unknown field 'on'");
}

TEST(LoadScene, PlannerOptionsAreValidated) {
  EXPECT_EQ(variantError(55, "  rollouts: 2.5").message(),
            "expected a positive integer, got '2.5'");
  EXPECT_EQ(variantError(56, "  seed: -1").message(), "expected a non-negative integer, got '-1'");
  EXPECT_EQ(variantError(56, "  threads: 0").message(), "expected an integer in 1..256, got '0'");
  EXPECT_EQ(variantError(56, "  seconds: 0").field(), "planner.seconds");
  EXPECT_EQ(variantError(56, "  max_depth: -3").field(), "planner.max_depth");
  const Scene s = parseVariant(56, "  seed: 18446744073709551615\n  seconds: 2.5\n  max_depth: 40");
  EXPECT_EQ(s.planner.seed, 18446744073709551615ull);
  EXPECT_EQ(s.planner.seconds, 2.5);
  EXPECT_EQ(s.planner.maxDepth, 40);
}

// The scene's motion settings (level 3's approach rule): read, written back only when not the
// defaults, validated by field.
TEST(LoadScene, MotionSettingsAreReadWrittenAndValidated) {
  const std::string text = readFile(fixture("valid"));
  const Scene plain = parseScene(text, fixture("inline"));
  EXPECT_EQ(plain.motion, MotionSettings());
  EXPECT_EQ(writeScene(plain).find("motion:"), std::string::npos);
  const Scene s = parseScene(
      text + "motion:\n  approach_slices: 4\n  approach_height: 0.08\n  approach_lateral: 0.001\n",
      fixture("inline"));
  EXPECT_EQ(s.motion.approachSlices, 4);
  EXPECT_EQ(s.motion.approachHeight, 0.08);
  EXPECT_EQ(s.motion.approachLateral, 0.001);
  EXPECT_EQ(parseScene(writeScene(s), fixture("inline")), s);
  InputError e = expectInputError(
      [&] { parseScene(text + "motion:\n  approach_slices: 9\n", fixture("inline")); });
  EXPECT_EQ(e.field(), "motion.approach_slices");
  EXPECT_CONTAINS(e.message(), "expected an integer in 0..8");
  e = expectInputError(
      [&] { parseScene(text + "motion:\n  approach_lateral: 0\n", fixture("inline")); });
  EXPECT_EQ(e.field(), "motion.approach_lateral");
  EXPECT_CONTAINS(e.message(), "(0, 0.1]");
  e = expectInputError(
      [&] { parseScene(text + "motion:\n  approach_heigth: 0.1\n", fixture("inline")); });
  EXPECT_CONTAINS(e.message(), "approach_height");
}

// robot.disabled_collisions (an SRDF's disable_collisions): written back, its names checked,
// and the pair is among the robot pairs that levels 2 and 3 and the start check do not count.
TEST(LoadScene, DisabledCollisionsAreKeptCheckedAndNotCounted) {
  Scene s = parseScene(readFile(fixture("valid")), fixture("inline"));
  ASSERT_GE(s.robot.size(), 2u);
  s.disabledCollisions = {{"arm", "base"}};
  const std::string text = writeScene(s);
  EXPECT_CONTAINS(text, "  disabled_collisions:\n    - [arm, base]\n");
  const Scene back = parseScene(text, fixture("inline"));
  EXPECT_EQ(back, s);
  const kin::Model model = buildKinematics(back);
  const int arm = model.findFrame("arm"), base = model.findFrame("base");
  const std::vector<std::pair<int, int>> pairs = robotPairsNotCounted(back, model, {base, arm});
  EXPECT_NE(
      std::find(pairs.begin(), pairs.end(), std::pair{std::min(arm, base), std::max(arm, base)}),
      pairs.end());
  s.disabledCollisions = {{"arm", "bsae"}};
  InputError e = expectInputError([&] { validateScene(s); });
  EXPECT_EQ(e.field(), "robot.disabled_collisions[0]");
  EXPECT_CONTAINS(e.message(), "no link named 'bsae' (did you mean 'base'?)");
  s.disabledCollisions = {{"arm", "arm"}};
  e = expectInputError([&] { validateScene(s); });
  EXPECT_CONTAINS(e.message(), "paired with itself");
}

TEST(LoadScene, ABoardIsThin) {
  const InputError e = variantError(23, "    size: [0.3, 0.4, 0.35]");
  EXPECT_EQ(e.field(), "objects[1].size[2]");
  EXPECT_CONTAINS(e.message(), "a board lies flat");
}

TEST(LoadScene, TopLevelMistakes) {
  InputError e = expectInputError([] { parseScene("- a\n- b\n", fixture("inline")); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_CONTAINS(e.message(), "expected a map with the fields name, domain");
  e = expectInputError([] { parseScene("name: x\n", fixture("inline")); });
  EXPECT_EQ(e.field(), "domain");
  EXPECT_CONTAINS(e.message(), "missing required field 'domain'");
  e = variantError(6, "table:");
  EXPECT_EQ(e.field(), "table");
  EXPECT_CONTAINS(e.message(), "unknown field 'table' (did you mean 'tables'?)");
}

TEST(ValidateScene, ReportsTheFieldWithoutAFilePosition) {
  Scene s = loadScene(fixture("valid"));
  EXPECT_NO_THROW(validateScene(s));
  s.objects[0].size.x() = -1;
  const InputError e = expectInputError([&] { validateScene(s); });
  EXPECT_EQ(e.file(), "");
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.field(), "objects[0].radius");
  EXPECT_EQ(std::string(e.what()),
            "'objects[0].radius': radius must be a positive number of metres, got -1");
}

// A scene built in code is checked by the planner block's one rule set
// (PlannerOptions::IsValid), reported under the key the file would have.
TEST(ValidateScene, PlannerOptionsAreCheckedByTheirOneRuleSet) {
  Scene s = loadScene(fixture("valid"));
  s.planner.threads = 257;
  InputError e = expectInputError([&] { validateScene(s); });
  EXPECT_EQ(std::string(e.what()), "'planner.threads': must be an integer in 1..256");
  s.planner = PlannerOptions();
  s.planner.maxDepth = 0;
  e = expectInputError([&] { validateScene(s); });
  EXPECT_EQ(std::string(e.what()), "'planner.max_depth': must be a positive integer");
  std::string why, field;
  s.planner = PlannerOptions();
  s.planner.seconds = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(s.planner.IsValid(&why, &field));
  EXPECT_EQ(field, "seconds");
  EXPECT_EQ(why, "must be a positive number of seconds");
}

}  // namespace
}  // namespace lgp::scene

namespace lgp::scene {
namespace {

std::string blockName(int i) {
  std::string s = "b";  // appended: "b" + std::to_string(i) trips GCC 12's false -Wrestrict
  return s += std::to_string(i);
}

// A stack of n blocks, each on the one before, listed top first.
Scene stack(int n) {
  Scene s = loadScene(test::fixture("valid"));
  s.objects.clear();
  for (int i = n - 1; i >= 0; --i) {
    Object o;
    o.name = blockName(i);
    o.size = Vec3(0.05, 0.05, 0.1);
    o.pose.pos = Vec3(0, 0, 0.6 + 0.05 + 0.1 * i);
    o.on = i == 0 ? "table" : blockName(i - 1);
    s.objects.push_back(o);
  }
  return s;
}

TEST(ValidateScene, DeepStacksAreCheckedInLinearTime) {
  Scene s = stack(1000);
  Stopwatch clock;
  EXPECT_NO_THROW(validateScene(s));
  const kin::Model m = buildKinematics(s);
  EXPECT_LT(clock.seconds(), 1.0);
  EXPECT_EQ(m.frame(m.findFrame("b999")).parent, m.findFrame("b998"));
  EXPECT_LT(m.findFrame("b0"), m.findFrame("b999"));
  // b0 on b2 closes the cycle b0 -> b2 -> b1 -> b0; reported at its first member in the list.
  s.objects[999].on = "b2";
  const InputError e = test::expectInputError([&] { validateScene(s); });
  EXPECT_EQ(e.field(), "objects[997].on");
  EXPECT_EQ(e.message(),
            "the 'on' relation has a cycle (b2 -> b1 -> b0 -> b2): every chain of supports must "
            "end on a table");
}

}  // namespace
}  // namespace lgp::scene
