#pragma once
// Per-node facts the snapshot does not carry, derived on the UI thread: each node's symbolic
// state (replayed from the root with the node's ground action, as the snapshot gives it,
// incrementally: a snapshot only adds nodes until the next reset), whether its level-1 result
// came from the cache, and the per-level badges (level_badges.hpp) of each node.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"
#include "lgp/planner/snapshot.hpp"
#include "lgp/ui/level_badges.hpp"

namespace lgp::ui {

class NodeStates {
 public:
  /// `problem` must outlive this object (the planner's logic problem).
  explicit NodeStates(const logic::Problem& problem);

  /// Brings the table up to date with `s` (new nodes only; everything again after a reset).
  void update(const planner::Snapshot& s);
  /// Forgets everything (the planner was reset or replaced).
  void clear();

  int size() const { return static_cast<int>(states_.size()); }
  /// The symbolic state of node `id` (0 <= id < size()).
  const logic::State& state(int id) const { return states_[id]; }
  /// A terminal node whose final state an earlier node had reached too (a transposition), or
  /// that was visited more than once: its level-1 result came from the evaluation cache.
  bool cached(const planner::TreeNode& n) const {
    return n.id >= 0 && n.id < size() && n.terminal && (n.visits > 1 || (duplicate_[n.id] & 1));
  }
  /// The level badges of `n` (nodeLevelStatuses with the candidates of the last update).
  LevelStatuses levels(const planner::TreeNode& n) const { return nodeLevelStatuses(n, levels_); }
  const logic::Problem& problem() const { return problem_; }

 private:
  const logic::Problem& problem_;
  std::vector<logic::State> states_;
  std::vector<char> duplicate_;  // a terminal node whose state an earlier terminal node has
  std::unordered_map<std::uint64_t, int> terminalByHash_;  // first terminal node of a state
  int lastIterations_ = 0;
  // Levels 2 and 3 through each node on a candidate's path, rebuilt with every update (cheap:
  // candidates x depth).
  std::unordered_map<int, LevelStatuses> levels_;
};

/// The node ids from the root to `id` within the snapshot's nodes (empty if id is not there).
std::vector<int> pathTo(const planner::Snapshot& s, int id);

}  // namespace lgp::ui
