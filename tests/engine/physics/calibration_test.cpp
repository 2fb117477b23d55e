// The calibration of the physics verifier: towers whose fate statics predicts, simulated with
// the default Options. These tests are the verifier's specification (docs/verify.md records
// the numbers they print): a change of Options or of the Bullet set-up must keep them passing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lgp/physics/simulate.hpp"
#include "towers.hpp"

namespace lgp::physics {
namespace {

using test::Stack;

const BodyResult& result(const Report& r, const std::string& name) {
  for (const BodyResult& b : r.bodies)
    if (b.name == name) return b;
  ADD_FAILURE() << "no body " << name;
  return r.bodies.front();
}

// A centred column of 12 levels, cylinders (r 0.05, h 0.2) and boards (0.3 x 0.3 x 0.02)
// alternating, 1.32 m high: statics says it stands, and it must not drift: every piece ends
// within a millimetre of where it was put and never leaves 2 mm and a quarter of a degree,
// a tenth of the thresholds.
TEST(Calibration, CentredColumnOf12LevelsStandsWithoutDrift) {
  Stack s;
  for (int i = 0; i < 6; ++i) {
    s.cylinder("cyl" + std::to_string(i), 0, 0);
    s.board("board" + std::to_string(i), 0, 0);
  }
  const Report r = simulate(s.bodies());
  ASSERT_EQ(r.verdict, Verdict::kStands) << r.message;
  double worstMm = 0, worstDeg = 0;
  for (const BodyResult& b : r.bodies) {
    EXPECT_LT(b.displacement, 1e-3) << b.name;
    EXPECT_LT(b.maxDisplacement, 2e-3) << b.name;
    EXPECT_LT(b.maxTiltDegrees, 0.25) << b.name;
    worstMm = std::max(worstMm, 1e3 * b.maxDisplacement);
    worstDeg = std::max(worstDeg, b.maxTiltDegrees);
  }
  std::printf("[calibration] 12-level column: at most %.3f mm and %.3f deg over the run; %s\n",
              worstMm, worstDeg, r.message.c_str());
}

// A column as tall as a 100-object tower: 29 cylinders (r 0.05, h 0.2) and 29 boards
// alternating, every board 4 cm off its cylinder's axis (1 cm inside the rim), and a
// cup-sized block (0.08 x 0.08 x 0.1) on top: 59 levels, 6.5 m. Statics says it stands (the
// load on each cylinder has its centre of mass about 2 cm off the axis). With one step for
// every depth, the chain of 59 contacts sagged and the column fell, 1 m at the top in 3 s
// (1/480 s, 150 iterations); the verifier divides the step for deep stacks, and the column
// must end within 1 cm of where it was put.
TEST(Calibration, OffsetColumnOf59LevelsStands) {
  Stack s;
  for (int i = 0; i < 29; ++i) {
    s.cylinder("cyl" + std::to_string(i), 0, 0);
    s.board("board" + std::to_string(i), 0.04, 0);
  }
  s.box("top", 0, 0, 0.08, 0.08, 0.1);
  const Report r = simulate(s.bodies());
  EXPECT_EQ(r.stackLevels, 59);
  EXPECT_DOUBLE_EQ(r.timeStep, Options{}.timeStep / 3);
  ASSERT_EQ(r.verdict, Verdict::kStands) << r.message;
  double worstMm = 0, worstDeg = 0;
  for (const BodyResult& b : r.bodies) {
    EXPECT_LT(b.displacement, 0.01) << b.name;
    worstMm = std::max(worstMm, 1e3 * b.maxDisplacement);
    worstDeg = std::max(worstDeg, b.maxTiltDegrees);
  }
  std::printf(
      "[calibration] offset 59-level column: at most %.3f mm and %.3f deg over the run; %s\n",
      worstMm, worstDeg, r.message.c_str());
}

// A small board (0.152 x 0.108 x 0.02, turned 27.4 deg) resting on two cylinders 2 mm apart:
// its centre 6 mm from the first one's axis, one corner over part of the second's top (the
// geometry of a generated 100-object plan, lgp gen --objects 100 --seed 244, level 44 of 81).
// Bullet's multi-point contacts perturb the board's orientation to collect more points, and
// for this pair they reported a 14 mm penetration where the two only touch: the second
// cylinder was kicked sideways at 2.7 m/s in the first step and the 81-level tower above fell.
// Every piece must stay within a millimetre.
TEST(Calibration, BoardOverPartOfASecondPillarDoesNotKickIt) {
  auto yawed = [](double x, double y, double z, double degrees) {
    const double a = degrees * test::kPi / 360;  // half the angle
    return Pose(Vec3(x, y, z), Quat(std::cos(a), 0, 0, std::sin(a)));
  };
  const double r = 0.05, h = 0.2, top = test::kTableTop + h;
  std::vector<Body> bodies = {test::table()};
  bodies.push_back({"first", geom::Shape::cylinder(r, h),
                    yawed(0, 0, test::kTableTop + h / 2, 31.6),
                    test::kWood * test::kPi * r * r * h});
  bodies.push_back({"second", geom::Shape::cylinder(r, h),
                    yawed(0.0802, -0.0630, test::kTableTop + h / 2, 40.5),
                    test::kWood * test::kPi * r * r * h});
  bodies.push_back({"board", geom::Shape::box(0.152, 0.108, 0.02),
                    yawed(0.0057, -0.0016, top + 0.01, 27.36), test::kWood * 0.152 * 0.108 * 0.02});
  const Report rep = simulate(bodies);
  EXPECT_TRUE(rep.stands()) << rep.message;
  for (const BodyResult& b : rep.bodies) EXPECT_LT(b.maxDisplacement, 1e-3) << b.name;
  std::printf("[calibration] board over part of a second pillar: %s\n", rep.message.c_str());
}

// A board (0.3 x 0.3 x 0.02) on one cylinder (r 0.05) with its centre offset by d along x.
Report boardOnCylinder(double d) {
  Stack s;
  s.cylinder("cyl", 0, 0).board("board", d, 0);
  return simulate(s.bodies());
}

// Statics: the board tips when its centre of mass passes the rim of the cylinder's top disc,
// d* = r = 0.05 m. Bisection on the simulated verdict finds the simulated d* to 0.05 mm; it
// lies within 1.5 mm of the prediction (Bullet rounds the rim by the 1 mm margin, and a board
// just past the rim tips too slowly to leave the thresholds in 3 s).
TEST(Calibration, BoardOnOneCylinderTipsAtTheRim) {
  double lo = 0.02, hi = 0.09;
  ASSERT_TRUE(boardOnCylinder(lo).stands()) << boardOnCylinder(lo).message;
  ASSERT_FALSE(boardOnCylinder(hi).stands());
  while (hi - lo > 5e-5) {
    const double mid = 0.5 * (lo + hi);
    (boardOnCylinder(mid).stands() ? lo : hi) = mid;
  }
  const double critical = 0.5 * (lo + hi);
  std::printf("[calibration] board on one cylinder: critical offset %.2f mm (static: 50.00 mm)\n",
              critical * 1e3);
  EXPECT_NEAR(critical, 0.05, 0.0015);
  // well inside and well outside the rim: the verdict and the board's fate are clear
  const Report in = boardOnCylinder(0.04);
  EXPECT_TRUE(in.stands()) << in.message;
  EXPECT_LT(result(in, "board").displacement, 1e-3);
  const Report out = boardOnCylinder(0.06);
  EXPECT_FALSE(out.stands()) << out.message;
  EXPECT_GT(result(out, "board").tiltDegrees, 45.0);
  EXPECT_EQ(out.bodies[static_cast<size_t>(out.worstBody)].name, "board");
}

// A cylinder (r 0.05) at the table's edge (x = 0.6): its centre 1 cm inside stands, 1 cm
// beyond the edge falls to the floor.
TEST(Calibration, CylinderOverhangingTheTableEdgeFalls) {
  Stack inside, beyond;
  inside.cylinder("cyl", 0.59, 0);
  beyond.cylinder("cyl", 0.61, 0);
  const Report a = simulate(inside.bodies());
  EXPECT_TRUE(a.stands()) << a.message;
  const Report b = simulate(beyond.bodies());
  EXPECT_FALSE(b.stands()) << b.message;
  EXPECT_GT(result(b, "cyl").displacement, 0.3);  // it lies on the floor, 0.6 m below
  std::printf(
      "[calibration] cylinder at the table edge: inside 1 cm moved %.3f mm; "
      "beyond 1 cm moved %.3f m, tilted %.0f deg\n",
      1e3 * result(a, "cyl").displacement, result(b, "cyl").displacement,
      result(b, "cyl").tiltDegrees);
}

// A board bridging two cylinders 0.2 m apart (its ends on their rims) stands; with one
// cylinder taken away it falls.
TEST(Calibration, BoardBridgingTwoCylindersStands) {
  Stack s;
  s.cylinder("left", -0.1, 0).at(test::kTableTop).cylinder("right", 0.1, 0).board("board", 0, 0);
  const Report r = simulate(s.bodies());
  EXPECT_TRUE(r.stands()) << r.message;
  EXPECT_LT(result(r, "board").maxDisplacement, 1e-3);

  std::vector<Body> oneLeg = s.bodies();
  oneLeg.erase(oneLeg.begin() + 2);  // "right"
  const Report f = simulate(oneLeg);
  EXPECT_FALSE(f.stands()) << f.message;
  EXPECT_TRUE(result(f, "board").moved);
}

// A tall thin block (0.06 x 0.06 x 0.3, 0.65 kg) on a board (1.08 kg) on one cylinder. The
// board alone is 4 cm off centre (1 cm inside the rim: it stands). With the block at the
// board's far end the load's centre of mass is at x = (1.08 * 0.04 + 0.65 * 0.16) / 1.73 =
// 0.085 m, 3.5 cm beyond the rim: it falls. The block above the cylinder's axis (x = 0, load
// at 0.025 m) stands.
TEST(Calibration, LoadWithCentreOfMassOutsideTheSupportFalls) {
  auto tower = [](double blockX) {
    Stack s;
    s.cylinder("cyl", 0, 0).board("board", 0.04, 0).box("block", blockX, 0, 0.06, 0.06, 0.3);
    return simulate(s.bodies());
  };
  const Report over = tower(0.0);
  EXPECT_TRUE(over.stands()) << over.message;
  const Report outside = tower(0.16);
  EXPECT_FALSE(outside.stands()) << outside.message;
  EXPECT_TRUE(result(outside, "board").moved);
  EXPECT_TRUE(result(outside, "block").moved);
  EXPECT_FALSE(result(outside, "cyl").isStatic);
}

}  // namespace
}  // namespace lgp::physics
