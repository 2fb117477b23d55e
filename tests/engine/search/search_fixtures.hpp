#pragma once
// Shared fixtures of the search tests: the shipped 3-object tower scene with its logic problem,
// and an exhaustive oracle over its final states.

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/grounder.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/scene/generator.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/evaluation.hpp"
#include "lgp/search/mcts.hpp"
#include "lgp/search/rollout.hpp"

namespace lgp::search::test {

struct TowerScene {
  explicit TowerScene(const std::string& file = "assets/scenes/tower3.yaml")
      : scene(scene::loadScene(std::string(LGP_SOURCE_DIR) + "/" + file)),
        domain(std::make_shared<logic::Domain>(logic::loadDomain(scene.domain))),
        problem(std::make_unique<logic::Problem>(levels::towerProblem(scene, domain))) {}

  Evaluator evaluator() const {
    return planner::level1Evaluator(scene, *problem, planner::searchEndSpaceSolverOptions());
  }

  /// Every distinct terminal state reachable from the initial state (depth-first).
  std::vector<logic::State> terminalStates() const {
    logic::Grounder grounder(*problem);
    std::vector<logic::State> out;
    std::unordered_set<logic::State> seen;
    std::function<void(const logic::State&)> visit = [&](const logic::State& s) {
      if (!seen.insert(s).second) return;
      std::vector<logic::GroundAction> acts;
      grounder.applicable(s, acts);
      if (acts.empty()) out.push_back(s);
      for (const auto& a : acts) visit(logic::apply(*problem, a, s));
    };
    visit(problem->initialState());
    return out;
  }

  scene::Scene scene;
  std::shared_ptr<logic::Domain> domain;
  std::unique_ptr<logic::Problem> problem;
};

/// A problem of the default generator (`lgp gen`) with its logic problem.
struct Generated {
  Generated(int objects, uint64_t seed, bool cup = false)
      : Generated(options(objects, seed, cup)) {}
  explicit Generated(scene::GeneratorOptions g) {
    g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
    scene = scene::generateTowerProblem(g);
    domain = std::make_shared<const logic::Domain>(logic::loadDomain(g.domain));
    problem = std::make_unique<logic::Problem>(levels::towerProblem(scene, domain));
  }
  static scene::GeneratorOptions options(int objects, uint64_t seed, bool cup) {
    scene::GeneratorOptions g;
    g.objects = objects;
    g.seed = seed;
    g.cup = cup;
    return g;
  }
  /// The generator's blocks-and-cup variant (lgp gen --blocks 0.4 --cylinders 0.3 --cup).
  static scene::GeneratorOptions blocksAndCup(int objects, uint64_t seed) {
    scene::GeneratorOptions g = options(objects, seed, true);
    g.blockFraction = 0.4;
    g.cylinderFraction = 0.3;
    return g;
  }
  Evaluator evaluator() const {
    return planner::level1Evaluator(scene, *problem, planner::searchEndSpaceSolverOptions());
  }
  scene::Scene scene;
  std::shared_ptr<const logic::Domain> domain;
  std::unique_ptr<logic::Problem> problem;
};

/// A level-1 request for a final state alone (the level-1 evaluator reads nothing else).
inline EvaluationRequest request(const logic::State& finalState, uint64_t seed) {
  EvaluationRequest r;
  r.finalState = finalState;
  r.seed = seed;
  return r;
}

/// The best value any terminal state reaches, evaluated with the search's seeds.
inline double bestTerminalScore(const TowerScene& t, uint64_t seed, Level1Result* best = nullptr) {
  const Evaluator eval = t.evaluator();
  double top = -1e300;
  for (const logic::State& s : t.terminalStates()) {
    const Level1Result e = eval(request(s, evaluationSeed(seed, s.hash())));
    if (e.feasible() && e.score > top) {
      top = e.score;
      if (best) *best = e;
    }
  }
  return top;
}

}  // namespace lgp::search::test
