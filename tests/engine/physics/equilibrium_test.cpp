// physics::equilibriumMargin on hand-built stacks whose margins follow from the geometry: the
// distance of each centre of mass (with its load) from the edge of the patch that carries it,
// or half the width of a patch where the centre of mass is over its middle.
#include "lgp/physics/equilibrium.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "towers.hpp"

namespace lgp::physics {
namespace {

using test::kPi;
using test::Stack;

// The bisection returns a feasible shrink within `resolution` below the true margin; the LP's
// tolerances move it by far less than this slack.
constexpr double kSlack = 1e-6;

void expectMargin(const MarginResult& r, double expected, const MarginOptions& o = {}) {
  EXPECT_TRUE(r.equilibrium) << r.message;
  EXPECT_LE(r.margin, expected + kSlack);
  EXPECT_GE(r.margin, expected - o.resolution - kSlack);
}

void expectNoEquilibrium(const MarginResult& r) {
  EXPECT_FALSE(r.equilibrium);
  EXPECT_EQ(r.margin, -1);
}

double area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i)
    a += p[i].x() * p[(i + 1) % p.size()].y() - p[i].y() * p[(i + 1) % p.size()].x();
  return 0.5 * a;
}

Body box(const std::string& name, const Vec3& centre, const Vec3& size, double mass,
         double yaw = 0) {
  return {name, geom::Shape::box(size.x(), size.y(), size.z()), Pose::fromXYZYaw(centre, yaw),
          mass};
}

TEST(EquilibriumMargin, CentredBlockShrinksToHalfItsWidth) {
  Stack s;
  s.box("block", 0, 0, 0.1, 0.1, 0.1);
  const MarginResult r = equilibriumMargin(s.bodies());
  expectMargin(r, 0.05);
  EXPECT_EQ(r.limiting, "block");
  EXPECT_TRUE(r.unsupported.empty());
  EXPECT_TRUE(r.message.empty());
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0].lower, 0);
  EXPECT_EQ(r.contacts[0].upper, 1);
  EXPECT_NEAR(area(r.contacts[0].patch), 0.01, 1e-12);  // counter-clockwise, the whole bottom

  // Yaw turns the patch, not its inradius.
  s.bodies()[1].pose = Pose::fromXYZYaw(s.bodies()[1].pose.pos, 0.5);
  const MarginResult turned = equilibriumMargin(s.bodies());
  expectMargin(turned, 0.05);
  ASSERT_EQ(turned.contacts.size(), 1u);
  EXPECT_NEAR(area(turned.contacts[0].patch), 0.01, 1e-12);
}

TEST(EquilibriumMargin, OffCentreBoardOnAPillar) {
  // The patch is the pillar's top, x in [-0.05, 0.05]; the board's centre of mass is at
  // x = 0.03, 0.02 inside the edge. The pillar with the board (0.6 and 0.48 kg) has its
  // combined centre at x = 0.0133, 0.0367 inside the table patch: the board limits.
  Stack s;
  s.box("pillar", 0, 0, 0.1, 0.1, 0.1).box("board", 0.03, 0, 0.4, 0.1, 0.02);
  const MarginResult r = equilibriumMargin(s.bodies());
  expectMargin(r, 0.02);
  EXPECT_EQ(r.limiting, "board");
  ASSERT_EQ(r.contacts.size(), 2u);
  EXPECT_NEAR(area(r.contacts[1].patch), 0.01, 1e-12);

  // Its centre 1 cm beyond the pillar's edge: no compressive forces hold it.
  Stack over;
  over.box("pillar", 0, 0, 0.1, 0.1, 0.1).box("board", 0.06, 0, 0.4, 0.1, 0.02);
  const MarginResult fall = equilibriumMargin(over.bodies());
  expectNoEquilibrium(fall);
  EXPECT_EQ(fall.limiting, "board");
  EXPECT_TRUE(fall.unsupported.empty());
}

Stack bridge(double boardX, double boardLength) {
  Stack s;
  s.box("left", -0.15, 0, 0.1, 0.1, 0.1).at(test::kTableTop);
  s.box("right", 0.15, 0, 0.1, 0.1, 0.1);
  s.box("board", boardX, 0, boardLength, 0.1, 0.02);
  return s;
}

TEST(EquilibriumMargin, BridgeHoldsWhileBothPatchesLast) {
  // Patches x in [-0.2, -0.1] and [0.1, 0.2], 0.1 wide in y, the board's centre between them:
  // balanced until both vanish at 0.05 (with the pillars' own patches on the table).
  const MarginResult r = equilibriumMargin(bridge(0, 0.5).bodies());
  expectMargin(r, 0.05);
  EXPECT_EQ(r.limiting, "board");
  EXPECT_EQ(r.contacts.size(), 4u);

  // Centred at x = 0.1 (spanning [-0.15, 0.35]): the left patch is x in [-0.15, -0.1], gone
  // at 0.025; then the right one alone, x in [0.1 + d, 0.2 - d], does not reach the centre.
  const MarginResult shifted = equilibriumMargin(bridge(0.1, 0.5).bodies());
  expectMargin(shifted, 0.025);
  EXPECT_EQ(shifted.limiting, "board");

  // 0.8 long centred at x = 0.25: the centre of mass is beyond the right pillar (x <= 0.2).
  const MarginResult over = equilibriumMargin(bridge(0.25, 0.8).bodies());
  expectNoEquilibrium(over);
  EXPECT_EQ(over.limiting, "board");
  EXPECT_EQ(over.contacts.size(), 4u);
}

TEST(StackLevels, CountsTheLongestChainOfRestingFreeBodies) {
  EXPECT_EQ(stackLevels({test::table()}), 0);  // nothing free
  Stack loose;
  loose.cylinder("a", -0.3, 0).at(test::kTableTop).cylinder("b", 0.3, 0);
  EXPECT_EQ(stackLevels(loose.bodies()), 1);
  Stack column;
  for (int i = 0; i < 6; ++i)
    column.cylinder("c" + std::to_string(i), 0, 0).board("b" + std::to_string(i), 0, 0);
  EXPECT_EQ(stackLevels(column.bodies()), 12);
  // The bridge's board rests on two pillars: one chain of 2 below the load.
  EXPECT_EQ(stackLevels(bridge(0, 0.5).bodies()), 2);
  EXPECT_EQ(restingContacts(bridge(0, 0.5).bodies()).size(), 4u);
  // Shuffled input order changes nothing: the chain is found from the heights.
  std::vector<Body> shuffled = column.bodies();
  std::reverse(shuffled.begin(), shuffled.end());
  EXPECT_EQ(stackLevels(shuffled), 12);
  // A piece hovering 1 cm above the column is not part of it.
  column.at(column.top() + 0.01).board("hover", 0, 0);
  EXPECT_EQ(stackLevels(column.bodies()), 12);
}

TEST(EquilibriumMargin, FloatingBodyIsUnsupported) {
  Stack s;
  s.at(test::kTableTop + 0.01).box("block", 0, 0, 0.1, 0.1, 0.1);
  const MarginResult r = equilibriumMargin(s.bodies());
  expectNoEquilibrium(r);
  EXPECT_EQ(r.unsupported, std::vector<int>{1});
  EXPECT_TRUE(r.contacts.empty());
  EXPECT_TRUE(r.limiting.empty());

  // A 1 mm gap is within the default touch tolerance (2 mm).
  Stack near;
  near.at(test::kTableTop + 0.001).box("block", 0, 0, 0.1, 0.1, 0.1);
  expectMargin(equilibriumMargin(near.bodies()), 0.05);
}

// A block A on the table, a board B on A whose own centre is 0.04 off A's axis, and optionally
// a cylinder C on B: 1 kg each, so the load on A's top is at the mean of B's and C's centres.
std::vector<Body> twoLevels(bool withC, double cx, double cr) {
  std::vector<Body> b = {test::table(), box("A", {0, 0, 0.65}, {0.1, 0.1, 0.1}, 1.0),
                         box("B", {0.04, 0, 0.71}, {0.4, 0.1, 0.02}, 1.0)};
  if (withC)
    b.push_back({"C", geom::Shape::cylinder(cr, 0.1), Pose::translation({cx, 0, 0.77}), 1});
  return b;
}

TEST(EquilibriumMargin, LoadAboveShiftsTheBalanceBelow) {
  // B alone: 0.05 - 0.04 from the edge of A's top.
  const MarginResult alone = equilibriumMargin(twoLevels(false, 0, 0));
  expectMargin(alone, 0.01);
  EXPECT_EQ(alone.limiting, "B");

  // C (r = 0.04) at x = -0.08 moves the load on A's top to x = -0.02: 0.03 from the edge.
  // C's own margin is its polygon's inradius, 0.04 cos(pi / 32) = 0.0398, and A with B and C
  // (centre x = -0.0133) has 0.0367: B limits.
  const MarginResult loaded = equilibriumMargin(twoLevels(true, -0.08, 0.04));
  expectMargin(loaded, 0.03);
  EXPECT_EQ(loaded.limiting, "B");

  // A thinner C (r = 0.02) limits first: 0.02 cos(pi / 32) = 0.019904.
  const MarginResult thin = equilibriumMargin(twoLevels(true, -0.08, 0.02));
  expectMargin(thin, 0.02 * std::cos(kPi / 32));
  EXPECT_EQ(thin.limiting, "C");

  // C at x = +0.1 puts the load at x = 0.07, beyond A's top: C stands on B, B tips.
  const MarginResult tips = equilibriumMargin(twoLevels(true, 0.1, 0.04));
  expectNoEquilibrium(tips);
  EXPECT_EQ(tips.limiting, "B");
}

TEST(EquilibriumMargin, TurningTheWholeSceneChangesNothing) {
  // Turned about the world z axis and moved, no patch edge or lever arm is axis-aligned.
  for (int k = 1; k <= 12; ++k) {
    const Pose turn = Pose::fromXYZYaw({0.003 * k, -0.002 * k, 0}, 0.29 * k);
    for (auto [withC, cx, cr, expected, limiting] :
         {std::tuple{false, 0.0, 0.0, 0.01, "B"},
          {true, -0.08, 0.04, 0.03, "B"},
          {true, -0.08, 0.02, 0.02 * std::cos(kPi / 32), "C"}}) {
      std::vector<Body> b = twoLevels(withC, cx, cr);
      for (Body& body : b) body.pose = turn * body.pose;
      const MarginResult r = equilibriumMargin(b);
      expectMargin(r, expected);
      EXPECT_EQ(r.limiting, limiting) << "turn " << k;
    }
  }
}

TEST(EquilibriumMargin, StaircaseLimitsAtTheWeakestInterface) {
  // Ten equal blocks 0.1 wide, block k at x = 0.005 k. Above the interface under block k the
  // load's centre is at 0.0025 (k + 9), the patch's right edge at 0.005 (k - 1) + 0.05: the
  // distance is 0.0225 + 0.0025 k for k >= 1 (0.0275 on the table), least under block 1.
  Stack s;
  for (int k = 0; k < 10; ++k) {
    std::string name = "b";  // not "b" + to_string: GCC 12's -Wrestrict false positive
    name += std::to_string(k);
    s.box(name, 0.005 * k, 0, 0.1, 0.1, 0.05);
  }
  const MarginResult r = equilibriumMargin(s.bodies());
  expectMargin(r, 0.025);
  EXPECT_EQ(r.limiting, "b1");
  EXPECT_EQ(r.contacts.size(), 10u);
}

TEST(EquilibriumMargin, CylinderMarginIsTheInscribedPolygonsInradius) {
  Stack s;
  s.cylinder("cyl", 0.1, -0.05, 0.05, 0.2);
  const MarginResult r = equilibriumMargin(s.bodies());
  expectMargin(r, 0.05 * std::cos(kPi / 32));
  EXPECT_EQ(r.limiting, "cyl");
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0].patch.size(), 32u);

  MarginOptions o;
  o.circleSides = 8;
  expectMargin(equilibriumMargin(s.bodies(), o), 0.05 * std::cos(kPi / 8), o);
}

TEST(EquilibriumMargin, MeshStandsOnItsBottomFace) {
  // A frustum: bottom square of half width 0.03, top 0.05; centre of mass at the frame origin.
  auto mesh = std::make_shared<geom::TriangleMesh>();
  for (double z : {-0.05, 0.05})
    for (double x : {-1.0, 1.0})
      for (double y : {-1.0, 1.0}) {
        const double h = z < 0 ? 0.03 : 0.05;
        mesh->vertices.emplace_back(h * x, h * y, z);
      }
  std::vector<Body> b = {
      test::table(),
      {"frustum", geom::Shape::fromMesh(mesh), Pose::fromXYZYaw({0, 0, 0.65}, 0.3), 1.0}};
  expectMargin(equilibriumMargin(b), 0.03);
  // A block on its top: the top face (half width 0.05) carries it.
  b.push_back(box("block", {0.02, 0, 0.75}, {0.1, 0.1, 0.1}, 1.0, 0.3));
  const MarginResult r = equilibriumMargin(b);
  EXPECT_TRUE(r.equilibrium);
  ASSERT_EQ(r.contacts.size(), 2u);
  EXPECT_GT(area(r.contacts[1].patch), 0.005);
}

TEST(EquilibriumMargin, WideBlockHoldsOverTheWholeRange) {
  Stack s;
  s.box("slab", 0, 0, 0.4, 0.4, 0.05);
  const MarginResult r = equilibriumMargin(s.bodies());
  EXPECT_TRUE(r.equilibrium);
  EXPECT_EQ(r.margin, MarginOptions{}.maxMargin);
  EXPECT_TRUE(r.limiting.empty());

  // Only tables: nothing to balance.
  const MarginResult tables = equilibriumMargin({test::table()});
  EXPECT_TRUE(tables.equilibrium);
  EXPECT_EQ(tables.margin, MarginOptions{}.maxMargin);
}

// The end configuration of a generated tower (lgp gen --objects 30 --seed 103 --blocks 0.4
// --cylinders 0.3 --cup, its plan's column): centred to 1e-9 m, 18 bodies, hundreds of vertex
// forces for 54 equations. GLPK's floating-point simplex called it infeasible at every shrink
// (it stands in the simulation); the margin is the smallest patch's: block5's 0.066 m side on
// board3, 0.033 m.
TEST(EquilibriumMargin, AGeneratedColumnIsInEquilibrium) {
  const std::vector<Body> bodies = {
      {"build_table", geom::Shape::box(0.6, 0.6, 0.05), Pose::translation({1.47, 0.0, 0.575}), 0.0},
      {"cyl7", geom::Shape::cylinder(0.05, 0.2),
       Pose::translation({1.5336040687177162, -0.10118268399563701, 0.7}), 0.9424777960769382},
      {"board6", geom::Shape::box(0.118, 0.457, 0.02),
       Pose::translation({1.5336041169467398, -0.1011826839062063, 0.8099999999999999}),
       0.6471120000000001},
      {"cyl5", geom::Shape::cylinder(0.05, 0.2),
       Pose::translation({1.5336040908534847, -0.10118268504272626, 0.9199999999999999}),
       0.9424777960769382},
      {"board4", geom::Shape::box(0.379, 0.455, 0.02),
       Pose::translation({1.5336040895259981, -0.10118268377967093, 1.03}), 2.0693400000000004},
      {"cyl6", geom::Shape::cylinder(0.05, 0.2),
       Pose::translation({1.533604089906794, -0.10118268387948712, 1.1400000000000001}),
       0.9424777960769382},
      {"board1", geom::Shape::box(0.165, 0.483, 0.02),
       Pose::translation({1.5336040902916794, -0.10118268390603312, 1.2500000000000002}),
       0.9563400000000001},
      {"cyl2", geom::Shape::cylinder(0.05, 0.2),
       Pose::translation({1.5336040926844856, -0.10118268503724505, 1.3600000000000003}),
       0.9424777960769382},
      {"board5", geom::Shape::box(0.359, 0.657, 0.02),
       Pose::translation({1.533604091085953, -0.10118268424957214, 1.4700000000000004}), 2.830356},
      {"cyl1", geom::Shape::cylinder(0.05, 0.2),
       Pose::translation({1.5336040899161076, -0.10118268332807415, 1.5800000000000005}),
       0.9424777960769382},
      {"board3", geom::Shape::box(0.161, 0.589, 0.02),
       Pose::translation({1.533604091801926, -0.10118268465140683, 1.6900000000000006}), 1.137948},
      {"block5", geom::Shape::box(0.088, 0.066, 0.189),
       Pose::translation({1.5336040912076099, -0.1011826834945938, 1.7945000000000007}), 0.6586272},
      {"board2", geom::Shape::box(0.247, 0.219, 0.02),
       Pose::translation({1.5336040916972, -0.10118268414372074, 1.8990000000000007}), 0.649116},
      {"cyl9", geom::Shape::cylinder(0.05, 0.2),
       Pose::translation({1.533604090289551, -0.10118268508162803, 2.009000000000001}),
       0.9424777960769382},
      {"board8", geom::Shape::box(0.168, 0.687, 0.02),
       Pose::translation({1.5336040915410507, -0.10118268371672878, 2.1190000000000007}),
       1.3849920000000002},
      {"block12", geom::Shape::box(0.073, 0.087, 0.182),
       Pose::translation({1.5336040912971916, -0.10118268397261088, 2.2200000000000006}),
       0.6935291999999998},
      {"board7", geom::Shape::box(0.361, 0.458, 0.02),
       Pose::translation({1.5336040911567914, -0.101182684137246, 2.3210000000000006}), 1.984056},
      {"block3", geom::Shape::box(0.088, 0.08, 0.179),
       Pose::translation({1.5336040911629778, -0.10118268414260524, 2.4205000000000005}),
       0.7560959999999999},
      {"cup", geom::Shape::cylinder(0.04, 0.1),
       Pose::translation({1.533604091116853, -0.10118268416020788, 2.5600000000000005}),
       0.20106192982974677},
  };
  const MarginResult r = equilibriumMargin(bodies);
  EXPECT_TRUE(r.equilibrium) << r.message;
  expectMargin(r, 0.033);
}

// A column of 100 boards: every patch goes at once, and two runs answer the same.
TEST(EquilibriumMargin, TallColumnIsDeterministic) {
  Stack s;
  for (int k = 0; k < 100; ++k) {
    std::string name = "b";
    name += std::to_string(k);
    s.box(name, 0, 0, 0.1, 0.1, 0.02);
  }
  const MarginResult r = equilibriumMargin(s.bodies());
  expectMargin(r, 0.05);
  EXPECT_EQ(r.limiting, "b99");  // the top body is checked first
  const MarginResult again = equilibriumMargin(s.bodies());
  EXPECT_EQ(again.margin, r.margin);
  EXPECT_EQ(again.limiting, r.limiting);
}

TEST(EquilibriumMargin, InvalidOptionsThrow) {
  const std::vector<Body> bodies = Stack().box("block", 0, 0, 0.1, 0.1, 0.1).bodies();
  std::string why;
  EXPECT_TRUE(MarginOptions{}.IsValid(&why));
  for (const char* field :
       {"touchTolerance", "resolution", "maxMargin", "circleSides", "gravity"}) {
    MarginOptions o;
    const std::string f = field;
    if (f == "touchTolerance") o.touchTolerance = -0.001;
    if (f == "resolution") o.resolution = 0;
    if (f == "maxMargin") o.maxMargin = NAN;
    if (f == "circleSides") o.circleSides = 2;
    if (f == "gravity") o.gravity = 0;
    EXPECT_FALSE(o.IsValid(&why)) << f;
    EXPECT_NE(why.find(f), std::string::npos) << why;
    EXPECT_FALSE(o.IsValid(nullptr));
    EXPECT_THROW(equilibriumMargin(bodies, o), std::invalid_argument) << f;
  }
}

TEST(EquilibriumMargin, BadBodiesAreReportedNotThrown) {
  const MarginResult none = equilibriumMargin({});
  expectNoEquilibrium(none);
  EXPECT_FALSE(none.message.empty());

  Stack s;
  s.box("block", 0, 0, 0.1, 0.1, 0.1);
  std::vector<Body> b = s.bodies();
  b[1].pose.pos.x() = NAN;
  MarginResult r = equilibriumMargin(b);
  expectNoEquilibrium(r);
  EXPECT_NE(r.message.find("'block'"), std::string::npos) << r.message;

  b = s.bodies();
  b[1].mass = -1;
  r = equilibriumMargin(b);
  expectNoEquilibrium(r);
  EXPECT_NE(r.message.find("mass"), std::string::npos) << r.message;

  b = s.bodies();
  b[1].shape.size.y() = 0;
  expectNoEquilibrium(equilibriumMargin(b));

  b = s.bodies();
  b[1].shape = geom::Shape::fromMesh(std::make_shared<geom::TriangleMesh>());
  expectNoEquilibrium(equilibriumMargin(b));

  // Tilted 20 degrees about x: not upright, reported, not measured.
  b = s.bodies();
  b[1].pose.rot = Quat(Eigen::AngleAxisd(20 * kPi / 180, Vec3::UnitX()));
  r = equilibriumMargin(b);
  expectNoEquilibrium(r);
  EXPECT_EQ(r.unsupported, std::vector<int>{1});
  EXPECT_TRUE(r.message.empty());

  // A sphere has no flat face: it rests on nothing.
  b = s.bodies();
  b[1].shape = geom::Shape::sphere(0.05);
  r = equilibriumMargin(b);
  expectNoEquilibrium(r);
  EXPECT_EQ(r.unsupported, std::vector<int>{1});
}

}  // namespace
}  // namespace lgp::physics
