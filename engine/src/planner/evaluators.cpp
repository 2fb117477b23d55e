#include "lgp/planner/evaluators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "lgp/core/rng.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/bound.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"

namespace lgp::planner {

search::Level1Result fromEndSpaceResult(const levels::EndSpaceResult& r, double seconds) {
  search::Level1Result e;
  const optim::Termination t = r.report.termination;
  if (t == optim::Termination::kCancelled) {
    e.status = search::LevelStatus::kInfeasible;
    e.interrupted = true;
    e.reason = "stopped unfinished (the time budget ran out or the search was paused)";
  } else if (r.feasible) {
    e.status = search::LevelStatus::kFeasible;
  } else if (t == optim::Termination::kNumericalFailure || t == optim::Termination::kInvalidInput) {
    e.status = search::LevelStatus::kFailed;
    e.reason = r.report.message;
  } else {
    e.status = search::LevelStatus::kInfeasible;
    char line[160];
    std::snprintf(line, sizeof line, "%s violation %.3g (solver: %s)",
                  r.maxEqViolation >= r.maxIneqViolation ? "equality" : "inequality",
                  std::max(r.maxEqViolation, r.maxIneqViolation),
                  std::string(optim::terminationName(t)).c_str());
    e.reason = line;
  }
  e.reward = r.reward;
  e.cost = r.cost;
  e.score = r.score;
  e.depth = r.depth;
  e.height = r.height;
  e.maxEqViolation = r.maxEqViolation;
  e.maxIneqViolation = r.maxIneqViolation;
  e.seconds = seconds;
  e.solverIterations = r.report.iterations;
  e.termination = std::string(optim::terminationName(t));
  e.poses = r.poses;
  return e;
}

namespace {

search::Level1Result interruptedResult(double seconds) {
  search::Level1Result e;
  e.status = search::LevelStatus::kInfeasible;
  e.interrupted = true;
  e.reason = "not started: the time budget ran out or the search was paused";
  e.seconds = seconds;
  return e;
}

}  // namespace

optim::Options searchEndSpaceSolverOptions() {
  optim::Options o = levels::defaultEndSpaceSolverOptions();
  o.recordTrace = false;
  return o;
}

search::Evaluator level1Evaluator(const scene::Scene& scene, const logic::Problem& problem,
                                  const optim::Options& solverOptions,
                                  const levels::EndSpaceOptions& endSpaceOptions) {
  // Captures the scene and problem by reference (they outlive the search) and the options by
  // value; each call builds its own NLP, so concurrent calls share nothing mutable. Level 1
  // depends on the final state alone: the sequence that reached it is not read.
  return
      [&scene, &problem, solverOptions, endSpaceOptions](const search::EvaluationRequest& request) {
        if (request.level != 1)
          throw std::invalid_argument("level1Evaluator: asked for level " +
                                      std::to_string(request.level));
        Stopwatch clock;
        if (request.shouldStop()) return interruptedResult(clock.seconds());
        const levels::Structure structure =
            levels::structureFromState(scene, problem, request.finalState);
        Rng rng(request.seed);
        // The request's deadline and cancel flag end the solve after the Newton iteration that
        // sees them (optim::Termination::kCancelled): the slack of a budget is one iteration.
        optim::Options o = solverOptions;
        o.callback = [&request, inner = solverOptions.callback](const optim::IterationRecord& it) {
          const optim::CallbackResult r = inner ? inner(it) : optim::CallbackResult::kContinue;
          if (r == optim::CallbackResult::kContinue && request.shouldStop())
            return optim::CallbackResult::kCancel;
          return r;
        };
        const levels::EndSpaceResult r =
            levels::solveEndSpace(scene, structure, o, rng, endSpaceOptions);
        return fromEndSpaceResult(r, clock.seconds());
      };
}

EvaluatorFactory level1EvaluatorFactory() {
  return [](const scene::Scene& scene, const logic::Problem& problem) {
    return level1Evaluator(scene, problem, searchEndSpaceSolverOptions());
  };
}

search::Options searchOptionsFromScene(const scene::PlannerOptions& planner) {
  search::Options o;
  o.rollouts = planner.rollouts;
  o.seconds = planner.seconds;
  o.seed = planner.seed;
  o.threads = planner.threads;
  o.maxDepth = planner.maxDepth;
  return o;
}

void storeInScene(const search::Options& options, scene::PlannerOptions& planner) {
  planner.rollouts = options.rollouts;
  planner.seed = options.seed;
  planner.threads = options.threads;
  planner.maxDepth = options.maxDepth;
  if (std::isfinite(options.seconds)) planner.seconds = options.seconds;
}

void fitToScene(search::Options& o, const scene::Scene& scene) {
  const levels::RewardBound b = levels::rewardBound(scene);
  o.stopDepth = 0;
  o.stopReward = std::numeric_limits<double>::infinity();
  if (!o.boundStop) return;
  if (scene.objective.type == scene::ObjectiveType::kCupHeight) {
    if (b.reward > 0) o.stopReward = b.reward - 1e-6;
  } else {
    o.stopDepth = b.depth;
  }
}

search::Options searchOptionsFromScene(const scene::Scene& scene) {
  search::Options o = searchOptionsFromScene(scene.planner);
  fitToScene(o, scene);
  return o;
}

search::Report planScene(const scene::Scene& scene, const search::Options& options,
                         const search::ProgressCallback& progress) {
  auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(scene.domain));
  const logic::Problem problem = levels::towerProblem(scene, domain);
  search::Mcts mcts(problem, level1Evaluator(scene, problem, searchEndSpaceSolverOptions()),
                    options);
  mcts.run(-1, progress);
  return mcts.report();
}

}  // namespace lgp::planner
