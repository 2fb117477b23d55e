#pragma once
// Levels 2 and 3 of a candidate (paper 4.3: "for the best of all generated final configurations
// we perform level 2 optimization and, if still feasible, level 3"): where the search's
// candidates meet levels::solveKeyframes / solvePath. `lgp plan` calls refine() on its top
// candidates after the search; the Planner runs it on a background thread of its own as an
// anytime refinement while the search goes on (planner.hpp).

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "lgp/core/trajectory.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/evaluation.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::planner {

struct RefineOptions {
  int levels = 3;  // the highest level a plan must pass: 1 (level 1 only), 2 or 3
  int top = 3;     // how many of the best level-1-feasible candidates get levels 2 and 3
  levels::MotionOptions motion;

  bool IsValid(std::string* why) const;
};

/// Levels 2 and 3 of one candidate.
struct Refinement {
  search::LevelResult level2, level3;  // kNotRequested where not run
  // The order in which the robot builds it (levels::bottomUpOrder of the candidate's actions).
  std::vector<std::string> executedActions;
  // Level 3's path when it is feasible; null otherwise.
  std::shared_ptr<const Trajectory> trajectory;
  // Levels 2 and 3 as the workbench shows them (motion_record.hpp), whenever the level was
  // solved, feasible or not; null where it was not run or broke down before a path existed.
  std::shared_ptr<const MotionRecord> motion2, motion3;
};

/// Runs level 2 and, if it is feasible and options.levels is 3, level 3 of `candidate` (which
/// must be feasible at level 1, with its end poses). Outcomes (infeasible, failed, cancelled) are
/// in the results; `cancel` (may be null) ends a running solve. `onLevel` (may be empty) is
/// called after each level with (level, result).
Refinement refine(const scene::Scene& scene, const logic::Problem& problem,
                  const search::Candidate& candidate, const RefineOptions& options,
                  std::atomic<bool>* cancel = nullptr,
                  const std::function<void(int, const search::LevelResult&)>& onLevel = {});

/// A level-2 or level-3 motion as a trajectory (slice times from its dt).
Trajectory toTrajectory(const levels::MotionResult& motion);

/// A motion result as a LevelResult (status feasible / infeasible / failed with the reason).
search::LevelResult levelResult(const levels::MotionResult& motion);

/// The candidate a plan is: the best (in rank order) whose levels 1 .. `levels` are all
/// feasible; -1 when none is (yet).
int bestPlan(const std::vector<search::Candidate>& candidates, int levels);

}  // namespace lgp::planner
