// What levels 2 and 3 leave for the workbench (MotionResult's record fields,
// core/motion_record.hpp): per-slice costs and violations that add up to the result's, a solver
// curve that ends where the solve ended, the worst rows of an infeasible motion naming the body and
// slice at fault, and closest pairs that an independent signed-distance query at that slice
// reproduces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "lgp/collision/collision.hpp"
#include "lgp/kin/data.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/levels/symbolic.hpp"
#include "motion_fixtures.hpp"

namespace lgp::levels {
namespace {

using motion_fixtures::kTower3;
using motion_fixtures::plan;

double largest(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// The record's sizes and sums against the result it belongs to.
void expectRecordMatchesResult(const MotionResult& r) {
  SCOPED_TRACE("level " + std::to_string(r.level));
  ASSERT_GT(r.slices, 0);
  EXPECT_EQ(static_cast<int>(r.sliceCost.size()), r.slices);
  EXPECT_EQ(static_cast<int>(r.sliceViolation.size()), r.slices);
  EXPECT_EQ(static_cast<int>(r.closest.size()), r.slices);
  // The slices partition the rows: their costs add up to the cost, their largest violation is
  // the result's (both from the same x; only the order of the sum differs).
  const double sum = std::accumulate(r.sliceCost.begin(), r.sliceCost.end(), 0.0);
  EXPECT_NEAR(sum, r.cost, 1e-9 * (1 + r.cost));
  const double worst = std::max(r.maxEqViolation, r.maxIneqViolation);
  EXPECT_NEAR(largest(r.sliceViolation), worst, 1e-12 + 1e-9 * worst);
  // One point per Newton iteration (accepted or rejected) of every attempt.
  ASSERT_FALSE(r.solverCost.empty());
  EXPECT_EQ(r.solverCost.size(), r.solverViolation.size());
  EXPECT_EQ(static_cast<int>(r.solverCost.size()), r.iterations);
  EXPECT_GE(r.recordSeconds, 0.0);
  EXPECT_LE(r.recordSeconds, r.seconds);
}

// Slice t's kinematics and collision state at the result, computed here, not by komo's problem.
struct SliceState {
  const kin::Model& model;
  kin::Data data;
  collision::Data cd;
  SliceState(const komo::Path& path, const VecX& x, int t)
      : model(path.modelAt(t)), data(model), cd(*path.collisionModel()) {
    kin::forward(model, data, x.segment(static_cast<Eigen::Index>(t) * path.nq(), path.nq()));
    collision::update(*path.collisionModel(), cd, model, data);
  }
};

// Every closest pair: at most 4 per slice, nearest first, within margin + 0.05, with the margin
// of the mode's rules, and its distance and witness points those of a shape pair of its two
// frames by collision::signedDistance.
int expectClosestPairsAgree(const scene::Scene& scene, const komo::Path& path,
                            const MotionResult& r, const MotionOptions& o) {
  SCOPED_TRACE("level " + std::to_string(r.level));
  const collision::Model& cm = *path.collisionModel();
  int pairs = 0;
  for (int t = 0; t < r.slices; ++t) {
    const std::vector<ClosestPair>& c = r.closest[t];
    EXPECT_LE(c.size(), 4u);
    if (c.empty()) continue;
    SliceState s(path, r.x, t);
    for (size_t i = 0; i < c.size(); ++i) {
      SCOPED_TRACE(c[i].a + " / " + c[i].b + " at slice " + std::to_string(t));
      if (i > 0) {
        EXPECT_LE(c[i - 1].distance - c[i - 1].margin, c[i].distance - c[i].margin);
      }
      EXPECT_LT(c[i].distance, c[i].margin + 0.05);
      const int fa = s.model.findFrame(c[i].a), fb = s.model.findFrame(c[i].b);
      EXPECT_TRUE(fa >= 0 && fb >= 0);
      if (fa < 0 || fb < 0) continue;
      EXPECT_DOUBLE_EQ(c[i].margin, path.pairRules(path.modeOf(t)).margin(fa, fb, o.margin));
      bool found = false;
      for (int sa : cm.shapesOfFrame(fa))
        for (int sb : cm.shapesOfFrame(fb)) {
          collision::DistanceResult d;
          collision::signedDistance(cm, s.cd, std::min(sa, sb), std::max(sa, sb), &d);
          const bool swapped = sa > sb;
          const Vec3& pa = swapped ? d.pointB : d.pointA;
          const Vec3& pb = swapped ? d.pointA : d.pointB;
          found |= std::abs(d.distance - c[i].distance) < 1e-9 &&
                   (pa - c[i].pointA).norm() < 1e-9 && (pb - c[i].pointB).norm() < 1e-9;
        }
      EXPECT_TRUE(found);
      // Body indices: the scene's numbering, -1 for a robot link.
      EXPECT_EQ(c[i].bodyA, bodyIndex(scene, c[i].a));
      EXPECT_EQ(c[i].bodyB, bodyIndex(scene, c[i].b));
      ++pairs;
    }
  }
  return pairs;
}

TEST(MotionRecord, Tower3KeyframesAndPathRecordWhatTheSolveEndedAt) {
  const auto p = plan("tower3", kTower3);
  const MotionOptions o;
  const MotionResult k = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_TRUE(k.feasible) << k.reason;
  const MotionResult r = solvePath(p->scene, p->manips, p->level1.poses, k, o);
  ASSERT_TRUE(r.feasible) << r.reason;
  for (const MotionResult* m : {&k, &r}) {
    expectRecordMatchesResult(*m);
    // Feasible at the first attempt: the curve ends at the kept result's cost and violation.
    EXPECT_NEAR(m->solverCost.back(), m->cost, 1e-9 * (1 + m->cost));
    EXPECT_NEAR(m->solverViolation.back(), largest(m->sliceViolation), 1e-12);
    EXPECT_LE(m->solverViolation.back(), o.tolerance);
    EXPECT_TRUE(m->worst.empty());
  }
  const MotionPath kp = buildMotionPath(p->scene, p->manips, p->level1.poses, o, 2);
  const MotionPath rp = buildMotionPath(p->scene, p->manips, p->level1.poses, o, 3, &k);
  EXPECT_GT(expectClosestPairsAgree(p->scene, *kp.path, k, o), 0);
  // At every pick the hand touches the object's top (margin 0): a closest pair at distance ~0.
  EXPECT_GT(expectClosestPairsAgree(p->scene, *rp.path, r, o), r.slices / 4);
  for (int t : r.keyframes) EXPECT_FALSE(r.closest[t].empty()) << t;
}

// cyl1's level-1 pose raised 3 m: its place is out of the robot's reach (the carriage ends
// 2.2 m high, the arm reaches 0.82 m below it).
TEST(MotionRecord, AnUnreachablePlaceIsTheWorstRow) {
  const auto p = plan("tower3", kTower3);
  std::vector<Pose> end = p->level1.poses;
  const int cyl1 = bodyIndex(p->scene, "cyl1");
  end[cyl1].pos.z() += 3.0;
  const MotionOptions o;
  const MotionResult r = solveKeyframes(p->scene, p->manips, end, o);
  ASSERT_FALSE(r.feasible);
  expectRecordMatchesResult(r);
  ASSERT_FALSE(r.worst.empty());
  EXPECT_LE(r.worst.size(), 20u);
  // The worst row concerns cyl1 at its pick or its place (the solver spreads the miss over the
  // place, the rigid grasp between them and the grasp); it is the largest violation of all.
  const int pick = r.keyframes[4], put = r.keyframes[5];
  const Violation& w = r.worst.front();
  EXPECT_EQ(w.names, std::vector<std::string>{"cyl1"}) << w.label;
  EXPECT_EQ(w.bodies, std::vector<int>{cyl1});
  EXPECT_TRUE(w.slice == pick || w.slice == put) << w.label;
  EXPECT_GT(w.value, o.tolerance);
  EXPECT_DOUBLE_EQ(w.value, r.sliceViolation[w.slice]);
  EXPECT_DOUBLE_EQ(w.value, std::max(r.maxEqViolation, r.maxIneqViolation));
  EXPECT_NE(r.reason.find("cyl1"), std::string::npos) << r.reason;
  // The place itself is listed, on its slice, in metres.
  const auto place = std::find_if(r.worst.begin(), r.worst.end(), [&](const Violation& v) {
    return v.term == "place pose" && v.bodies == std::vector<int>{cyl1};
  });
  ASSERT_NE(place, r.worst.end());
  EXPECT_EQ(place->type, "eq");
  EXPECT_EQ(place->slice, put);
  EXPECT_GT(place->value, 0.1);  // a large part of the 3 m
  EXPECT_DOUBLE_EQ(place->tolerance, o.tolerance);
  EXPECT_NE(place->label.find("place pose: cyl1 at slice " + std::to_string(put) + ", "),
            std::string::npos)
      << place->label;
  for (size_t i = 1; i < r.worst.size(); ++i) {
    EXPECT_GE(r.worst[i - 1].value, r.worst[i].value);
    EXPECT_GT(r.worst[i].value, 0.01 * o.tolerance);
  }
  // One entry per (term, slice, pair).
  for (size_t i = 0; i < r.worst.size(); ++i)
    for (size_t j = i + 1; j < r.worst.size(); ++j)
      EXPECT_FALSE(r.worst[i].term == r.worst[j].term && r.worst[i].slice == r.worst[j].slice &&
                   r.worst[i].names == r.worst[j].names)
          << r.worst[i].label;
}

// A 0.25 m margin between the robot's links and the tables: the hand on a 0.2 m pillar's top is
// about 0.2 m above the table, so collision rows are violated; each entry names the link and
// the body, and its value is how far the pair is inside its margin less the row's 0.1 mm slack.
TEST(MotionRecord, CollisionRowsNameTheLinkAndTheBody) {
  const auto p = plan("tower3", kTower3);
  MotionOptions o;
  o.margin = 0.25;
  const MotionResult r = solveKeyframes(p->scene, p->manips, p->level1.poses, o);
  ASSERT_FALSE(r.feasible);
  expectRecordMatchesResult(r);
  const MotionPath mp = buildMotionPath(p->scene, p->manips, p->level1.poses, o, 2);
  int collisions = 0, links = 0, violated = 0;
  for (const Violation& w : r.worst) {
    if (w.term != "collision") continue;
    ++collisions;
    SCOPED_TRACE(w.label);
    EXPECT_EQ(w.type, "ineq");
    ASSERT_EQ(w.names.size(), 2u);
    // Listed: violated, or within a hundredth of the tolerance of it (MotionResult::worst).
    EXPECT_GE(w.value, 0.0);
    violated += w.value > o.tolerance;
    EXPECT_NE(w.label.find("collision: " + w.names[0] + " / " + w.names[1] + " at slice " +
                           std::to_string(w.slice)),
              std::string::npos);
    // Bodies: those of the two names that are scene bodies (a robot link is not).
    std::vector<int> bodies;
    for (const std::string& n : w.names)
      if (bodyIndex(p->scene, n) >= 0) bodies.push_back(bodyIndex(p->scene, n));
    EXPECT_EQ(w.bodies, bodies);
    links += bodies.size() == 1;  // a link against a table or an object
    // The pair's distance by an independent query (the nearest of its frames' shapes): the
    // value is margin - d - slack.
    SliceState s(*mp.path, r.x, w.slice);
    const collision::Model& cm = *mp.path->collisionModel();
    const int fa = s.model.findFrame(w.names[0]), fb = s.model.findFrame(w.names[1]);
    const double margin = mp.path->pairRules(mp.path->modeOf(w.slice)).margin(fa, fb, o.margin);
    double nearest = 1e9;
    for (int sa : cm.shapesOfFrame(fa))
      for (int sb : cm.shapesOfFrame(fb)) {
        collision::DistanceResult d;
        nearest = std::min(
            nearest, collision::signedDistance(cm, s.cd, std::min(sa, sb), std::max(sa, sb), &d));
      }
    EXPECT_NEAR(w.value, margin - nearest - 1e-4, 1e-9);
  }
  EXPECT_GT(collisions, 0);
  EXPECT_GT(violated, 0);
  EXPECT_GT(links, 0);
}

}  // namespace
}  // namespace lgp::levels
