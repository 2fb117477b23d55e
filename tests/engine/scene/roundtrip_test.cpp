// Writing: writeScene's text reads back into an equal Scene, byte-stable, with file paths
// relative to where the text is written.
#include <gtest/gtest.h>

#include <cmath>

#include "lgp/scene/scene.hpp"
#include "scene_test_util.hpp"

namespace lgp::scene {
namespace {

using test::fixture;
using test::shippedScene;
using test::sourcePath;

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, WrittenSceneReadsBackEqualAndWritesTheSameBytes) {
  const std::string path = GetParam();
  const Scene s = loadScene(path);
  const std::string text = writeScene(s, path);
  const Scene back = parseScene(text, path);
  EXPECT_TRUE(back == s) << text;
  EXPECT_EQ(writeScene(back, path), text);
}

INSTANTIATE_TEST_SUITE_P(ShippedAndFixture, RoundTrip,
                         ::testing::Values(shippedScene("tower3"), shippedScene("tower6"),
                                           shippedScene("tower12"), shippedScene("random100"),
                                           fixture("valid"),
                                           sourcePath("tests/data/urdf/all_joints.yaml"),
                                           sourcePath("tests/data/urdf/gripper.yaml")),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           const std::string& p = i.param;
                           const size_t slash = p.rfind('/');
                           return p.substr(slash + 1, p.size() - slash - 6);
                         });

TEST(WriteScene, PathsAreRelativeToTheOutputFile) {
  const Scene s = loadScene(shippedScene("tower12"));
  const std::string text = writeScene(s, shippedScene("copy"));
  EXPECT_CONTAINS(text, "\ndomain: ../domains/tower.pddl\n");
  EXPECT_CONTAINS(text, "\n    mesh: ../meshes/cup.obj\n");
  // Without an output path the stored absolute paths are written: readable from anywhere.
  const std::string absolute = writeScene(s);
  EXPECT_CONTAINS(absolute, "\ndomain: " + sourcePath("assets/domains/tower.pddl") + "\n");
  EXPECT_TRUE(parseScene(absolute, fixture("elsewhere")) == s);
}

TEST(WriteScene, YawIsWrittenShortWhereItIsExact) {
  const Scene s = loadScene(shippedScene("tower6"));
  EXPECT_CONTAINS(writeScene(s, shippedScene("tower6")), "\n    yaw: 0.3\n");
}

// Every kind of value the format has, with numbers that need all 17 digits.
Scene everything() {
  Scene s = loadScene(fixture("valid"));
  s.name = "every thing: \"quoted\"";
  s.tables[0].pose = Pose::fromXYZYaw(Vec3(0, 0, 0.575), 0.123456789012345);
  Object cup;
  cup.name = "cup";
  cup.kind = ObjectKind::kCup;
  cup.size = Vec3(0.04, 0.1, 0);
  cup.mesh = sourcePath("assets/meshes/cup.obj");
  cup.on = "site";
  cup.pose = Pose::fromXYZYaw(Vec3(1.0 + 1.0 / 30.0, 0.1, 0.65), -2.5);
  s.objects.push_back(cup);
  s.objective.type = ObjectiveType::kCupHeight;
  s.objective.cup = "cup";
  s.objective.heightReward = 12.5;
  s.objective.spreadWeight = 1e-7;
  RobotLink slide;
  slide.name = "slide";
  slide.parent = "arm";
  slide.joint = kin::JointType::kPrismatic;
  slide.axis = Vec3(1, 2, 2);
  slide.lower = VecX::Constant(1, -0.25);
  slide.upper = VecX::Constant(1, 0.5);
  slide.maxVelocity = VecX::Constant(1, 0.75);
  slide.maxAcceleration = VecX::Constant(1, 2.5);
  slide.maxEffort = VecX::Constant(1, 87.5);
  slide.jointName = "slide joint: \"quoted\"";
  slide.start = VecX::Constant(1, 0.1 + 1.0 / 3.0);
  slide.origin = Pose(Vec3(0, 0, -0.3), Quat(Eigen::AngleAxisd(0.7, Vec3(1, 1, 0).normalized())));
  LinkShape look;  // a visual: drawn, never collided
  look.type = geom::ShapeType::kMesh;
  look.mesh = sourcePath("tests/data/meshes/tetra.obj");
  look.scale = Vec3(2, 1, 0.5);
  look.rgba = Vec4(0.1, 0.2, 0.3, 0.75);
  slide.visuals.push_back(look);
  LinkShape plain;
  plain.type = geom::ShapeType::kSphere;
  plain.size = Vec3(0.01, 0, 0);
  slide.visuals.push_back(plain);
  LinkShape cyl;
  cyl.type = geom::ShapeType::kCylinder;
  cyl.size = Vec3(0.02, 0.1, 0);
  cyl.local = Pose(Vec3(0, 0.01, 0), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX())));
  slide.shapes.push_back(cyl);
  LinkShape caps;
  caps.type = geom::ShapeType::kCapsule;
  caps.size = Vec3(0.01, 0.05, 0);
  slide.shapes.push_back(caps);
  s.robot.push_back(slide);
  RobotLink free;
  free.name = "floating";
  free.joint = kin::JointType::kFree;
  free.lower = VecX::Constant(7, -1);
  free.upper = VecX::Constant(7, 1);
  free.start = (VecX(7) << 0.25, 0, -0.5, 0.6, 0, 0.8, 0).finished();
  s.robot.push_back(free);
  RobotLink base2;
  base2.name = "cart";
  base2.joint = kin::JointType::kTransXYPhi;
  base2.origin = Pose::translation(Vec3(-1, 0, 0));
  base2.maxVelocity = Vec3(1.0, 1.0, 0.5);  // rate limits without position limits
  s.robot.push_back(base2);
  Obstacle rock;
  rock.name = "rock";
  rock.shape.type = geom::ShapeType::kSphere;
  rock.shape.size = Vec3(0.5, 0, 0);
  rock.shape.local = Pose::translation(Vec3(1, -1.5, 0.8));
  s.obstacles.push_back(rock);
  Obstacle beam;
  beam.name = "beam";
  beam.shape.type = geom::ShapeType::kBox;
  beam.shape.size = Vec3(0.1, 2, 0.1);
  beam.shape.local = Pose(Vec3(0, 0, 2), Quat(Eigen::AngleAxisd(0.3, Vec3(1, 0, 0))));
  s.obstacles.push_back(beam);
  s.planner.seed = 18446744073709551615ull;
  s.planner.seconds = 0.1;
  s.planner.threads = 2;
  validateScene(s);
  return s;
}

TEST(WriteScene, EveryFieldRoundTripsExactly) {
  const Scene s = everything();
  const std::string path = fixture("everything");
  const std::string text = writeScene(s, path);
  const Scene back = parseScene(text, path);
  EXPECT_TRUE(back == s) << text;
  EXPECT_EQ(back.name, "every thing: \"quoted\"");
  EXPECT_EQ(back.robot[2].axis, Vec3(1, 2, 2));  // stored as given; the model normalizes
  EXPECT_EQ(back.tables[0].pose.rot.coeffs(), s.tables[0].pose.rot.coeffs());
  EXPECT_EQ(writeScene(back, path), text);
  EXPECT_CONTAINS(text, "\n    yaw: 0.123456789012345\n");
  EXPECT_CONTAINS(text, "\n  seed: 18446744073709551615\n");
}

TEST(WriteScene, EqualityNoticesEachChange) {
  const Scene s = everything();
  Scene t = s;
  EXPECT_TRUE(t == s);
  t.objects[3].pose.pos.x() = std::nextafter(t.objects[3].pose.pos.x(), 2.0);
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[2].lower[0] = -0.2;
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[2].maxAcceleration[0] = 2.0;
  EXPECT_FALSE(t == s);
  t = s;
  t.planner.seed = 1;
  EXPECT_FALSE(t == s);
  t = s;
  t.objective.cup = "";
  EXPECT_FALSE(t == s);
  t = s;
  t.objects[0].density = 700;
  EXPECT_FALSE(t == s);
  t = s;
  t.objective.formulation = Formulation::kPaper;
  EXPECT_FALSE(t == s);
  t = s;
  t.objective.stabilityMargin = 0.02;
  EXPECT_FALSE(t == s);
  t = s;
  t.obstacles[1].shape.size.y() = 2.5;
  EXPECT_FALSE(t == s);
  t = s;
  t.obstacles.pop_back();
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[2].maxEffort[0] = 80;
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[2].jointName = "slide";
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[2].start[0] = 0.5;
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[2].visuals[0].rgba[3] = 1;
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[2].visuals[0].scale.x() = 1;
  EXPECT_FALSE(t == s);
  t = s;
  t.robot[2].visuals.pop_back();
  EXPECT_FALSE(t == s);
}

TEST(WriteScene, LinkFieldsOfUrdfRobotsRoundTripWrittenAsLinks) {
  const std::string text = writeScene(everything(), fixture("everything"));
  EXPECT_CONTAINS(text, "\n      joint_name: \"slide joint: \\\"quoted\\\"\"\n");
  EXPECT_CONTAINS(text, "\n        effort: [87.5]\n");
  EXPECT_CONTAINS(text,
                  "\n      visuals:\n        - type: mesh\n          mesh: ../meshes/tetra.obj\n"
                  "          scale: [2, 1, 0.5]\n          rgba: [0.1, 0.2, 0.3, 0.75]\n"
                  "        - type: sphere\n          radius: 0.01\n");
  EXPECT_CONTAINS(text,
                  "\n  start:\n    slide: 0.43333333333333335\n"
                  "    floating: [0.25, 0, -0.5, 0.6, 0, 0.8, 0]\nplanner:\n");
  // The scaled mesh is loaded scaled.
  const Scene back = parseScene(text, fixture("everything"));
  EXPECT_LT((back.robot[2].visuals[0].meshData->upper() - Vec3(0.2, 0.1, 0.05)).norm(), 1e-7);
}

TEST(WriteScene, DensityAndFormulationRoundTrip) {
  Scene s = everything();
  s.objects[0].density = 750.5;
  s.objective.formulation = Formulation::kPaper;
  s.objective.stabilityMargin = 0.015;
  s.objective.clearance = 0.001;
  const std::string path = fixture("everything");
  const std::string text = writeScene(s, path);
  EXPECT_CONTAINS(text, "\n    density: 750.5\n");
  EXPECT_CONTAINS(text, "\n  formulation: paper\n");
  const Scene back = parseScene(text, path);
  EXPECT_TRUE(back == s) << text;
  // Without `density` an object gets its kind's default: wood, or a cup's effective density.
  EXPECT_EQ(back.objects[1].density, 0.0);
  EXPECT_EQ(back.objects[1].effectiveDensity(), defaultDensity(back.objects[1].kind));
  EXPECT_NEAR(s.objects[0].mass(), 750.5 * s.objects[0].primitiveShape().volume(), 1e-12);
  EXPECT_EQ(defaultDensity(ObjectKind::kBoard), 600.0);
  EXPECT_EQ(defaultDensity(ObjectKind::kCup), 400.0);
}

}  // namespace
}  // namespace lgp::scene
