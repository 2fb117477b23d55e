#pragma once
// What the search learns about one action sequence, as plain values: an EvaluationRequest (the
// sequence, its final symbolic state, the seed and the geometric level), the result of one level
// (LevelResult; level 1's end-space values in Level1Result) and the results of all three levels
// of a candidate (LevelResults). The Evaluator is the seam through which the search obtains
// level-1 results.
//
// The search knows nothing of geometry: it depends on logic and core alone (a test checks the
// includes). The real level-1 evaluator (structure of the state -> end-space NLP -> r, f,
// poses) lives in the planner (planner/evaluators.hpp), which joins the scene, the levels and
// the search; tests inject synthetic or failing evaluators through the same seam. The search
// requests level 1 only; levels 2 (keyframes) and 3 (the full path) will be run by the planner
// on the top-K candidates and written into their slots of LevelResults.

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lgp/core/motion_record.hpp"
#include "lgp/core/pose.hpp"
#include "lgp/core/trajectory.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::search {

inline constexpr int kNumLevels = 3;  // level 1 (end space), 2 (keyframes), 3 (full path)

/// Where one level of one action sequence stands.
enum class LevelStatus : std::uint8_t {
  kNotRequested,  // nobody asked for this level (levels 2 and 3 today)
  kPending,       // asked for, waiting for a worker
  kRunning,       // a worker is solving it
  kFeasible,      // solved: every constraint within the level's feasibility tolerance
  kInfeasible,    // solved, but a constraint is violated (LevelResult::reason says which)
  kFailed,        // the solve broke down (NaN, invalid input; LevelResult::reason says why)
};
/// "not requested", "pending", "running", "feasible", "infeasible", "failed".
const char* levelStatusName(LevelStatus s);
/// True and sets *s for those names.
bool parseLevelStatus(const std::string& name, LevelStatus* s);

/// The result of one geometric level for one action sequence.
struct LevelResult {
  LevelStatus status = LevelStatus::kNotRequested;
  std::string reason;             // kInfeasible, kFailed: one line saying why; else ""
  double cost = 0.0;              // the level's objective at the optimum (level 1: f)
  double seconds = 0.0;           // wall time of the evaluation (build + solve), seconds
  int solverIterations = 0;       // Newton iterations of the NLP solve
  std::string termination;        // optim::terminationName of the solve ("" when not solved)
  double maxEqViolation = 0.0;    // max |h| of the equalities (scaled units)
  double maxIneqViolation = 0.0;  // max(0, g) of the inequalities (scaled units)
  /// The evaluation stopped unfinished because the request's deadline passed or its cancel flag
  /// was set (status kInfeasible: never feasible). Says nothing of the state: the search
  /// neither backs it up nor caches it.
  bool interrupted = false;

  bool feasible() const { return status == LevelStatus::kFeasible; }
  /// Solved, feasible or not (a result the search can back up).
  bool solved() const {
    return status == LevelStatus::kFeasible || status == LevelStatus::kInfeasible ||
           status == LevelStatus::kFailed;
  }
  double maxViolation() const { return std::max(maxEqViolation, maxIneqViolation); }
};

/// Level 1 (paper 4.1): the end configuration of the final state, and what the objective says
/// of it.
struct Level1Result : LevelResult {
  double reward = 0.0;  // r (appendix A)
  double score = 0.0;   // r - f
  int depth = 0;        // depth of the highest piece, levels
  double height = 0.0;  // highest top face above the build table's top, metres
  // World pose of every body's centre in the end configuration: the scene's tables, then its
  // objects, in scene order (levels::Structure numbering). Empty for synthetic evaluators.
  std::vector<Pose> poses;
};

/// One result per level of a candidate action sequence. Level 1 keeps its end-space values;
/// levels 2 and 3 are "not requested" until the planner runs them.
struct LevelResults {
  Level1Result level1;
  LevelResult level2;  // keyframes
  LevelResult level3;  // the full path

  /// The result of `level` (1, 2 or 3); for level 1 its LevelResult part.
  const LevelResult& at(int level) const;
  LevelResult& at(int level);
};

/// Levels 2 and 3 of one candidate, as a Refiner returns them (planner::refine computes them;
/// the search records them: mcts.hpp). Plain values.
struct Refinement {
  LevelResult level2, level3;  // kNotRequested where not run
  /// Status kNotRequested, unless a near-miss repair re-solved level 1 (the end configuration
  /// moved, e.g. two neighbours given more room): then the new level-1 result, which replaces
  /// the candidate's, and levels 2 and 3 are those of the new end configuration.
  Level1Result level1;
  /// Every near-miss repair tried, in order, one line each with its outcome ("clearance
  /// cyl3 / cyl4 +5 mm: level 2 feasible"); empty when the first solves passed or nothing
  /// was close enough to repair. `repair` names the one that made it pass ("" none).
  std::vector<std::string> repairs;
  std::string repair;
  // The order in which the robot builds it (the planner's bottom-up order of the actions).
  std::vector<std::string> executedActions;
  // Level 3's path when it is feasible; null otherwise.
  std::shared_ptr<const Trajectory> trajectory;
  // Levels 2 and 3 as the workbench shows them (motion_record.hpp), whenever the level was
  // solved, feasible or not; null where it was not run or broke down before a path existed.
  std::shared_ptr<const MotionRecord> motion2, motion3;

  /// A level that ran to its end was infeasible or failed: the candidate cannot be executed
  /// (as it is). A cancelled level (LevelResult::interrupted) refutes nothing.
  bool refuted() const { return refutes(level2) || refutes(level3); }
  /// Cancelled before a verdict (a pause, reset or the time budget): says nothing.
  bool cancelled() const { return level2.interrupted || level3.interrupted || level1.interrupted; }
  static bool refutes(const LevelResult& r) {
    return r.solved() && !r.feasible() && !r.interrupted;
  }
};

/// What an Evaluator is asked: evaluate this action sequence at this level.
struct EvaluationRequest {
  int level = 1;                             // 1, 2 or 3
  std::vector<logic::GroundAction> actions;  // the sequence from the initial state
  std::vector<std::string> actionTexts;      // logic::toString of each, PDDL style
  logic::State finalState;                   // the state after the last action
  std::uint64_t seed = 0;  // seeds the evaluation's own Rng (the NLP's start noise); the
                           // search derives it from its seed and the final state's hash
                           // (evaluationSeed), so the same state always gets the same seed
  /// When the search's time budget runs out (time_point::max(): never). An evaluator should
  /// stop its solve soon after (within one solver iteration) and return a result with
  /// `interrupted` set.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// Set from any thread to stop the evaluation the same way (a pause); may be null.
  const std::atomic<bool>* cancel = nullptr;

  /// The deadline has passed or the cancel flag is set.
  bool shouldStop() const {
    return (cancel && cancel->load(std::memory_order_relaxed)) ||
           std::chrono::steady_clock::now() >= deadline;
  }
};

/// Evaluates a request of level 1 and returns its result (status feasible, infeasible or
/// failed). Level 1 depends on the final state alone (the structure defines the end-space NLP),
/// which is why the search caches its results by final state; the sequence is there for the
/// levels that need it and for messages. Must be safe to call from several threads at once when
/// Options::threads > 1. May throw: the search passes the exception to its caller (the planner
/// turns it into a failed state).
using Evaluator = std::function<Level1Result(const EvaluationRequest& request)>;

}  // namespace lgp::search
