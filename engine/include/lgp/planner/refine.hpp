#pragma once
// Levels 2 and 3 of a candidate (paper 4.3: "for the best of all generated final configurations
// we perform level 2 optimization and, if still feasible, level 3"): where the search's
// candidates meet levels::solveKeyframes / solvePath. `lgp plan` calls refine() on its top
// candidates after the search; the Planner runs it on a background thread of its own as an
// anytime refinement while the search goes on (planner.hpp).

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lgp/core/motion_record.hpp"
#include "lgp/core/trajectory.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/evaluation.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::planner {

/// A near-miss repair (RefineOptions::repairs).
enum class Repair { kStarts, kClearance, kMargins };
/// "starts", "clearance", "margins".
const char* repairName(Repair r);
/// The repair of that name; nullopt for any other text.
std::optional<Repair> parseRepair(std::string_view name);

struct RefineOptions {
  int levels = 3;  // the highest level a plan must pass: 1 (level 1 only), 2 or 3
  int top = 3;     // how many of the best level-1-feasible candidates get levels 2 and 3 when a
                   // budget ends the search (the one at the bound is refined in any case)
  levels::MotionOptions motion;
  /// Near-miss repair: when level 2 or 3 ends infeasible with its largest violation at most
  /// `nearMiss` (metres / radians), the strategies of `repairs` are tried in their order, each
  /// with one more solve of levels 2 (and 3), before the candidate is given up (docs/search.md):
  ///   starts     level 2 again from other initializations (more restarts, other seeds, twice
  ///              the evaluations), level 3 from its keyframes;
  ///   clearance  level 1 again with more room (repairClearance, or twice the miss if more)
  ///              between the bodies the failing rows name (a collision of two objects; the
  ///              hand and a neighbour of the object it handles), then levels 2 and 3 from the
  ///              new end configuration;
  ///   margins    levels 2 and 3 with the collision margins raised by marginBoost (a path that
  ///              keeps the larger margins keeps the scene's).
  /// Empty: no repair, a miss refutes its candidate at once. Each strategy at most once.
  std::vector<Repair> repairs = {Repair::kStarts, Repair::kClearance, Repair::kMargins};
  double nearMiss = 0.02;
  double repairClearance = 0.005;
  double marginBoost = 0.004;

  bool IsValid(std::string* why) const;
};

/// Levels 2 and 3 of one candidate (search::Refinement: results, records, repairs).
using Refinement = search::Refinement;

/// Called after each level with the level (2 or 3) and the refinement so far: that level's
/// result and, where it was solved, its record (motion2 / motion3) filled, later ones not yet.
using LevelCallback = std::function<void(int level, const Refinement& sofar)>;

/// Runs level 2 and, if it is feasible and options.levels is 3, level 3 of `candidate` (which
/// must be feasible at level 1, with its end poses), then the near-miss repairs where a level
/// missed by little (RefineOptions). Outcomes (infeasible, failed, cancelled) are in the
/// results; `cancel` (may be null) and `deadline` end a running solve (that level is then
/// `interrupted`). `onLevel` (may be empty) is called after each level of the first attempt, so
/// that level 2's record can be shown while level 3 runs, and once more with a repair's result.
Refinement refine(
    const scene::Scene& scene, const logic::Problem& problem, const search::Candidate& candidate,
    const RefineOptions& options, const std::atomic<bool>* cancel = nullptr,
    const LevelCallback& onLevel = {},
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

/// refine() as the search's Refiner (Mcts::setRefiner): `scene` and `problem` must outlive it.
search::Refiner refiner(const scene::Scene& scene, const logic::Problem& problem,
                        const RefineOptions& options);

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
