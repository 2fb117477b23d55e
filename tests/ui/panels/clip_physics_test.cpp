#include <gtest/gtest.h>

#include "lgp/physics/report.hpp"
#include "lgp/ui/clip.hpp"

namespace lgp::ui {
namespace {

// A table and a cylinder sampled three times; the cylinder falls 4.1 cm.
physics::Report report(physics::Verdict verdict, double tilt) {
  physics::Report r;
  r.verdict = verdict;
  r.bodies.resize(2);
  r.bodies[0].name = "table";
  r.bodies[0].isStatic = true;
  r.bodies[1].name = "cyl1";
  r.bodies[1].displacement = verdict == physics::Verdict::kFalls ? 0.041 : 0.0004;
  r.bodies[1].tiltDegrees = tilt;
  r.worstBody = 1;
  r.times = {0, 1.0 / 60, 2.0 / 60};
  for (double t : r.times) {
    std::vector<Pose> poses(2);
    poses[1].pos = Vec3(0, 0, 0.8 - t);
    r.trajectory.push_back(poses);
  }
  return r;
}

TEST(PhysicsClip, FramesCaptionPhaseAndMarkedBody) {
  VecX q(3);
  q << 0.1, 0.2, 0.3;
  const Clip c = physicsClip(report(physics::Verdict::kFalls, 5), q, 2);
  EXPECT_EQ(c.source, ClipSource::kPhysics);
  EXPECT_EQ(c.candidate, 2);
  ASSERT_EQ(c.numFrames(), 3);
  EXPECT_DOUBLE_EQ(c.times[2], 2.0 / 60);
  ASSERT_EQ(c.bodies.size(), 3u);
  EXPECT_DOUBLE_EQ(c.bodies[2][1].pos.z(), 0.8 - 2.0 / 60);
  ASSERT_EQ(c.robot.size(), 3u);  // the robot held where the plan left it
  EXPECT_EQ(c.robot[1], q);
  EXPECT_EQ(c.markedBody, 1);
  EXPECT_EQ(c.caption, "falls: cyl1 moved 4.1 cm");
  ASSERT_EQ(c.phases.size(), 1u);
  EXPECT_EQ(c.phases[0].label, "physics: falls");
  EXPECT_EQ(c.phases[0].first, 0);
  EXPECT_EQ(c.phases[0].last, 2);
  EXPECT_FALSE(c.stepped);
  EXPECT_TRUE(c.keyframes.empty());
  // A piece that tipped over says so.
  EXPECT_EQ(physicsClip(report(physics::Verdict::kFalls, 35), q, 2).caption,
            "falls: cyl1 moved 4.1 cm, tilted 35 deg");
}

TEST(PhysicsClip, StandsWithoutRobotAndInvalidInput) {
  const Clip c = physicsClip(report(physics::Verdict::kStands, 0.1), VecX(), 0);
  EXPECT_EQ(c.caption, "stands");
  EXPECT_EQ(c.phases.at(0).label, "physics: stands");
  EXPECT_TRUE(c.robot.empty());  // no level 2/3 record: the robot at home
  EXPECT_EQ(c.numFrames(), 3);
  physics::Report bad;
  bad.verdict = physics::Verdict::kInvalidInput;
  bad.message = "body cyl1: mass -1 is not positive";
  const Clip b = physicsClip(bad, VecX(), 0);
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(b.caption, "not simulated: body cyl1: mass -1 is not positive");
}

}  // namespace
}  // namespace lgp::ui
