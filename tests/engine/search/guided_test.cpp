// The guided search (the default mode), the bound of the tower objectives and the
// simplification of the best plan: generated problems reach the bound, the bound is never
// exceeded, infeasible nodes are pruned, no action of a returned plan is redundant.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "lgp/scene/generator.hpp"
#include "lgp/search/bound.hpp"
#include "lgp/search/stacking.hpp"
#include "search_fixtures.hpp"

namespace lgp::search {
namespace {

using test::TowerScene;

scene::Object piece(scene::ObjectKind kind, double height) {
  scene::Object o;
  o.kind = kind;
  o.size = kind == scene::ObjectKind::Cylinder || kind == scene::ObjectKind::Cup
               ? Vec3(0.05, height, 0)
               : Vec3(0.1, 0.1, height);
  return o;
}

struct Generated {
  Generated(int objects, uint64_t seed, bool cup = false) {
    scene::GeneratorOptions g;
    g.objects = objects;
    g.seed = seed;
    g.cup = cup;
    g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
    scene = scene::generateTowerProblem(g);
    domain = std::make_shared<const logic::Domain>(logic::loadDomain(g.domain));
    problem = std::make_unique<logic::Problem>(levels::towerProblem(scene, domain));
  }
  scene::Scene scene;
  std::shared_ptr<const logic::Domain> domain;
  std::unique_ptr<logic::Problem> problem;
};

TEST(RewardBound, AlternatingColumnOfThePieces) {
  using K = scene::ObjectKind;
  scene::Scene s;
  // 3 pillars (a cylinder of 0.2, blocks of 0.15 and 0.12), boards of 0.02 and 0.03, a cup
  s.objects = {piece(K::Cylinder, 0.2), piece(K::Block, 0.15), piece(K::Block, 0.12),
               piece(K::Board, 0.02),   piece(K::Board, 0.03), piece(K::Cup, 0.1)};
  s.objective.type = scene::ObjectiveType::CupHeight;
  RewardBound b = rewardBound(s);
  EXPECT_EQ(b.pillars, 3);
  EXPECT_EQ(b.boards, 2);
  EXPECT_EQ(b.blocks, 2);
  // pillar, board, pillar, board, block: 2 min(3, 2) + 1 = 5 levels, the cup on the block: 6
  EXPECT_EQ(b.depth, 6);
  // the cup on cyl 0.2 + board 0.03 + block 0.15 + board 0.02 + block 0.12 = 0.52 m
  EXPECT_NEAR(b.height, 0.52, 1e-12);
  EXPECT_NEAR(b.reward, 50 * 0.52, 1e-9);
  // without blocks the cup needs a board on top: cylinders 0.2 and boards 0.02, 0.03
  s.objects = {piece(K::Cylinder, 0.2), piece(K::Cylinder, 0.2), piece(K::Cylinder, 0.2),
               piece(K::Board, 0.02),   piece(K::Board, 0.03),   piece(K::Cup, 0.1)};
  b = rewardBound(s);
  EXPECT_NEAR(b.height, 0.45, 1e-12);  // 2 x (0.2) + 0.02 + 0.03
  EXPECT_EQ(b.depth, 5);               // c b c b cup (c b c b c leaves the cup no seat)
  // tower objective: 10 x depth + 0.2 (pillars + 4 boards + cup)
  s.objective.type = scene::ObjectiveType::Tower;
  b = rewardBound(s);
  EXPECT_NEAR(b.reward, 10 * 5 + 0.2 * (3 + 8 + 1), 1e-9);
  // more boards than pillars: the column ends on a board, 2 P
  s.objects = {piece(K::Cylinder, 0.2), piece(K::Board, 0.02), piece(K::Board, 0.02),
               piece(K::Board, 0.02)};
  EXPECT_EQ(rewardBound(s).depth, 2);
  EXPECT_EQ(rewardBound(s).height, 0.0);  // no cup
}

// The generated problems of the issue: 60 % cylinders, the rest boards: 2 B + 1 levels.
TEST(RewardBound, GeneratedProblems) {
  for (const auto& [n, depth] : {std::pair{8, 7}, {12, 11}, {20, 17}, {30, 25}, {50, 41}}) {
    const Generated g(n, 100);
    EXPECT_EQ(rewardBound(g.scene).depth, depth) << n << " objects";
  }
}

// No reachable state of tower3 is deeper than the bound, and the deepest one reaches it.
TEST(RewardBound, IsTheDeepestReachableStateOfTower3) {
  TowerScene t;
  const StackingPolicy policy(*t.problem);
  int deepest = 0;
  for (const logic::State& s : t.terminalStates()) deepest = std::max(deepest, policy.top(s));
  EXPECT_EQ(deepest, rewardBound(t.scene).depth);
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
    EXPECT_EQ(policy.top(state), rewardBound(g.scene).depth);
    EXPECT_EQ(steps, rewardBound(g.scene).depth);
    logic::State replay = g.problem->initialState();
    for (const logic::GroundAction& a : actions) {
      ASSERT_TRUE(logic::isApplicable(*g.problem, replay, a));
      replay = logic::apply(*g.problem, a, replay);
    }
    EXPECT_EQ(replay, state);
  }
}

// The default search of generated problems of 8 and 12 objects reaches the bound, feasibly,
// tower and cup_height; the paper's random rollouts at the same iterations do not.
TEST(Guided, ReachesTheBoundOnSmallGeneratedProblems) {
  for (int n : {8, 12}) {
    for (uint64_t seed : {100, 101, 102}) {
      for (bool cup : {false, true}) {
        const Generated g(n, seed, cup);
        const RewardBound bound = rewardBound(g.scene);
        const Options o = optionsFromScene(g.scene);
        ASSERT_EQ(o.mode, Mode::kGuided);
        Mcts mcts(*g.problem, level1Evaluator(g.scene, *g.problem, searchEndSpaceSolverOptions()),
                  o);
        mcts.run();
        const Report r = mcts.report();
        ASSERT_NE(r.best(), nullptr);
        const std::string what = std::to_string(n) + " objects, seed " + std::to_string(seed) +
                                 (cup ? ", cup_height" : ", tower");
        EXPECT_TRUE(r.best()->evaluation.feasible) << what;
        EXPECT_EQ(r.stop, StopReason::kBound) << what;
        if (cup)
          EXPECT_NEAR(r.best()->evaluation.reward, bound.reward, 1e-6) << what;
        else
          EXPECT_EQ(r.best()->evaluation.depth, bound.depth) << what;
        EXPECT_LE(r.best()->evaluation.reward, bound.reward + 1e-9) << what;
      }
    }
  }
  const Generated g(12, 100);
  Options random = optionsFromScene(g.scene);
  random.mode = Mode::kRandom;
  Mcts paper(*g.problem, level1Evaluator(g.scene, *g.problem, searchEndSpaceSolverOptions()),
             random);
  paper.run();
  ASSERT_NE(paper.report().best(), nullptr);
  EXPECT_LT(paper.report().best()->evaluation.depth, rewardBound(g.scene).depth);
}

// A synthetic objective: 10 per level of the highest piece, less 0.01 per placed object, and
// infeasible above `maxDepth` levels. Every placement beside the column is redundant.
Evaluator depthEvaluator(const logic::Problem& problem, int maxDepth) {
  auto policy = std::make_shared<StackingPolicy>(problem);
  const auto done = problem.domain().findPredicate("done");
  return [policy, done, maxDepth](const logic::State& s, uint64_t) {
    Evaluation e;
    e.depth = policy->top(s);
    e.feasible = e.depth <= maxDepth;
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
    if (applicable && eval(s, 0).score >= plan.evaluation.score) ++redundant;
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
    EXPECT_GE(r.best()->evaluation.score, plain.best()->evaluation.score) << "seed " << seed;
    EXPECT_GT(simplified.counters().simplifications, 0);
    EXPECT_EQ(simplified.counters().iterations, 30);  // not counted as iterations
  }
  EXPECT_GT(withRedundancy, 0) << "the test needs plans with a redundant action";
}

// The same on level 1 and cup_height: pieces beside the cup's column only add cost.
TEST(Simplification, CupHeightPlansCarryOnlyTheColumn) {
  const Generated g(12, 103, true);
  Options o = optionsFromScene(g.scene);
  o.mode = Mode::kMcts;
  o.rollouts = 60;
  Mcts mcts(*g.problem, level1Evaluator(g.scene, *g.problem, searchEndSpaceSolverOptions()), o);
  mcts.run();
  const Report report = mcts.report();
  ASSERT_NE(report.best(), nullptr);
  const Candidate& best = *report.best();
  ASSERT_TRUE(best.evaluation.feasible);
  // every action is under the cup: the cup's depth is the number of actions
  EXPECT_EQ(static_cast<int>(best.actions.size()), best.evaluation.depth);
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
  EXPECT_TRUE(mcts.report().best()->evaluation.feasible);
  EXPECT_EQ(mcts.report().best()->evaluation.depth, 2);
  for (const Node& n : mcts.tree().nodes()) {
    if (n.depth > 0 && n.levels[0].evaluations > 0 && n.children.empty() && n.visits > 0 &&
        !n.levels[0].feasible && n.best < 0) {
      EXPECT_TRUE(n.exhausted);
    }
  }
}

TEST(Guided, SameSeedIsBitIdenticalAcrossSplitRuns) {
  const Generated g(20, 104);
  Options o = optionsFromScene(g.scene);
  o.stopDepth = 0;  // run the whole budget
  o.rollouts = 25;
  const Evaluator eval = level1Evaluator(g.scene, *g.problem, searchEndSpaceSolverOptions());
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
    EXPECT_EQ(a.candidates()[i].evaluation.score, b.candidates()[i].evaluation.score);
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
