// planner::refine's motion records (Refinement::motion2 / motion3): filled whenever a level was
// solved, feasible or not, with the level's trajectory and keyframes; level 2's is handed to the
// callback before level 3 starts, so the Planner can publish it while level 3 runs.
#include "lgp/planner/refine.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::planner {
namespace {

// tower3 and a candidate with its level-1 result, as the search would hand it over.
struct Tower3 {
  scene::Scene scene = scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
  std::shared_ptr<const logic::Domain> domain =
      std::make_shared<const logic::Domain>(logic::loadDomain(scene.domain));
  logic::Problem problem = levels::towerProblem(scene, domain);

  search::Candidate candidate(const scene::Scene& s) const {
    search::Candidate c;
    search::EvaluationRequest request;
    request.finalState = problem.initialState();
    for (const char* t : {"(place-pillar-on-table cyl2 table build_table lvl0 lvl1)",
                          "(place-board-on-1 board1 table cyl2 lvl1 lvl2)",
                          "(place-pillar-on-board cyl1 table board1 lvl2 lvl3)"}) {
      c.actions.push_back(logic::parseGroundAction(problem, t));
      c.actionTexts.push_back(t);
      request.finalState = logic::apply(problem, c.actions.back(), request.finalState);
    }
    request.actions = c.actions;
    request.seed = 1;
    c.levels.level1 = level1Evaluator(s, problem, searchEndSpaceSolverOptions())(request);
    return c;
  }
};

void expectRecordOf(const MotionRecord& m, int level, const search::LevelResult& result,
                    int slices) {
  SCOPED_TRACE("level " + std::to_string(level));
  EXPECT_EQ(m.level, level);
  EXPECT_EQ(m.feasible, result.feasible());
  ASSERT_EQ(m.trajectory.numSlices(), slices);
  std::string why;
  EXPECT_TRUE(m.trajectory.IsValid(&why)) << why;
  EXPECT_EQ(m.sliceCost.size(), static_cast<size_t>(slices));
  EXPECT_EQ(m.sliceViolation.size(), static_cast<size_t>(slices));
  EXPECT_EQ(m.closest.size(), static_cast<size_t>(slices));
  EXPECT_FALSE(m.solverCost.empty());
  EXPECT_EQ(m.solverCost.size(), m.solverViolation.size());
  EXPECT_EQ(m.keyframes.size(), 6u);  // a pick and a place per action
  for (int k : m.keyframes) EXPECT_LT(k, slices);
  EXPECT_EQ(m.worst.empty(), m.feasible);
}

TEST(RefineRecords, BothLevelsAndLevel2sBeforeLevel3Starts) {
  const Tower3 w;
  const search::Candidate c = w.candidate(w.scene);
  ASSERT_TRUE(c.levels.level1.feasible()) << c.levels.level1.reason;
  RefineOptions o;
  std::vector<int> calls;
  std::shared_ptr<const MotionRecord> early;
  const Refinement r =
      refine(w.scene, w.problem, c, o, nullptr, [&](int level, const Refinement& sofar) {
        calls.push_back(level);
        if (level == 2) {
          early = sofar.motion2;
          EXPECT_TRUE(sofar.level2.feasible());
          EXPECT_EQ(sofar.level3.status, search::LevelStatus::kNotRequested);
          EXPECT_FALSE(sofar.motion3);
        } else {
          EXPECT_TRUE(sofar.motion3);
        }
      });
  EXPECT_EQ(calls, (std::vector<int>{2, 3}));
  ASSERT_TRUE(r.motion2 && r.motion3);
  EXPECT_EQ(r.motion2, early);                 // the same record, not recomputed
  expectRecordOf(*r.motion2, 2, r.level2, 6);  // level 2: its slices are the keyframes
  for (int j = 0; j < 6; ++j) EXPECT_EQ(r.motion2->keyframes[j], j);
  expectRecordOf(*r.motion3, 3, r.level3, 3 * 2 * o.motion.stepsPerPhase);
  // Level 3's record holds the path the plan executes.
  ASSERT_TRUE(r.trajectory);
  EXPECT_EQ(r.motion3->trajectory.numSlices(), r.trajectory->numSlices());
  EXPECT_EQ(r.motion3->trajectory.slices.back().robot, r.trajectory->slices.back().robot);
}

// The carriage cannot descend to the pieces: level 2 is infeasible, its record is still there
// (with the rows that failed), and level 3 never runs.
TEST(RefineRecords, AnInfeasibleLevel2KeepsItsRecordAndLevel3HasNone) {
  Tower3 w;
  const search::Candidate c = w.candidate(w.scene);
  ASSERT_TRUE(c.levels.level1.feasible());
  scene::Scene fixedHigh = w.scene;
  fixedHigh.robot[0].lower.z() = fixedHigh.robot[0].upper.z() = 0.6;
  const Refinement r = refine(fixedHigh, w.problem, c, RefineOptions());
  EXPECT_EQ(r.level2.status, search::LevelStatus::kInfeasible) << r.level2.reason;
  ASSERT_TRUE(r.motion2);
  expectRecordOf(*r.motion2, 2, r.level2, 6);
  EXPECT_FALSE(r.motion2->worst.empty());
  EXPECT_EQ(r.level3.status, search::LevelStatus::kNotRequested);
  EXPECT_FALSE(r.motion3);
  EXPECT_FALSE(r.trajectory);
}

TEST(RefineRecords, LevelOneOnlyLeavesNoRecords) {
  const Tower3 w;
  RefineOptions o;
  o.levels = 1;
  const Refinement r = refine(w.scene, w.problem, w.candidate(w.scene), o);
  EXPECT_FALSE(r.motion2);
  EXPECT_FALSE(r.motion3);
}

}  // namespace
}  // namespace lgp::planner

// Near-miss repair (RefineOptions): generated problems whose best candidate missed level 2 or
// 3 by a few millimetres (lgp bench quality, issue #21), each repaired by one strategy. The
// candidate is what the default search hands over (level 1, deterministic); refine() with
// repair off reproduces the miss, with repair on the named strategy makes it pass.
namespace lgp::planner {
namespace {

struct NearMiss {
  int objects;
  std::uint64_t seed;
  bool blocksAndCup;
  int failedLevel;       // of the first attempt
  const char* strategy;  // the repair that makes it pass
  int iteration = -1;    // the candidate first reached in this iteration; -1: the best
  // Level 3's cost keeping held objects upright (MotionOptions::uprightWeight) the miss was
  // recorded with: the level-3 miss below is one of a path without it (with it, that path
  // passes at the first attempt, and no generated problem of 20-30 objects, seeds 100-110,
  // either variant, misses level 3 at all).
  double uprightWeight = levels::MotionOptions().uprightWeight;
  // The carriage's rise the problem was generated with (GeneratorOptions::reach): where the
  // miss was recorded with the generator's earlier rule, which raised it to fit the tallest
  // tower (2.96 m at 30 objects, seed 105), that rise.
  double reach = scene::GeneratorOptions::kDefaultReach;
};

class RefineRepair : public ::testing::TestWithParam<NearMiss> {};

TEST_P(RefineRepair, TheNamedStrategyRepairsTheRecordedNearMiss) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // The misses were recorded with the Release build's arithmetic (-O3, the solvers' AVX2
  // kernels); the sanitizer builds (-O2, instrumented) round along other paths, and a miss of
  // a few millimetres and its repair are that sensitive (the margins case passes there in 1 of
  // 2 builds). scripts/test.sh runs them.
  GTEST_SKIP() << "recorded near-misses are those of the Release build";
#endif
  const NearMiss& m = GetParam();
  scene::GeneratorOptions g;
  g.objects = m.objects;
  g.seed = m.seed;
  g.reach = m.reach;
  if (m.blocksAndCup) {
    g.cylinderFraction = 0.3;
    g.blockFraction = 0.4;
    g.cup = true;
  }
  g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
  const scene::Scene s = scene::generateTowerProblem(g);
  const search::Report report = planScene(s, searchOptionsFromScene(s));
  ASSERT_NE(report.best(), nullptr);
  const search::Candidate* pick = report.best();
  for (const search::Candidate& c : report.candidates)
    if (c.iteration == m.iteration) pick = &c;
  ASSERT_TRUE(m.iteration < 0 || pick->iteration == m.iteration);
  const search::Candidate& best = *pick;
  ASSERT_TRUE(best.levels.level1.feasible());
  auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(s.domain));
  const logic::Problem problem = levels::towerProblem(s, domain);

  RefineOptions plain;
  plain.motion.uprightWeight = m.uprightWeight;
  plain.repairs.clear();
  const Refinement missed = refine(s, problem, best, plain);
  ASSERT_TRUE(missed.refuted());
  const search::LevelResult& miss = m.failedLevel == 2 ? missed.level2 : missed.level3;
  EXPECT_EQ(miss.status, search::LevelStatus::kInfeasible);
  EXPECT_LE(miss.maxViolation(), RefineOptions().nearMiss);
  EXPECT_TRUE(missed.repairs.empty());

  // The named strategy alone repairs it (and so does the default order of all three).
  RefineOptions alone;
  alone.motion.uprightWeight = m.uprightWeight;
  const std::optional<Repair> strategy = parseRepair(m.strategy);
  ASSERT_TRUE(strategy);
  alone.repairs = {*strategy};
  const Refinement repaired = refine(s, problem, best, alone);
  EXPECT_FALSE(repaired.refuted()) << repaired.level2.reason << repaired.level3.reason;
  EXPECT_TRUE(repaired.level2.feasible());
  EXPECT_TRUE(repaired.level3.feasible());
  ASSERT_TRUE(repaired.trajectory);
  EXPECT_EQ(repaired.repair.rfind(m.strategy, 0), 0u) << repaired.repair;
  ASSERT_GE(repaired.repairs.size(), 2u);
  EXPECT_EQ(
      repaired.repairs.front().rfind("first attempt: level " + std::to_string(m.failedLevel), 0),
      0u)
      << repaired.repairs.front();
  EXPECT_NE(repaired.repairs.back().find("feasible"), std::string::npos);
  EXPECT_FALSE(refine(s, problem, best, RefineOptions()).refuted());
  // Cut short once the first attempt has failed (the cancel flag set from the level callback,
  // as a pause would): no verdict, so that the search records nothing and may try again.
  std::atomic<bool> cancel{false};
  RefineOptions recorded;
  recorded.motion.uprightWeight = m.uprightWeight;
  const Refinement cut =
      refine(s, problem, best, recorded, &cancel, [&](int level, const Refinement& sofar) {
        const search::LevelResult& l = level == 2 ? sofar.level2 : sofar.level3;
        if (l.solved() && !l.feasible()) cancel = true;
      });
  EXPECT_TRUE(cut.cancelled());
  EXPECT_FALSE(cut.refuted());
  ASSERT_FALSE(cut.repairs.empty());
  EXPECT_EQ(cut.repairs.back().rfind("cut short", 0), 0u) << cut.repairs.back();
  // Clearance moves the end configuration: a new level 1, feasible, with the poses levels 2
  // and 3 were solved for; the other strategies keep the candidate's.
  if (std::string(m.strategy) == "clearance") {
    EXPECT_TRUE(repaired.level1.feasible());
    EXPECT_EQ(repaired.level1.poses.size(), best.levels.level1.poses.size());
  } else {
    EXPECT_EQ(repaired.level1.status, search::LevelStatus::kNotRequested);
  }
}

INSTANTIATE_TEST_SUITE_P(Recorded, RefineRepair,
                         ::testing::Values(NearMiss{20, 105, false, 2, "starts"},
                                           NearMiss{30, 105, false, 2, "clearance", -1, 1.0, 2.96},
                                           NearMiss{25, 102, true, 3, "clearance", 1, 0.0},
                                           NearMiss{25, 110, false, 2, "margins", -1, 1.0, 2.52}),
                         [](const auto& info) {
                           return std::string(info.param.blocksAndCup ? "blocks_cup_" : "") +
                                  std::to_string(info.param.objects) + "objects_seed" +
                                  std::to_string(info.param.seed);
                         });

}  // namespace
}  // namespace lgp::planner
