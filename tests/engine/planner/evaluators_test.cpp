// The planner's level-1 evaluator and the search defaults of a scene: a solve becomes a level
// result with the right status and reason; requests of other levels are refused.
#include "lgp/planner/evaluators.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/ground_action.hpp"

namespace lgp::planner {
namespace {

TEST(FromEndSpaceResult, StatusAndReason) {
  levels::EndSpaceResult r;
  r.feasible = true;
  r.report.termination = optim::Termination::kConverged;
  r.reward = 30.6;
  r.cost = 1e-9;
  r.score = 30.6 - 1e-9;
  r.depth = 3;
  r.poses.resize(5);
  r.report.iterations = 4;
  search::Level1Result e = fromEndSpaceResult(r, 0.25);
  EXPECT_EQ(e.status, search::LevelStatus::kFeasible);
  EXPECT_EQ(e.reason, "");
  EXPECT_EQ(e.depth, 3);
  EXPECT_EQ(e.seconds, 0.25);
  EXPECT_EQ(e.solverIterations, 4);
  EXPECT_EQ(e.termination, "converged");
  EXPECT_EQ(e.poses.size(), 5u);

  r.feasible = false;
  r.report.termination = optim::Termination::kInfeasible;
  r.maxEqViolation = 0.004;
  r.maxIneqViolation = 0.25;
  e = fromEndSpaceResult(r, 0.25);
  EXPECT_EQ(e.status, search::LevelStatus::kInfeasible);
  EXPECT_EQ(e.reason, "inequality violation 0.25 (solver: infeasible)");

  r.report.termination = optim::Termination::kNumericalFailure;
  r.report.message = "NaN in term stability[2]";
  e = fromEndSpaceResult(r, 0.25);
  EXPECT_EQ(e.status, search::LevelStatus::kFailed);
  EXPECT_EQ(e.reason, "NaN in term stability[2]");
  EXPECT_FALSE(e.feasible());
  EXPECT_TRUE(e.solved());
}

struct Tower3 : ::testing::Test {
  void SetUp() override {
    scene = scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
    auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(scene.domain));
    problem = std::make_unique<logic::Problem>(levels::towerProblem(scene, domain));
  }
  scene::Scene scene;
  std::unique_ptr<logic::Problem> problem;
};

TEST_F(Tower3, Level1EvaluatorSolvesTheFinalStateAndRefusesOtherLevels) {
  const search::Evaluator eval = level1Evaluator(scene, *problem, searchEndSpaceSolverOptions());
  search::EvaluationRequest r;
  r.actions = {logic::parseGroundAction(
      *problem, "(place-pillar-on-table cyl1 table build_table lvl0 lvl1)")};
  r.actionTexts = {logic::toString(*problem, r.actions[0])};
  r.finalState = logic::apply(*problem, r.actions[0], problem->initialState());
  r.seed = 3;
  const search::Level1Result e = eval(r);
  EXPECT_EQ(e.status, search::LevelStatus::kFeasible) << e.reason;
  EXPECT_EQ(e.depth, 1);
  EXPECT_EQ(e.poses.size(), 5u);
  EXPECT_GT(e.seconds, 0.0);
  // the same request gives the same result (the seed is the only randomness)
  EXPECT_EQ(eval(r).score, e.score);
  r.level = 2;
  EXPECT_THROW(eval(r), std::invalid_argument);
}

// Issue #14 item 4: level 1 never reports an end configuration feasible while two bodies
// overlap, moved by the plan or not. board1 is moved into the foot of cyl2 (validateScene would
// refuse that scene; the evaluator holds on its own) and the plan places cyl1 only: the end
// space is solved as before, but board1 still passes through cyl2 (20 mm: board1 is 20 mm thick
// and lies on the table, where cyl2 stands).
TEST_F(Tower3, Level1EvaluatorRejectsAnEndConfigurationWithOverlaps) {
  scene::Object& board = scene.objects[2];
  ASSERT_EQ(board.name, "board1");
  board.pose.pos.head<2>() = scene.objects[1].pose.pos.head<2>();  // under cyl2
  const search::Evaluator eval = level1Evaluator(scene, *problem, searchEndSpaceSolverOptions());
  search::EvaluationRequest r;
  r.actions = {logic::parseGroundAction(
      *problem, "(place-pillar-on-table cyl1 table build_table lvl0 lvl1)")};
  r.actionTexts = {logic::toString(*problem, r.actions[0])};
  r.finalState = logic::apply(*problem, r.actions[0], problem->initialState());
  r.seed = 3;
  const search::Level1Result e = eval(r);
  EXPECT_EQ(e.status, search::LevelStatus::kInfeasible);
  EXPECT_EQ(e.reason, "'cyl2' and 'board1' overlap by 20 mm in the end configuration");
  EXPECT_EQ(e.depth, 1);  // the rest of the result is the solve's
}

TEST_F(Tower3, SearchOptionsFromTheSceneStopAtTheBound) {
  const search::Options o = searchOptionsFromScene(scene);
  EXPECT_EQ(o.rollouts, scene.planner.rollouts);
  EXPECT_EQ(o.seed, scene.planner.seed);
  EXPECT_EQ(o.stopDepth, 3);  // pillar, board, pillar
  search::Options off = o;
  off.boundStop = false;
  fitToScene(off, scene);
  EXPECT_EQ(off.stopDepth, 0);
}

// The one mapping between a scene's planner block and the search options, both ways: what the
// workbench saves is what `lgp plan` then runs.
TEST(SearchOptionsFromScene, StoreInSceneIsItsInverse) {
  scene::PlannerOptions p;
  p.rollouts = 17;
  p.seed = 99;
  p.threads = 3;
  p.seconds = 4.5;
  p.maxDepth = 12;
  search::Options o = searchOptionsFromScene(p);
  EXPECT_EQ(o.rollouts, 17);
  EXPECT_EQ(o.seed, 99u);
  EXPECT_EQ(o.threads, 3);
  EXPECT_EQ(o.seconds, 4.5);
  EXPECT_EQ(o.maxDepth, 12);
  scene::PlannerOptions back;
  storeInScene(o, back);
  EXPECT_EQ(back, p);
  // an unlimited budget has no scene form: the scene keeps its seconds
  o.seconds = std::numeric_limits<double>::infinity();
  o.rollouts = 5;
  storeInScene(o, back);
  EXPECT_EQ(back.seconds, 4.5);
  EXPECT_EQ(back.rollouts, 5);
}

}  // namespace
}  // namespace lgp::planner
