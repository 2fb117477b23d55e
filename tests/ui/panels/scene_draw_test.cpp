#include "lgp/ui/scene_draw.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lgp::ui {
namespace {

// A table, a cylinder and a cup drawn from a mesh, at their initial poses.
planner::SceneModel model() {
  planner::SceneModel m;
  m.bodies.resize(3);
  m.bodies[0].name = "table";
  m.bodies[0].kind = "table";
  m.bodies[0].size = Vec3(1, 1, 0.05);
  m.bodies[1].name = "cyl1";
  m.bodies[1].kind = "cylinder";
  m.bodies[1].shape = geom::ShapeType::kCylinder;
  m.bodies[1].size = Vec3(0.05, 0.2, 0);
  m.bodies[2].name = "cup";
  m.bodies[2].kind = "cup";
  m.bodies[2].shape = geom::ShapeType::kCylinder;
  m.bodies[2].size = Vec3(0.04, 0.1, 0);
  m.bodies[2].mesh = "cup.obj";
  m.initialPoses.resize(3);
  m.initialPoses[1].pos = Vec3(0.1, 0, 0.7);
  m.numTables = 1;
  return m;
}

TEST(SceneDraw, OneItemPerBodyColouredByKind) {
  const planner::SceneModel m = model();
  const render::DrawList l = sceneDrawList(m, m.initialPoses, {}, {});
  ASSERT_EQ(l.items.size(), 3u);
  EXPECT_EQ(l.items[1].primitive, render::Primitive::kCylinder);
  EXPECT_FLOAT_EQ(l.items[1].size.x(), 0.05f);
  EXPECT_FLOAT_EQ(l.items[1].size.y(), 0.2f);
  EXPECT_FLOAT_EQ(l.items[1].position.z(), 0.7f);
  EXPECT_EQ(l.items[0].colour, kindColour("table"));  // tables keep their colour
  // A piece: its kind's hue, lighter or darker by at most 16 %.
  const Eigen::Vector4f kind = kindColour("cylinder");
  const float k = l.items[1].colour.z() / kind.z();
  EXPECT_GE(k, 0.84f);
  EXPECT_LE(k, 1.16f);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(l.items[1].colour[c], std::min(1.f, kind[c] * k), 1e-6) << c;
  EXPECT_NE(kindColour("cylinder"), kindColour("board"));
  EXPECT_NE(kindColour("cup"), kindColour("block"));
  EXPECT_EQ(l.items[2].primitive, render::Primitive::kCylinder);  // no mesh lookup: primitive
  for (int i = 0; i < 3; ++i) EXPECT_EQ(l.items[i].id, i);
}

// Stacked boards of one kind are told apart by their shade: consecutive bodies differ by at
// least a few percent of lightness.
TEST(SceneDraw, PiecesOfOneKindDifferInShade) {
  planner::SceneModel m;
  m.bodies.resize(6);
  m.initialPoses.resize(6);
  for (planner::BodyModel& b : m.bodies) {
    b.kind = "board";
    b.size = Vec3(0.3, 0.1, 0.02);
  }
  const render::DrawList l = sceneDrawList(m, m.initialPoses, {}, {});
  ASSERT_EQ(l.items.size(), 6u);
  for (int i = 0; i + 1 < 6; ++i)
    EXPECT_GT(std::abs(l.items[i].colour.x() - l.items[i + 1].colour.x()), 0.02f) << i;
}

TEST(SceneDraw, MeshesSelectionAndGhosts) {
  SceneDrawOptions o;
  o.selectedBody = 1;
  const planner::SceneModel m = model();
  std::vector<Pose> moved = m.initialPoses;
  moved[1].pos.z() += 0.3;  // only cyl1 differs
  o.ghost = &moved;
  const render::DrawList l = sceneDrawList(
      m, m.initialPoses, o, [](const std::string& f) { return f == "cup.obj" ? 7 : -1; });
  ASSERT_EQ(l.items.size(), 4u);
  EXPECT_EQ(l.items[2].primitive, render::Primitive::kMesh);
  EXPECT_EQ(l.items[2].mesh, 7);
  EXPECT_EQ(l.items[1].style, render::Style::kSelected);
  EXPECT_EQ(l.items[0].style, render::Style::kSolid);
  EXPECT_EQ(l.items[3].style, render::Style::kGhost);
  EXPECT_EQ(l.items[3].id, 3 + 1);  // model.size() + index of the ghost body
  EXPECT_FLOAT_EQ(l.items[3].position.z(), 1.0f);
}

TEST(SceneDraw, HighlightedBodiesAreFlaggedOverTheSelection) {
  SceneDrawOptions o;
  o.selectedBody = 1;
  o.highlight = {0, 1};  // an explain row's pair: the table and cyl1
  const planner::SceneModel m = model();
  const render::DrawList l = sceneDrawList(m, m.initialPoses, o, {});
  ASSERT_EQ(l.items.size(), 3u);
  EXPECT_EQ(l.items[0].style, render::Style::kFlagged);
  EXPECT_EQ(l.items[1].style, render::Style::kFlagged);
  EXPECT_EQ(l.items[2].style, render::Style::kSolid);
}

// An explain row naming a robot link ("cyl1 / hand"): the link's shapes are flagged like the
// bodies (issue 23 item 10: the hand was not tinted), the other links are not.
TEST(SceneDraw, HighlightedLinksAreFlagged) {
  planner::SceneModel m = model();
  m.robot.links = {"arm", "hand"};
  m.robot.shapes.resize(3);
  m.robot.shapes[0].link = 0;
  m.robot.shapes[1].link = 1;
  m.robot.shapes[2].link = 1;
  for (planner::RobotShape& sh : m.robot.shapes) sh.size = Vec3(0.05, 0.05, 0.05);
  const std::vector<Pose> robot(3);
  SceneDrawOptions o;
  o.robot = &robot;
  o.highlight = {1};
  o.highlightLinks = {1};
  const render::DrawList l = sceneDrawList(m, m.initialPoses, o, {});
  ASSERT_EQ(l.items.size(), 6u);
  EXPECT_EQ(l.items[1].style, render::Style::kFlagged);  // cyl1
  for (const render::DrawItem& it : l.items) {
    const int shape = robotShapeOfItem(m, it.id);
    if (shape < 0) continue;
    EXPECT_EQ(it.style,
              m.robot.shapes[shape].link == 1 ? render::Style::kFlagged : render::Style::kSolid)
        << shape;
  }
}

}  // namespace
}  // namespace lgp::ui
