// Trajectory::IsValid: a consistent path passes; each kind of inconsistency is named.
#include "lgp/core/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace lgp {
namespace {

// 5 slices of a 15-coordinate robot and 3 bodies, two phases sharing slice 2.
Trajectory path() {
  Trajectory t;
  t.dt = 0.05;
  for (int k = 0; k < 5; ++k) {
    TrajectorySlice s;
    s.time = 0.05 * k;
    s.robot = VecX::Constant(15, 0.1 * k);
    for (int b = 0; b < 3; ++b) s.bodies.push_back(Pose::fromXYZYaw(Vec3(b, 0, 0.6), 0.3 * b));
    s.manipulationFrame = Pose::translation(Vec3(0, 0, 1));
    t.slices.push_back(std::move(s));
  }
  t.phases = {{"(pick a)", 0, 2, -1}, {"(place a)", 2, 4, 1}};
  return t;
}

std::string why(const Trajectory& t, int bodies = -1) {
  std::string w;
  EXPECT_FALSE(t.IsValid(&w, bodies));
  return w;
}

TEST(Trajectory, ConsistentPathIsValid) {
  const Trajectory t = path();
  EXPECT_TRUE(t.IsValid(nullptr));
  EXPECT_TRUE(t.IsValid(nullptr, 3));
  EXPECT_EQ(t.numSlices(), 5);
  Trajectory noPhases = t;
  noPhases.phases.clear();
  EXPECT_TRUE(noPhases.IsValid(nullptr));
}

TEST(Trajectory, SizesTimesAndFiniteness) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Trajectory t = path();
  t.dt = 0;
  EXPECT_EQ(why(t), "dt must be a positive number of seconds");
  t = path();
  t.slices.clear();
  EXPECT_EQ(why(t), "a trajectory needs at least one slice");
  t = path();
  t.slices[3].time = t.slices[2].time;
  EXPECT_EQ(why(t), "slice 3: time 0.100000 does not come after the previous 0.100000");
  t = path();
  t.slices[1].time = nan;
  EXPECT_EQ(why(t), "slice 1: time is not finite");
  t = path();
  t.slices[4].robot.resize(14);
  EXPECT_EQ(why(t), "slice 4: robot configuration has 14 coordinates, the first slice 15");
  t = path();
  t.slices[2].robot[7] = nan;
  EXPECT_EQ(why(t), "slice 2: robot configuration is not finite");
  t = path();
  t.slices[1].bodies.pop_back();
  EXPECT_EQ(why(t), "slice 1: 2 body poses, expected 3");
  EXPECT_EQ(why(path(), 4), "slice 0: 3 body poses, expected 4");
  t = path();
  t.slices[0].bodies[2].pos.z() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(why(t),
            "slice 0: pose of body 2 is not finite or its quaternion is not of unit length");
  t = path();
  t.slices[3].bodies[0].rot = Quat(2, 0, 0, 0);
  EXPECT_EQ(why(t),
            "slice 3: pose of body 0 is not finite or its quaternion is not of unit length");
  t = path();
  t.slices[2].manipulationFrame.rot = Quat(0.9, 0, 0, 0);
  EXPECT_EQ(why(t), "slice 2: manipulation frame pose is not finite or not of unit length");
}

TEST(Trajectory, Phases) {
  Trajectory t = path();
  t.phases[1].lastSlice = 5;
  EXPECT_EQ(why(t), "phase 1: slices 2..5 are not a range within 0..4");
  t = path();
  t.phases[0].lastSlice = -1;
  EXPECT_EQ(why(t), "phase 0: slices 0..-1 are not a range within 0..4");
  t = path();
  t.phases[1].firstSlice = 1;
  EXPECT_EQ(why(t), "phase 1: starts at slice 1 before the previous phase ends (2)");
  t = path();
  t.phases[1].heldBody = 3;
  EXPECT_EQ(why(t), "phase 1: held body 3 is not -1 or a body index");
  t = path();
  t.phases[0].heldBody = -2;
  EXPECT_EQ(why(t), "phase 0: held body -2 is not -1 or a body index");
}

}  // namespace
}  // namespace lgp
