#pragma once
// The geometric evaluators of the search, and the search's defaults for a scene: where the
// scene, the levels and the search meet. The search (search/evaluation.hpp) only knows the
// request and result types; this is the module that turns a request into a level-1 end-space
// solve of a tower scene, and a scene's `planner:` block and pieces into search options.
//
// Why in the planner and not in levels: levels is the geometry of one action sequence (the end
// space today, keyframes and paths next) and knows nothing of trees, candidates or requests; the
// planner already joins every module the search needs (scene, logic problem, levels, search),
// and it will be the one that runs levels 2 and 3 on the top-K candidates (issue 11).

#include <functional>

#include "lgp/levels/end_space.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/optim/options.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/evaluation.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::planner {

/// The level-1 evaluator of a tower scene: levels::structureFromState of the request's final
/// state, then levels::solveEndSpace with these options (the solver's trace is only recorded if
/// asked for) and an Rng seeded with the request's seed. The request's deadline and cancel flag
/// stop the solve after the current Newton iteration (the result then `interrupted`, never
/// feasible; solverOptions.callback still runs). Requests of level 2 or 3 are a
/// programmer error (std::invalid_argument). `scene` and `problem` must outlive the evaluator;
/// calls from several threads are safe.
search::Evaluator level1Evaluator(const scene::Scene& scene, const logic::Problem& problem,
                                  const optim::Options& solverOptions,
                                  const levels::EndSpaceOptions& endSpaceOptions = {});

/// The level-1 solver options the search uses by default: defaultEndSpaceSolverOptions()
/// without the trace (a search makes thousands of solves and keeps none of their traces).
optim::Options searchEndSpaceSolverOptions();

/// A level-1 result, converted from an end-space solve (`seconds` as measured by the caller):
/// interrupted (infeasible) where the solve was cancelled; feasible; failed where the solver broke
/// down (numerical failure, invalid input; the reason is its message); otherwise infeasible, the
/// reason naming the largest violation and the solver's termination.
search::Level1Result fromEndSpaceResult(const levels::EndSpaceResult& result, double seconds);

/// The structure of a final state (search::StructureKey, Mcts::setStructureKey): its atoms with
/// every object replaced by the first object of the same kind and size (to the millimetre), so
/// that two towers that differ only in which of two equal cylinders stands where are one
/// structure. Tables and the other objects of the problem (levels) keep their identity.
/// `scene` and `problem` need not outlive it.
search::StructureKey structureKey(const scene::Scene& scene, const logic::Problem& problem);

/// The guided search's preference among pieces placed at the same level
/// (Mcts::setPiecePreference), per logic object: for the cup objective each piece's height
/// (the reward is the cup's height, and the column of the tallest pillars and the thickest
/// boards is its bound, levels::rewardBound); empty for the tower objective, whose reward counts
/// levels and pieces, not metres.
std::vector<double> piecePreference(const scene::Scene& scene, const logic::Problem& problem);

/// What every search of a scene is set up with beyond its options (lgp plan, the planner
/// service, the benchmarks): structureKey and piecePreference. Call before the first run().
void configureSearch(search::Mcts& mcts, const scene::Scene& scene, const logic::Problem& problem);

/// Makes the evaluator of final states for a scene and its logic problem (both outlive it).
using EvaluatorFactory =
    std::function<search::Evaluator(const scene::Scene&, const logic::Problem&)>;

/// The level-1 evaluator (level1Evaluator with searchEndSpaceSolverOptions).
EvaluatorFactory level1EvaluatorFactory();

/// The search options a scene's `planner:` block asks for (rollouts, seconds, seed, threads,
/// max depth); the other fields keep their defaults. The one mapping between the two, with
/// storeInScene for the way back.
search::Options searchOptionsFromScene(const scene::PlannerOptions& planner);
/// The inverse: writes those five fields of `options` into `planner` (what a saved scene runs
/// again), except an unlimited time budget (seconds = inf, headless runs), which has no scene
/// form: the scene keeps its own.
void storeInScene(const search::Options& options, scene::PlannerOptions& planner);
/// Fits the options to the scene's objective: the stop at the bound of its pieces
/// (levels::rewardBound: tower, stopDepth = its depth; cup_height, stopReward = its reward less
/// 1e-6, none where the cup has no seat).
void fitToScene(search::Options& options, const scene::Scene& scene);
/// The default search of a scene: its planner block as above, and fitToScene.
search::Options searchOptionsFromScene(const scene::Scene& scene);

/// Convenience: a whole search of a tower scene with the level-1 evaluator: builds the domain
/// and logic problem of the scene, runs until a budget is spent. Throws InputError for a bad
/// domain; std::invalid_argument for bad options.
search::Report planScene(const scene::Scene& scene, const search::Options& options,
                         const search::ProgressCallback& progress = {});

}  // namespace lgp::planner
