// The guided search (the default mode) against the bound of the tower objectives
// (tests/engine/levels/bound_test.cpp tests the bound itself) and the simplification of the best
// plan: generated problems reach the bound, the bound is never exceeded, infeasible nodes are
// pruned, no action of a returned plan is redundant.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>

#include "lgp/levels/bound.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/search/stacking.hpp"
#include "search_fixtures.hpp"

namespace lgp::search {
namespace {

using test::Generated;
using test::TowerScene;

// No reachable state of tower3 is deeper than the bound, and the deepest one reaches it.
TEST(RewardBound, IsTheDeepestReachableStateOfTower3) {
  TowerScene t;
  const StackingPolicy policy(*t.problem);
  int deepest = 0;
  for (const logic::State& s : t.terminalStates()) deepest = std::max(deepest, policy.top(s));
  EXPECT_EQ(deepest, levels::rewardBound(t.scene).depth);
  EXPECT_EQ(deepest, 3);
}

TEST(Stacking, RolloutBuildsTheAlternatingColumn) {
  const Generated g(20, 101);
  const StackingPolicy policy(*g.problem);
  RolloutWorkspace ws(*g.problem);
  for (uint64_t seed = 0; seed < 5; ++seed) {
    Rng rng(seed);
    logic::State state = g.problem->initialState();
    std::vector<logic::GroundAction> actions;
    const int steps = stackingRollout(state, 100, 0.0, policy, rng, ws, actions);
    // without random steps: one piece per level, 2 B + 1 of them, and it stops there
    EXPECT_EQ(policy.top(state), levels::rewardBound(g.scene).depth);
    EXPECT_EQ(steps, levels::rewardBound(g.scene).depth);
    logic::State replay = g.problem->initialState();
    for (const logic::GroundAction& a : actions) {
      ASSERT_TRUE(logic::isApplicable(*g.problem, replay, a));
      replay = logic::apply(*g.problem, a, replay);
    }
    EXPECT_EQ(replay, state);
  }
}

// The cup objective's preference (planner::piecePreference, the pieces' heights): the rollout
// without random steps places, at every level, the tallest piece of those that fit there, so
// the pillars and boards of its column are the tallest of the scene (blocks of random heights
// and 0.2 m cylinders). Without the preference some rollout takes a shorter piece.
TEST(Stacking, PreferenceBuildsTheColumnOfTheTallestPieces) {
  const Generated g(Generated::blocksAndCup(20, 104));
  StackingPolicy uniform(*g.problem);
  StackingPolicy tallest(*g.problem);
  tallest.setPreference(planner::piecePreference(g.scene, *g.problem));
  RolloutWorkspace ws(*g.problem);
  // Per kind (pillars: cylinders and blocks; boards), the scene's heights, tallest first.
  std::vector<double> pillars, boards;
  for (const scene::Object& o : g.scene.objects) {
    if (o.kind == scene::ObjectKind::kBoard) boards.push_back(o.height());
    if (o.kind == scene::ObjectKind::kCylinder || o.kind == scene::ObjectKind::kBlock)
      pillars.push_back(o.height());
  }
  for (auto* v : {&pillars, &boards}) std::sort(v->begin(), v->end(), std::greater<>());
  // The column's pillars and boards, tallest first: the first action argument is what moves.
  auto column = [&](const std::vector<logic::GroundAction>& actions, scene::ObjectKind kind) {
    std::vector<double> h;
    for (const logic::GroundAction& a : actions) {
      const scene::Object* o = g.scene.findObject(g.problem->objectName(a.args[0]));
      EXPECT_NE(o, nullptr);
      const bool pillar =
          o && (o->kind == scene::ObjectKind::kCylinder || o->kind == scene::ObjectKind::kBlock);
      if (o && (o->kind == kind || (kind == scene::ObjectKind::kCylinder && pillar)))
        h.push_back(o->height());
    }
    std::sort(h.begin(), h.end(), std::greater<>());
    return h;
  };
  auto prefix = [](const std::vector<double>& all, size_t n) {
    return std::vector<double>(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n));
  };
  int shorter = 0;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    for (const StackingPolicy* policy : {&tallest, &uniform}) {
      Rng rng(seed);
      logic::State state = g.problem->initialState();
      std::vector<logic::GroundAction> actions;
      stackingRollout(state, 100, 0.0, *policy, rng, ws, actions);
      const std::vector<double> p = column(actions, scene::ObjectKind::kCylinder);
      const std::vector<double> b = column(actions, scene::ObjectKind::kBoard);
      ASSERT_FALSE(p.empty());
      if (policy == &tallest) {
        EXPECT_EQ(p, prefix(pillars, p.size())) << "seed " << seed;
        EXPECT_EQ(b, prefix(boards, b.size())) << "seed " << seed;
      } else if (p != prefix(pillars, p.size()) || b != prefix(boards, b.size())) {
        ++shorter;
      }
    }
  }
  EXPECT_GT(shorter, 0) << "the uniform rollouts happened to take the tallest pieces too";
  EXPECT_THROW(tallest.setPreference({1.0, 2.0}), std::invalid_argument);
}

// A problem taller than the robot reaches (20 objects, a carriage that cannot rise: 1.38 m above
// the build table, 12 of the 17 levels the pieces allow): the stacking rollouts end at the
// reach's depth (Options::stackingDepth, from planner::fitToScene), and the search reaches it.
// Without the limit every rollout stacks all 17 levels, above the reach, and no end is feasible.
TEST(Guided, StopsStackingWhereTheReachEnds) {
  scene::GeneratorOptions go = Generated::options(20, 100, false);
  go.reach = 0.0;
  const Generated g(go);
  const levels::RewardBound bound = levels::rewardBound(g.scene);
  ASSERT_EQ(bound.piecesDepth, 17);
  ASSERT_EQ(bound.depth, 12);
  Options o = planner::searchOptionsFromScene(g.scene);
  EXPECT_EQ(o.stackingDepth, 12);
  o.rollouts = 20;
  Mcts mcts(*g.problem,
            planner::level1Evaluator(g.scene, *g.problem, planner::searchEndSpaceSolverOptions()),
            o);
  mcts.run();
  const Report r = mcts.report();
  ASSERT_NE(r.best(), nullptr);
  EXPECT_TRUE(r.best()->levels.level1.feasible());
  EXPECT_EQ(r.stop, StopReason::kBound);
  EXPECT_EQ(r.best()->levels.level1.depth, 12);
  Options unlimited = o;
  unlimited.stackingDepth = 0;
  unlimited.boundStop = false;
  unlimited.rollouts = 3;
  Mcts full(*g.problem,
            planner::level1Evaluator(g.scene, *g.problem, planner::searchEndSpaceSolverOptions()),
            unlimited);
  full.run();
  const Report f = full.report();
  ASSERT_NE(f.best(), nullptr);
  EXPECT_FALSE(f.best()->levels.level1.feasible());
  // Scenes whose pieces, not the reach, decide the depth keep full rollouts.
  EXPECT_EQ(planner::searchOptionsFromScene(Generated(20, 100).scene).stackingDepth, 0);
}

// The default search of generated problems of 8 and 12 objects reaches the bound, feasibly,
// tower and cup_height; the paper's random rollouts at the same iterations do not.
TEST(Guided, ReachesTheBoundOnSmallGeneratedProblems) {
  for (int n : {8, 12}) {
    for (uint64_t seed : {100, 101, 102}) {
      for (bool cup : {false, true}) {
        const Generated g(n, seed, cup);
        const levels::RewardBound bound = levels::rewardBound(g.scene);
        const Options o = planner::searchOptionsFromScene(g.scene);
        ASSERT_EQ(o.mode, Mode::kGuided);
        Mcts mcts(
            *g.problem,
            planner::level1Evaluator(g.scene, *g.problem, planner::searchEndSpaceSolverOptions()),
            o);
        mcts.run();
        const Report r = mcts.report();
        ASSERT_NE(r.best(), nullptr);
        const std::string what = std::to_string(n) + " objects, seed " + std::to_string(seed) +
                                 (cup ? ", cup_height" : ", tower");
        EXPECT_TRUE(r.best()->levels.level1.feasible()) << what;
        EXPECT_EQ(r.stop, StopReason::kBound) << what;
        if (cup)
          EXPECT_NEAR(r.best()->levels.level1.reward, bound.reward, 1e-6) << what;
        else
          EXPECT_EQ(r.best()->levels.level1.depth, bound.depth) << what;
        EXPECT_LE(r.best()->levels.level1.reward, bound.reward + 1e-9) << what;
      }
    }
  }
  const Generated g(12, 100);
  Options random = planner::searchOptionsFromScene(g.scene);
  random.mode = Mode::kRandom;
  Mcts paper(*g.problem,
             planner::level1Evaluator(g.scene, *g.problem, planner::searchEndSpaceSolverOptions()),
             random);
  paper.run();
  ASSERT_NE(paper.report().best(), nullptr);
  EXPECT_LT(paper.report().best()->levels.level1.depth, levels::rewardBound(g.scene).depth);
}

// A synthetic objective: 10 per level of the highest piece, less 0.01 per placed object, and
// infeasible above `maxDepth` levels. Every placement beside the column is redundant.
Evaluator depthEvaluator(const logic::Problem& problem, int maxDepth) {
  auto policy = std::make_shared<StackingPolicy>(problem);
  const auto done = problem.domain().findPredicate("done");
  return [policy, done, maxDepth](const EvaluationRequest& r) {
    const logic::State& s = r.finalState;
    Level1Result e;
    e.depth = policy->top(s);
    e.status = e.depth <= maxDepth ? LevelStatus::kFeasible : LevelStatus::kInfeasible;
    e.reward = 10.0 * e.depth;
    e.cost = 0.01 * static_cast<double>(s.atoms(*done).size());
    e.score = e.reward - e.cost;
    return e;
  };
}

// The actions of a plan that can be dropped while the rest stays applicable without lowering
// the score.
int redundantActions(const logic::Problem& problem, const Evaluator& eval, const Candidate& plan) {
  int redundant = 0;
  for (size_t drop = 0; drop < plan.actions.size(); ++drop) {
    logic::State s = problem.initialState();
    bool applicable = true;
    for (size_t i = 0; i < plan.actions.size() && applicable; ++i) {
      if (i == drop) continue;
      applicable = logic::isApplicable(problem, s, plan.actions[i]);
      if (applicable) s = logic::apply(problem, plan.actions[i], s);
    }
    if (applicable && eval(test::request(s, 0)).score >= plan.levels.level1.score) ++redundant;
  }
  return redundant;
}

// What the simplification promises: no action of the returned plan can be dropped while the
// rest stays applicable without lowering the score. The paper's random rollouts place every
// piece somewhere and leave many.
TEST(Simplification, ReturnedPlansHaveNoRedundantAction) {
  const Generated t(12, 100);
  const Evaluator eval = depthEvaluator(*t.problem, 100);
  int withRedundancy = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    Options o;
    o.mode = Mode::kRandom;
    o.rollouts = 30;
    o.seed = seed;
    o.simplify = false;
    Mcts found(*t.problem, eval, o);
    found.run();
    const Report plain = found.report();
    ASSERT_NE(plain.best(), nullptr);
    if (redundantActions(*t.problem, eval, *plain.best()) > 0) ++withRedundancy;
    o.simplify = true;
    Mcts simplified(*t.problem, eval, o);
    simplified.run();
    const Report r = simplified.report();
    ASSERT_NE(r.best(), nullptr);
    EXPECT_EQ(redundantActions(*t.problem, eval, *r.best()), 0) << "seed " << seed;
    EXPECT_GE(r.best()->levels.level1.score, plain.best()->levels.level1.score) << "seed " << seed;
    EXPECT_GT(simplified.counters().simplifications, 0);
    EXPECT_EQ(simplified.counters().iterations, 30);  // not counted as iterations
  }
  EXPECT_GT(withRedundancy, 0) << "the test needs plans with a redundant action";
}

// The same on level 1 and cup_height: pieces beside the cup's column only add cost.
TEST(Simplification, CupHeightPlansCarryOnlyTheColumn) {
  const Generated g(12, 103, true);
  Options o = planner::searchOptionsFromScene(g.scene);
  o.mode = Mode::kMcts;
  o.rollouts = 60;
  Mcts mcts(*g.problem,
            planner::level1Evaluator(g.scene, *g.problem, planner::searchEndSpaceSolverOptions()),
            o);
  mcts.run();
  const Report report = mcts.report();
  ASSERT_NE(report.best(), nullptr);
  const Candidate& best = *report.best();
  ASSERT_TRUE(best.levels.level1.feasible());
  // every action is under the cup: the cup's depth is the number of actions
  EXPECT_EQ(static_cast<int>(best.actions.size()), best.levels.level1.depth);
}

// Guided pruning: a node whose own state is infeasible is closed, and the search still finds
// the best feasible structure.
TEST(Guided, PrunesInfeasibleNodes) {
  TowerScene t("assets/scenes/tower6.yaml");
  Options o;
  o.rollouts = 200;
  o.seed = 2;
  Mcts mcts(*t.problem, depthEvaluator(*t.problem, 2), o);
  mcts.run();
  EXPECT_GT(mcts.counters().pruned, 0);
  ASSERT_NE(mcts.report().best(), nullptr);
  EXPECT_TRUE(mcts.report().best()->levels.level1.feasible());
  EXPECT_EQ(mcts.report().best()->levels.level1.depth, 2);
  for (const Node& n : mcts.tree().nodes()) {
    if (n.depth > 0 && n.levels[0].evaluations > 0 && n.children.empty() && n.visits > 0 &&
        !n.levels[0].feasible && n.best < 0) {
      EXPECT_TRUE(n.exhausted);
    }
  }
}

TEST(Guided, SameSeedIsBitIdenticalAcrossSplitRuns) {
  const Generated g(20, 104);
  Options o = planner::searchOptionsFromScene(g.scene);
  o.stopDepth = 0;  // run the whole budget
  o.rollouts = 25;
  const Evaluator eval =
      planner::level1Evaluator(g.scene, *g.problem, planner::searchEndSpaceSolverOptions());
  Mcts a(*g.problem, eval, o);
  Mcts b(*g.problem, eval, o);
  a.run();
  b.run(4);
  b.run(9);
  b.run();
  ASSERT_EQ(a.tree().size(), b.tree().size());
  for (int i = 0; i < a.tree().size(); ++i) {
    EXPECT_EQ(a.tree().node(i).actionText, b.tree().node(i).actionText);
    EXPECT_EQ(a.tree().node(i).valueSum, b.tree().node(i).valueSum);
  }
  ASSERT_EQ(a.candidates().size(), b.candidates().size());
  for (size_t i = 0; i < a.candidates().size(); ++i) {
    EXPECT_EQ(a.candidates()[i].actionTexts, b.candidates()[i].actionTexts);
    EXPECT_EQ(a.candidates()[i].levels.level1.score, b.candidates()[i].levels.level1.score);
  }
  EXPECT_EQ(a.counters().simplifications, b.counters().simplifications);
}

TEST(Guided, StallsAfterPatience) {
  TowerScene t("assets/scenes/tower6.yaml");
  Options o;
  o.rollouts = 1000;
  o.patience = 5;
  o.seed = 1;
  Mcts mcts(*t.problem, depthEvaluator(*t.problem, 100), o);
  EXPECT_EQ(mcts.run(), StopReason::kStalled);
  EXPECT_LT(mcts.iterations(), 1000);
  EXPECT_TRUE(mcts.finished());
}

}  // namespace
}  // namespace lgp::search
