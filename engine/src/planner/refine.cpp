#include "lgp/planner/refine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "lgp/core/timer.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/search/rollout.hpp"

namespace lgp::planner {

const char* repairName(Repair r) {
  switch (r) {
    case Repair::kStarts:
      return "starts";
    case Repair::kClearance:
      return "clearance";
    case Repair::kMargins:
      return "margins";
  }
  return "?";
}

std::optional<Repair> parseRepair(std::string_view name) {
  for (Repair r : {Repair::kStarts, Repair::kClearance, Repair::kMargins})
    if (name == repairName(r)) return r;
  return std::nullopt;
}

bool RefineOptions::IsValid(std::string* why) const {
  if (levels < 1 || levels > 3) {
    if (why) *why = "levels must be 1, 2 or 3, got " + std::to_string(levels);
    return false;
  }
  if (top < 1) {
    if (why) *why = "top must be >= 1, got " + std::to_string(top);
    return false;
  }
  for (size_t i = 0; i < repairs.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (repairs[i] == repairs[j]) {
        if (why) *why = std::string("repairs names ") + repairName(repairs[i]) + " twice";
        return false;
      }
  if (!(nearMiss >= 0) || !(repairClearance >= 0) || !(marginBoost >= 0) ||
      !std::isfinite(nearMiss + repairClearance + marginBoost)) {
    if (why) *why = "nearMiss, repairClearance and marginBoost must be finite and >= 0";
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
  const bool cancelled = m.termination == "cancelled";
  const bool failed =
      m.termination == "numerical failure" || m.termination == "invalid input" || cancelled;
  r.status = m.feasible
                 ? search::LevelStatus::kFeasible
                 : (failed ? search::LevelStatus::kFailed : search::LevelStatus::kInfeasible);
  r.reason = m.feasible ? "" : m.reason;
  r.interrupted = cancelled;  // says nothing of the candidate
  r.cost = m.cost;
  r.seconds = m.seconds;
  r.solverIterations = m.iterations;
  r.termination = m.termination;
  r.maxEqViolation = m.maxEqViolation;
  r.maxIneqViolation = m.maxIneqViolation;
  return r;
}

namespace {

// Levels 2 and (options.levels 3) 3 of `manips` ending in `end`, into `out`'s level and record
// fields; `onLevel` (may be empty) after each level.
void solveLevels(const scene::Scene& scene, const std::vector<levels::Manipulation>& manips,
                 const std::vector<Pose>& end, const levels::MotionOptions& motion,
                 int levelsWanted, Refinement& out, const LevelCallback& onLevel) {
  // A record wherever the solver ran to a path (feasible or not; not after a breakdown that
  // left no path).
  auto record = [](const levels::MotionResult& m) {
    return m.sliceViolation.empty() ? nullptr
                                    : std::make_shared<const MotionRecord>(motionRecord(m));
  };
  out.level3 = search::LevelResult();
  out.motion3 = nullptr;
  out.trajectory = nullptr;
  const levels::MotionResult keyframes = levels::solveKeyframes(scene, manips, end, motion);
  out.level2 = levelResult(keyframes);
  out.motion2 = record(keyframes);
  if (onLevel) onLevel(2, out);
  if (levelsWanted < 3 || !keyframes.feasible) return;
  const levels::MotionResult path = levels::solvePath(scene, manips, end, keyframes, motion);
  out.level3 = levelResult(path);
  out.motion3 = record(path);
  // The plan's path is the record's (an aliasing pointer: one copy of the slices).
  if (path.feasible)
    out.trajectory = out.motion3
                         ? std::shared_ptr<const Trajectory>(out.motion3, &out.motion3->trajectory)
                         : std::make_shared<const Trajectory>(toTrajectory(path));
  if (onLevel) onLevel(3, out);
}

const std::string& bodyName(const scene::Scene& scene, int body) {
  const size_t tables = scene.tables.size();
  const size_t b = static_cast<size_t>(body);
  return b < tables ? scene.tables[b].name : scene.objects[b - tables].name;
}

const search::LevelResult& levelOf(const Refinement& r, int level) {
  return level == 2 ? r.level2 : r.level3;
}

// The level that refuted `r` (2 or 3) and its record; 0 when none did.
int failedLevel(const Refinement& r) {
  if (Refinement::refutes(r.level2)) return 2;
  if (Refinement::refutes(r.level3)) return 3;
  return 0;
}

std::string mm(double metres) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f mm", metres * 1e3);
  return b;
}

// The pairs of bodies the failing level's worst rows name: two objects in collision, or an
// object and a robot link, paired with the object the robot handles at that slice. Each with
// the room it should get: the scene's clearance plus max(minimum, twice the miss).
std::vector<levels::EndSpaceOptions::PairClearance> crowdedPairs(
    const scene::Scene& scene, const std::vector<levels::Manipulation>& manips,
    const MotionRecord& failed, double minimum) {
  const int tables = static_cast<int>(scene.tables.size());
  std::vector<levels::EndSpaceOptions::PairClearance> pairs;
  auto add = [&](int a, int b, double miss) {
    if (a < tables || b < tables || a == b) return;
    const double room = scene.objective.clearance + std::max(minimum, 2 * miss);
    for (auto& p : pairs)
      if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) {
        p.clearance = std::max(p.clearance, room);
        return;
      }
    pairs.push_back({a, b, room});
  };
  for (const Violation& v : failed.worst) {
    if (v.term != "collision") continue;
    if (v.bodies.size() >= 2) {
      add(v.bodies[0], v.bodies[1], v.value);
    } else if (v.bodies.size() == 1 && v.slice >= 0) {
      // A robot link at a neighbour: the robot is at the object of the phase holding the slice.
      for (const TrajectoryPhase& ph : failed.trajectory.phases)
        if (v.slice >= ph.firstSlice && v.slice <= ph.lastSlice)
          for (const levels::Manipulation& m : manips)
            if (m.actionText == ph.action) add(v.bodies[0], m.body, v.value);
    }
  }
  return pairs;
}

}  // namespace

Refinement refine(const scene::Scene& scene, const logic::Problem& problem,
                  const search::Candidate& candidate, const RefineOptions& options,
                  const std::atomic<bool>* cancel, const LevelCallback& onLevel,
                  std::chrono::steady_clock::time_point deadline) {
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
  // The scene's approach rule (its `motion:` settings) holds for every refinement of it.
  motion.applyScene(scene.motion);
  motion.cancel = cancel;
  motion.deadline = deadline;
  try {
    const std::vector<logic::GroundAction> actions =
        levels::bottomUpOrder(scene, problem, candidate.actions);
    for (const logic::GroundAction& a : actions)
      out.executedActions.push_back(logic::toString(problem, a));
    const std::vector<levels::Manipulation> manips = levels::manipulations(scene, problem, actions);
    solveLevels(scene, manips, end, motion, options.levels, out, onLevel);
    const int failed = failedLevel(out);
    if (options.repairs.empty() || failed == 0 || out.cancelled()) return out;
    const search::LevelResult& miss = levelOf(out, failed);
    const std::shared_ptr<const MotionRecord> record = failed == 2 ? out.motion2 : out.motion3;
    if (!(miss.maxViolation() <= options.nearMiss)) {
      out.repairs.push_back("none tried: level " + std::to_string(failed) + " misses by " +
                            mm(miss.maxViolation()) + ", beyond the near miss of " +
                            mm(options.nearMiss));
      return out;
    }
    out.repairs.push_back("first attempt: level " + std::to_string(failed) + " " +
                          search::levelStatusName(miss.status) + " by " + mm(miss.maxViolation()) +
                          " (" + miss.reason + ")");
    // Each repair is one more attempt from the same sequence; the first that passes every
    // level is the result, otherwise the first attempt's failure stands.
    // A repair cut short (the deadline, a cancel) leaves the verdict open: the failing level is
    // marked interrupted, so that the search records nothing and may refine it again.
    bool cut = false;
    auto unfinished = [&] {
      (failed == 2 ? out.level2 : out.level3).interrupted = true;
      out.repairs.push_back("cut short: the repairs did not finish (a pause or the time budget)");
      return out;
    };
    auto attempt = [&](const std::string& name, const std::vector<Pose>& poses,
                       const levels::MotionOptions& m, const search::Level1Result* level1) {
      Refinement a;
      a.executedActions = out.executedActions;
      solveLevels(scene, manips, poses, m, options.levels, a, {});
      if (a.cancelled()) {
        cut = true;
        return false;
      }
      const int f = failedLevel(a);
      out.repairs.push_back(name + ": " +
                            (f == 0 ? "levels 2-" + std::to_string(options.levels) + " feasible"
                                    : "level " + std::to_string(f) + " " +
                                          search::levelStatusName(levelOf(a, f).status) + " by " +
                                          mm(levelOf(a, f).maxViolation())));
      if (f != 0) return false;
      a.repairs = std::move(out.repairs);
      a.repair = name;
      if (level1) a.level1 = *level1;
      out = std::move(a);
      if (onLevel) onLevel(options.levels, out);
      return true;
    };
    // Other initializations.
    auto starts = [&] {
      levels::MotionOptions m = motion;
      m.restarts = motion.restarts + 2;
      m.restartSeed = motion.restartSeed + 100;
      m.maxEvaluations = 2 * motion.maxEvaluations;
      return attempt("starts", end, m, nullptr);
    };
    // More room between the bodies the failure names: level 1 again.
    auto clearance = [&] {
      if (!record) return false;
      levels::EndSpaceOptions roomy;
      roomy.pairClearance = crowdedPairs(scene, manips, *record, options.repairClearance);
      if (roomy.pairClearance.empty()) return false;
      std::string name = "clearance";
      for (const auto& p : roomy.pairClearance)
        name += std::string(name.size() > 9 ? ", " : " ") + bodyName(scene, p.a) + " / " +
                bodyName(scene, p.b) + " " + mm(p.clearance);
      search::EvaluationRequest request;
      request.finalState = candidate.finalState;
      request.actions = candidate.actions;
      request.seed = search::deriveSeed(candidate.stateHash, 3, 1);
      request.deadline = deadline;
      request.cancel = cancel;
      const search::Level1Result level1 =
          level1Evaluator(scene, problem, searchEndSpaceSolverOptions(), roomy)(request);
      if (level1.interrupted) {
        cut = true;
        return false;
      }
      if (!level1.feasible()) {
        out.repairs.push_back(name + ": level 1 " + search::levelStatusName(level1.status) + " (" +
                              level1.reason + ")");
        return false;
      }
      return attempt(name, level1.poses, motion, &level1);
    };
    // Larger margins.
    auto margins = [&] {
      levels::MotionOptions m = motion;
      m.margin += options.marginBoost;
      m.heldMargin += options.marginBoost / 2;
      return attempt("margins +" + mm(options.marginBoost), end, m, nullptr);
    };
    for (Repair r : options.repairs) {
      const bool passed = r == Repair::kStarts      ? starts()
                          : r == Repair::kClearance ? clearance()
                                                    : margins();
      if (passed) return out;
      if (cut) return unfinished();
    }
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

search::Refiner refiner(const scene::Scene& scene, const logic::Problem& problem,
                        const RefineOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("RefineOptions: " + why);
  return [&scene, &problem, options](const search::Candidate& c,
                                     std::chrono::steady_clock::time_point deadline,
                                     const std::atomic<bool>* cancel) {
    return refine(scene, problem, c, options, cancel, {}, deadline);
  };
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
