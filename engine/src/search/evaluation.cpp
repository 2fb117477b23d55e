#include "lgp/search/evaluation.hpp"

#include "lgp/core/rng.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/symbolic.hpp"

namespace lgp::search {

Evaluation fromEndSpaceResult(const levels::EndSpaceResult& r, double seconds) {
  Evaluation e;
  e.feasible = r.feasible;
  e.reward = r.reward;
  e.cost = r.cost;
  e.score = r.score;
  e.depth = r.depth;
  e.height = r.height;
  e.maxEqViolation = r.maxEqViolation;
  e.maxIneqViolation = r.maxIneqViolation;
  e.seconds = seconds;
  e.solverIterations = r.report.iterations;
  e.termination = std::string(optim::terminationName(r.report.termination));
  e.poses = r.poses;
  return e;
}

optim::Options searchEndSpaceSolverOptions() {
  optim::Options o = levels::defaultEndSpaceSolverOptions();
  o.record_trace = false;
  return o;
}

Evaluator level1Evaluator(const scene::Scene& scene, const logic::Problem& problem,
                          const optim::Options& solverOptions,
                          const levels::EndSpaceOptions& endSpaceOptions) {
  // Captures the scene and problem by reference (they outlive the search) and the options by
  // value; each call builds its own NLP, so concurrent calls share nothing mutable.
  return
      [&scene, &problem, solverOptions, endSpaceOptions](const logic::State& state, uint64_t seed) {
        Stopwatch clock;
        const levels::Structure structure = levels::structureFromState(scene, problem, state);
        Rng rng(seed);
        const levels::EndSpaceResult r =
            levels::solveEndSpace(scene, structure, solverOptions, rng, endSpaceOptions);
        return fromEndSpaceResult(r, clock.seconds());
      };
}

}  // namespace lgp::search
