// planner::refine's motion records (Refinement::motion2 / motion3): filled whenever a level was
// solved, feasible or not, with the level's trajectory and keyframes; level 2's is handed to the
// callback before level 3 starts, so the Planner can publish it while level 3 runs.
#include "lgp/planner/refine.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/planner/evaluators.hpp"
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
