// A scene's robot from a URDF file (robot: {urdf: ...}): its base pose, MoveIt-style joint_limits,
// the start posture (robot.start, also for links written in the scene), forward kinematics of
// the scene's model, the round trip through writeScene, and the errors of each field.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "lgp/kin/data.hpp"
#include "lgp/scene/overlap.hpp"
#include "lgp/scene/scene.hpp"
#include "scene_test_util.hpp"

namespace lgp::scene {
namespace {

using test::expectInputError;
using test::fixture;
using test::replaceLine;
using test::sourcePath;

std::string urdfScene(const std::string& name) {
  return sourcePath("tests/data/urdf/" + name + ".yaml");
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const RobotLink& linkNamed(const Scene& s, const std::string& name) {
  for (const RobotLink& l : s.robot)
    if (l.name == name) return l;
  ADD_FAILURE() << "no link " << name;
  return s.robot.front();
}

TEST(UrdfScene, LoadsTheRobotWithItsLimitsAndStart) {
  const Scene s = loadScene(urdfScene("all_joints"));
  EXPECT_EQ(s.urdf.file, sourcePath("tests/data/urdf/all_joints.urdf"));
  EXPECT_TRUE(s.urdf.basePose.isApprox(Pose::fromXYZYaw(Vec3(0.5, 0, 1.5), 0.25), 1e-15));
  ASSERT_EQ(s.robot.size(), 10u);
  EXPECT_TRUE(s.robot[0].origin.isApprox(s.urdf.basePose, 1e-15));  // the root link at base_pose
  EXPECT_EQ(s.robotCoordinates(), 16);
  // joint_limits: acceleration added, an upper limit and a velocity replaced, position limits
  // added to a continuous joint; the URDF's other values stay.
  const RobotLink& rev = linkNamed(s, "link1");
  EXPECT_EQ(rev.maxAcceleration, VecX::Constant(1, 4));
  EXPECT_EQ(rev.maxVelocity, VecX::Constant(1, 2));
  EXPECT_EQ(rev.upper, VecX::Constant(1, 1.5));
  const RobotLink& pri = linkNamed(s, "link3");
  EXPECT_EQ(pri.lower, VecX::Constant(1, -0.1));
  EXPECT_EQ(pri.upper, VecX::Constant(1, 0.15));
  EXPECT_EQ(pri.maxVelocity, VecX::Constant(1, 0.4));
  EXPECT_EQ(pri.maxEffort, VecX::Constant(1, 100));
  EXPECT_EQ(linkNamed(s, "link2").lower, VecX::Constant(1, -3));
  ASSERT_EQ(s.urdf.jointLimits.size(), 3u);
  EXPECT_EQ(s.urdf.jointLimits[1].joint, "j_pri");
  EXPECT_EQ(s.urdf.jointLimits[1].lower.size(), 0);  // not given: the URDF's
  // The kinematic model keeps them for level 3.
  const kin::Model m = buildKinematics(s);
  const kin::Joint& j = m.frame(m.findFrame("link1")).joint;
  EXPECT_EQ(j.maxAcceleration, VecX::Constant(1, 4));
  EXPECT_EQ(m.velocityLimits()[2], 0.4);
  // start: by joint name, neutral where not given, in q's layout.
  VecX expected = VecX::Zero(16);
  expected[0] = 0.3;                                // j_rev
  expected[2] = 0.05;                               // j_pri
  expected.segment(3, 7) << 0, 0, 0.1, 1, 0, 0, 0;  // j_float
  EXPECT_EQ(s.startConfiguration(), expected);
  EXPECT_EQ(s.effector().link, "tool");
}

// The scene's model at a non-zero configuration, against the hand computation of urdf_test.cpp
// (the chain base - link1 - link2 - link3 - tool) turned by the scene's base_pose: yaw 0.25 about
// z at (0.5, 0, 1.5). At q1 = pi/2 - 0.5, q2 = pi/6, q3 = 0.1 the tool is at (0, y, z) in the base
// frame, y = 0.1 cos(pi/6) + 0.2 sin(pi/6) = 0.1866025, z = 0.3 - 0.1 sin(pi/6) + 0.2 cos(pi/6)
// = 0.4232051, so at (0.5 - y sin 0.25, y cos 0.25, 1.5 + z) in the world.
TEST(UrdfScene, ForwardKinematicsOfTheScenesModelMatchesTheHandComputation) {
  const Scene s = loadScene(urdfScene("all_joints"));
  const kin::Model m = buildKinematics(s);
  ASSERT_EQ(m.nq(), 16);  // tables and objects have no coordinates
  VecX q = s.startConfiguration();
  q[0] = M_PI / 2 - 0.5;
  q[1] = M_PI / 6;
  q[2] = 0.1;
  kin::Data d(m);
  kin::forward(m, d, q);
  const double y = 0.1 * std::cos(M_PI / 6) + 0.2 * std::sin(M_PI / 6);
  const double z = 0.3 - 0.1 * std::sin(M_PI / 6) + 0.2 * std::cos(M_PI / 6);
  EXPECT_NEAR(y, 0.1866025, 1e-7);
  EXPECT_NEAR(z, 0.4232051, 1e-7);
  const Pose tool = d.pose[static_cast<size_t>(m.findFrame("tool"))];
  EXPECT_LT((tool.pos - Vec3(0.5 - y * std::sin(0.25), y * std::cos(0.25), 1.5 + z)).norm(), 1e-12);
  // Its z axis: Rz(0.25 + pi/2) Ry(2 pi/3) z = Rz(0.25 + pi/2) (sin 2pi/3, 0, cos 2pi/3).
  const double a = 0.25 + M_PI / 2;
  const Vec3 zAxis(std::cos(a) * std::sin(2 * M_PI / 3), std::sin(a) * std::sin(2 * M_PI / 3),
                   std::cos(2 * M_PI / 3));
  EXPECT_LT((tool.rot * Vec3::UnitZ() - zAxis).norm(), 1e-12);
  // The grasp point of the end effector, 2 cm along the tool's z.
  const EndEffector e = s.effector();
  EXPECT_LT((tool * e.point - (tool.pos + 0.02 * zAxis)).norm(), 1e-12);
}

TEST(UrdfScene, WritesTheUrdfReferenceAndReadsBackEqual) {
  for (const char* name : {"all_joints", "gripper"}) {
    const std::string path = urdfScene(name);
    const Scene s = loadScene(path);
    const std::string text = writeScene(s, path);
    EXPECT_EQ(text.find("links:"), std::string::npos) << text;
    const Scene back = parseScene(text, path);
    EXPECT_TRUE(back == s) << text;
    EXPECT_EQ(writeScene(back, path), text);
  }
  const Scene s = loadScene(urdfScene("all_joints"));
  const std::string text = writeScene(s, urdfScene("all_joints"));
  EXPECT_CONTAINS(text,
                  "robot:\n  urdf: all_joints.urdf\n  base_pose:\n    position: [0.5, 0, 1.5]\n"
                  "    yaw: 0.25\n  end_effector:\n    link: tool\n    point: [0, 0, 0.02]\n"
                  "  joint_limits:\n    j_rev:\n      acceleration: 4\n    j_pri:\n"
                  "      upper: 0.15\n      velocity: 0.4\n    j_cont:\n      lower: -3\n"
                  "      upper: 3\n  start:\n    j_rev: 0.3\n    j_pri: 0.05\n"
                  "    j_float: [0, 0, 0.1, 1, 0, 0, 0]\nplanner:\n");
  // Relative to where the text goes, as meshes and the domain are.
  const std::string elsewhere = fixture("copy");
  const std::string moved = writeScene(s, elsewhere);
  EXPECT_CONTAINS(moved, "\n  urdf: ../urdf/all_joints.urdf\n");
  EXPECT_TRUE(parseScene(moved, elsewhere) == s);
  // The reference is part of the scene's value.
  Scene t = s;
  t.urdf.basePose.pos.z() = 1.6;
  EXPECT_FALSE(t == s);
  t = s;
  t.urdf.jointLimits[0].acceleration[0] = 5;
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[1].start[0] = 0.2;
  EXPECT_FALSE(t == s);
}

// The fields of the robot: a copy of all_joints.yaml with line n replaced.
std::string variant(int n, const std::string& line) {
  return replaceLine(readFile(urdfScene("all_joints")), n, line);
}

struct SceneCase {
  const char* name;  // the test's name
  int line;          // the line of all_joints.yaml replaced
  const char* text;  // by this
  int errorLine, errorColumn;
  const char* field;
  const char* message;  // a part of the message
};

void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name; }

class BadUrdfScene : public ::testing::TestWithParam<SceneCase> {};

TEST_P(BadUrdfScene, NamesFileLineFieldAndWhatWasExpected) {
  const SceneCase& c = GetParam();
  const std::string path = urdfScene("all_joints");
  const InputError e = expectInputError([&] { parseScene(variant(c.line, c.text), path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), c.errorLine);
  EXPECT_EQ(e.column(), c.errorColumn);
  EXPECT_EQ(e.field(), c.field);
  EXPECT_CONTAINS(e.message(), c.message);
}

const SceneCase kSceneCases[] = {
    // The start outside the joint's limits, the URDF's or the scene's.
    {"start_outside_urdf_limits", 39, "    j_rev: 2", 39, 12, "robot.start.j_rev",
     "link 'link1' (joint 'j_rev') of all_joints.urdf: the start value 2 lies outside the "
     "joint's limits [-1.5, 1.5]"},
    {"start_outside_scene_limits", 40, "    j_pri: 0.18", 40, 12, "robot.start.j_pri",
     "the start value 0.18 lies outside the joint's limits [-0.1, 0.15]"},
    {"start_unknown_joint", 39, "    j_revv: 0.3", 39, 5, "robot.start.j_revv",
     "no joint named 'j_revv' in "},
    {"start_fixed_joint", 39, "    j_fixed: 0.3", 39, 5, "robot.start.j_fixed",
     "joint 'j_fixed' is fixed in the robot (a fixed joint, or a mimic joint, which is fixed at "
     "its offset): it has no coordinates"},
    {"start_mimic_joint", 39, "    j_mimic: 0.3", 39, 5, "robot.start.j_mimic",
     "joint 'j_mimic' is fixed"},
    {"start_wrong_length", 41, "    j_float: [0, 0, 0.1]", 41, 14, "robot.start.j_float",
     "expected a list of 7 numbers (the free joint's coordinates: x, y, z, then a quaternion), "
     "got 3 numbers"},
    // joint_limits by URDF joint name, MoveIt style.
    {"zero_acceleration", 31, "      acceleration: 0", 31, 21,
     "robot.joint_limits.j_rev.acceleration",
     "an acceleration limit must be a number in (0, 1e6], got 0"},
    {"override_lower_above_upper", 31, "      lower: 2", 31, 14, "robot.joint_limits.j_rev.lower",
     "lower[0] = 2 exceeds upper[0] = 1.5"},
    {"misspelled_limit", 31, "      lowr: 2", 31, 7, "robot.joint_limits.j_rev.lowr",
     "unknown field 'lowr' (did you mean 'lower'?); known fields here: lower, upper, velocity, "
     "acceleration, effort"},
    {"limits_unknown_joint", 30, "    j_rve:", 30, 5, "robot.joint_limits.j_rve",
     "no joint named 'j_rve' in "},
    {"lower_without_upper", 37, "      velocity: 3", 36, 14, "robot.joint_limits.j_cont.lower",
     "joint 'j_cont' has no position limits in the URDF: give 'lower' and 'upper' together"},
    // The robot's fields.
    {"misspelled_robot_field", 23, "  base_pos:", 23, 3, "robot.base_pos",
     "unknown field 'base_pos' (did you mean 'base_pose'?); known fields here: links, urdf, "
     "base_pose, end_effector, joint_limits, start"},
    {"missing_urdf", 22, "  urdf: all_joint.urdf", 22, 9, "robot.urdf", "the URDF file '"},
    {"links_and_urdf", 22, "  urdf: all_joints.urdf\n  links: []", 22, 9, "robot.urdf",
     "give either 'links' (the chain written here) or 'urdf' (a robot from a URDF file), not "
     "both"},
    {"unknown_effector_link", 27, "    link: tol", 27, 11, "robot.end_effector.link",
     "no link named 'tol' (did you mean"},
    // A URDF link whose name a table of the scene has.
    {"link_name_taken", 10, "  - name: Link1", 22, 9, "robot.urdf.link1.name",
     "link 'link1' (joint 'j_rev') of all_joints.urdf: duplicate name 'link1': tables[1].name at "
     "line 10 has it already"},
};

INSTANTIATE_TEST_SUITE_P(Fields, BadUrdfScene, ::testing::ValuesIn(kSceneCases),
                         [](const ::testing::TestParamInfo<SceneCase>& i) { return i.param.name; });

TEST(UrdfScene, AStartThatTheLimitsExcludeMustBeGiven) {
  // Limits that leave out 0 (a Panda's fourth joint) and no start for the joint: the message
  // says what to write.
  std::string text = variant(31, "      lower: 0.5\n      upper: 1");
  text = replaceLine(text, 40, "    # none for j_rev");  // the lines moved down by one
  const std::string path = urdfScene("all_joints");
  const InputError e = expectInputError([&] { parseScene(text, path); });
  EXPECT_EQ(e.field(), "robot.start");
  EXPECT_GT(e.line(), 39);
  EXPECT_EQ(e.message(),
            "link 'link1' (joint 'j_rev') of all_joints.urdf: the limits [0.5, 1] exclude its "
            "start value 0 (the joint's neutral value: robot.start gives none for it); give one, "
            "e.g. start: {j_rev: 0.75}");
  EXPECT_NO_THROW(parseScene(replaceLine(text, 40, "    j_rev: 0.75"), path));
}

TEST(UrdfScene, ABadUrdfIsReportedAtItsOwnLine) {
  const std::string path = urdfScene("all_joints");
  const InputError e = expectInputError(
      [&] { parseScene(variant(22, "  urdf: bad/lower_above_upper.urdf"), path); });
  EXPECT_EQ(e.file(), sourcePath("tests/data/urdf/bad/lower_above_upper.urdf"));
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(e.message(), "joint 'j2': <limit> lower 1.2 > upper 0.5");
}

// robot.start for links written in the scene: keyed by link name.
TEST(UrdfScene, LinksWrittenInTheSceneTakeAStartByLinkName) {
  const std::string path = fixture("valid");
  const std::string base = readFile(path);
  const std::string withStart =
      replaceLine(base, 54, "  start:\n    base: [-0.2, 0.1, 0.3]\n    arm: 0.5\nplanner:");
  const Scene s = parseScene(withStart, path);
  VecX expected(4);
  expected << -0.2, 0.1, 0.3, 0.5;
  EXPECT_EQ(s.startConfiguration(), expected);
  const std::string text = writeScene(s, path);
  EXPECT_CONTAINS(text, "\n  start:\n    base: [-0.2, 0.1, 0.3]\n    arm: 0.5\nplanner:\n");
  EXPECT_TRUE(parseScene(text, path) == s);
  // Without one: neutral, as kin::Model has it.
  const Scene plain = loadScene(path);
  EXPECT_EQ(plain.startConfiguration(), buildKinematics(plain).neutralConfiguration());

  const InputError outside = expectInputError(
      [&] { parseScene(replaceLine(base, 54, "  start:\n    base: [-2, 0, 0]\nplanner:"), path); });
  EXPECT_EQ(outside.field(), "robot.start.base[0]");
  EXPECT_EQ(outside.line(), 55);
  EXPECT_CONTAINS(outside.message(),
                  "the start value -2 of coordinate 0 lies outside the joint's limits [-1, 1]");
  // A start that puts the arm into the board is a start overlap.
  const InputError into = expectInputError([&] {
    parseScene(replaceLine(base, 54, "  start:\n    base: [-0.5, 0, -0.8]\nplanner:"), path);
  });
  EXPECT_EQ(into.field(), "robot.links[1]");
  EXPECT_CONTAINS(into.message(), "link 'arm' overlaps");
  EXPECT_CONTAINS(into.message(),
                  "in the robot's start posture (robot.start, where levels 2 and 3 "
                  "begin)");
  // The URDF form's fields do not apply.
  const InputError basePose = expectInputError([&] {
    parseScene(replaceLine(base, 54, "  base_pose: {position: [0, 0, 1]}\nplanner:"), path);
  });
  EXPECT_EQ(basePose.field(), "robot.base_pose");
  EXPECT_CONTAINS(basePose.message(), "'base_pose' does not apply here");
  const InputError unknown = expectInputError(
      [&] { parseScene(replaceLine(base, 54, "  start:\n    bse: [0, 0, 0]\nplanner:"), path); });
  EXPECT_EQ(unknown.message(), "no link named 'bse' (did you mean 'base'?)");
}

// Which robot links may touch: a link and its parent at the joint, links fixed to each other (one
// rigid body: a Panda's hand on link8 on link7), and across shapeless links (one joint).
TEST(RobotPairsThatTouch, RigidBodiesAndShapelessLinksInBetween) {
  kin::Model m;
  auto add = [&](const char* name, int parent, kin::JointType joint, bool shape) {
    kin::Frame f;
    f.name = name;
    f.parent = parent;
    f.joint.type = joint;
    if (shape) f.shapes.push_back({geom::Shape::sphere(0.1), Pose()});
    return m.addFrame(std::move(f));
  };
  const int table = add("table", -1, kin::JointType::kFixed, true);
  const int a = add("a", -1, kin::JointType::kHinge, true);
  const int b = add("b", a, kin::JointType::kFixed, true);   // one body with a
  const int c = add("c", b, kin::JointType::kHinge, false);  // shapeless
  const int d = add("d", c, kin::JointType::kHinge, true);   // touches a-b across c
  const int e = add("e", d, kin::JointType::kHinge, true);   // touches d only
  const std::vector<std::pair<int, int>> pairs = robotPairsThatTouch(m, {e, d, c, b, a});
  EXPECT_EQ(pairs,
            (std::vector<std::pair<int, int>>{{a, b}, {a, c}, {a, d}, {b, c}, {b, d}, {d, e}}));
  EXPECT_EQ(table, 0);  // not a robot frame: in no pair
}

}  // namespace
}  // namespace lgp::scene
