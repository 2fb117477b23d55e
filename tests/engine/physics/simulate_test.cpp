// physics::simulate as an API: bad input is a reported verdict, the same input gives the same
// report bit for bit, the trajectory has the documented samples, contacts at zero distance and
// small overlaps do not explode, and bodiesFromScene / bodiesFromViews build what the scene
// and the plan document describe.
#include "lgp/physics/simulate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "lgp/core/error.hpp"
#include "lgp/planner/snapshot.hpp"
#include "lgp/scene/scene.hpp"
#include "towers.hpp"

namespace lgp::physics {
namespace {

using test::Stack;

std::vector<Body> boardOnCylinder(double offset) {
  Stack s;
  s.cylinder("cyl", 0, 0).board("board", offset, 0);
  return s.bodies();
}

TEST(Simulate, InvalidOptionsAndBodiesAreReportedNotThrown) {
  Options o;
  o.timeStep = 0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("timeStep"), std::string::npos) << why;
  Report r = simulate(boardOnCylinder(0), o);
  EXPECT_EQ(r.verdict, Verdict::kInvalidInput);
  EXPECT_NE(r.message.find("timeStep"), std::string::npos) << r.message;
  EXPECT_TRUE(r.trajectory.empty());

  for (auto [field, value] :
       {std::pair{"maxTiltDegrees", 0.0}, {"margin", 0.05}, {"seconds", -1.0}}) {
    Options bad;
    if (std::string(field) == "maxTiltDegrees") bad.maxTiltDegrees = value;
    if (std::string(field) == "margin") bad.margin = value;
    if (std::string(field) == "seconds") bad.seconds = value;
    EXPECT_FALSE(bad.IsValid(&why)) << field;
    EXPECT_NE(why.find(field), std::string::npos) << why;
  }

  std::vector<Body> bodies = boardOnCylinder(0);
  bodies[2].mass = -1;
  r = simulate(bodies);
  EXPECT_EQ(r.verdict, Verdict::kInvalidInput);
  EXPECT_NE(r.message.find("'board'"), std::string::npos) << r.message;
  bodies = boardOnCylinder(0);
  bodies[1].shape.size.y() = 0;
  EXPECT_EQ(simulate(bodies).verdict, Verdict::kInvalidInput);
  bodies = boardOnCylinder(0);
  bodies[1].pose.pos.x() = NAN;
  EXPECT_EQ(simulate(bodies).verdict, Verdict::kInvalidInput);
  EXPECT_TRUE(Options().IsValid(&why)) << why;
}

TEST(Simulate, IdenticalInputGivesIdenticalReports) {
  Stack s;
  s.cylinder("cyl", 0, 0).board("board", 0.055, 0).box("block", 0.1, 0.02, 0.05, 0.05, 0.1);
  const Report a = simulate(s.bodies());
  const Report b = simulate(s.bodies());
  EXPECT_FALSE(a.stands());  // something moves, so the comparison covers real dynamics
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t k = 0; k < a.trajectory.size(); ++k)
    for (size_t i = 0; i < a.trajectory[k].size(); ++i) {
      const Pose& p = a.trajectory[k][i];
      const Pose& q = b.trajectory[k][i];
      ASSERT_EQ(std::memcmp(p.pos.data(), q.pos.data(), sizeof(double) * 3), 0) << k << " " << i;
      ASSERT_EQ(std::memcmp(p.rot.coeffs().data(), q.rot.coeffs().data(), sizeof(double) * 4), 0);
    }
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.worstBody, b.worstBody);
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(a.bodies[i].displacement, b.bodies[i].displacement);
    EXPECT_EQ(a.bodies[i].tiltDegrees, b.bodies[i].tiltDegrees);
  }
}

TEST(Simulate, TrajectoryIsSampledAtRecordHzFromStartToEnd) {
  Options o;
  o.seconds = 1.0;
  o.recordHz = 60;
  const std::vector<Body> bodies = boardOnCylinder(0.07);
  const Report r = simulate(bodies, o);
  EXPECT_EQ(r.steps, static_cast<int>(std::lround(1.0 / o.timeStep)));
  EXPECT_DOUBLE_EQ(r.simulatedSeconds, 1.0);
  ASSERT_EQ(r.times.size(), 61u);  // 1 s at 60 Hz, the start included
  ASSERT_EQ(r.trajectory.size(), 61u);
  EXPECT_DOUBLE_EQ(r.times.front(), 0.0);
  EXPECT_DOUBLE_EQ(r.times.back(), 1.0);
  EXPECT_NEAR(r.times[1], 1.0 / 60, 1e-12);
  for (size_t i = 0; i < bodies.size(); ++i) {
    EXPECT_TRUE(r.trajectory.front()[i].isApprox(bodies[i].pose, 1e-12)) << i;
  }
  // the table is static, the board falls
  EXPECT_TRUE(r.trajectory.back()[0].isApprox(bodies[0].pose, 0));
  EXPECT_TRUE(r.bodies[0].isStatic);
  EXPECT_LT(r.trajectory.back()[2].pos.z(), bodies[2].pose.pos.z() - 0.05);
  EXPECT_DOUBLE_EQ(r.bodies[2].displacement,
                   (r.trajectory.back()[2].pos - bodies[2].pose.pos).norm());

  o.recordHz = 0;
  const Report ends = simulate(bodies, o);
  EXPECT_EQ(ends.trajectory.size(), 2u);
  EXPECT_EQ(ends.message, r.message);  // recording does not change the dynamics
}

// Level 1 may leave a body a fraction of a millimetre inside its supporter. The split impulse
// pushes it out without a kick: the board rises by the overlap and stays.
TEST(Simulate, OverlapIsPushedApartWithoutKick) {
  std::vector<Body> bodies = boardOnCylinder(0);
  bodies[2].pose.pos.z() -= 0.0005;
  const Report r = simulate(bodies);
  EXPECT_TRUE(r.stands()) << r.message;
  EXPECT_LT(r.bodies[2].maxDisplacement, 1.5e-3);
  EXPECT_LT(r.bodies[2].displacement, 1e-3);
  std::printf(
      "[calibration] 0.5 mm overlap: the board ends %.3f mm from its start, %.3f mm at "
      "most\n",
      1e3 * r.bodies[2].displacement, 1e3 * r.bodies[2].maxDisplacement);
}

TEST(Simulate, WithoutTheFloorAFallingBodyKeepsFalling) {
  Stack s;
  s.cylinder("cyl", 0.65, 0);  // beyond the table's edge
  Options o;
  o.floor = false;
  o.seconds = 1;
  const Report r = simulate(s.bodies(), o);
  EXPECT_FALSE(r.stands());
  // free fall for about 1 s: 4.9 m, less the time it slid off the edge
  EXPECT_GT(r.bodies[1].displacement, 3.0);
  o.floor = true;
  EXPECT_LT(simulate(s.bodies(), o).bodies[1].displacement, 0.8);
}

scene::Scene tower12() {
  return scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower12.yaml");
}

TEST(BodiesFromScene, TablesStaticObjectsWithMassAndRealShapes) {
  const scene::Scene s = tower12();
  const std::vector<Body> bodies = bodiesFromScene(s);
  ASSERT_EQ(bodies.size(), s.tables.size() + s.objects.size());
  for (size_t i = 0; i < s.tables.size(); ++i) {
    EXPECT_TRUE(bodies[i].isStatic());
    EXPECT_EQ(bodies[i].shape.type, geom::ShapeType::kBox);
  }
  bool sawMesh = false;
  for (size_t j = 0; j < s.objects.size(); ++j) {
    const scene::Object& o = s.objects[j];
    const Body& b = bodies[s.tables.size() + j];
    EXPECT_EQ(b.name, o.name);
    EXPECT_DOUBLE_EQ(b.mass, o.mass());
    EXPECT_GT(b.mass, 0);
    EXPECT_TRUE(b.pose.isApprox(o.pose));
    if (o.meshData) {
      EXPECT_EQ(b.shape.type, geom::ShapeType::kMesh);
      sawMesh = true;
    } else {
      EXPECT_EQ(b.shape.type, o.primitiveShape().type);
    }
  }
  EXPECT_TRUE(sawMesh) << "tower12 has a cup with a mesh";
  // the initial scene: every object rests on a table, and stands
  const Report r = simulate(bodies);
  EXPECT_TRUE(r.stands()) << r.message;
}

TEST(BodiesFromViews, SameBodiesAsTheScene) {
  const scene::Scene s = tower12();
  const std::vector<Body> a = bodiesFromScene(s);
  const std::vector<Body> b = bodiesFromViews(planner::bodiesAt(s));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].shape.type, b[i].shape.type);
    EXPECT_EQ(a[i].shape.size, b[i].shape.size);
    EXPECT_DOUBLE_EQ(a[i].mass, b[i].mass);
    if (a[i].shape.type == geom::ShapeType::kMesh) {
      EXPECT_EQ(a[i].shape.mesh->vertices.size(), b[i].shape.mesh->vertices.size());
    }
  }
  std::vector<planner::Body> views = planner::bodiesAt(s);
  for (planner::Body& v : views)
    if (!v.mesh.empty()) v.mesh = "/nonexistent/cup.obj";
  EXPECT_THROW(bodiesFromViews(views), InputError);
}

}  // namespace
}  // namespace lgp::physics
