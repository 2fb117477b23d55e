// Every KOMO feature's Jacobian, through the whole path problem, against central finite
// differences: one generic check run over a table of terms (each on every slice of a path with
// two kinematic switches, so every term is also checked at the slices right after a switch and
// at the slices that read the constant prefix).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "komo_fixtures.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/komo/problem.hpp"
#include "support/finite_difference.hpp"

namespace lgp::komo {
namespace {

using fixtures::World;
using optim::TermType;

constexpr int kSlices = 12;
const Pose kTarget(Vec3(0.1, 1.0, 0.65), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())));

// Three modes: the box on the table (slices 0-3), held (4-7), placed on the build table (8-11).
Path switchedPath(const World& w) {
  Path path(w.model, kSlices, 0.1, w.q0);
  path.addMode(4, fixtures::heldModel(w, Pose(Vec3(0.01, -0.02, -0.05), Quat::Identity())));
  path.addMode(8, fixtures::placedModel(w, kTarget));
  return path;
}

// A configuration per slice with the gripper near the box (penetrating some of the time), the
// arm's quaternions and the manipulation joint perturbed.
VecX nearBox(const World& w, Rng& rng) {
  const int nq = w.model->nq();
  VecX x(kSlices * nq);
  for (int t = 0; t < kSlices; ++t) {
    VecX q = w.q0;
    q.head<3>() = Vec3(0.2, -0.2, -0.1);
    for (int k = 0; k < nq; ++k) q[k] += rng.uniform(-0.05, 0.05);
    x.segment(t * nq, nq) = q;
  }
  return x;
}

struct TermCase {
  std::string name;
  std::function<void(const World&, Path&)> add;  // adds the term(s) on all slices
};

std::vector<TermCase> termTable() {
  const int last = kSlices - 1;
  std::vector<TermCase> t;
  t.push_back({"acceleration", [=](const World&, Path& p) {
                 p.addTerm(acceleration(), TermType::kSos, 1.0, 0, last);
               }});
  t.push_back({"acceleration(subset)", [=](const World&, Path& p) {
                 p.addTerm(acceleration({5, 0, 2}), TermType::kEq, 2.0, 0, last);
               }});
  t.push_back({"velocity", [=](const World&, Path& p) {
                 p.addTerm(velocity(), TermType::kSos, 0.5, 0, last);
               }});
  t.push_back({"velocityLimit", [=](const World& w, Path& p) {
                 VecX v(w.robotCoords.size());
                 for (int i = 0; i < v.size(); ++i) v[i] = 0.1 + 0.05 * i;
                 p.addTerm(velocityLimit(w.robotCoords, v), TermType::kIneq, 1.0, 0, last);
               }});
  t.push_back(
      {"accelerationLimit", [=](const World&, Path& p) {
         p.addTerm(accelerationLimit({4, 1}, Vec2(2.0, 0.5)), TermType::kIneq, 2.0, 0, last);
       }});
  t.push_back({"coordinateChange", [=](const World& w, Path& p) {
                 p.addTerm(coordinateChange(w.manipCoords), TermType::kEq, 1.0, 0, last);
               }});
  t.push_back({"homing", [=](const World& w, Path& p) {
                 VecX home(w.robotCoords.size());
                 for (size_t i = 0; i < w.robotCoords.size(); ++i) home[i] = w.q0[w.robotCoords[i]];
                 p.addTerm(homing(w.robotCoords, home), TermType::kSos, 0.1, 0, last);
               }});
  t.push_back({"linear", [=](const World& w, Path& p) {
                 const std::vector<int> c = {w.manipCoords[2], w.manipCoords[0], w.manipCoords[1]};
                 MatX A(2, 3);
                 A << 1, 2, -1, 0.5, 0, 3;
                 p.addTerm(linear(c, A, Vec2(0.1, -0.2)), TermType::kIneq, 1.0, 0, last);
               }});
  t.push_back({"quaternionNorm", [=](const World&, Path& p) {
                 p.addTerm(quaternionNorm(), TermType::kSos, 1.0, 0, last);
               }});
  t.push_back({"position(hand)", [=](const World& w, Path& p) {
                 p.addTerm(position(w.hand, Vec3(0.01, 0.02, -0.1), Vec3(0.3, 0.2, 0.8)),
                           TermType::kEq, 10.0, 0, last);
               }});
  t.push_back({"position(box)", [=](const World& w, Path& p) {
                 p.addTerm(position(w.box, Vec3(0.05, 0, 0.05), Vec3(0.3, 0.2, 0.8)), TermType::kEq,
                           1.0, 0, last);
               }});
  t.push_back({"positionBound(hand)", [=](const World& w, Path& p) {
                 MatX A(2, 3);
                 A << 0, 0, -1, 1, -0.5, 0.2;
                 p.addTerm(positionBound(w.hand, Vec3(0.01, 0, -0.1), A, Vec2(-0.7, 0.1)),
                           TermType::kIneq, 10.0, 0, last);
               }});
  t.push_back({"displacementBound(hand)", [=](const World& w, Path& p) {
                 MatX A(3, 3);
                 A << 1, 0, 0, 0.7, 0.7, 0, 0, 0, 1;
                 p.addTerm(displacementBound(w.hand, Vec3(0, 0.02, -0.17), A, Vec3(0.002, 0, 0)),
                           TermType::kIneq, 100.0, 0, last);
               }});
  // The box switches parent at slices 4 and 8: its displacement there compares positions in two
  // modes' kinematics.
  t.push_back({"displacementBound(box)", [=](const World& w, Path& p) {
                 MatX A(2, 3);
                 A << 0, 0, 1, -1, 0.3, 0;
                 p.addTerm(displacementBound(w.box, Vec3(0, 0, 0.05), A, Vec2(0.001, 0.002)),
                           TermType::kEq, 1.0, 0, last);
               }});
  t.push_back({"upright(hand)", [=](const World& w, Path& p) {
                 p.addTerm(upright(w.hand), TermType::kSos, 2.0, 0, last);
               }});
  // The box is held by the hand between its switches: its z axis turns with the arm's joints.
  t.push_back({"upright(box)", [=](const World& w, Path& p) {
                 p.addTerm(upright(w.box), TermType::kEq, 1.0, 0, last);
               }});
  t.push_back({"pose(hand)", [=](const World& w, Path& p) {
                 p.addTerm(pose(w.hand, kTarget), TermType::kEq, 1.0, 0, last);
               }});
  t.push_back({"pose(box)", [=](const World& w, Path& p) {
                 p.addTerm(pose(w.box, kTarget), TermType::kEq, 1.0, 0, last);
               }});
  t.push_back({"relativePose(manip,box)", [=](const World& w, Path& p) {
                 p.addTerm(relativePose(w.manip, w.box, Pose(Vec3(0, 0, -0.05), kTarget.rot)),
                           TermType::kEq, 1.0, 0, last);
               }});
  t.push_back({"relativePose(world,hand)", [=](const World& w, Path& p) {
                 p.addTerm(relativePose(-1, w.hand, kTarget), TermType::kEq, 1.0, 0, last);
               }});
  t.push_back({"relativePose(hand,box)", [=](const World& w, Path& p) {
                 p.addTerm(relativePose(w.hand, w.box, kTarget), TermType::kSos, 3.0, 0, last);
               }});
  t.push_back({"collision", [=](const World& w, Path& p) {
                 p.pairRules(1).exclude(w.hand, w.box);
                 p.pairRules(1).setMargin(w.box, w.table, 0.0);
                 p.pairRules(2).setMargin(w.hand, w.box, 0.02);
                 p.addTerm(collision(0.05), TermType::kIneq, 1.0, 0, last);
               }});
  return t;
}

::testing::AssertionResult jacobianMatches(PathProblem& problem, const VecX& x) {
  VecX phi;
  optim::SparseJacobian J;
  problem.evaluateSparse(x, phi, &J);
  auto f = [&](const VecX& y) {
    VecX v;
    problem.evaluateSparse(y, v, nullptr);
    return v;
  };
  return test::jacobianNear(MatX(J), test::numericJacobian(f, x, 1e-6), 1e-5);
}

TEST(KomoFeatures, EveryTermMatchesFiniteDifferencesAcrossTwoSwitches) {
  const World w = fixtures::paperWorld();
  Rng rng(7);
  int checked = 0;
  for (const TermCase& c : termTable()) {
    Path path = switchedPath(w);
    c.add(w, path);
    PathProblem problem(path);
    ASSERT_GT(problem.pattern().rows(), 0) << c.name;
    for (int trial = 0; trial < 3; ++trial) {
      const VecX x = nearBox(w, rng);
      EXPECT_TRUE(jacobianMatches(problem, x)) << c.name << " trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * static_cast<int>(termTable().size()));
}

// The collision row is only worth checking where pairs are within their margins: count them.
TEST(KomoFeatures, CollisionRowsAreActiveInTheCheckedConfigurations) {
  const World w = fixtures::paperWorld();
  Path path = switchedPath(w);
  path.addTerm(collision(0.05), TermType::kIneq, 1.0, 0, kSlices - 1);
  PathProblem problem(path);
  Rng rng(7);
  VecX phi;
  problem.evaluateSparse(nearBox(w, rng), phi, nullptr);
  int active = 0;
  for (int t = 0; t < kSlices; ++t) active += phi[t] > 0;
  EXPECT_GE(active, kSlices / 2);
}

// After the grasp switch the box's position depends on the robot's and the manipulation
// joint's coordinates of that slice; before it, on none.
TEST(KomoFeatures, ObjectColumnsFollowTheSwitch) {
  const World w = fixtures::paperWorld();
  Path path = switchedPath(w);
  path.addTerm(position(w.box, Vec3::Zero(), Vec3::Zero()), TermType::kEq, 1.0, 0, kSlices - 1);
  PathProblem problem(path);
  const optim::SparseJacobian& P = problem.pattern();
  const int nq = w.model->nq();
  for (int t = 0; t < kSlices; ++t) {
    const auto [r0, r1] = problem.rows(0, t);
    ASSERT_EQ(r1 - r0, 3);
    const int entries = P.outerIndexPtr()[r0 + 1] - P.outerIndexPtr()[r0];
    EXPECT_EQ(entries, t >= 4 && t < 8 ? nq : 0) << "slice " << t;
  }
}

// The rate limits' values by hand: a coordinate moving 0.03 per slice of 0.1 s runs at 0.3 /s,
// against a limit of 0.2 the + row is 0.1 over and the - row 0.5 under; its acceleration from
// rest is 0.03 / 0.01 = 3 /s^2 at the first slice; bad limits are refused.
TEST(KomoFeatures, RateLimitsByHand) {
  const World w = fixtures::paperWorld();
  const int nq = w.model->nq();
  Path path(w.model, 3, 0.1, w.q0);
  const int k = w.robotCoords.front();
  path.addTerm(velocityLimit({k}, VecX::Constant(1, 0.2)), TermType::kIneq, 1.0, 0, 2);
  path.addTerm(accelerationLimit({k}, VecX::Constant(1, 1.0)), TermType::kIneq, 1.0, 0, 0);
  PathProblem problem(path);
  VecX x(3 * nq);
  for (int t = 0; t < 3; ++t) {
    x.segment(t * nq, nq) = w.q0;
    x[t * nq + k] = w.q0[k] + 0.03 * (t + 1);
  }
  VecX phi;
  problem.evaluateSparse(x, phi, nullptr);
  const auto [v0, v1] = problem.rows(0, 1);
  ASSERT_EQ(v1 - v0, 2);
  EXPECT_NEAR(phi[v0], 0.1, 1e-12);
  EXPECT_NEAR(phi[v0 + 1], -0.5, 1e-12);
  const auto [a0, a1] = problem.rows(1, 0);
  ASSERT_EQ(a1 - a0, 2);
  EXPECT_NEAR(phi[a0], 3.0 - 1.0, 1e-9);
  EXPECT_THROW(velocityLimit({k}, VecX::Constant(1, 0.0)), std::invalid_argument);
  EXPECT_THROW(velocityLimit({k, k}, Vec2(1, 1)), std::invalid_argument);
  EXPECT_THROW(accelerationLimit({k}, Vec2(1, 1)), std::invalid_argument);
}

// The position bounds' values by hand: the hand point moved 3 cm along x and 1 cm down over a
// slice gives A d - b row by row; the height bound reads the point's z; bad shapes are refused.
TEST(KomoFeatures, PositionBoundsByHand) {
  const World w = fixtures::paperWorld();
  const int nq = w.model->nq();
  Path path(w.model, 2, 0.1, w.q0);
  MatX A(3, 3);
  A << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  path.addTerm(displacementBound(w.hand, Vec3::Zero(), A, Vec3(0.002, 0.002, 0)), TermType::kIneq,
               1.0, 1, 1);
  MatX up(1, 3);
  up << 0, 0, -1;
  path.addTerm(positionBound(w.hand, Vec3::Zero(), up, VecX::Constant(1, -10.0)), TermType::kIneq,
               1.0, 1, 1);
  PathProblem problem(path);
  VecX x(2 * nq);
  x.head(nq) = w.q0;
  x.tail(nq) = w.q0;
  const int base = w.robotCoords.front();  // the carriage's x; its z is base + 2
  x[nq + base] += 0.03;
  x[nq + base + 2] -= 0.01;
  VecX phi;
  problem.evaluateSparse(x, phi, nullptr);
  const auto [d0, d1] = problem.rows(0, 1);
  ASSERT_EQ(d1 - d0, 3);
  EXPECT_NEAR(phi[d0], 0.03 - 0.002, 1e-12);
  EXPECT_NEAR(phi[d0 + 1], -0.002, 1e-12);
  EXPECT_NEAR(phi[d0 + 2], -0.01, 1e-12);
  kin::Data data(*w.model);
  kin::forward(*w.model, data, x.tail(nq));
  const auto [h0, h1] = problem.rows(1, 1);
  ASSERT_EQ(h1 - h0, 1);
  EXPECT_NEAR(phi[h0], 10.0 - data.pose[w.hand].pos.z(), 1e-12);
  EXPECT_THROW(displacementBound(w.hand, Vec3::Zero(), MatX::Identity(2, 2), Vec2(0, 0)),
               std::invalid_argument);
  EXPECT_THROW(positionBound(w.hand, Vec3::Zero(), A, Vec2(0, 0)), std::invalid_argument);
}

// upright: the horizontal part of the frame's z axis; the hand's ball joint turned by 0.3 rad
// about x under an upright arm tilts it by 0.3 rad.
TEST(KomoFeatures, UprightByHand) {
  const World w = fixtures::paperWorld();
  Path path(w.model, 1, 0.1, w.q0);
  path.addTerm(upright(w.hand), TermType::kSos, 1.0, 0, 0);
  PathProblem problem(path);
  VecX x = w.q0;
  const int qi = w.model->frame(w.hand).joint.qIndex;
  x.segment<4>(qi) << std::cos(0.15), std::sin(0.15), 0, 0;
  VecX phi;
  problem.evaluateSparse(x, phi, nullptr);
  const auto [r0, r1] = problem.rows(0, 0);
  ASSERT_EQ(r1 - r0, 2);
  kin::Data data(*w.model);
  kin::forward(*w.model, data, x);
  const Vec3 z = data.pose[w.hand].rot * Vec3::UnitZ();
  EXPECT_NEAR(phi[r0], z.x(), 1e-12);
  EXPECT_NEAR(phi[r0 + 1], z.y(), 1e-12);
  EXPECT_NEAR(Vec2(phi[r0], phi[r0 + 1]).norm(), std::sin(0.3), 1e-9);
  x.segment<4>(qi) << 1, 0, 0, 0;
  problem.evaluateSparse(x, phi, nullptr);
  EXPECT_NEAR(Vec2(phi[r0], phi[r0 + 1]).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace lgp::komo
