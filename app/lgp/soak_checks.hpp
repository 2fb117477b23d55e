#pragma once
// What `lgp soak` asserts of one `lgp plan` run, given its exit code and its plan document
// (docs/plan-json.md): exit code equal to feasibility, no non-finite number, no feasible plan
// whose end configuration has two bodies overlapping.

#include <string>
#include <vector>

#include "lgp/planner/snapshot.hpp"

namespace lgp::app {

/// Two bodies of an end configuration that interpenetrate.
struct Overlap {
  std::string a, b;    // body names
  double depth = 0.0;  // penetration depth, metres (> 0)
};

/// Every pair of `bodies` (tables and objects, world poses) that overlaps by more than
/// `tolerance` metres, by the engine's signed distance (collision module; a cup is its
/// cylinder), deepest first.
std::vector<Overlap> overlaps(const std::vector<planner::Body>& bodies, double tolerance);

/// The outcome of checking one plan run.
struct PlanCheck {
  bool feasible = false;              // "best" passed every requested level
  std::vector<std::string> findings;  // one sentence each; empty: the run is sound
};

/// Checks the plan document `text` (the file `path`, for messages) that `lgp plan --levels
/// levels` wrote and exited with `exitCode`: it parses (io::parsePlan), every number is finite
/// (a non-finite one is written as null: null is accepted only where docs/plan-json.md allows
/// it), the exit code is 0 exactly when "best" is feasible at every requested level (1
/// otherwise), and a feasible best has no two bodies overlapping by more than `overlapTolerance`
/// metres.
PlanCheck checkPlan(const std::string& text, const std::string& path, int levels, int exitCode,
                    double overlapTolerance);

}  // namespace lgp::app
