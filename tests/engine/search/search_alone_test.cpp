// The search on its own: built and linked against lgp_search (logic and core) and nothing else
// of the engine, on a PDDL problem read by logic, with a synthetic evaluator. That it links at
// all is the check that the search depends on no geometric module; the test itself shows that
// such a search is complete: every mode runs, results land in the level-1 slot.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "lgp/logic/domain.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::search {
namespace {

TEST(SearchAlone, RunsOnALogicProblemWithASyntheticEvaluator) {
  const std::string root = LGP_SOURCE_DIR;
  auto domain =
      std::make_shared<const logic::Domain>(logic::loadDomain(root + "/assets/domains/tower.pddl"));
  const logic::Problem problem =
      logic::loadProblem(root + "/tests/data/logic/tower-3.pddl", domain);
  // One point per fact of the final state: the largest structures score highest.
  const Evaluator facts = [](const EvaluationRequest& r) {
    Level1Result e;
    e.status = LevelStatus::kFeasible;
    e.reward = e.score = static_cast<double>(r.finalState.size());
    return e;
  };
  for (Mode mode : {Mode::kGuided, Mode::kMcts, Mode::kRandom}) {
    Options o;
    o.mode = mode;
    o.rollouts = 40;
    o.seed = 5;
    Mcts search(problem, facts, o);
    search.run();
    const Report r = search.report();
    ASSERT_NE(r.best(), nullptr) << modeName(mode);
    EXPECT_TRUE(r.best()->levels.level1.feasible());
    EXPECT_GT(r.best()->levels.level1.score, static_cast<double>(problem.initialState().size()));
    EXPECT_EQ(r.best()->levels.level2.status, LevelStatus::kNotRequested);
    EXPECT_GT(r.counters.levels[0].evaluations, 0);
  }
}

}  // namespace
}  // namespace lgp::search
