// The scene-to-logic bridge of the tower domain, end to end on the shipped 3-object scene:
// symbolic actions from the initial state, the structure of the final state, its level-1 optimum.
#include "lgp/levels/symbolic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "lgp/levels/end_space.hpp"
#include "lgp/levels/inspect.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/grounder.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/evaluation.hpp"
#include "lgp/search/mcts.hpp"
#include "lgp/search/rollout.hpp"
#include "support/finite_difference.hpp"

namespace lgp::levels {
namespace {

struct Tower3 : ::testing::Test {
  void SetUp() override {
    scene = scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
    domain = std::make_shared<logic::Domain>(logic::loadDomain(scene.domain));
    problem = std::make_unique<logic::Problem>(towerProblem(scene, domain));
  }
  std::set<std::string> applicable(const logic::State& s) {
    logic::Grounder g(*problem);
    std::vector<logic::GroundAction> acts;
    g.applicable(s, acts);
    std::set<std::string> out;
    for (const auto& a : acts) out.insert(logic::toString(*problem, a));
    return out;
  }
  logic::State act(const logic::State& s, const std::string& action) {
    return logic::apply(*problem, logic::parseGroundAction(*problem, action), s);
  }
  scene::Scene scene;
  std::shared_ptr<logic::Domain> domain;
  std::unique_ptr<logic::Problem> problem;
};

TEST_F(Tower3, InitialFactsAndActions) {
  const logic::State s0 = problem->initialState();
  const auto facts = logic::facts(*problem, s0);
  EXPECT_NE(std::find(facts.begin(), facts.end(), "(build-site build_table)"), facts.end());
  EXPECT_NE(std::find(facts.begin(), facts.end(), "(supports table board1)"), facts.end());
  EXPECT_NE(std::find(facts.begin(), facts.end(), "(free cyl2)"), facts.end());
  // only pillars can go onto the (empty) build table
  EXPECT_EQ(applicable(s0),
            (std::set<std::string>{"(place-pillar-on-table cyl1 table build_table lvl0 lvl1)",
                                   "(place-pillar-on-table cyl2 table build_table lvl0 lvl1)"}));
  const Structure st = structureFromState(scene, *problem, s0);
  EXPECT_EQ(st.supporters, initialStructure(scene).supporters);
  EXPECT_EQ(std::count(st.placed.begin(), st.placed.end(), 1), 0);
}

TEST_F(Tower3, BoardOnTwoCylindersEndToEnd) {
  logic::State s = problem->initialState();
  s = act(s, "(place-pillar-on-table cyl1 table build_table lvl0 lvl1)");
  s = act(s, "(place-pillar-on-table cyl2 table build_table lvl0 lvl1)");
  EXPECT_EQ(applicable(s),
            (std::set<std::string>{"(place-board-on-1 board1 table cyl1 lvl1 lvl2)",
                                   "(place-board-on-1 board1 table cyl2 lvl1 lvl2)",
                                   "(place-board-on-2 board1 table cyl1 cyl2 lvl1 lvl2)",
                                   "(place-board-on-2 board1 table cyl2 cyl1 lvl1 lvl2)"}));
  s = act(s, "(place-board-on-2 board1 table cyl1 cyl2 lvl1 lvl2)");
  EXPECT_TRUE(applicable(s).empty());  // nothing is left to place
  const Structure st = structureFromState(scene, *problem, s);
  const int board = bodyIndex(scene, "board1");
  EXPECT_EQ(st.supporters[board].size(), 2u);
  EXPECT_TRUE(st.placed[board]);
  Rng rng(1);
  const EndSpaceResult r = solveEndSpace(scene, st, defaultEndSpaceSolverOptions(), rng);
  ASSERT_TRUE(r.feasible) << r.report.summary();
  EXPECT_EQ(r.depth, 2);
  EXPECT_NEAR(r.reward, 10 * 2 + 0.2 * (1 + 1 + 4), 1e-12);
  // the cylinders end at opposite corners of the 0.3 x 0.5 board, inset by their radius
  const Vec3 c1 = r.poses[board].inverse() * r.poses[bodyIndex(scene, "cyl1")].pos;
  EXPECT_NEAR(std::abs(c1.x()), 0.10, 2e-3);
  EXPECT_NEAR(std::abs(c1.y()), 0.20, 2e-3);
}

// The inspector's re-run of a final state: with the search's seed it reproduces the search's
// evaluation (same optimum, trace on), and its per-term report agrees with the result.
TEST_F(Tower3, InspectionReproducesTheSearchEvaluationAndReportsEveryTerm) {
  logic::State s = problem->initialState();
  s = act(s, "(place-pillar-on-table cyl1 table build_table lvl0 lvl1)");
  s = act(s, "(place-pillar-on-table cyl2 table build_table lvl0 lvl1)");
  s = act(s, "(place-board-on-2 board1 table cyl1 cyl2 lvl1 lvl2)");
  const uint64_t seed = search::evaluationSeed(7, s.hash());
  search::EvaluationRequest request;
  request.finalState = s;
  request.seed = seed;
  const search::Level1Result e =
      planner::level1Evaluator(scene, *problem, planner::searchEndSpaceSolverOptions())(request);
  const Level1Inspection in = inspectLevel1(scene, *problem, s, seed);
  EXPECT_NEAR(in.result.score, e.score, 1e-9);
  EXPECT_EQ(in.result.feasible, e.feasible());
  EXPECT_FALSE(in.result.report.trace.empty());
  ASSERT_EQ(in.terms.size(), in.result.terms.size());
  double cost = 0, worst = 0;
  for (const TermReport& t : in.terms) {
    cost += t.contribution;
    worst = std::max(worst, t.violation);
    EXPECT_FALSE(t.label.empty());
  }
  EXPECT_NEAR(cost, in.result.cost, 1e-12);
  EXPECT_NEAR(worst, std::max(in.result.maxEqViolation, in.result.maxIneqViolation), 1e-12);
  EXPECT_EQ(termLabel(scene, in.terms.front().info), "support_area: cyl1 on build_table");
  // The end configuration after every iteration (the workbench's solver slider shows them): one
  // per trace record, the last one the result's poses.
  ASSERT_EQ(in.iteratePoses.size(), in.result.report.trace.size());
  ASSERT_EQ(in.iteratePoses.back().size(), in.result.poses.size());
  for (size_t b = 0; b < in.result.poses.size(); ++b)
    EXPECT_LT((in.iteratePoses.back()[b].pos - in.result.poses[b].pos).norm(), 1e-12) << b;
  EXPECT_GT((in.iteratePoses.front()[3].pos - in.result.poses[3].pos).norm() +
                (in.iteratePoses.front()[4].pos - in.result.poses[4].pos).norm(),
            0.0);
}

// The closed-form end-space Jacobian on what the search produces: random rollouts of generated
// 20- and 30-object problems (towers several levels deep, boards on two supporters in different
// chains, box-box, box-disc and disc-disc pairs), on a build table turned by a yaw so that no
// frame is axis-aligned, at start points near and far from the supporters' centres.
TEST(EndSpaceOnRollouts, JacobianMatchesFiniteDifferences) {
  int rows = 0, multi = 0;
  for (int objects : {20, 30}) {
    scene::GeneratorOptions g;
    g.objects = objects;
    g.seed = 77 + objects;
    g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
    scene::Scene sc = scene::generateTowerProblem(g);
    for (scene::Table& t : sc.tables)
      if (t.buildSite) t.pose = Pose::fromXYZYaw(t.pose.pos, 0.4);
    auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(g.domain));
    const logic::Problem problem = towerProblem(sc, domain);
    search::RolloutWorkspace ws(problem);
    for (int r = 0; r < 3; ++r) {
      Rng rng(100 * objects + r);
      logic::State state = problem.initialState();
      std::vector<logic::GroundAction> actions;
      search::rollout(state, 100, rng, ws, actions);
      const Structure st = structureFromState(sc, problem, state);
      for (int b = 0; b < st.numBodies(); ++b) multi += st.placed[b] && st.supporters[b].size() > 1;
      EndSpaceProblem p(sc, st);
      for (double spread : {1.0, 3.0}) {
        const VecX x = p.initialGuess(rng) * spread;
        VecX phi;
        MatX J;
        p.evaluate(x, phi, &J);
        rows += static_cast<int>(phi.size());
        auto f = [&](const VecX& y) {
          VecX v;
          p.evaluate(y, v, nullptr);
          return v;
        };
        EXPECT_TRUE(test::jacobianNear(J, test::numericJacobian(f, x, 1e-7), 1e-4))
            << objects << " objects, rollout " << r << ", spread " << spread;
        VecX phiS;
        optim::SparseJacobian JS;
        p.evaluateSparse(x, phiS, &JS);
        EXPECT_TRUE(MatX(JS).isApprox(J, 1e-12));
      }
    }
  }
  EXPECT_GT(rows, 1000);
  EXPECT_GT(multi, 0);  // some board rests on two supporters
}

}  // namespace
}  // namespace lgp::levels
