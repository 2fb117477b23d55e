#pragma once
// JSON documents of plans and planner snapshots (schema: docs/plan-json.md). The documents are
// returned as text; the JSON library stays inside engine/src/io.

#include <string>

#include "lgp/planner/snapshot.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::io {

/// The version of the `lgp-plan` document planJson writes. 2: per candidate, the results of
/// every level nested under "levels" and an optional "trajectory" (1: flat level-1 fields);
/// readPlan reads both.
inline constexpr int kPlanFormatVersion = 2;
/// The version of the `lgp-snapshot` document (2: candidates as in the plan document version 2).
inline constexpr int kSnapshotFormatVersion = 2;

/// What was asked of the search, recorded next to the result.
struct PlanRun {
  std::string scenePath;    // as given on the command line
  search::Options options;  // the options the search ran with
  int levels = 1;           // the levels a plan had to pass (1, 2 or 3)
  // Index into report.candidates of the plan: the best candidate that passed every requested
  // level; -1: none did (best is null). With levels = 1: the first candidate.
  int best = 0;
  // The signal that stopped the run ("SIGINT", "SIGTERM"), "" none: the search's `stop` is then
  // "interrupted" and `interrupted_by` names it.
  std::string interruptedBy{};
};

/// The `lgp plan` document: scene, objective, seed, options, search counters, the best plan
/// (actions, the result of each level: r, f, score, feasibility; the end configuration of every
/// table and object; the trajectory when it has one), the other candidates, per-level and
/// rollout timings. `best` is candidates[run.best], null when nothing was evaluated or no
/// candidate passed the requested levels.
std::string planJson(const scene::Scene& scene, const PlanRun& run, const search::Report& report);

/// A planner snapshot: state, counters, candidates with their bodies and the flattened tree.
std::string snapshotJson(const planner::Snapshot& snapshot);

}  // namespace lgp::io
