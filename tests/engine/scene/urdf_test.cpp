// URDF files into robot links (scene/urdf.hpp): the joint mapping, limits, geometry, meshes found
// by package://, relative and file:// names, forward kinematics against poses computed by hand,
// and bad files, each reported with the file, the line and the element.
#include "lgp/scene/urdf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "lgp/kin/data.hpp"
#include "lgp/scene/limits.hpp"
#include "scene_test_util.hpp"

namespace lgp::scene {
namespace {

using test::expectInputError;
using test::sourcePath;

std::string urdfFixture(const std::string& rel) { return sourcePath("tests/data/urdf/" + rel); }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const RobotLink& linkNamed(const std::vector<RobotLink>& links, const std::string& name) {
  for (const RobotLink& l : links)
    if (l.name == name) return l;
  ADD_FAILURE() << "no link " << name;
  return links.front();
}

// A model of the links alone (as buildKinematics adds them after tables and objects).
kin::Model modelOf(const std::vector<RobotLink>& links) {
  Scene s;
  s.robot = links;
  return buildKinematics(s);
}

TEST(Urdf, EveryJointTypeMapsToItsRobotLink) {
  const std::vector<RobotLink> links = loadUrdf(urdfFixture("all_joints.urdf"));
  // The file's joint order, each link after its parent; planar about x adds wall_slider_plane.
  std::vector<std::string> names;
  for (const RobotLink& l : links) names.push_back(l.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"base", "link1", "link2", "link3", "tool", "free_body",
                                      "slider", "wall_slider_plane", "wall_slider", "follower"}));
  const RobotLink& base = links[0];
  EXPECT_EQ(base.parent, "world");
  EXPECT_EQ(base.joint, kin::JointType::kFixed);
  EXPECT_EQ(base.jointName, "");

  const RobotLink& rev = linkNamed(links, "link1");
  EXPECT_EQ(rev.jointName, "j_rev");
  EXPECT_EQ(rev.parent, "base");
  EXPECT_EQ(rev.joint, kin::JointType::kHinge);
  EXPECT_EQ(rev.axis, Vec3::UnitZ());
  EXPECT_EQ(rev.lower, VecX::Constant(1, -1.5));
  EXPECT_EQ(rev.upper, VecX::Constant(1, 1.5));
  EXPECT_EQ(rev.maxVelocity, VecX::Constant(1, 2));
  EXPECT_EQ(rev.maxEffort, VecX::Constant(1, 50));
  EXPECT_EQ(rev.maxAcceleration.size(), 0);  // URDF has none
  EXPECT_TRUE(rev.origin.isApprox(Pose::fromXYZYaw(Vec3(0, 0, 0.1), 0.5), 1e-15));

  const RobotLink& cont = linkNamed(links, "link2");
  EXPECT_EQ(cont.joint, kin::JointType::kHinge);
  EXPECT_EQ(cont.lower.size(), 0);  // continuous: no position limits
  EXPECT_EQ(cont.maxVelocity, VecX::Constant(1, 3));
  EXPECT_EQ(cont.maxEffort, VecX::Constant(1, 10));
  EXPECT_EQ(cont.axis, Vec3::UnitY());

  const RobotLink& pri = linkNamed(links, "link3");
  EXPECT_EQ(pri.joint, kin::JointType::kPrismatic);
  EXPECT_EQ(pri.axis, Vec3::UnitX());
  EXPECT_EQ(pri.lower, VecX::Constant(1, -0.1));
  EXPECT_EQ(pri.upper, VecX::Constant(1, 0.2));

  EXPECT_EQ(linkNamed(links, "tool").joint, kin::JointType::kFixed);
  EXPECT_EQ(linkNamed(links, "tool").jointName, "j_fixed");
  EXPECT_EQ(linkNamed(links, "free_body").joint, kin::JointType::kFree);
  EXPECT_EQ(linkNamed(links, "slider").joint, kin::JointType::kTransXYPhi);
  // Planar about x: the extra link carries the joint, the child is fixed on it.
  const RobotLink& plane = linkNamed(links, "wall_slider_plane");
  EXPECT_EQ(plane.joint, kin::JointType::kTransXYPhi);
  EXPECT_EQ(plane.jointName, "j_planar_x");
  EXPECT_EQ(linkNamed(links, "wall_slider").parent, "wall_slider_plane");
  EXPECT_EQ(linkNamed(links, "wall_slider").joint, kin::JointType::kFixed);
  // Mimic: fixed at its offset (no coupling in kin::Model); the joint's name is kept.
  const RobotLink& follower = linkNamed(links, "follower");
  EXPECT_EQ(follower.joint, kin::JointType::kFixed);
  EXPECT_EQ(follower.jointName, "j_mimic");
  EXPECT_TRUE(follower.origin.isApprox(Pose::fromXYZYaw(Vec3(0, -0.5, 0), 0.25), 1e-15));

  // 1 + 1 + 1 + 7 + 3 + 3 coordinates.
  EXPECT_EQ(modelOf(links).nq(), 16);
}

TEST(Urdf, CollisionsBecomeShapesAndVisualsKeepTheirColour) {
  const std::vector<RobotLink> links = loadUrdf(urdfFixture("all_joints.urdf"));
  const RobotLink& base = linkNamed(links, "base");
  ASSERT_EQ(base.shapes.size(), 1u);
  EXPECT_EQ(base.shapes[0].type, geom::ShapeType::kBox);
  EXPECT_EQ(base.shapes[0].size, Vec3(0.2, 0.2, 0.1));  // full extents, as ours
  ASSERT_EQ(base.visuals.size(), 1u);
  EXPECT_EQ(base.visuals[0].rgba, Vec4(0.5, 0.5, 0.5, 1));  // the robot's material "grey"
  const LinkShape& cyl = linkNamed(links, "link1").shapes.at(0);
  EXPECT_EQ(cyl.type, geom::ShapeType::kCylinder);
  EXPECT_EQ(cyl.size, Vec3(0.03, 0.2, 0));  // radius, length: along local z in both
  EXPECT_EQ(cyl.local.pos, Vec3(0, 0, 0.1));
  const LinkShape& sphere = linkNamed(links, "link2").shapes.at(0);
  EXPECT_EQ(sphere.type, geom::ShapeType::kSphere);
  EXPECT_EQ(sphere.size.x(), 0.04);
  const LinkShape& box = linkNamed(links, "link3").shapes.at(0);
  EXPECT_TRUE(box.local.isApprox(Pose::fromXYZYaw(Vec3(0, 0, 0.025), 0.3), 1e-15));
  // The tool has a visual (an inline material) and no collision geometry.
  const RobotLink& tool = linkNamed(links, "tool");
  EXPECT_TRUE(tool.shapes.empty());
  ASSERT_EQ(tool.visuals.size(), 1u);
  EXPECT_EQ(tool.visuals[0].rgba, Vec4(1, 0, 0, 0.5));
  // Visuals are never collided: the kinematic model has the collision shapes only.
  const kin::Model m = modelOf(links);
  EXPECT_EQ(m.frame(m.findFrame("tool")).shapes.size(), 0u);
  EXPECT_EQ(m.numShapes(), 8);
}

// URDF's spelling of a capsule, a cylinder and two spheres of its radius at its end faces (in
// either order), is read as one capsule; a triple that does not close the ends stays three.
TEST(Urdf, ACylinderWithSpheresAtItsEndsIsACapsule) {
  const std::string path = urdfFixture("inline.urdf");
  auto link = [&](const std::string& collisions) {
    return parseUrdf("<robot name=\"r\">\n<link name=\"a\">\n" + collisions + "</link>\n</robot>\n",
                     path)
        .at(0);
  };
  auto collision = [](const std::string& xyz, const std::string& rpy, const std::string& geom) {
    return "<collision><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><geometry>" + geom +
           "</geometry></collision>\n";
  };
  // Along x (turned by pi/2 about y), centred at (0.1, 0, 0.2), length 0.3: ends at x = -0.05 and
  // 0.25.
  const std::string cylinder = collision("0.1 0 0.2", "0 1.5707963267948966 0",
                                         "<cylinder radius=\"0.04\" length=\"0.3\"/>");
  const std::string sphereA = collision("0.25 0 0.2", "0 0 0", "<sphere radius=\"0.04\"/>");
  const std::string sphereB = collision("-0.05 0 0.2", "0 0 0", "<sphere radius=\"0.04\"/>");
  for (const std::string& spheres : {sphereA + sphereB, sphereB + sphereA}) {
    const RobotLink l = link(cylinder + spheres);
    ASSERT_EQ(l.shapes.size(), 1u);
    EXPECT_EQ(l.shapes[0].type, geom::ShapeType::kCapsule);
    EXPECT_EQ(l.shapes[0].size, Vec3(0.04, 0.3, 0));
    EXPECT_TRUE(l.shapes[0].local.pos.isApprox(Vec3(0.1, 0, 0.2), 1e-15));
  }
  // A sphere of another radius, or off the end, or before the cylinder: three shapes.
  EXPECT_EQ(
      link(cylinder + sphereA + collision("-0.05 0 0.2", "0 0 0", "<sphere radius=\"0.05\"/>"))
          .shapes.size(),
      3u);
  EXPECT_EQ(
      link(cylinder + sphereA + collision("-0.06 0 0.2", "0 0 0", "<sphere radius=\"0.04\"/>"))
          .shapes.size(),
      3u);
  EXPECT_EQ(link(sphereA + cylinder + sphereB).shapes.size(), 3u);
  // The Panda's capsules: 3 shapes each in the file, one each in the robot.
  const std::vector<RobotLink> panda = loadUrdf(sourcePath("assets/robots/panda_mobile.urdf"));
  int capsules = 0, shapes = 0;
  for (const RobotLink& l : panda)
    for (const LinkShape& s : l.shapes) {
      ++shapes;
      capsules += s.type == geom::ShapeType::kCapsule;
    }
  EXPECT_GT(capsules, 10);
  EXPECT_EQ(shapes, capsules + 5);  // boxes: the platform's two, the lift's, the two fingers
}

// Hand computation for the chain base - link1 - link2 - link3 - tool with the base at `base`:
// link1 = T(0, 0, 0.1) Rz(0.5 + q1); link2 = link1 T(0, 0, 0.2) Ry(q2); link3 = link2 T(0, 0,
// 0.15) T(q3, 0, 0); tool = link3 T(0, 0, 0.05) Ry(pi/2). At q1 = pi/2 - 0.5 (so Rz(pi/2)),
// q2 = pi/6, q3 = 0.1, in the base frame: the tool is at Rz(pi/2) (q3 cos q2 + 0.2 sin q2, 0,
// -q3 sin q2 + 0.2 cos q2) + (0, 0, 0.3) = (0, 0.1866025, 0.4232051), rotated Rz(pi/2) Ry(2pi/3):
// its z axis is (0, sin 2pi/3, cos 2pi/3) = (0, 0.8660254, -0.5).
TEST(Urdf, ForwardKinematicsAtANonZeroConfigurationMatchesTheHandComputation) {
  const Pose base = Pose::fromXYZYaw(Vec3(0.5, 0, 1.5), M_PI / 2);
  const std::vector<RobotLink> links = loadUrdf(urdfFixture("all_joints.urdf"), base);
  const kin::Model m = modelOf(links);
  VecX q = m.neutralConfiguration();
  const double q1 = M_PI / 2 - 0.5, q2 = M_PI / 6, q3 = 0.1;
  q[0] = q1;  // j_rev
  q[1] = q2;  // j_cont
  q[2] = q3;  // j_pri
  // j_float: x, y, z, then a quaternion (about z by 0.4).
  q.segment(3, 3) = Vec3(0.1, 0.2, 0.3);
  q.segment(6, 4) = Vec4(std::cos(0.2), 0, 0, std::sin(0.2));
  q.segment(10, 3) = Vec3(0.1, -0.2, 0.7);  // j_planar: x, y, angle about z
  q.segment(13, 3) = Vec3(0.1, 0.2, 0.6);   // j_planar_x: in the y-z plane, angle about x
  kin::Data d(m);
  kin::forward(m, d, q);
  auto world = [&](const char* name) { return d.pose[static_cast<size_t>(m.findFrame(name))]; };

  // In the base frame, then through the base pose: Rz(pi/2) (x, y, z) = (-y, x, z).
  const Vec3 toolInBase(0, 0.1 * std::sqrt(3.0) / 2 + 0.1, -0.05 + 0.2 * std::sqrt(3.0) / 2 + 0.3);
  EXPECT_NEAR(toolInBase.y(), 0.1866025, 1e-7);
  EXPECT_NEAR(toolInBase.z(), 0.4232051, 1e-7);
  const Pose tool = world("tool");
  EXPECT_LT((tool.pos - Vec3(0.5 - toolInBase.y(), 0, 1.5 + toolInBase.z())).norm(), 1e-12);
  EXPECT_LT((tool.rot * Vec3::UnitZ() - Vec3(-std::sqrt(3.0) / 2, 0, -0.5)).norm(), 1e-12);
  // The tool's y axis is the hinge axis of j_cont: Rz(pi/2) y = -x in the base, then -y in world.
  EXPECT_LT((tool.rot * Vec3::UnitY() - Vec3(0, -1, 0)).norm(), 1e-12);

  // link2's frame: T(0, 0, 0.3) in the base.
  EXPECT_LT((world("link2").pos - Vec3(0.5, 0, 1.8)).norm(), 1e-12);
  // free_body: the origin (0.5, 0, 0) plus (0.1, 0.2, 0.3), turned by the base: (-0.2, 0.6, 0.3).
  EXPECT_LT((world("free_body").pos - Vec3(0.3, 0.6, 1.8)).norm(), 1e-12);
  auto about = [](double angle, const Vec3& axis) { return Quat(Eigen::AngleAxisd(angle, axis)); };
  EXPECT_LT(world("free_body").rot.angularDistance(about(M_PI / 2 + 0.4, Vec3::UnitZ())), 1e-12);
  // slider: (-0.5, 0, 0) + (0.1, -0.2, 0) in the base, yaw 0.7: (0.2, -0.4, 0) in the world.
  EXPECT_LT((world("slider").pos - Vec3(0.7, -0.4, 1.5)).norm(), 1e-12);
  EXPECT_LT(world("slider").rot.angularDistance(about(M_PI / 2 + 0.7, Vec3::UnitZ())), 1e-12);
  // wall_slider: moves in the plane normal to its axis x (so its x does not change) by
  // |(0.1, 0.2)| from its origin (0, 0.5, 0), and turns about x by 0.6; its frame is the URDF's.
  const Pose wall = base.inverse() * world("wall_slider");
  EXPECT_NEAR(wall.pos.x(), 0, 1e-12);
  EXPECT_NEAR((wall.pos - Vec3(0, 0.5, 0)).norm(), std::hypot(0.1, 0.2), 1e-12);
  EXPECT_LT(wall.rot.angularDistance(about(0.6, Vec3::UnitX())), 1e-12);
  // At q = 0 the extra link leaves the child where the URDF has it.
  kin::forward(m, d, m.neutralConfiguration());
  EXPECT_TRUE(
      (base.inverse() * world("wall_slider")).isApprox(Pose::translation(Vec3(0, 0.5, 0)), 1e-12));
  // follower: fixed at the mimic offset 0.25, whatever j_rev does.
  kin::forward(m, d, q);
  EXPECT_TRUE(world("follower").isApprox(base * Pose::fromXYZYaw(Vec3(0, -0.5, 0), 0.25), 1e-12));
}

TEST(Urdf, MeshesArePackageRelativeAndScaledAndARootNamedWorldIsTheWorld) {
  const std::string path = urdfFixture("gripper_description/urdf/gripper.urdf");
  const Pose base = Pose::translation(Vec3(0.5, 0, 0));
  const std::vector<RobotLink> links = loadUrdf(path, base);
  ASSERT_EQ(links.size(), 3u);  // palm, finger, finger2: no link for the world
  const RobotLink& palm = links[0];
  EXPECT_EQ(palm.name, "palm");
  EXPECT_EQ(palm.parent, "world");
  EXPECT_EQ(palm.jointName, "mount");
  EXPECT_TRUE(palm.origin.isApprox(Pose::translation(Vec3(0.5, 0, 1.2)), 1e-15));  // base * mount
  // package://gripper_description/meshes/palm.stl: the directory above the URDF's.
  const std::string meshes = urdfFixture("gripper_description/meshes/");
  ASSERT_EQ(palm.visuals.size(), 1u);
  EXPECT_EQ(palm.visuals[0].mesh, meshes + "palm.stl");
  EXPECT_EQ(palm.visuals[0].rgba, Vec4(0, 0, 1, 1));
  ASSERT_TRUE(palm.visuals[0].meshData);
  // assimp reads vertices as floats: 1e-6 relative.
  EXPECT_LT((palm.visuals[0].meshData->upper() - Vec3(0.05, 0.05, 0.02)).norm(), 1e-7);
  // ../meshes/palm.stl relative to the URDF, scaled (2, 1, 0.5).
  ASSERT_EQ(palm.shapes.size(), 1u);
  EXPECT_EQ(palm.shapes[0].mesh, meshes + "palm.stl");
  EXPECT_EQ(palm.shapes[0].scale, Vec3(2, 1, 0.5));
  EXPECT_LT((palm.shapes[0].meshData->upper() - Vec3(0.1, 0.05, 0.01)).norm(), 1e-7);
  EXPECT_LT((palm.shapes[0].meshData->lower() + Vec3(0.1, 0.05, 0.01)).norm(), 1e-7);
  EXPECT_EQ(links[1].shapes.at(0).mesh, meshes + "finger.obj");
  EXPECT_EQ(links[1].shapes.at(0).meshData->triangles.size(), 12u);
  // The mimic finger is fixed at its offset along its axis (0, -1, 0).
  EXPECT_EQ(links[2].joint, kin::JointType::kFixed);
  EXPECT_LT((links[2].origin.pos - Vec3(0, -0.035, -0.1)).norm(), 1e-15);

  // file:// names an absolute path; a plain absolute path works too.
  std::string text = readFile(path);
  const std::string from = "package://gripper_description/meshes/finger.obj";
  text.replace(text.find(from), from.size(), "file://" + meshes + "finger.obj");
  text.replace(text.find(from), from.size(), meshes + "finger.obj");
  const std::vector<RobotLink> again = parseUrdf(text, path, base);
  EXPECT_EQ(again[1].shapes.at(0).mesh, meshes + "finger.obj");
  EXPECT_EQ(again[2].shapes.at(0).mesh, meshes + "finger.obj");
  // package://NAME where the URDF's own directory is NAME.
  const std::string inUrdfDir = "package://urdf/../meshes/finger.obj";
  text = readFile(path);
  text.replace(text.find(from), from.size(), inUrdfDir);
  EXPECT_EQ(parseUrdf(text, path)[1].shapes.at(0).mesh, meshes + "finger.obj");
}

struct BadUrdf {
  const char* file;  // tests/data/urdf/bad/<file>.urdf
  int line;
  const char* message;  // a part of the message
};

void PrintTo(const BadUrdf& c, std::ostream* os) { *os << c.file; }

class BadUrdfFile : public ::testing::TestWithParam<BadUrdf> {};

TEST_P(BadUrdfFile, NamesFileLineAndElement) {
  const BadUrdf& c = GetParam();
  const std::string path = urdfFixture(std::string("bad/") + c.file + ".urdf");
  const InputError e = expectInputError([&] { loadUrdf(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), c.line);
  EXPECT_CONTAINS(e.message(), c.message);
  const std::string where = path + ":" + std::to_string(c.line) + ": ";
  EXPECT_EQ(std::string(e.what()).substr(0, where.size()), where);
}

const BadUrdf kBadUrdfs[] = {
    {"malformed", 6, "malformed XML: Error reading end tag."},
    {"missing_parent", 7,
     "joint 'j1': its parent link 'bse' does not exist (did you mean 'base'?)"},
    {"two_roots", 6,
     "two root links, 'base' (line 4) and 'tool': no joint has either as its child; a URDF robot "
     "is one tree"},
    {"loop", 11,
     "the joints form a loop (arm -> hand -> arm), not connected to the root link 'base'"},
    {"lower_above_upper", 10, "joint 'j2': <limit> lower 1.2 > upper 0.5"},
    {"missing_mesh", 7,
     "link 'base': <collision> 1: <mesh> filename 'meshes/no_such_mesh.stl': the file '"},
    {"missing_package", 7,
     "link 'base': <visual> 1: <mesh> filename 'package://no_such_description/meshes/base.stl': "
     "no directory 'no_such_description' in "},
    {"bad_name", 5,
     "link 'upper arm': a link name starts with a letter and has only letters, digits, '_' and "
     "'-'"},
    {"two_parents", 15,
     "joint 'j3': link 'hand' is already the child of joint 'j2' (line 11): in a URDF tree every "
     "link has one parent joint"},
    {"no_limit", 6, "joint 'j1': a revolute joint needs <limit lower=... upper=... effort=... "},
    {"unknown_type", 6, "joint 'j1': unknown joint type 'revolut' (did you mean 'revolute'?)"},
    {"bad_number", 8, "link 'base': <collision> 1: <box> size '0.1 0.1 wide' is not 3 numbers"},
    {"xacro", 4, "<xacro:property> is a xacro macro: this is a xacro file, not URDF"},
};

INSTANTIATE_TEST_SUITE_P(Fixtures, BadUrdfFile, ::testing::ValuesIn(kBadUrdfs),
                         [](const ::testing::TestParamInfo<BadUrdf>& i) { return i.param.file; });

TEST(BadUrdfFile, MissingMeshNamesTheResolvedFile) {
  const std::string path = urdfFixture("bad/missing_mesh.urdf");
  const InputError e = expectInputError([&] { loadUrdf(path); });
  std::string expected = "'";  // appended: GCC 12 warns falsely (-Wrestrict) on "'" + ...
  expected += urdfFixture("bad/meshes/no_such_mesh.stl");
  expected += "' does not exist (relative filenames start at the URDF file's directory)";
  EXPECT_CONTAINS(e.message(), expected);
}

TEST(BadUrdfFile, TextErrorsNameTheElement) {
  const std::string path = urdfFixture("inline.urdf");
  auto message = [&](const std::string& body) {
    return std::string(expectInputError([&] {
                         parseUrdf("<robot name=\"r\">\n" + body + "\n</robot>\n", path);
                       }).what());
  };
  EXPECT_EQ(message("<link name=\"a\"/><link name=\"A\"/>"),
            path +
                ":2: link 'A': a second link of this name (the first at line 2); link names "
                "are compared ignoring case");
  EXPECT_EQ(message("<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"fixed\">"
                    "<parent link=\"a\"/><child link=\"b\"/><origin xyz=\"0 0\"/></joint>"),
            path + ":4: joint 'j': <origin> xyz '0 0' is not 3 numbers separated by spaces");
  EXPECT_EQ(message("<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"revolute\">"
                    "<parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 0\"/>"
                    "<limit effort=\"1\" velocity=\"1\"/></joint>"),
            path + ":4: joint 'j': <axis> xyz '0 0 0': the axis must not be zero");
  EXPECT_EQ(message("<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"revolute\">"
                    "<parent link=\"a\"/><child link=\"b\"/>\n<limit upper=\"1\" velocity=\"1\"/>"
                    "</joint>"),
            path + ":5: joint 'j': <limit> has no 'effort' attribute");
  EXPECT_EQ(message("<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"prismatic\">"
                    "<parent link=\"a\"/><child link=\"b\"/>\n<limit effort=\"1\" velocity=\"-2\"/>"
                    "</joint>"),
            path + ":5: joint 'j': <limit> velocity -2 is negative (0 means no limit)");
  EXPECT_EQ(message("<link name=\"a\">\n<collision><geometry><cylinder radius=\"0.1\" "
                    "length=\"0\"/></geometry></collision></link>"),
            path +
                ":3: link 'a': <collision> 1: <cylinder> length 0: sizes are positive numbers "
                "of metres");
  EXPECT_EQ(message("<link name=\"world\"/>\n<link name=\"a\"/>\n<joint name=\"j\" type=\"fixed\">"
                    "<parent link=\"a\"/><child link=\"world\"/></joint>"),
            path +
                ":2: link 'world': the name 'world' is reserved for the world frame (a URDF's "
                "root link may be called 'world': it is then the scene's world)");
  EXPECT_EQ(message("<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"fixed\">"
                    "<parent link=\"a\"/><child link=\"b\"/>\n<mimic joint=\"k\"/></joint>"),
            path +
                ":5: joint 'j': a fixed joint cannot <mimic> another (only revolute, continuous "
                "and prismatic joints can)");
  EXPECT_EQ(message(""), path + ":1: the robot has no <link>");
  EXPECT_EQ(expectInputError([&] { parseUrdf("<robt/>", path); }).what(),
            path + ":1: the document's element is <robt>: a URDF file has one <robot> element");
  EXPECT_EQ(expectInputError([&] { parseUrdf("", path); }).message().substr(0, 14),
            "malformed XML:");
}

TEST(BadUrdfFile, TooManyLinksAndTooLargeFilesAreRefused) {
  const std::string path = urdfFixture("many.urdf");
  std::string body = "<robot name=\"many\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i <= kMaxRobotLinks; ++i)
    body += std::string("<link name=\"l") + std::to_string(i) + "\"/><joint name=\"j" +
            std::to_string(i) + "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) +
            "\"/><child link=\"l" + std::to_string(i) + "\"/></joint>\n";
  body += "</robot>\n";
  EXPECT_EQ(expectInputError([&] { parseUrdf(body, path); }).what(),
            path + ":1: the robot has 65 links; the limit is 64");
  const std::string big(kMaxUrdfBytes + 1, ' ');
  EXPECT_CONTAINS(expectInputError([&] { parseUrdf(big, path); }).what(),
                  "the limit is 16777216 bytes (16 MB)");
}

}  // namespace
}  // namespace lgp::scene
