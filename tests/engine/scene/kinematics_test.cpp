// The kinematic model of a scene: frames for tables, objects on their supporters, the robot.
#include <gtest/gtest.h>

#include <cmath>

#include "lgp/kin/data.hpp"
#include "lgp/scene/scene.hpp"
#include "scene_test_util.hpp"

namespace lgp::scene {
namespace {

using test::fixture;
using test::shippedScene;

int dofs(const kin::Model& m) {
  int n = 0;
  for (const kin::Frame& f : m.frames()) n += kin::jointDof(f.joint.type);
  return n;
}

TEST(BuildKinematics, Tower6FramesSupportsAndPaperRobot) {
  const Scene s = loadScene(shippedScene("tower6"));
  const kin::Model m = buildKinematics(s);
  EXPECT_EQ(m.numFrames(), 2 + 6 + 4);
  EXPECT_EQ(m.nq(), 15);  // trans3 + 3 ball joints
  EXPECT_EQ(dofs(m), 12);
  const int table = m.findFrame("table"), board2 = m.findFrame("board2");
  const int block1 = m.findFrame("block1"), base = m.findFrame("base");
  ASSERT_GE(table, 0);
  ASSERT_GE(block1, 0);
  EXPECT_EQ(m.frame(table).parent, -1);
  EXPECT_EQ(m.frame(board2).parent, table);
  EXPECT_EQ(m.frame(block1).parent, board2);
  EXPECT_EQ(m.frame(block1).joint.type, kin::JointType::kFixed);
  EXPECT_EQ(m.frame(base).parent, -1);
  EXPECT_EQ(m.frame(base).joint.type, kin::JointType::kTrans3);
  EXPECT_EQ(m.frame(base).joint.qIndex, 0);  // the robot's coordinates come first
  EXPECT_EQ(m.frame(m.findFrame("hand")).joint.type, kin::JointType::kBall);
  EXPECT_EQ(m.lowerLimits().head<3>(), s.robot[0].lower);
  EXPECT_TRUE(std::isinf(m.lowerLimits()[3]));  // ball joints are unbounded
  EXPECT_EQ(m.numShapes(), 2 + 6 + 5);
}

TEST(BuildKinematics, NeutralConfigurationReproducesTheScenePoses) {
  for (const char* name : {"tower6", "tower12", "random100"}) {
    const Scene s = loadScene(shippedScene(name));
    const kin::Model m = buildKinematics(s);
    kin::Data d(m);
    kin::forward(m, d, m.neutralConfiguration());
    for (const Table& t : s.tables)
      EXPECT_TRUE(d.pose[m.findFrame(t.name)].isApprox(t.pose, 1e-12));
    for (const Object& o : s.objects)
      EXPECT_TRUE(d.pose[m.findFrame(o.name)].isApprox(o.pose, 1e-12)) << name << " " << o.name;
    EXPECT_TRUE(d.pose[m.findFrame("base")].isApprox(s.robot[0].origin, 1e-12));
  }
}

TEST(BuildKinematics, SupportersPrecedeWhatRestsOnThem) {
  Scene s = loadScene(fixture("valid"));
  std::swap(s.objects[1], s.objects[2]);  // block1 listed before board1, which carries it
  validateScene(s);
  const kin::Model m = buildKinematics(s);
  EXPECT_LT(m.findFrame("board1"), m.findFrame("block1"));
  EXPECT_EQ(m.frame(m.findFrame("block1")).parent, m.findFrame("board1"));
  // block1 sits 6 cm above board1's centre: the origin is the relative pose.
  EXPECT_TRUE(m.frame(m.findFrame("block1")).origin.pos.isApprox(Vec3(0, 0, 0.06), 1e-12));
}

TEST(BuildKinematics, ShapesOfEachKind) {
  const Scene s = loadScene(shippedScene("tower12"));
  const kin::Model m = buildKinematics(s);
  const kin::Frame& cup = m.frame(m.findFrame("cup"));
  ASSERT_EQ(cup.shapes.size(), 1u);
  EXPECT_EQ(cup.shapes[0].shape.type, geom::ShapeType::kMesh);
  EXPECT_EQ(cup.shapes[0].shape.mesh->triangles.size(), 256u);
  const kin::Frame& cyl = m.frame(m.findFrame("cyl1"));
  EXPECT_EQ(cyl.shapes[0].shape.type, geom::ShapeType::kCylinder);
  EXPECT_EQ(cyl.shapes[0].shape.size, Vec3(0.05, 0.2, 0));
  const kin::Frame& board = m.frame(m.findFrame("board1"));
  EXPECT_EQ(board.shapes[0].shape.type, geom::ShapeType::kBox);
  EXPECT_EQ(board.shapes[0].shape.size, Vec3(0.3, 0.6, 0.02));
  const kin::Frame& table = m.frame(m.findFrame("table"));
  EXPECT_EQ(table.shapes[0].shape.size, Vec3(1.6, 1.2, 0.05));
  const kin::Frame& hand = m.frame(m.findFrame("hand"));
  ASSERT_EQ(hand.shapes.size(), 2u);
  EXPECT_EQ(hand.shapes[0].shape.type, geom::ShapeType::kCapsule);
  EXPECT_EQ(hand.shapes[1].local.pos, Vec3(0, 0, -0.16));
}

TEST(BuildKinematics, HingeAxisAndMeshShapesOfTheFixtureRobot) {
  const kin::Model m = buildKinematics(loadScene(fixture("valid")));
  const kin::Frame& arm = m.frame(m.findFrame("arm"));
  EXPECT_EQ(arm.joint.type, kin::JointType::kHinge);
  EXPECT_EQ(arm.joint.axis, Vec3(0, 1, 0));
  EXPECT_EQ(arm.parent, m.findFrame("base"));
  EXPECT_EQ(arm.shapes[1].shape.type, geom::ShapeType::kMesh);
  EXPECT_EQ(m.nq(), 4);
}

}  // namespace
}  // namespace lgp::scene
