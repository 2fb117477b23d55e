// Level 1: the effective end space of small structures, its Jacobian, and known optima.
#include "lgp/levels/end_space.hpp"

#include <gtest/gtest.h>

#include "levels_fixtures.hpp"
#include "lgp/optim/solver.hpp"
#include "support/finite_difference.hpp"

namespace lgp::levels {
namespace {

using fixtures::object;
using fixtures::place;
using fixtures::towerScene;
using scene::ObjectKind;

// cyl1, cyl2 (r 0.05, h 0.2) and a 0.3 x 0.5 board.
scene::Scene boardOnTwoCylinders(Structure* st) {
  const scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.5, 0, 0.7), "table"),
      object("cyl2", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.3, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.5, 0.02), Vec3(0.3, 0, 0.61), "table"),
  });
  *st = initialStructure(sc);
  place(sc, *st, "cyl1", {"build"});
  place(sc, *st, "cyl2", {"build"});
  place(sc, *st, "board1", {"cyl1", "cyl2"});
  return sc;
}

TEST(EndSpace, TermsOfBoardOnTwoCylinders) {
  Structure st;
  const scene::Scene sc = boardOnTwoCylinders(&st);
  EndSpaceProblem p(sc, st);
  EXPECT_EQ(p.dimension(), 9);
  int count[7] = {0, 0, 0, 0, 0, 0, 0};
  for (const TermInfo& t : p.terms()) count[static_cast<int>(t.kind)]++;
  EXPECT_EQ(count[static_cast<int>(TermKind::kSupportArea)], 4 + 4 + 4 + 4);  // round inners
  EXPECT_EQ(count[static_cast<int>(TermKind::kEqualHeight)], 1);
  EXPECT_EQ(count[static_cast<int>(TermKind::kSpread)], 2);
  EXPECT_EQ(count[static_cast<int>(TermKind::kCentring)], 3);  // the board; not on the table
  EXPECT_EQ(count[static_cast<int>(TermKind::kLoadCentring)], 0);
  EXPECT_EQ(count[static_cast<int>(TermKind::kNonPenetration)], 1);  // the two cylinders
  // the board's load over the hull of the two cylinder tops, a capsule (one row); each cylinder
  // carries its share at its own top centre, over its own footprint: constant rows, left out
  EXPECT_EQ(count[static_cast<int>(TermKind::kStability)], 1);
}

TEST(EndSpace, JacobianMatchesFiniteDifferencesDenseAndSparse) {
  scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.5, 0, 0.7), "table"),
      object("blk", ObjectKind::kBlock, Vec3(0.08, 0.1, 0.2), Vec3(-0.3, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.5, 0.02), Vec3(0.3, 0, 0.61), "table"),
      object("blk2", ObjectKind::kBlock, Vec3(0.06, 0.07, 0.1), Vec3(0.6, 0, 0.65), "table"),
      object("cyl3", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(0.8, 0, 0.7), "table"),
  });
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "blk", {"build"});
  place(sc, st, "board1", {"blk", "cyl1"});
  place(sc, st, "blk2", {"board1"});
  place(sc, st, "cyl3", {"board1"});
  EndSpaceProblem p(sc, st);
  // near and far: the exact and the bounding-circle branch of non-penetration
  fixtures::expectJacobianMatches(p, 4, 5);
}

TEST(EndSpace, BoardOnTwoCylindersSpreadsThemToTheBoardEnds) {
  Structure st;
  const scene::Scene sc = boardOnTwoCylinders(&st);
  Rng rng(1);
  const EndSpaceResult r = solveEndSpace(sc, st, defaultEndSpaceSolverOptions(), rng);
  ASSERT_TRUE(r.feasible) << r.report.summary();
  const int c1 = bodyIndex(sc, "cyl1"), c2 = bodyIndex(sc, "cyl2"), b = bodyIndex(sc, "board1");
  // In the board's frame the cylinders sit in opposite corners, inset by their radius:
  // (+-(0.15 - 0.05), +-(0.25 - 0.05)).
  const Pose boardInv = r.poses[b].inverse();
  const Vec3 p1 = boardInv * r.poses[c1].pos, p2 = boardInv * r.poses[c2].pos;
  EXPECT_NEAR(std::abs(p1.x()), 0.10, 2e-3);
  EXPECT_NEAR(std::abs(p1.y()), 0.20, 2e-3);
  EXPECT_NEAR((p1 - p2).head<2>().norm(), 2 * std::hypot(0.1, 0.2), 4e-3);
  EXPECT_LT((p1 + p2).head<2>().norm(), 4e-3);  // the board centred over them
  // heights: cylinders on the build table (top 0.6), the board on top of them
  EXPECT_NEAR(r.poses[c1].pos.z(), 0.7, 1e-12);
  EXPECT_NEAR(r.poses[b].pos.z(), 0.81, 1e-12);
  EXPECT_EQ(r.depth, 2);
  EXPECT_NEAR(r.height, 0.22, 1e-9);
  // r = 10 h + 0.2 (1 + 1 + 4)
  EXPECT_NEAR(r.reward, 20 + 0.2 * 6, 1e-12);
  EXPECT_NEAR(r.score, r.reward - r.cost, 1e-12);
  // the spread cost is what remains: 2 * (0.3 (1 - 0.2236))^2
  EXPECT_NEAR(r.cost, 2 * std::pow(0.3 * (1 - std::hypot(0.1, 0.2)), 2), 2e-3);
  // every support-area inequality holds
  for (size_t i = 0; i < r.terms.size(); ++i) {
    if (r.terms[i].type == optim::TermType::kIneq) {
      EXPECT_LE(r.termValues[i], 1e-3);
    }
  }
}

TEST(EndSpace, UnequalSupportHeightsAreInfeasible) {
  scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.5, 0, 0.7), "table"),
      object("blk", ObjectKind::kBlock, Vec3(0.08, 0.08, 0.1), Vec3(-0.3, 0, 0.65), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.5, 0.02), Vec3(0.3, 0, 0.61), "table"),
  });
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "blk", {"build"});
  place(sc, st, "board1", {"cyl1", "blk"});
  Rng rng(2);
  const EndSpaceResult r = solveEndSpace(sc, st, defaultEndSpaceSolverOptions(), rng);
  EXPECT_FALSE(r.feasible);
  EXPECT_NEAR(r.maxEqViolation, 10 * 0.1, 1e-9);  // 10 x the 0.1 m height difference
}

TEST(EndSpace, CylindersOnOneBoardDoNotOverlapAndStayOnIt) {
  scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.5, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.2, 0.2, 0.02), Vec3(0.3, 0, 0.61), "table"),
      object("cyl2", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.3, 0, 0.7), "table"),
      object("cyl3", ObjectKind::kCylinder, Vec3(0.05, 0.2, 0), Vec3(-0.1, 0, 0.7), "table"),
      object("blk", ObjectKind::kBlock, Vec3(0.06, 0.06, 0.1), Vec3(0.1, 0.3, 0.65), "table"),
  });
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "board1", {"cyl1"});
  place(sc, st, "cyl2", {"board1"});
  place(sc, st, "cyl3", {"board1"});
  place(sc, st, "blk", {"board1"});
  Rng rng(3);
  const EndSpaceResult r = solveEndSpace(sc, st, defaultEndSpaceSolverOptions(), rng);
  ASSERT_TRUE(r.feasible) << r.report.summary() << " ineq " << r.maxIneqViolation;
  const int b = bodyIndex(sc, "board1");
  const Pose inv = r.poses[b].inverse();
  const int c2 = bodyIndex(sc, "cyl2"), c3 = bodyIndex(sc, "cyl3"), k = bodyIndex(sc, "blk");
  EXPECT_GE((r.poses[c2].pos - r.poses[c3].pos).head<2>().norm(), 0.1 - 1e-3);
  for (int c : {c2, c3}) {
    const Vec3 p = inv * r.poses[c].pos;
    EXPECT_LE(std::abs(p.x()), 0.05 + 1e-3);
    EXPECT_LE(std::abs(p.y()), 0.05 + 1e-3);
  }
  // the block's corners inside the board as well
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const Vec3 corner = inv * (r.poses[k] * Vec3(sx * 0.03, sy * 0.03, 0));
      EXPECT_LE(std::abs(corner.x()), 0.1 + 1e-3);
      EXPECT_LE(std::abs(corner.y()), 0.1 + 1e-3);
    }
}

TEST(EndSpace, NothingPlacedHasNoVariables) {
  Structure st;
  const scene::Scene sc = boardOnTwoCylinders(&st);
  const Structure init = initialStructure(sc);
  Rng rng(0);
  const EndSpaceResult r = solveEndSpace(sc, init, defaultEndSpaceSolverOptions(), rng);
  EXPECT_EQ(r.x.size(), 0);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_EQ(r.depth, 0);
}

TEST(Structure, DepthsAndCyclesAndAbove) {
  Structure st;
  const scene::Scene sc = boardOnTwoCylinders(&st);
  const auto d = constructionDepths(sc, st);
  EXPECT_EQ(d[bodyIndex(sc, "build")], 0);
  EXPECT_EQ(d[bodyIndex(sc, "table")], -1);
  EXPECT_EQ(d[bodyIndex(sc, "cyl1")], 1);
  EXPECT_EQ(d[bodyIndex(sc, "board1")], 2);
  EXPECT_EQ(st.above(bodyIndex(sc, "build")).size(), 3u);
  Structure bad = st;
  bad.supporters[bodyIndex(sc, "cyl1")] = {bodyIndex(sc, "board1")};
  EXPECT_THROW(validateStructure(sc, bad), std::invalid_argument);
}

}  // namespace
}  // namespace lgp::levels
