// "Exhausted" means every reachable final state was evaluated (issue #14 item 8). A plan may stop
// at any node, so the final states are all reachable states, not only the ends of full
// rollouts: the search used to close a node once its children were closed, without ever
// evaluating the node's own state, and reported "exhausted" with only the rollouts' ends seen.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <unordered_set>
#include <vector>

#include "lgp/logic/grounder.hpp"
#include "lgp/search/stacking.hpp"
#include "search_fixtures.hpp"

namespace lgp::search {
namespace {

using test::TowerScene;

// Feasible only while something can still be placed (the state is not terminal): every full
// rollout ends infeasible, the best plans stop before the end. Score: 10 per level of the tower.
Evaluator stopEarlyEvaluator(const logic::Problem& problem) {
  auto grounder = std::make_shared<logic::Grounder>(problem);
  auto policy = std::make_shared<StackingPolicy>(problem);
  return [grounder, policy](const EvaluationRequest& r) {
    std::vector<logic::GroundAction> acts;
    grounder->applicable(r.finalState, acts);
    Level1Result e;
    e.depth = policy->top(r.finalState);
    e.status = acts.empty() ? LevelStatus::kInfeasible : LevelStatus::kFeasible;
    e.reward = 10.0 * e.depth;
    e.score = e.reward;
    return e;
  };
}

// The oracle: the best feasible score over every reachable state (depth-first), and how many
// states there are.
double bestReachableScore(const TowerScene& t, const Evaluator& eval, int* states) {
  logic::Grounder grounder(*t.problem);
  std::unordered_set<logic::State> seen;
  double best = -1e300;
  std::function<void(const logic::State&)> visit = [&](const logic::State& s) {
    if (!seen.insert(s).second) return;
    const Level1Result e = eval(test::request(s, 0));
    if (e.feasible()) best = std::max(best, e.score);
    std::vector<logic::GroundAction> acts;
    grounder.applicable(s, acts);
    for (const auto& a : acts) visit(logic::apply(*t.problem, a, s));
  };
  visit(t.problem->initialState());
  *states = static_cast<int>(seen.size());
  return best;
}

class Exhaustion : public ::testing::TestWithParam<Mode> {};

TEST_P(Exhaustion, MeansEveryReachableStateWasEvaluated) {
  TowerScene t;
  const Evaluator eval = stopEarlyEvaluator(*t.problem);
  int states = 0;
  const double oracle = bestReachableScore(t, eval, &states);
  ASSERT_GT(oracle, 0) << "the fixture needs a feasible non-terminal state above the start";
  Options o;
  o.mode = GetParam();
  o.rolloutStop = 0;  // full rollouts (the paper): every rollout ends in a terminal state
  o.rollouts = 10000;
  o.seed = 3;
  o.boundStop = false;
  o.stopDepth = 0;
  o.simplify = false;  // the simplification evaluates shorter sequences: it would hide the bug
  Mcts mcts(*t.problem, eval, o);
  const StopReason stop = mcts.run();
  const Report r = mcts.report();
  EXPECT_EQ(stop, StopReason::kExhausted) << r.message;
  ASSERT_NE(r.best(), nullptr);
  EXPECT_TRUE(r.best()->levels.level1.feasible()) << r.message;
  EXPECT_DOUBLE_EQ(r.best()->levels.level1.score, oracle) << r.message;
  // each distinct state was solved once (the cache answers the rest), and all of them were
  EXPECT_EQ(r.counters.levels[0].evaluations, states) << r.message;
}

INSTANTIATE_TEST_SUITE_P(Modes, Exhaustion, ::testing::Values(Mode::kMcts, Mode::kGuided),
                         [](const ::testing::TestParamInfo<Mode>& p) {
                           return std::string(modeName(p.param));
                         });

}  // namespace
}  // namespace lgp::search
