#pragma once
// Levels 2 and 3 of a candidate (paper 4.3: "for the best of all generated final configurations
// we perform level 2 optimization and, if still feasible, level 3"): where the search's
// candidates meet levels::solveKeyframes / solvePath. `lgp plan` calls refine() on its top
// candidates after the search; the Planner runs it on a background thread of its own as an
// anytime refinement while the search goes on (planner.hpp).

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lgp/core/motion_record.hpp"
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

/// Called after each level with the level (2 or 3) and the refinement so far: that level's
/// result and, where it was solved, its record (motion2 / motion3) filled, later ones not yet.
using LevelCallback = std::function<void(int level, const Refinement& sofar)>;

/// Runs level 2 and, if it is feasible and options.levels is 3, level 3 of `candidate` (which
/// must be feasible at level 1, with its end poses). Outcomes (infeasible, failed, cancelled) are
/// in the results; `cancel` (may be null) ends a running solve. `onLevel` (may be empty) is
/// called after each level, so that level 2's record can be shown while level 3 runs.
Refinement refine(const scene::Scene& scene, const logic::Problem& problem,
                  const search::Candidate& candidate, const RefineOptions& options,
                  std::atomic<bool>* cancel = nullptr, const LevelCallback& onLevel = {});

/// A level-2 or level-3 motion as a trajectory (slice times from its dt; level 2: one slice per
/// keyframe).
Trajectory toTrajectory(const levels::MotionResult& motion);

/// What the workbench shows of a level-2 or level-3 solve: its trajectory (toTrajectory), the
/// keyframes, and MotionResult's per-slice costs and violations, solver curve, worst rows and
/// closest pairs (copied).
MotionRecord motionRecord(const levels::MotionResult& motion);

/// A motion result as a LevelResult (status feasible / infeasible / failed with the reason).
search::LevelResult levelResult(const levels::MotionResult& motion);

/// The candidate a plan is: the best (in rank order) whose levels 1 .. `levels` are all
/// feasible; -1 when none is (yet).
int bestPlan(const std::vector<search::Candidate>& candidates, int levels);

}  // namespace lgp::planner
