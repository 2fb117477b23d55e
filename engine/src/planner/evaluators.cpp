#include "lgp/planner/evaluators.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

#include "lgp/core/rng.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/bound.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/scene/overlap.hpp"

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

// Level 1's last word on a feasible result: two bodies overlapping in its end configuration
// (deeper than scene::kOverlapTolerance), whether the plan moved them or not, make it
// infeasible. The end space constrains the placed objects; this holds for every body.
void rejectOverlaps(const scene::OverlapChecker& overlaps, const levels::Structure& structure,
                    search::Level1Result& e) {
  const std::optional<scene::BodyOverlap> o = overlaps.deepest(e.poses, structure.supporters);
  if (!o) return;
  char line[200];
  std::snprintf(line, sizeof line, "'%s' and '%s' overlap by %.3g mm in the end configuration",
                overlaps.bodyName(o->bodyA).c_str(), overlaps.bodyName(o->bodyB).c_str(),
                o->depth * 1e3);
  e.status = search::LevelStatus::kInfeasible;
  e.reason = line;
}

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
  auto overlaps = std::make_shared<const scene::OverlapChecker>(scene);
  return [&scene, &problem, solverOptions, endSpaceOptions,
          overlaps](const search::EvaluationRequest& request) {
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
    search::Level1Result e = fromEndSpaceResult(r, clock.seconds());
    if (e.feasible()) rejectOverlaps(*overlaps, structure, e);
    return e;
  };
}

search::StructureKey structureKey(const scene::Scene& scene, const logic::Problem& problem) {
  // Each logic object's class: the first object of its kind and size.
  std::vector<logic::ObjectId> cls(static_cast<size_t>(problem.numObjects()));
  for (int o = 0; o < problem.numObjects(); ++o)
    cls[static_cast<size_t>(o)] = static_cast<logic::ObjectId>(o);
  std::map<std::tuple<int, long, long, long>, logic::ObjectId> first;
  for (const scene::Object& obj : scene.objects) {
    const std::optional<logic::ObjectId> id = problem.findObject(obj.name);
    if (!id) continue;
    const auto mm = [](double v) { return std::lround(v * 1e3); };
    const auto key = std::make_tuple(static_cast<int>(obj.kind), mm(obj.size.x()), mm(obj.size.y()),
                                     mm(obj.size.z()));
    cls[*id] = first.emplace(key, *id).first->second;
  }
  return [cls](const logic::State& state) {
    std::uint64_t h = 0;  // a sum: the atoms' order does not matter, repeats count
    for (const logic::Atom& a : state.atoms()) {
      std::array<logic::ObjectId, logic::kMaxArity> args;
      for (int i = 0; i < logic::kMaxArity; ++i) {
        const logic::ObjectId o = a.arg(i);
        args[static_cast<size_t>(i)] = o < cls.size() ? cls[o] : o;
      }
      h += logic::atomHash(logic::Atom::make(a.predicate(), args));
    }
    return h;
  };
}

std::vector<double> piecePreference(const scene::Scene& scene, const logic::Problem& problem) {
  if (scene.objective.type != scene::ObjectiveType::kCupHeight) return {};
  std::vector<double> out(static_cast<size_t>(problem.numObjects()), 0.0);
  for (const scene::Object& obj : scene.objects)
    if (const std::optional<logic::ObjectId> id = problem.findObject(obj.name))
      out[*id] = obj.height();
  return out;
}

void configureSearch(search::Mcts& mcts, const scene::Scene& scene, const logic::Problem& problem) {
  mcts.setStructureKey(structureKey(scene, problem));
  mcts.setPiecePreference(piecePreference(scene, problem));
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
  // Rollouts no longer than the reach lets a column grow (not a stop: the tree may go deeper).
  o.stackingDepth = b.depth < b.piecesDepth ? b.depth : 0;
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
  configureSearch(mcts, scene, problem);
  mcts.run(-1, progress);
  return mcts.report();
}

}  // namespace lgp::planner
