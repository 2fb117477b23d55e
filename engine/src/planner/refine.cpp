#include "lgp/planner/refine.hpp"

#include <exception>
#include <stdexcept>

#include "lgp/core/timer.hpp"
#include "lgp/logic/ground_action.hpp"

namespace lgp::planner {

bool RefineOptions::IsValid(std::string* why) const {
  if (levels < 1 || levels > 3) {
    if (why) *why = "levels must be 1, 2 or 3, got " + std::to_string(levels);
    return false;
  }
  if (top < 1) {
    if (why) *why = "top must be >= 1, got " + std::to_string(top);
    return false;
  }
  return motion.IsValid(why);
}

Trajectory toTrajectory(const levels::MotionResult& m) {
  Trajectory t;
  t.dt = m.dt;
  t.slices.resize(m.robot.size());
  for (size_t i = 0; i < m.robot.size(); ++i) {
    TrajectorySlice& s = t.slices[i];
    s.time = m.dt * static_cast<double>(i + 1);  // slice 0 is one step after the start
    s.robot = m.robot[i];
    s.bodies = m.bodies[i];
    s.manipulationFrame = m.manipulationFrame[i];
  }
  for (const levels::MotionPhase& p : m.phases) {
    if (p.last < p.first) continue;  // an empty carry (a pick and place on one slice)
    t.phases.push_back({p.action, p.first, p.last, p.held});
  }
  return t;
}

MotionRecord motionRecord(const levels::MotionResult& m) {
  MotionRecord r;
  r.level = m.level;
  r.feasible = m.feasible;
  r.trajectory = toTrajectory(m);
  r.keyframes = m.keyframes;
  r.sliceCost = m.sliceCost;
  r.sliceViolation = m.sliceViolation;
  r.solverCost = m.solverCost;
  r.solverViolation = m.solverViolation;
  r.worst = m.worst;
  r.closest = m.closest;
  return r;
}

search::LevelResult levelResult(const levels::MotionResult& m) {
  search::LevelResult r;
  // The solve broke down (or was cancelled): failed; it ran but a constraint stays violated:
  // infeasible.
  const bool failed = m.termination == "numerical failure" || m.termination == "invalid input" ||
                      m.termination == "cancelled";
  r.status = m.feasible
                 ? search::LevelStatus::kFeasible
                 : (failed ? search::LevelStatus::kFailed : search::LevelStatus::kInfeasible);
  r.reason = m.feasible ? "" : m.reason;
  r.cost = m.cost;
  r.seconds = m.seconds;
  r.solverIterations = m.iterations;
  r.termination = m.termination;
  r.maxEqViolation = m.maxEqViolation;
  r.maxIneqViolation = m.maxIneqViolation;
  return r;
}

Refinement refine(const scene::Scene& scene, const logic::Problem& problem,
                  const search::Candidate& candidate, const RefineOptions& options,
                  std::atomic<bool>* cancel, const LevelCallback& onLevel) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("RefineOptions: " + why);
  Refinement out;
  if (options.levels < 2) return out;
  const std::vector<Pose>& end = candidate.levels.level1.poses;
  auto failWith = [&](search::LevelResult& r, const std::string& reason) {
    r.status = search::LevelStatus::kFailed;
    r.reason = reason;
  };
  if (!candidate.levels.level1.feasible() || end.empty()) {
    failWith(out.level2, "level 1 is not feasible: nothing to build");
    return out;
  }
  levels::MotionOptions motion = options.motion;
  motion.cancel = cancel;
  try {
    const std::vector<logic::GroundAction> actions =
        levels::bottomUpOrder(scene, problem, candidate.actions);
    for (const logic::GroundAction& a : actions)
      out.executedActions.push_back(logic::toString(problem, a));
    const std::vector<levels::Manipulation> manips = levels::manipulations(scene, problem, actions);
    // A record wherever the solver ran to a path (feasible or not; not after a breakdown that
    // left no path).
    auto record = [](const levels::MotionResult& m) {
      return m.sliceViolation.empty() ? nullptr
                                      : std::make_shared<const MotionRecord>(motionRecord(m));
    };
    const levels::MotionResult keyframes = levels::solveKeyframes(scene, manips, end, motion);
    out.level2 = levelResult(keyframes);
    out.motion2 = record(keyframes);
    if (onLevel) onLevel(2, out);
    if (options.levels < 3 || !keyframes.feasible) return out;
    const levels::MotionResult path = levels::solvePath(scene, manips, end, keyframes, motion);
    out.level3 = levelResult(path);
    out.motion3 = record(path);
    // The plan's path is the record's (an aliasing pointer: one copy of the slices).
    if (path.feasible)
      out.trajectory =
          out.motion3 ? std::shared_ptr<const Trajectory>(out.motion3, &out.motion3->trajectory)
                      : std::make_shared<const Trajectory>(toTrajectory(path));
    if (onLevel) onLevel(3, out);
  } catch (const std::exception& e) {
    // A sequence the motion levels cannot read (an action that moves no object) or a broken
    // solve: the candidate is not a plan, and the planner goes on.
    search::LevelResult& r =
        out.level2.status == search::LevelStatus::kNotRequested ? out.level2 : out.level3;
    failWith(r, e.what());
    if (onLevel) onLevel(&r == &out.level2 ? 2 : 3, out);
  }
  return out;
}

int bestPlan(const std::vector<search::Candidate>& candidates, int levels) {
  for (size_t i = 0; i < candidates.size(); ++i) {
    bool ok = true;
    for (int l = 1; l <= levels; ++l) ok = ok && candidates[i].levels.at(l).feasible();
    if (ok) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace lgp::planner
