// Level 1's stable formulation: the static-stability inequalities (their values, exact
// Jacobians on every kind of contact patch, locality) and the non-penetration clearance, against
// the paper's formulation.
#include <gtest/gtest.h>

#include <cmath>

#include "levels_fixtures.hpp"
#include "lgp/levels/end_space.hpp"
#include "lgp/optim/solver.hpp"
#include "support/finite_difference.hpp"

namespace lgp::levels {
namespace {

using fixtures::expectJacobianMatches;
using fixtures::object;
using fixtures::place;
using fixtures::towerScene;
using scene::ObjectKind;

const Vec3 kCyl(0.05, 0.2, 0);

int countKind(const EndSpaceProblem& p, TermKind k) {
  int n = 0;
  for (const TermInfo& t : p.terms()) n += t.kind == k;
  return n;
}

// The rows of one kind about one body, at x.
std::vector<double> rowsOf(EndSpaceProblem& p, const VecX& x, TermKind k, int body) {
  VecX phi;
  p.evaluate(x, phi, nullptr);
  std::vector<double> out;
  for (size_t i = 0; i < p.terms().size(); ++i)
    if (p.terms()[i].kind == k && p.terms()[i].body == body) out.push_back(phi[i]);
  return out;
}

// A board on one cylinder carrying a block: one round patch (the cylinder's top).
TEST(Stability, JacobianOnARoundPatch) {
  const scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, kCyl, Vec3(-0.5, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.4, 0.02), Vec3(0.3, 0, 0.61), "table"),
      object("blk", ObjectKind::kBlock, Vec3(0.06, 0.08, 0.12), Vec3(0.6, 0, 0.66), "table"),
  });
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "board1", {"cyl1"});
  place(sc, st, "blk", {"board1"});
  EndSpaceProblem p(sc, st);
  // board1: its load over the cylinder's top (1 row); cyl1: the board's weight over its own
  // footprint (1 row); the block rests on its own footprint with nothing on it: none
  EXPECT_EQ(countKind(p, TermKind::kStability), 2);
  expectJacobianMatches(p, 1);
}

// A board on a block (the block's top is the patch: 4 rows) carrying a cylinder, and a board
// bridging a cylinder and a block of equal height (two patches: the hull's 16 rows).
TEST(Stability, JacobianOnBoxPatchesAndAHull) {
  const scene::Scene sc = towerScene({
      object("blk1", ObjectKind::kBlock, Vec3(0.08, 0.1, 0.2), Vec3(-0.6, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.4, 0.02), Vec3(-0.2, 0, 0.61), "table"),
      object("cyl1", ObjectKind::kCylinder, kCyl, Vec3(0.1, 0, 0.7), "table"),
      object("cyl2", ObjectKind::kCylinder, kCyl, Vec3(0.3, 0, 0.7), "table"),
      object("blk2", ObjectKind::kBlock, Vec3(0.07, 0.09, 0.2), Vec3(0.5, 0, 0.7), "table"),
      object("board2", ObjectKind::kBoard, Vec3(0.3, 0.5, 0.02), Vec3(0.8, 0, 0.61), "table"),
  });
  Structure st = initialStructure(sc);
  place(sc, st, "blk1", {"build"});
  place(sc, st, "board1", {"blk1"});
  place(sc, st, "cyl1", {"board1"});
  place(sc, st, "cyl2", {"build"});
  place(sc, st, "blk2", {"build"});
  place(sc, st, "board2", {"cyl2", "blk2"});
  EndSpaceProblem p(sc, st);
  EXPECT_EQ(
      rowsOf(p, VecX::Zero(p.dimension()), TermKind::kStability, bodyIndex(sc, "board1")).size(),
      4u);
  EXPECT_EQ(
      rowsOf(p, VecX::Zero(p.dimension()), TermKind::kStability, bodyIndex(sc, "board2")).size(),
      16u);
  expectJacobianMatches(p, 2);
}

// Two towers (cylinder, board, cylinder) joined by a bridge board on their top cylinders: each
// lower board carries its top cylinder entirely and half the bridge's load at that cylinder.
scene::Scene bridgeScene(Structure* st) {
  const scene::Scene sc = towerScene({
      object("cylA", ObjectKind::kCylinder, kCyl, Vec3(-0.8, 0, 0.7), "table"),
      object("cylB", ObjectKind::kCylinder, kCyl, Vec3(-0.6, 0, 0.7), "table"),
      object("boardA", ObjectKind::kBoard, Vec3(0.2, 0.2, 0.02), Vec3(-0.3, 0, 0.61), "table"),
      object("boardB", ObjectKind::kBoard, Vec3(0.2, 0.2, 0.02), Vec3(0.0, 0, 0.61), "table"),
      object("cylC", ObjectKind::kCylinder, kCyl, Vec3(0.3, 0, 0.7), "table"),
      object("cylD", ObjectKind::kCylinder, kCyl, Vec3(0.5, 0, 0.7), "table"),
      object("bridge", ObjectKind::kBoard, Vec3(0.2, 0.6, 0.02), Vec3(0.8, 0, 0.61), "table"),
  });
  *st = initialStructure(sc);
  place(sc, *st, "cylA", {"build"});
  place(sc, *st, "cylB", {"build"});
  place(sc, *st, "boardA", {"cylA"});
  place(sc, *st, "boardB", {"cylB"});
  place(sc, *st, "cylC", {"boardA"});
  place(sc, *st, "cylD", {"boardB"});
  place(sc, *st, "bridge", {"cylC", "cylD"});
  return sc;
}

TEST(Stability, BridgeSharesItsLoadAndRowsStayLocal) {
  Structure st;
  const scene::Scene sc = bridgeScene(&st);
  EndSpaceProblem p(sc, st);
  expectJacobianMatches(p, 3);  // the bridge on two cylinders: the capsule row
  // cylC 3 cm off boardA's centre, everything else centred: boardA's load, in cylA's frame,
  // is boardA at 0 and cylC plus half the bridge at 0.03.
  const int boardA = bodyIndex(sc, "boardA"), cylC = bodyIndex(sc, "cylC");
  VecX x = VecX::Zero(p.dimension());
  x[p.bodyVariable(cylC)] = 0.03;
  const double mBoard = 600 * 0.2 * 0.2 * 0.02, mCyl = 600 * M_PI * 0.05 * 0.05 * 0.2;
  const double mBridge = 600 * 0.2 * 0.6 * 0.02;
  const double share = mCyl + 0.5 * mBridge;
  const double g = 0.03 * share / (mBoard + share);
  const double r = 0.05 - 0.01;  // the cylinder's top shrunk by the margin
  const std::vector<double> rows = rowsOf(p, x, TermKind::kStability, boardA);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0], 10 * (g - r), 1e-12);
  // The rows about tower A never touch tower B's joints.
  VecX phi;
  MatX J;
  Rng rng(5);
  p.evaluate(p.initialGuess(rng), phi, &J);
  for (size_t i = 0; i < p.terms().size(); ++i) {
    if (p.terms()[i].kind != TermKind::kStability || p.terms()[i].body != boardA) continue;
    for (const char* other : {"cylB", "boardB", "cylD", "bridge"})
      EXPECT_EQ(J.row(i).segment(p.bodyVariable(bodyIndex(sc, other)), 3).norm(), 0.0) << other;
  }
}

// A board resting 9 cm off its cylinder's axis, with the soft centring terms switched off:
// the paper's NLP calls that feasible (the cylinder's top lies under the board), though the board
// tips; the stable one moves it back to the rim of the shrunk disc.
TEST(Stability, HoldsWhereThePapersNlpLetsTheBoardTip) {
  scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, kCyl, Vec3(-0.5, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.3, 0.02), Vec3(0.3, 0, 0.61), "table"),
  });
  sc.objective.centringWeightSingle = 0;
  sc.objective.centringWeightSeveral = 0;
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "board1", {"cyl1"});
  const int board = bodyIndex(sc, "board1"), cyl = bodyIndex(sc, "cyl1");
  auto offset = [&](const EndSpaceResult& r) {
    return (r.poses[board].pos - r.poses[cyl].pos).head<2>().norm();
  };
  VecX start = VecX::Zero(6);
  start[3] = 0.09;
  Rng rng(0);
  for (scene::Formulation f : {scene::Formulation::kPaper, scene::Formulation::kStable}) {
    sc.objective.formulation = f;
    const EndSpaceResult r = solveEndSpace(sc, st, defaultEndSpaceSolverOptions(), rng, {}, &start);
    ASSERT_TRUE(r.feasible) << scene::formulationName(f) << ": " << r.report.summary();
    if (f == scene::Formulation::kPaper) {
      EXPECT_NEAR(offset(r), 0.09, 1e-9);
    } else {
      EXPECT_LE(offset(r), 0.04 + 1e-4);
      EXPECT_GE(offset(r), 0.03);  // moved only as far as needed
    }
  }
}

// A board on two cylinders 0.2 m apart: its load (the board alone) must lie within the shrunk
// radius (0.04) of the segment between the cylinder tops.
TEST(Stability, CapsuleOfTwoCylinders) {
  const scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, kCyl, Vec3(-0.5, 0, 0.7), "table"),
      object("cyl2", ObjectKind::kCylinder, kCyl, Vec3(-0.3, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.4, 0.3, 0.02), Vec3(0.3, 0, 0.61), "table"),
  });
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "cyl2", {"build"});
  place(sc, st, "board1", {"cyl1", "cyl2"});
  EndSpaceProblem p(sc, st);
  const int board = bodyIndex(sc, "board1");
  VecX x = VecX::Zero(p.dimension());
  x[p.bodyVariable(bodyIndex(sc, "cyl2"))] = 0.2;  // cyl2 0.2 m along x from cyl1
  for (double side : {0.03, 0.07}) {
    // the board's centre 0.1 m along the axis (between the two) and `side` beside it
    x[p.bodyVariable(board)] = 0.1;
    x[p.bodyVariable(board) + 1] = side;
    const std::vector<double> rows = rowsOf(p, x, TermKind::kStability, board);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_NEAR(rows[0], 10 * (side - 0.04), 1e-12) << side;
  }
  // beyond an end: the distance to that cylinder's centre
  x[p.bodyVariable(board)] = 0.25;
  x[p.bodyVariable(board) + 1] = 0.03;
  EXPECT_NEAR(rowsOf(p, x, TermKind::kStability, board)[0], 10 * (std::hypot(0.05, 0.03) - 0.04),
              1e-12);
  expectJacobianMatches(p, 4);
}

TEST(Stability, PaperFormulationHasNeitherStabilityNorNonPenetration) {
  Structure st;
  scene::Scene sc = bridgeScene(&st);
  EndSpaceProblem stable(sc, st);
  EXPECT_GT(countKind(stable, TermKind::kStability), 0);
  EXPECT_GT(countKind(stable, TermKind::kNonPenetration), 0);
  sc.objective.formulation = scene::Formulation::kPaper;
  EndSpaceProblem paper(sc, st);
  EXPECT_EQ(countKind(paper, TermKind::kStability), 0);
  EXPECT_EQ(countKind(paper, TermKind::kNonPenetration), 0);
  EXPECT_EQ(countKind(paper, TermKind::kSupportArea), countKind(stable, TermKind::kSupportArea));
}

// Two cylinders on one board: centring pulls both to its centre, the clearance keeps them
// 0.1 m (two radii) plus the clearance apart.
TEST(Stability, ClearanceKeepsNeighboursApart) {
  scene::Scene sc = towerScene({
      object("cyl1", ObjectKind::kCylinder, kCyl, Vec3(-0.5, 0, 0.7), "table"),
      object("board1", ObjectKind::kBoard, Vec3(0.3, 0.3, 0.02), Vec3(0.3, 0, 0.61), "table"),
      object("cyl2", ObjectKind::kCylinder, kCyl, Vec3(-0.3, 0, 0.7), "table"),
      object("cyl3", ObjectKind::kCylinder, kCyl, Vec3(-0.1, 0, 0.7), "table"),
  });
  sc.objective.clearance = 0.005;
  Structure st = initialStructure(sc);
  place(sc, st, "cyl1", {"build"});
  place(sc, st, "board1", {"cyl1"});
  place(sc, st, "cyl2", {"board1"});
  place(sc, st, "cyl3", {"board1"});
  Rng rng(7);
  const EndSpaceResult r = solveEndSpace(sc, st, defaultEndSpaceSolverOptions(), rng);
  ASSERT_TRUE(r.feasible) << r.report.summary();
  const double d =
      (r.poses[bodyIndex(sc, "cyl2")].pos - r.poses[bodyIndex(sc, "cyl3")].pos).head<2>().norm();
  EXPECT_GE(d, 0.1 + 0.005 - 1e-4);
  EXPECT_LE(d, 0.1 + 0.005 + 2e-3);  // no farther than the clearance asks
}

}  // namespace
}  // namespace lgp::levels
