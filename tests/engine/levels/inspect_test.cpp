// Level 1 explained in the workbench's terms (levels::level1Violations): the violated terms of a
// level-1 result, largest first, with the bodies they concern and the scale divided out.
#include "lgp/levels/inspect.hpp"

#include <gtest/gtest.h>

#include "levels_fixtures.hpp"

namespace lgp::levels {
namespace {

using fixtures::object;
using fixtures::place;
using fixtures::towerScene;
using scene::ObjectKind;

// A board on a 0.2 m pillar and a 0.1 m block: its supporters' tops differ by 0.1 m, which no
// placement fixes (EndSpace.UnequalSupportHeightsAreInfeasible).
TEST(Level1Violations, UnequalSupportHeightsNameTheBoardAndTheLowSupporter) {
  const scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.5, 0, 0.7), "table"),
      object("blk", ObjectKind::kBlock, Vec3(0.08, 0.08, 0.1), Vec3(-0.3, 0, 0.65), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.5, 0.02), Vec3(0.3, 0, 0.61), "table"),
  });
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "blk", {"build"});
  place(sc, st, "board1", {"cyl1", "blk"});
  Rng rng(2);
  Level1Inspection in;
  in.structure = st;
  in.result = solveEndSpace(sc, st, defaultEndSpaceSolverOptions(), rng);
  ASSERT_FALSE(in.result.feasible);
  const std::vector<Violation> v = level1Violations(sc, in);
  ASSERT_FALSE(v.empty());
  // The equality of heights, off by the 0.1 m difference (its rows carry support_precision 10).
  const Violation& w = v.front();
  EXPECT_EQ(w.term, "equal_height");
  EXPECT_EQ(w.type, "eq");
  EXPECT_EQ(w.names, (std::vector<std::string>{"board1", "blk"}));
  EXPECT_EQ(w.bodies, (std::vector<int>{bodyIndex(sc, "board1"), bodyIndex(sc, "blk")}));
  EXPECT_EQ(w.label, "equal_height: board1 on blk");
  EXPECT_EQ(w.slice, -1);
  EXPECT_NEAR(w.value, 0.1, 1e-9);
  EXPECT_NEAR(w.tolerance, EndSpaceOptions().feasibilityTolerance / 10, 1e-15);
  EXPECT_GT(w.value, w.tolerance);
  for (size_t i = 1; i < v.size(); ++i) {
    EXPECT_GE(v[i - 1].value, v[i].value);
    EXPECT_FALSE(v[i].term == w.term && v[i].bodies == w.bodies);  // each term once
  }
  EXPECT_LE(level1Violations(sc, in, 1).size(), 1u);
}

TEST(Level1Violations, AFeasibleStateHasNone) {
  const scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.5, 0, 0.7), "table"),
      object("cyl2", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.3, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.5, 0.02), Vec3(0.3, 0, 0.61), "table"),
  });
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "cyl2", {"build"});
  place(sc, st, "board1", {"cyl1", "cyl2"});
  Rng rng(1);
  Level1Inspection in;
  in.result = solveEndSpace(sc, st, defaultEndSpaceSolverOptions(), rng);
  ASSERT_TRUE(in.result.feasible);
  EXPECT_TRUE(level1Violations(sc, in).empty());
}

}  // namespace
}  // namespace lgp::levels
