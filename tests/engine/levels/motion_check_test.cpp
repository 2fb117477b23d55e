// levels::checkMotion on paths written by hand: every rule breaks where it should, with the
// slice, the value and the limit in its sentence, and not elsewhere.
#include "lgp/levels/motion_check.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace lgp::levels {
namespace {

constexpr double kDt = 0.1;
constexpr int kSlices = 20;

// One robot coordinate and one body (body 0 a table, body 1 the held box). Reach 0-4 (the pick
// at slice 4), carry 5-14 (the place at 14), reach 15-19. The box rises 1 cm per slice for
// the 3 slices after the pick, moves sideways in the middle, and comes down 1 cm per slice for
// slices 10-12, then rests (13, 14), all vertical.
Trajectory vertical() {
  Trajectory p;
  p.dt = kDt;
  Vec3 box(0, 0, 0.5);
  for (int t = 0; t < kSlices; ++t) {
    if (t >= 5 && t <= 7) box.z() += 0.01;
    if (t == 8 || t == 9) box.x() += 0.05;
    if (t >= 10 && t <= 12) box.z() -= 0.01;
    TrajectorySlice s;
    s.time = t * kDt;
    s.robot = VecX::Constant(1, 0.01 * t);  // 0.1 /s, no acceleration
    s.bodies = {Pose(), Pose::translation(box)};
    p.slices.push_back(s);
  }
  p.phases = {{"reach", 0, 4, -1}, {"(pick box)", 5, 14, 1}, {"reach", 15, 19, -1}};
  return p;
}

MotionRules rules() {
  MotionRules r;
  r.maxVelocity = VecX::Constant(1, 0.2);
  r.maxAcceleration = VecX::Constant(1, 1.0);
  return r;
}

TEST(MotionCheck, AVerticalApproachWithinTheLimitsPasses) {
  const MotionCheck c = checkMotion(vertical(), rules());
  EXPECT_TRUE(c.ok()) << (c.breaches.empty() ? "" : c.breaches.front().text);
  EXPECT_EQ(c.windows, 2);
  EXPECT_NEAR(c.maxVelocityRatio, 0.5, 1e-9);
  EXPECT_NEAR(c.maxAccelerationRatio, 0.0, 1e-9);
  EXPECT_NEAR(c.maxLateral, 0.0, 1e-12);
}

TEST(MotionCheck, SidewaysMotionNextToAPlaceIsNamedBySlice) {
  Trajectory p = vertical();
  for (int t = 11; t < kSlices; ++t) p.slices[t].bodies[1].pos.y() += 0.003;  // at slice 11
  const MotionCheck c = checkMotion(p, rules());
  ASSERT_EQ(c.breachCount, 1);
  const MotionBreach& b = c.breaches.front();
  EXPECT_EQ(b.slice, 11);
  EXPECT_EQ(b.rule, "approach");
  EXPECT_EQ(b.body, 1);
  EXPECT_EQ(b.action, "(pick box)");
  EXPECT_NEAR(b.value, 0.003, 1e-12);
  EXPECT_NE(b.text.find("slice 11"), std::string::npos) << b.text;
  EXPECT_NE(b.text.find("3.00 mm sideways"), std::string::npos) << b.text;
  EXPECT_NEAR(c.maxLateral, 0.003, 1e-12);
  // The same motion in the middle of the carry (slice 8) is no breach.
  Trajectory q = vertical();
  for (int t = 8; t < kSlices; ++t) q.slices[t].bodies[1].pos.y() += 0.003;
  EXPECT_TRUE(checkMotion(q, rules()).ok());
}

TEST(MotionCheck, WrongWayVerticalMotionBreaks) {
  Trajectory p = vertical();
  // Sinking right after the pick (slice 6), rising into the place (slice 13).
  for (int t = 6; t < kSlices; ++t) p.slices[t].bodies[1].pos.z() -= 0.02;
  for (int t = 13; t < kSlices; ++t) p.slices[t].bodies[1].pos.z() += 0.004;
  const MotionCheck c = checkMotion(p, rules());
  ASSERT_EQ(c.breachCount, 2);
  EXPECT_EQ(c.breaches[0].slice, 6);
  EXPECT_EQ(c.breaches[0].rule, "retreat");
  EXPECT_NE(c.breaches[0].text.find("sinks"), std::string::npos) << c.breaches[0].text;
  EXPECT_EQ(c.breaches[1].slice, 13);
  EXPECT_EQ(c.breaches[1].rule, "approach");
  EXPECT_NE(c.breaches[1].text.find("rises 4.00 mm"), std::string::npos) << c.breaches[1].text;
}

TEST(MotionCheck, RateLimitsBreakPerCoordinateAndSlice) {
  Trajectory p = vertical();
  // A jump of 0.04 at slice 10: 0.5 /s there (limit 0.2), accelerations of 4 and -4 /s^2 at
  // slices 10 and 11 (limit 1).
  for (int t = 10; t < kSlices; ++t) p.slices[t].robot[0] += 0.04;
  const MotionCheck c = checkMotion(p, rules());
  ASSERT_EQ(c.breachCount, 3);
  EXPECT_EQ(c.breaches[0].rule, "velocity limit");
  EXPECT_EQ(c.breaches[0].slice, 10);
  EXPECT_EQ(c.breaches[0].coordinate, 0);
  EXPECT_NEAR(c.breaches[0].value, 0.5, 1e-9);
  EXPECT_NE(c.breaches[0].text.find("slice 10: coordinate 0 moves at 0.5 /s (limit 0.2)"),
            std::string::npos)
      << c.breaches[0].text;
  EXPECT_NEAR(c.maxVelocityRatio, 2.5, 1e-9);
  EXPECT_NEAR(c.maxAccelerationRatio, 4.0, 1e-9);
  // Unlimited coordinates and an empty rule are not checked.
  MotionRules none = rules();
  none.maxVelocity[0] = std::numeric_limits<double>::infinity();
  none.maxAcceleration.resize(0);
  EXPECT_TRUE(checkMotion(p, none).ok());
  // Within the slack (1 %) of a limit is no breach.
  MotionRules near = rules();
  near.maxVelocity[0] = 0.5 / 1.005;
  near.maxAcceleration[0] = 4.0;
  EXPECT_TRUE(checkMotion(p, near).ok());
}

TEST(MotionCheck, RulesAreValidated) {
  std::string why;
  EXPECT_TRUE(rules().IsValid(&why)) << why;
  MotionRules r = rules();
  r.maxVelocity[0] = 0;
  EXPECT_FALSE(r.IsValid(&why));
  EXPECT_NE(why.find("rate limits"), std::string::npos);
  r = rules();
  r.approachLateral = 0;
  EXPECT_FALSE(r.IsValid(&why));
}

}  // namespace
}  // namespace lgp::levels
