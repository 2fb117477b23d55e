// Levels 2 and 3 (docs/komo.md, "Levels 2 and 3"): the manipulations of an action sequence and the
// entry points; the path itself is built in motion_*.cpp (motion_builder.hpp).
#include "lgp/levels/motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "lgp/core/rng.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/kin/data.hpp"
#include "lgp/komo/path.hpp"
#include "lgp/komo/problem.hpp"
#include "lgp/komo/solve.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/optim/report.hpp"
#include "motion_builder.hpp"

namespace lgp::levels {

bool MotionOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (stepsPerPhase < 2) return fail("stepsPerPhase must be >= 2");
  if (!(dt > 0) || !std::isfinite(dt)) return fail("dt must be positive");
  if (!(margin >= 0) || !(heldMargin >= 0)) return fail("margins must be >= 0");
  if (!(homingWeight >= 0)) return fail("homingWeight must be >= 0");
  if (!(uprightWeight >= 0) || !std::isfinite(uprightWeight))
    return fail("uprightWeight must be finite and >= 0");
  if (!(tolerance > 0)) return fail("tolerance must be positive");
  if (!(gripInset >= 0 && gripInset < 1)) return fail("gripInset must be in [0, 1)");
  if (maxEvaluations < 1) return fail("maxEvaluations must be >= 1");
  if (restarts < 0) return fail("restarts must be >= 0");
  if (restartSeed < 0) return fail("restartSeed must be >= 0");
  if (approachSlices < 0) return fail("approachSlices must be >= 0");
  // A reach phase holds a leaving window, an arriving window and its 2 resting slices.
  if (approachSlices > 0 && 2 * approachSlices + 3 > stepsPerPhase)
    return fail("approachSlices leave no room: 2 approachSlices + 3 must be <= stepsPerPhase");
  if (!(approachHeight >= 0) || !std::isfinite(approachHeight))
    return fail("approachHeight must be >= 0");
  if (!(approachLateral > 0) || !std::isfinite(approachLateral))
    return fail("approachLateral must be positive");
  return true;
}

std::vector<Manipulation> manipulations(const scene::Scene& scene, const logic::Problem& problem,
                                        const std::vector<logic::GroundAction>& actions) {
  std::vector<Manipulation> out;
  logic::State state = problem.initialState();
  Structure before = structureFromState(scene, problem, state);
  for (size_t i = 0; i < actions.size(); ++i) {
    if (!logic::isApplicable(problem, state, actions[i]))
      throw std::invalid_argument("manipulations: action " + std::to_string(i) + " (" +
                                  logic::toString(problem, actions[i]) + ") is not applicable");
    state = logic::apply(problem, actions[i], state);
    Structure after = structureFromState(scene, problem, state);
    int moved = -1;
    for (int b = before.numTables; b < after.numBodies(); ++b)
      if (after.supporters[b] != before.supporters[b]) {
        if (moved >= 0)
          throw std::invalid_argument("manipulations: action " + std::to_string(i) +
                                      " moves more than one object");
        moved = b;
      }
    if (moved < 0)
      throw std::invalid_argument("manipulations: action " + std::to_string(i) + " (" +
                                  logic::toString(problem, actions[i]) + ") moves no object");
    Manipulation m;
    m.action = static_cast<int>(i);
    m.actionText = logic::toString(problem, actions[i]);
    m.body = moved;
    m.from = before.supporters[moved];
    m.to = after.supporters[moved];
    out.push_back(std::move(m));
    before = std::move(after);
  }
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].last = true;
    for (size_t j = i + 1; j < out.size(); ++j)
      if (out[j].body == out[i].body) out[i].last = false;
  }
  return out;
}

std::vector<logic::GroundAction> bottomUpOrder(const scene::Scene& scene,
                                               const logic::Problem& problem,
                                               const std::vector<logic::GroundAction>& actions) {
  const std::vector<Manipulation> m = manipulations(scene, problem, actions);
  logic::State s = problem.initialState();
  for (const logic::GroundAction& a : actions) s = logic::apply(problem, a, s);
  const std::vector<int> depth = constructionDepths(scene, structureFromState(scene, problem, s));
  std::vector<int> order(actions.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  // Objects outside the construction (depth -1) sort as if at the deepest level: they go last
  // among the construction's pieces only if they were there already; keep them in place by
  // giving them the depth of the action before them.
  std::vector<int> key(actions.size());
  int previous = 0;
  for (size_t i = 0; i < actions.size(); ++i) {
    const int d = depth[m[i].body];
    key[i] = d >= 0 ? d : previous;
    previous = key[i];
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  std::vector<logic::GroundAction> out;
  logic::State t = problem.initialState();
  for (int i : order) {
    if (!logic::isApplicable(problem, t, actions[i])) return actions;
    t = logic::apply(problem, actions[i], t);
    out.push_back(actions[i]);
  }
  return out;
}

namespace {

using detail::kPrecision;
using detail::MotionBuilder;

komo::Options solverOptions(const MotionOptions& o) {
  komo::Options k;
  optim::Options& s = k.solver;
  // A hundredth of the feasibility tolerance per row: the in-hand rigidity and the parking
  // joints are chains of per-slice equalities whose errors add up over a phase.
  s.constraintTolerance = o.tolerance * 0.01 * kPrecision;
  s.gradientTolerance = 1e-3;
  s.stepTolerance = 1e-7;
  // Measured on tower12 (8 actions; keyframes and the 320-slice path): a step that lowers the
  // merit by less than 1e-3 of it ends an inner loop (3 in a row), and the Levenberg-Marquardt
  // damping starts at 1e-3 instead of 1. With damping 1 the smooth, low-frequency modes of a
  // long path (second differences: eigenvalues ~1e-3) see gradient descent and the path took
  // 400 evaluations (the cap) to a cost of 1.25; with 1e-3, 67 evaluations to 0.40. Keyframes:
  // 73 evaluations instead of 168 at the same cost (+0.02%). A tighter stall tolerance (1e-4)
  // bought 14% less cost for twice the time.
  s.costTolerance = 1e-3;
  s.damping = 1e-3;
  s.maxEvaluations = o.maxEvaluations;
  s.maxIterations = o.maxEvaluations;
  // The record's solver curve (MotionResult::solverCost): one IterationRecord per Newton step.
  s.recordTrace = true;
  s.cancel = o.cancel;
  if (o.deadline != std::chrono::steady_clock::time_point::max())
    s.callback = [deadline = o.deadline](const optim::IterationRecord&) {
      return std::chrono::steady_clock::now() >= deadline ? optim::CallbackResult::kCancel
                                                          : optim::CallbackResult::kContinue;
    };
  return k;
}

MotionResult empty(int level) {
  MotionResult r;
  r.level = level;
  r.feasible = true;
  r.termination = "converged";
  return r;
}

}  // namespace

MotionPath buildMotionPath(const scene::Scene& scene,
                           const std::vector<Manipulation>& manipulations,
                           const std::vector<Pose>& endPoses, const MotionOptions& options,
                           int level, const MotionResult* keyframes) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("MotionOptions: " + why);
  if (manipulations.empty()) throw std::invalid_argument("buildMotionPath: no manipulations");
  if (level != 2 && level != 3) throw std::invalid_argument("buildMotionPath: level 2 or 3");
  if (level == 3 && !keyframes)
    throw std::invalid_argument("buildMotionPath: level 3 needs keyframes");
  MotionBuilder B(scene, manipulations, endPoses, options, level);
  MotionPath out;
  out.start = level == 2 ? B.keyframeStart() : pathStart(B, *keyframes, options);
  out.path = B.sharedPath();
  return out;
}

MotionResult solveKeyframes(const scene::Scene& scene,
                            const std::vector<Manipulation>& manipulations,
                            const std::vector<Pose>& endPoses, const MotionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("MotionOptions: " + why);
  if (manipulations.empty()) return empty(2);
  Stopwatch watch;
  MotionBuilder B(scene, manipulations, endPoses, options, 2);
  const VecX start = B.keyframeStart();
  MotionResult best;
  int evaluations = 0, iterations = 0;
  std::vector<double> curveCost, curveViolation;  // every attempt's, in order
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    VecX x = start;
    if (attempt > 0) {
      Rng rng(static_cast<uint64_t>(options.restartSeed + attempt));
      const int nq = B.path().nq();
      for (int t = 0; t < B.path().slices(); ++t)
        for (int k : B.world().robotCoords) x[t * nq + k] += rng.normal(0.0, 0.1);
    }
    komo::Report rep;
    komo::solve(B.path(), solverOptions(options), x, &rep);
    MotionResult r = finish(B, manipulations, options, 2, std::move(x), rep, watch.seconds());
    evaluations += r.evaluations;
    iterations += r.iterations;
    curveCost.insert(curveCost.end(), r.solverCost.begin(), r.solverCost.end());
    curveViolation.insert(curveViolation.end(), r.solverViolation.begin(), r.solverViolation.end());
    const bool better =
        attempt == 0 || (r.feasible && !best.feasible) ||
        (!best.feasible && std::max(r.maxEqViolation, r.maxIneqViolation) <
                               std::max(best.maxEqViolation, best.maxIneqViolation));
    if (better) best = std::move(r);
    if (best.feasible || r.termination == "cancelled") break;
  }
  // The counts and the solver curve of every attempt (the time is the whole call's).
  best.evaluations = evaluations;
  best.iterations = iterations;
  best.solverCost = std::move(curveCost);
  best.solverViolation = std::move(curveViolation);
  if (static_cast<int>(best.bodies.size()) == best.slices) explain(B, options, best);
  best.seconds = watch.seconds();
  return best;
}

MotionResult solvePath(const scene::Scene& scene, const std::vector<Manipulation>& manipulations,
                       const std::vector<Pose>& endPoses, const MotionResult& keyframes,
                       const MotionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("MotionOptions: " + why);
  if (manipulations.empty()) return empty(3);
  Stopwatch watch;
  MotionBuilder B(scene, manipulations, endPoses, options, 3);
  const komo::Path& path = B.path();
  const int nq = path.nq();
  const int K2 = 2 * static_cast<int>(manipulations.size());
  if (keyframes.x.size() != static_cast<Eigen::Index>(K2) * nq)
    throw std::invalid_argument(
        "solvePath: the keyframes are not a level-2 result of these "
        "manipulations");
  // A path that ends infeasible (the start's straight lines through a neighbour left the solver
  // in a collision it could not climb out of) is tried again from a start lifted twice as high.
  MotionResult best;
  int evaluations = 0, iterations = 0;
  std::vector<double> curveCost, curveViolation;  // every attempt's, in order
  for (int attempt = 0; attempt <= std::min(1, options.restarts); ++attempt) {
    VecX x = pathStart(B, keyframes, options, attempt == 0 ? 0.3 : 0.6);
    komo::Report rep;
    komo::solve(path, solverOptions(options), x, &rep);
    MotionResult r = finish(B, manipulations, options, 3, std::move(x), rep, watch.seconds());
    evaluations += r.evaluations;
    iterations += r.iterations;
    curveCost.insert(curveCost.end(), r.solverCost.begin(), r.solverCost.end());
    curveViolation.insert(curveViolation.end(), r.solverViolation.begin(), r.solverViolation.end());
    const bool better =
        attempt == 0 || (r.feasible && !best.feasible) ||
        (!best.feasible && std::max(r.maxEqViolation, r.maxIneqViolation) <
                               std::max(best.maxEqViolation, best.maxIneqViolation));
    if (better) best = std::move(r);
    if (best.feasible || r.termination == "cancelled") break;
  }
  best.evaluations = evaluations;
  best.iterations = iterations;
  best.solverCost = std::move(curveCost);
  best.solverViolation = std::move(curveViolation);
  if (static_cast<int>(best.bodies.size()) == best.slices) explain(B, options, best);
  best.seconds = watch.seconds();
  return best;
}

}  // namespace lgp::levels
