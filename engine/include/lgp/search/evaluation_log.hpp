#pragma once
// Which evaluation gave each tree node its value (Node::best), kept so that the node can be
// inspected later: the inspector re-runs the final state that explains the node's value, not the
// node's own state, which the search may never have evaluated (issue #13).
//
// A node's best value comes from one backed-up evaluation of a final state reached through the
// node: the tree path to the deepest node of that iteration's sequence (its leaf: the node itself
// or a descendant), then the rollout beyond it. The log keeps such an evaluation once, as an
// EvaluationRecord: the leaf, the rollout's actions, the final state's hash and what level 1
// said (value, feasible, cache hit). The tree part of the sequence comes from the log's own copy
// of the tree's skeleton (each node's parent and action, appended as nodes are created). No
// State is stored: the final state is the initial state with the sequence applied (a few applies,
// far cheaper than the solve it explains), and its hash is there to check the replay.
//
// Only backups that raise some node's best make a record, so there are at most as many records
// as iterations (one per iteration while the tree grows by a node per iteration). One log per
// search: Mcts::reset() starts a new one, so a log never changes meaning under a reader.
//
// Threads: the search thread is the one writer (addNode, add). Any thread may read, at any time,
// the nodes and records that existed when it learnt their ids (a snapshot's TreeNode ids and
// bestEvaluation indices): entries never change once appended. Every access holds the mutex,
// the writer's only for a push_back, a reader's for copying one record and one path.

#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

#include "lgp/logic/ground_action.hpp"

namespace lgp::search {

/// One evaluation that became the best of at least one tree node.
struct EvaluationRecord {
  int iteration = 0;  // 0-based iteration whose backup it was
  int leaf = 0;       // the deepest tree node of its sequence
  int depth = 0;      // the leaf's depth: actions of the sequence along the tree path
  std::vector<logic::GroundAction> rollout;  // the actions beyond the leaf, in order
  std::uint64_t stateHash = 0;               // State::hash() of the final state
  double value = 0.0;     // the backed-up value: score r - f, less the penalty when infeasible
  bool feasible = false;  // level 1 found the end configuration feasible
  bool cacheHit = false;  // the result came from the evaluation cache (an earlier solve)

  int actions() const { return depth + static_cast<int>(rollout.size()); }
};

class EvaluationLog {
 public:
  EvaluationLog();  // the root (node 0) only, no record
  EvaluationLog(const EvaluationLog&) = delete;
  EvaluationLog& operator=(const EvaluationLog&) = delete;

  // --- The search thread ---------------------------------------------------------------------
  /// Records tree node `id`, which must be nodes() (ids are dense, parents first): a child of
  /// `parent` reached by `action`.
  void addNode(int id, int parent, const logic::GroundAction& action);
  /// Appends a record (its leaf must be a recorded node); returns its index.
  int add(EvaluationRecord record);

  // --- Any thread ----------------------------------------------------------------------------
  int nodes() const;  // tree nodes recorded
  int size() const;   // records
  /// A copy of record `index` (0 <= index < size()); with `actions`, also its whole sequence:
  /// the tree actions from the root to its leaf, then its rollout.
  EvaluationRecord record(int index, std::vector<logic::GroundAction>* actions = nullptr) const;
  /// The tree actions from the root to node `id` (0 <= id < nodes()).
  std::vector<logic::GroundAction> treeActions(int id) const;

 private:
  struct NodeEntry {
    int parent = -1;
    logic::GroundAction action;
  };
  void pathLocked(int id, std::vector<logic::GroundAction>& out) const;

  mutable std::mutex mutex_;
  std::deque<NodeEntry> nodes_;  // a deque: appends move nothing, so they stay O(1) under the
                                 // lock at a million nodes
  std::deque<EvaluationRecord> records_;
};

}  // namespace lgp::search
