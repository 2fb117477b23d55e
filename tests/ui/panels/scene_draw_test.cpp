#include "lgp/ui/scene_draw.hpp"

#include <gtest/gtest.h>

namespace lgp::ui {
namespace {

std::vector<planner::Body> bodies() {
  std::vector<planner::Body> b(3);
  b[0].name = "table";
  b[0].kind = "table";
  b[0].size = Vec3(1, 1, 0.05);
  b[1].name = "cyl1";
  b[1].kind = "cylinder";
  b[1].shape = geom::ShapeType::Cylinder;
  b[1].size = Vec3(0.05, 0.2, 0);
  b[1].pose.pos = Vec3(0.1, 0, 0.7);
  b[2].name = "cup";
  b[2].kind = "cup";
  b[2].shape = geom::ShapeType::Cylinder;
  b[2].size = Vec3(0.04, 0.1, 0);
  b[2].mesh = "cup.obj";
  return b;
}

TEST(SceneDraw, OneItemPerBodyColouredByKind) {
  const render::DrawList l = sceneDrawList(bodies(), {}, {});
  ASSERT_EQ(l.items.size(), 3u);
  EXPECT_EQ(l.items[1].primitive, render::Primitive::Cylinder);
  EXPECT_FLOAT_EQ(l.items[1].size.x(), 0.05f);
  EXPECT_FLOAT_EQ(l.items[1].size.y(), 0.2f);
  EXPECT_FLOAT_EQ(l.items[1].position.z(), 0.7f);
  EXPECT_EQ(l.items[1].colour, kindColour("cylinder"));
  EXPECT_NE(kindColour("cylinder"), kindColour("board"));
  EXPECT_NE(kindColour("cup"), kindColour("block"));
  EXPECT_EQ(l.items[2].primitive, render::Primitive::Cylinder);  // no mesh lookup: primitive
  for (int i = 0; i < 3; ++i) EXPECT_EQ(l.items[i].id, i);
}

TEST(SceneDraw, MeshesSelectionAndGhosts) {
  SceneDrawOptions o;
  o.selectedBody = 1;
  std::vector<planner::Body> moved = bodies();
  moved[1].pose.pos.z() += 0.3;  // only cyl1 differs
  o.ghost = &moved;
  const render::DrawList l =
      sceneDrawList(bodies(), o, [](const std::string& f) { return f == "cup.obj" ? 7 : -1; });
  ASSERT_EQ(l.items.size(), 4u);
  EXPECT_EQ(l.items[2].primitive, render::Primitive::Mesh);
  EXPECT_EQ(l.items[2].mesh, 7);
  EXPECT_EQ(l.items[1].style, render::Style::Selected);
  EXPECT_EQ(l.items[0].style, render::Style::Solid);
  EXPECT_EQ(l.items[3].style, render::Style::Ghost);
  EXPECT_EQ(l.items[3].id, 3 + 1);  // bodies.size() + index of the ghost body
  EXPECT_FLOAT_EQ(l.items[3].position.z(), 1.0f);
}

}  // namespace
}  // namespace lgp::ui
