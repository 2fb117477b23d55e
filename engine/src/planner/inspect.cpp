// Planner::inspect: the evaluation that gave a tree node its value, from a snapshot and the
// search's evaluation log (search/evaluation_log.hpp), on the caller's thread.
#include <cassert>
#include <string>
#include <utility>

#include "lgp/logic/ground_action.hpp"
#include "lgp/planner/planner.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::planner {

namespace {

// The initial state with `actions` applied (each one applicable: the search applied them).
logic::State replay(const logic::Problem& problem,
                    const std::vector<logic::GroundAction>& actions) {
  logic::State state = problem.initialState();
  logic::State next;
  for (const logic::GroundAction& a : actions) {
    assert(logic::isApplicable(problem, state, a));
    logic::apply(problem, a, state, next);
    std::swap(state, next);
  }
  return state;
}

std::string plural(int n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

std::string NodeEvaluation::source() const {
  if (!evaluated) return "";
  const std::string rollout = "a rollout of " + plural(rolloutActions, "action");
  if (leaf == node) return rolloutActions == 0 ? "the node's own state" : rollout + " beyond it";
  std::string s = "descendant node " + std::to_string(leaf) + " (" +
                  plural(treeActions - depth, "action") + " below)";
  if (rolloutActions > 0) s += " and " + rollout;
  return s;
}

NodeEvaluation Planner::inspect(const Snapshot& snapshot, int node) const {
  NodeEvaluation out;
  out.node = node;
  if (snapshot.model != model_ || !snapshot.evaluations) {
    out.reason = "the snapshot is not this planner's";
    return out;
  }
  if (node < 0 || node >= static_cast<int>(snapshot.nodes.size())) {
    out.reason = "node " + std::to_string(node) + " is not in the snapshot (" +
                 std::to_string(snapshot.nodes.size()) + " nodes)";
    return out;
  }
  const search::EvaluationLog& log = *snapshot.evaluations;
  const TreeNode& t = snapshot.nodes[static_cast<size_t>(node)];
  out.depth = t.depth;
  out.nodeState = replay(*problem_, log.treeActions(node));
  assert(out.nodeState.hash() == t.stateHash);
  if (t.visits == 0 || t.bestEvaluation < 0) {
    out.reason = "node " + std::to_string(node) +
                 " has not been evaluated yet (0 visits): no rollout through it has been "
                 "backed up";
    return out;
  }
  const search::EvaluationRecord r = log.record(t.bestEvaluation, &out.actions);
  out.evaluated = true;
  out.evaluation = t.bestEvaluation;
  out.finalState = replay(*problem_, out.actions);
  out.stateHash = r.stateHash;
  assert(out.finalState.hash() == r.stateHash && r.stateHash == t.bestStateHash);
  out.actionTexts.reserve(out.actions.size());
  for (const logic::GroundAction& a : out.actions)
    out.actionTexts.push_back(logic::toString(*problem_, a));
  out.seed = search::evaluationSeed(snapshot.options.seed, r.stateHash);
  out.leaf = r.leaf;
  out.treeActions = r.depth;
  out.rolloutActions = static_cast<int>(r.rollout.size());
  out.iteration = r.iteration;
  out.value = r.value;
  out.feasible = r.feasible;
  out.fromCache = r.cacheHit;
  return out;
}

}  // namespace lgp::planner
