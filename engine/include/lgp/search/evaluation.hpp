#pragma once
// What the search learns about one final symbolic state: the level-1 result (paper 4.1) as plain
// values, and the Evaluator seam through which the search obtains it.
//
// The search never calls the levels module directly: it asks an Evaluator. level1Evaluator()
// is the real one (structure of the state -> end-space NLP -> r, f, poses); tests inject
// synthetic or failing evaluators through the same seam.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/levels/end_space.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"
#include "lgp/optim/options.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::search {

/// One level-1 evaluation of a final state, as plain values.
struct Evaluation {
  bool feasible = false;          // constraints within the end space's feasibility tolerance
  double reward = 0.0;            // r (appendix A)
  double cost = 0.0;              // f: sum of squared sos terms at the optimum
  double score = 0.0;             // r - f
  int depth = 0;                  // depth of the highest piece, levels
  double height = 0.0;            // highest top face above the build table's top, metres
  double maxEqViolation = 0.0;    // max |h| of the equalities (scaled units)
  double maxIneqViolation = 0.0;  // max(0, g) of the inequalities (scaled units)
  double seconds = 0.0;           // wall time of this evaluation (build + solve), seconds
  int solverIterations = 0;       // Newton iterations of the NLP solve
  std::string termination;        // optim::terminationName of the solve
  // World pose of every body's centre in the end configuration: the scene's tables, then its
  // objects, in scene order (levels::Structure numbering). Empty for synthetic evaluators.
  std::vector<Pose> poses;

  double maxViolation() const { return std::max(maxEqViolation, maxIneqViolation); }
};

/// Evaluates a final state. `seed` seeds the evaluation's own Rng (the NLP's start noise); the
/// search derives it from the options' seed and the state, so the same state always gets the
/// same seed. Must be safe to call from several threads at once when Options::threads > 1.
/// May throw: the search passes the exception to its caller (the planner turns it into a failed
/// state).
using Evaluator = std::function<Evaluation(const logic::State& finalState, uint64_t seed)>;

/// The level-1 evaluator of a tower scene: levels::structureFromState, then
/// levels::solveEndSpace with these options (the solver's trace is only recorded if asked for).
/// `scene` and `problem` must outlive the evaluator; calls from several threads are safe.
Evaluator level1Evaluator(const scene::Scene& scene, const logic::Problem& problem,
                          const optim::Options& solverOptions,
                          const levels::EndSpaceOptions& endSpaceOptions = {});

/// The level-1 solver options the search uses by default: defaultEndSpaceSolverOptions()
/// without the trace (a search makes thousands of solves and keeps none of their traces).
optim::Options searchEndSpaceSolverOptions();

/// One evaluation, converted from a level-1 result (`seconds` as measured by the caller).
Evaluation fromEndSpaceResult(const levels::EndSpaceResult& result, double seconds);

}  // namespace lgp::search
