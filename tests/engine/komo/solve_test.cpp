// Solving paths: a pick and place across two switches (the box follows the hand and ends at its
// target), and the reported outcomes: infeasible, NaN, cancelled, invalid input.
#include "lgp/komo/solve.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "komo_fixtures.hpp"

namespace lgp::komo {
namespace {

using fixtures::World;
using optim::TermType;

const Pose kTarget(Vec3(0.1, 1.0, 0.65), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ())));
constexpr int kPick = 9, kPlace = 19, kSlices = 30;

struct PickPlace {
  World w = fixtures::paperWorld();
  Path path;
  VecX x;

  PickPlace() : path(w.model, kSlices, 0.1, w.q0) {
    const int last = kSlices - 1;
    path.addMode(kPick + 1, fixtures::heldModel(w));
    path.addMode(kPlace + 1, fixtures::placedModel(w, kTarget));
    path.addTerm(acceleration(), TermType::kSos, 1.0, 0, last);
    path.addTerm(quaternionNorm(), TermType::kSos, 1.0, 0, last);
    // Grasp: the manipulation frame on the box, within the graspable region below the gripper.
    path.addTerm(relativePose(w.manip, w.box, Pose()), TermType::kEq, 1e2, kPick, kPick);
    const std::vector<int> t = {w.manipCoords[0], w.manipCoords[1], w.manipCoords[2]};
    MatX A(6, 3);
    A << MatX::Identity(3, 3), -MatX::Identity(3, 3);
    VecX b(6);
    b << 0.02, 0.02, -0.04, 0.02, 0.02, 0.06;  // |x|, |y| <= 0.02, -0.06 <= z <= -0.04
    path.addTerm(linear(t, A, b), TermType::kIneq, 1.0, kPick, kPick);
    for (int key : {kPick, kPlace}) {
      path.addTerm(velocity(w.robotCoords), TermType::kEq, 1.0, key, key);
      path.addTerm(acceleration(w.robotCoords), TermType::kEq, 1.0, key, key);
    }
    path.addTerm(coordinateChange(w.manipCoords), TermType::kEq, 1e1, kPick + 1, kPlace);
    path.addTerm(pose(w.box, kTarget), TermType::kEq, 1e2, kPlace, kPlace);
    // Non-collision with the pair rules of the three modes.
    path.pairRules(0).setMargin(w.hand, w.box, 0.0);
    path.pairRules(1).exclude(w.hand, w.box);
    path.pairRules(1).setMargin(w.box, w.table, 0.0);
    path.pairRules(1).setMargin(w.box, w.build, 0.0);
    path.pairRules(2).setMargin(w.hand, w.box, 0.0);
    path.addTerm(collision(0.02), TermType::kIneq, 1.0, 0, last);

    // Start: interpolate through a pick and a place posture of the base above the box.
    VecX pick = w.q0, place = w.q0;
    pick.head<3>() = Vec3(0.2, -0.2, -0.08);
    place.head<3>() = Vec3(0.1, 0.7, -0.08);
    for (VecX* q : {&pick, &place}) q->segment<3>(w.manipCoords[0]) = Vec3(0, 0, -0.05);
    x = interpolate(path, {{kPick, pick}, {kPlace, place}});
  }
};

TEST(KomoSolve, PickAndPlaceAcrossTwoSwitches) {
  PickPlace p;
  Report report;
  solve(p.path, Options(), p.x, &report);
  ASSERT_TRUE(report.converged()) << report.summary();
  EXPECT_EQ(report.solver.linearSolver, optim::LinearSolver::kBanded);
  // Within the constraint tolerance (1e-4, scaled phi; the collision row is in metres).
  EXPECT_LE(report.maxViolation(), Options().solver.constraintTolerance);
  EXPECT_GT(report.timing.evaluations, 0);
  const World& w = p.w;
  const auto poses = framePoses(p.path, p.x, {w.box, w.hand, w.manip});
  // Until the pick the box stays on the table; at the pick the manipulation frame is on it.
  EXPECT_TRUE(poses[kPick][0].isApprox(Pose::translation(Vec3(0.2, 0.1, 0.65)), 1e-12));
  EXPECT_TRUE(poses[kPick][2].isApprox(poses[kPick][0], 1e-3));
  // While held it keeps its pose relative to the hand (< 1 mm), and moves with it.
  const Pose inHand = poses[kPick + 1][1].inverse() * poses[kPick + 1][0];
  for (int t = kPick + 1; t <= kPlace; ++t)
    EXPECT_TRUE((poses[t][1].inverse() * poses[t][0]).isApprox(inHand, 1e-3)) << t;
  EXPECT_GT((poses[kPlace][0].pos - poses[kPick][0].pos).norm(), 0.5);
  // It ends at its target (< 1 mm) and stays there.
  EXPECT_LT((poses[kPlace][0].pos - kTarget.pos).norm(), 1e-3);
  EXPECT_LT(std::abs(std::abs(poses[kPlace][0].rot.dot(kTarget.rot)) - 1.0), 1e-6);
  EXPECT_TRUE(poses[kSlices - 1][0].isApprox(kTarget, 1e-12));
  // The robot stands still at both keyframes.
  const int nq = w.model->nq();
  for (int key : {kPick, kPlace})
    for (int k : w.robotCoords) EXPECT_NEAR(p.x[key * nq + k], p.x[(key - 1) * nq + k], 1e-5);
}

// A path, its models and its collision model are read-only during a solve: two threads solving
// the same path at once get the serial result bit for bit (each solve has its own problem, kin
// and collision data).
TEST(KomoSolve, ConcurrentSolvesOfOnePathAgreeWithTheSerialOne) {
  PickPlace p;
  VecX serial = p.x;
  Report report;
  solve(p.path, Options(), serial, &report);
  ASSERT_TRUE(report.converged()) << report.summary();
  std::vector<VecX> xs(2, p.x);
  std::vector<std::thread> threads;
  for (VecX& x : xs) threads.emplace_back([&p, &x] { solve(p.path, Options(), x, nullptr); });
  for (std::thread& t : threads) t.join();
  for (const VecX& x : xs) EXPECT_TRUE(x == serial);
}

TEST(KomoSolve, UnreachableTargetIsReportedInfeasible) {
  const World w = fixtures::paperWorld();
  for (bool locked : {false, true}) {
    Path path(w.model, 10, 0.1, w.q0);
    path.addTerm(acceleration(), TermType::kSos, 1.0, 0, 9);
    // Out of reach: the base moves at most 1 m sideways (its joint limits) and the arm reaches
    // 0.8 m; or a target 0.3 m away from a robot whose velocity must be zero throughout.
    const Vec3 target = locked ? Vec3(0.3, 0.3, 1.0) : Vec3(4, 0, 1);
    if (locked) path.addTerm(velocity(), TermType::kEq, 1.0, 0, 9);
    path.addTerm(position(w.hand, Vec3::Zero(), target), TermType::kEq, 1.0, 9, 9);
    VecX x = interpolate(path, {});
    Report report;
    solve(path, Options(), x, &report);
    EXPECT_EQ(report.solver.termination, optim::Termination::kInfeasible)
        << (locked ? "locked: " : "far: ") << report.summary();
    EXPECT_GT(report.maxViolation(), 0.1);
    // The joint limits are bounds: the base ends at its limit, never beyond.
    const VecX lo = w.model->lowerLimits(), hi = w.model->upperLimits();
    const int nq = w.model->nq();
    for (int t = 0; t < 10; ++t)
      for (int k = 0; k < 3; ++k) {
        EXPECT_LE(x[t * nq + k], hi[k]);
        EXPECT_GE(x[t * nq + k], lo[k]);
      }
    if (!locked) {
      EXPECT_NEAR(x[9 * nq + 0], hi[0], 1e-9);
    }
  }
}

// A feature that is NaN at one slice: the open interface used by a test.
class NanAt final : public Feature {
 public:
  explicit NanAt(int t) : t_(t) {}
  std::string name() const override { return "nanAt"; }
  int order() const override { return 0; }
  void pattern(const SliceView&, Pattern& p) const override {
    p.beginRow();
    p.add(0, 0);
  }
  void evaluate(const SliceView& v, const Pattern&, double* phi, double* jac) const override {
    phi[0] = v.t == t_ ? std::numeric_limits<double>::quiet_NaN() : v.q[0][0];
    if (jac) jac[0] = 1.0;
  }

 private:
  int t_;
};

TEST(KomoSolve, NanIsReportedNotThrown) {
  const World w = fixtures::paperWorld();
  Path path(w.model, 8, 0.1, w.q0);
  path.addTerm(acceleration(), TermType::kSos, 1.0, 0, 7);
  path.addTerm(std::make_shared<NanAt>(3), TermType::kSos, 1.0, 0, 7);
  VecX x = interpolate(path, {});
  Report report;
  solve(path, Options(), x, &report);
  EXPECT_EQ(report.solver.termination, optim::Termination::kNumericalFailure);
  EXPECT_NE(report.solver.message.find("nan"), std::string::npos) << report.solver.message;
}

TEST(KomoSolve, CancelFlagStopsTheSolve) {
  PickPlace p;
  std::atomic<bool> cancel{false};
  Options options;
  options.solver.cancel = &cancel;
  int calls = 0;
  options.solver.callback = [&](const optim::IterationRecord&) {
    if (++calls == 2) cancel = true;
    return optim::CallbackResult::kContinue;
  };
  Report report;
  solve(p.path, options, p.x, &report);
  EXPECT_EQ(report.solver.termination, optim::Termination::kCancelled);
  EXPECT_LE(report.solver.iterations, 3);
  EXPECT_TRUE(p.x.allFinite());
}

TEST(KomoSolve, WrongSizeIsInvalidInput) {
  const World w = fixtures::paperWorld();
  Path path(w.model, 4, 0.1, w.q0);
  path.addTerm(acceleration(), TermType::kSos, 1.0, 0, 3);
  VecX x = VecX::Zero(5);
  Report report;
  solve(path, Options(), x, &report);
  EXPECT_EQ(report.solver.termination, optim::Termination::kInvalidInput);
  EXPECT_EQ(x.size(), 5);
}

}  // namespace
}  // namespace lgp::komo
