// The path's structure: mode validation, the band (no row couples slices more than k = 2
// apart), a fixed sparsity pattern, linear growth in T, interpolation and frame poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "komo_fixtures.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/komo/problem.hpp"
#include "lgp/komo/solve.hpp"

namespace lgp::komo {
namespace {

using fixtures::World;
using optim::TermType;

const Pose kTarget(Vec3(0.1, 1.0, 0.65), Quat::Identity());

// A pick and place path of T slices with every term type: picks at T/3, places at 2T/3.
Path everyTermPath(const World& w, int T) {
  const int pick = T / 3, place = 2 * T / 3, last = T - 1;
  Path path(w.model, T, 0.1, w.q0);
  path.addMode(pick + 1, fixtures::heldModel(w));
  path.addMode(place + 1, fixtures::placedModel(w, kTarget));
  path.pairRules(1).exclude(w.hand, w.box);
  path.addTerm(acceleration(), TermType::kSos, 1.0, 0, last);
  path.addTerm(velocity(w.robotCoords), TermType::kSos, 0.1, 0, last);
  path.addTerm(quaternionNorm(), TermType::kSos, 1.0, 0, last);
  VecX home(3);
  home << 0, 0, 0;
  path.addTerm(homing({0, 1, 2}, home), TermType::kSos, 0.01, 0, last);
  path.addTerm(relativePose(w.manip, w.box, Pose()), TermType::kEq, 1e2, pick, pick);
  MatX A(2, 1);
  A << 1, -1;
  path.addTerm(linear({w.manipCoords[2]}, A, Vec2(-0.04, 0.06)), TermType::kIneq, 1.0, pick, pick);
  path.addTerm(velocity(w.robotCoords), TermType::kEq, 1.0, pick, pick);
  path.addTerm(acceleration(w.robotCoords), TermType::kEq, 1.0, pick, pick);
  path.addTerm(coordinateChange(w.manipCoords), TermType::kEq, 1.0, pick + 1, place);
  path.addTerm(pose(w.box, kTarget), TermType::kEq, 1e2, place, place);
  path.addTerm(position(w.hand, Vec3::Zero(), Vec3(0, 0.3, 1.2)), TermType::kSos, 1.0, last, last);
  path.addTerm(collision(0.02), TermType::kIneq, 1.0, 0, last);
  return path;
}

// Slice of a column.
int sliceOf(int col, int nq) { return col / nq; }

TEST(KomoPath, NoRowCouplesSlicesMoreThanTwoApart) {
  const World w = fixtures::paperWorld();
  const int nq = w.model->nq(), T = 90;
  Path path = everyTermPath(w, T);
  PathProblem problem(path);
  const optim::SparseJacobian& J = problem.pattern();
  ASSERT_EQ(J.cols(), T * nq);
  int widest = 0;
  for (int r = 0; r < J.rows(); ++r) {
    const int b = J.outerIndexPtr()[r], e = J.outerIndexPtr()[r + 1];
    if (b == e) continue;
    const int span = sliceOf(J.innerIndexPtr()[e - 1], nq) - sliceOf(J.innerIndexPtr()[b], nq);
    widest = std::max(widest, span);
  }
  EXPECT_LE(widest, 2);
  EXPECT_EQ(widest, 2);  // the accelerations do reach two slices back
  // Hence the Newton matrix J^T J has half-bandwidth < 3 nq.
  int band = 0;
  for (int r = 0; r < J.rows(); ++r) {
    const int b = J.outerIndexPtr()[r], e = J.outerIndexPtr()[r + 1];
    if (b < e) band = std::max(band, J.innerIndexPtr()[e - 1] - J.innerIndexPtr()[b]);
  }
  EXPECT_LT(band, 3 * nq);
}

TEST(KomoPath, PatternIsStableAcrossEvaluations) {
  const World w = fixtures::paperWorld();
  Path path = everyTermPath(w, 30);
  PathProblem problem(path);
  const optim::SparseJacobian P = problem.pattern();
  Rng rng(3);
  optim::SparseJacobian J;
  VecX phi;
  for (int trial = 0; trial < 3; ++trial) {
    VecX x = interpolate(path, {});
    for (int i = 0; i < x.size(); ++i) x[i] += rng.uniform(-0.3, 0.3);
    problem.evaluateSparse(x, phi, &J);
    ASSERT_EQ(J.nonZeros(), P.nonZeros());
    EXPECT_TRUE(std::equal(P.outerIndexPtr(), P.outerIndexPtr() + P.rows() + 1, J.outerIndexPtr()));
    EXPECT_TRUE(std::equal(P.innerIndexPtr(), P.innerIndexPtr() + P.nonZeros(), J.innerIndexPtr()));
  }
}

// Jacobian nonzeros and rows grow by the same amount per slice, and the band does not grow.
TEST(KomoPath, SizeGrowsLinearlyInTheNumberOfSlices) {
  const World w = fixtures::paperWorld();
  std::vector<long> nnz, rows;
  std::vector<int> band;
  for (int T : {60, 120, 240}) {
    Path path = everyTermPath(w, T);
    PathProblem problem(path);
    const optim::SparseJacobian& J = problem.pattern();
    nnz.push_back(J.nonZeros());
    rows.push_back(J.rows());
    int b = 0;
    for (int r = 0; r < J.rows(); ++r) {
      const int s = J.outerIndexPtr()[r], e = J.outerIndexPtr()[r + 1];
      if (s < e) b = std::max(b, J.innerIndexPtr()[e - 1] - J.innerIndexPtr()[s]);
    }
    band.push_back(b);
  }
  EXPECT_EQ(nnz[2] - nnz[1], 2 * (nnz[1] - nnz[0]));
  EXPECT_EQ(rows[2] - rows[1], 2 * (rows[1] - rows[0]));
  EXPECT_EQ(band[0], band[1]);
  EXPECT_EQ(band[1], band[2]);
}

// A term's target shifts its rows before the scale: one value for every row, or one per row;
// the Jacobian is the feature's; a target of the wrong size is refused when the problem is
// built, a non-finite one when the term is added.
TEST(KomoPath, TermTargetsShiftTheRows) {
  const World w = fixtures::paperWorld();
  const int nq = w.model->nq();
  Path path(w.model, 2, 0.1, w.q0);
  const std::vector<int> c = {w.robotCoords[0], w.robotCoords[1]};
  path.addTerm(homing(c, Vec2(0.1, 0.2)), TermType::kEq, 3.0, 0, 1, VecX::Constant(1, 0.5));
  path.addTerm(homing(c, Vec2::Zero()), TermType::kIneq, 2.0, 1, 1, Vec2(0.25, -1.0));
  PathProblem problem(path);
  VecX x(2 * nq);
  x << w.q0, w.q0;
  x[nq + c[0]] = 1.0;
  x[nq + c[1]] = 2.0;
  VecX phi;
  optim::SparseJacobian J;
  problem.evaluateSparse(x, phi, &J);
  const auto [a0, a1] = problem.rows(0, 1);
  ASSERT_EQ(a1 - a0, 2);
  EXPECT_NEAR(phi[a0], 3.0 * (1.0 - 0.1 - 0.5), 1e-12);
  EXPECT_NEAR(phi[a0 + 1], 3.0 * (2.0 - 0.2 - 0.5), 1e-12);
  const auto [b0, b1] = problem.rows(1, 1);
  EXPECT_NEAR(phi[b0], 2.0 * (1.0 - 0.25), 1e-12);
  EXPECT_NEAR(phi[b0 + 1], 2.0 * (2.0 + 1.0), 1e-12);
  EXPECT_NEAR(MatX(J)(b0, nq + c[0]), 2.0, 1e-12);  // the target does not touch the Jacobian
  Path bad(w.model, 2, 0.1, w.q0);
  bad.addTerm(homing(c, Vec2::Zero()), TermType::kEq, 1.0, 0, 1, Vec3(1, 2, 3));
  EXPECT_THROW(PathProblem{bad}, std::invalid_argument);
  EXPECT_THROW(bad.addTerm(homing(c, Vec2::Zero()), TermType::kEq, 1.0, 0, 1,
                           VecX::Constant(1, std::nan(""))),
               std::invalid_argument);
}

TEST(KomoPath, JointLimitsAreBoundsOfEverySlice) {
  const World w = fixtures::paperWorld();
  Path path(w.model, 4, 0.1, w.q0);
  path.addTerm(acceleration(), TermType::kSos, 1.0, 0, 3);
  PathProblem problem(path);
  VecX lo, hi;
  ASSERT_TRUE(problem.bounds(lo, hi));
  const int nq = w.model->nq();
  ASSERT_EQ(lo.size(), 4 * nq);
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(lo.segment(t * nq, nq), w.model->lowerLimits());
    EXPECT_EQ(hi.segment(t * nq, nq), w.model->upperLimits());
  }
  EXPECT_EQ(hi[0], 1.0);           // the base's x limit, relative to its origin
  EXPECT_TRUE(std::isinf(hi[3]));  // the arm's ball joints are unbounded
  path.setJointLimits(false);
  PathProblem unbounded(path);
  EXPECT_FALSE(unbounded.bounds(lo, hi));
}

TEST(KomoPath, ModesMustKeepFramesAndLayout) {
  const World w = fixtures::paperWorld();
  Path path(w.model, 10, 0.1, w.q0);
  // A moving frame may not switch.
  EXPECT_THROW(kin::reattach(*w.model, w.hand, -1, Pose()), std::invalid_argument);
  // Another frame layout: the hand's ball joint re-parented by reparent renumbers frames.
  const kin::SwitchResult renumbered =
      kin::reparent(*w.model, w.q0, w.box, w.manip, kin::Joint(), Pose());
  EXPECT_THROW(path.addMode(5, std::make_shared<kin::Model>(renumbered.model)),
               std::invalid_argument);
  // A model with an extra coordinate.
  kin::Model bigger = *w.model;
  kin::Frame extra;
  extra.name = "extra";
  extra.joint.type = kin::JointType::kHinge;
  bigger.addFrame(extra);
  EXPECT_THROW(path.addMode(5, std::make_shared<kin::Model>(bigger)), std::invalid_argument);
  // Modes must start after the previous one and inside the path.
  EXPECT_THROW(path.addMode(0, fixtures::heldModel(w)), std::invalid_argument);
  EXPECT_THROW(path.addMode(10, fixtures::heldModel(w)), std::invalid_argument);
  EXPECT_EQ(path.addMode(5, fixtures::heldModel(w)), 1);
  EXPECT_THROW(path.addMode(5, fixtures::heldModel(w)), std::invalid_argument);
  EXPECT_EQ(path.modeOf(4), 0);
  EXPECT_EQ(path.modeOf(5), 1);
  EXPECT_EQ(path.modeOf(9), 1);
  // Terms inside the path only.
  EXPECT_THROW(path.addTerm(acceleration(), TermType::kSos, 1.0, 0, 10), std::invalid_argument);
  EXPECT_THROW(path.addTerm(acceleration(), TermType::kSos, 0.0, 0, 9), std::invalid_argument);
}

TEST(KomoPath, ReattachKeepsIdsAndMovesTheSubtree) {
  const World w = fixtures::paperWorld();
  const kin::Model held = kin::reattach(*w.model, w.box, w.manip, Pose());
  ASSERT_EQ(held.numFrames(), w.model->numFrames());
  EXPECT_EQ(held.frame(w.box).parent, w.manip);
  EXPECT_EQ(held.dofsOf(w.box), held.dofsOf(w.manip));
  EXPECT_LT(w.box, w.manip);  // the box hangs below a frame with a larger index
  kin::Data d(held);
  VecX q = w.q0;
  q[0] = 0.3;
  kin::forward(held, d, q);
  EXPECT_TRUE(d.pose[w.box].isApprox(d.pose[w.manip], 1e-12));
  EXPECT_THROW(kin::reattach(held, w.box, w.box, Pose()), std::invalid_argument);
}

// The helper builds the same manipulation frame as the fixture's scene link.
TEST(KomoPath, ManipulationFrameIsAFreeJointAtThePoint) {
  const World w = fixtures::paperWorld();
  kin::Model m = *w.model;
  const int fromScene = m.findFrame("manip");
  const int manip = addManipulationFrame(m, w.hand, m.frame(fromScene).origin.pos, "manip2");
  EXPECT_EQ(manip, m.numFrames() - 1);
  EXPECT_EQ(m.nq(), w.model->nq() + 7);
  const std::vector<int> c = coordinatesOf(m, manip);
  ASSERT_EQ(c.size(), 7u);
  EXPECT_EQ(c.front(), w.model->nq());
  EXPECT_EQ(coordinatesOf(m, fromScene), w.manipCoords);
  EXPECT_TRUE(coordinatesOf(m, w.box).empty());
  kin::Data d(m);
  kin::forward(m, d, m.neutralConfiguration());
  EXPECT_TRUE(d.pose[manip].isApprox(d.pose[fromScene], 1e-12));
  EXPECT_THROW(addManipulationFrame(m, w.hand, Vec3::Zero(), "manip2"), std::invalid_argument);
}

TEST(KomoPath, InterpolationIsLinearWithUnitQuaternions) {
  const World w = fixtures::paperWorld();
  Path path(w.model, 10, 0.1, w.q0);
  VecX key = w.q0;
  key[0] = 1.0;
  const int ball = w.model->frame(w.hand).joint.qIndex;
  key.segment<4>(ball) = Vec4(0, 1, 0, 0);  // a half turn about x
  const VecX x = interpolate(path, {{4, key}});
  const int nq = w.model->nq();
  // slice -1 is the initial configuration, slice 4 the keyframe: slice 1 is 2/5 of the way.
  EXPECT_NEAR(x[1 * nq + 0], 0.4, 1e-12);
  EXPECT_NEAR(x[4 * nq + 0], 1.0, 1e-12);
  EXPECT_NEAR(x[9 * nq + 0], 1.0, 1e-12);  // held after the last keyframe
  for (int t = 0; t < 10; ++t) EXPECT_NEAR(x.segment<4>(t * nq + ball).norm(), 1.0, 1e-12) << t;
  EXPECT_THROW(interpolate(path, {{4, key}, {4, key}}), std::invalid_argument);
  EXPECT_THROW(interpolate(path, {{10, key}}), std::invalid_argument);
}

TEST(KomoPath, FramePosesUseEachSlicesMode) {
  const World w = fixtures::paperWorld();
  Path path(w.model, 6, 0.1, w.q0);
  path.addMode(3, fixtures::heldModel(w));
  VecX x = interpolate(path, {});
  const int nq = w.model->nq();
  for (int t = 0; t < 6; ++t) x[t * nq + 1] = 0.1 * t;  // the base moves in y
  const auto poses = framePoses(path, x, {w.box, w.manip});
  ASSERT_EQ(poses.size(), 6u);
  EXPECT_TRUE(poses[0][0].isApprox(poses[2][0], 1e-12));  // on the table
  for (int t = 3; t < 6; ++t) EXPECT_TRUE(poses[t][0].isApprox(poses[t][1], 1e-12));  // held
}

}  // namespace
}  // namespace lgp::komo
