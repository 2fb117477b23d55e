#pragma once
// The search tree over action sequences (paper 4.3). A node is the action sequence from the root
// to it; it stores the action that leads to it, not the symbolic state (states are replayed from
// the root when needed: a few applies, far cheaper than one level-1 solve). Nodes live in one
// vector and refer to each other by index, so a snapshot copies the tree as plain values. Which
// final state gave a node its value is an index into the search's EvaluationLog
// (evaluation_log.hpp), not a copy of the state.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "lgp/logic/ground_action.hpp"
#include "lgp/search/evaluation.hpp"

namespace lgp::search {

/// What one geometric level learnt through a node: the values of the best evaluation among the
/// rollouts that passed through it (level 1), and how many there were. Levels 2 (keyframes) and
/// 3 (full path) fill their entries once they exist.
struct LevelStats {
  int evaluations = 0;     // evaluations backed up through the node (cache hits included)
  bool feasible = false;   // of the best one
  double cost = 0.0;       // f of the best one
  double reward = 0.0;     // r of the best one
  double violation = 0.0;  // max constraint violation of the best one (scaled units)
  double seconds = 0.0;    // wall time of the best one's solve, seconds (a cache hit reports
                           // the time of the solve that filled the cache)
};

struct Node {
  int parent = -1;              // index of the parent; -1 for the root
  int depth = 0;                // number of actions from the root
  logic::GroundAction action;   // the action from the parent (unused at the root)
  std::string actionText;       // logic::toString of it ("" at the root)
  std::uint64_t stateHash = 0;  // State::hash() of the node's state (siblings differ in it)
  std::vector<int> children;    // in creation order

  // Expansion (MCTS): the successors not yet made children, one action per distinct successor
  // state. Filled when the node is created by the MCTS tree policy.
  bool expanded = false;
  std::vector<logic::GroundAction> untried;
  bool terminal = false;   // no action applies, or the depth limit is reached
  bool exhausted = false;  // terminal, or every successor is a child and all are exhausted:
                           // further visits cannot learn anything new

  int visits = 0;         // backed-up rollouts through the node
  int inFlight = 0;       // rollouts through the node whose evaluation is pending (virtual loss)
  double valueSum = 0.0;  // sum of backed-up values
  double best = -std::numeric_limits<double>::infinity();  // best backed-up value
  std::array<LevelStats, kNumLevels> levels{};             // levels[0]: level 1

  // The evaluation that gave `best` (the first that reached it): its record in the search's
  // EvaluationLog (-1 while unvisited), the hash of its final state, the length of its
  // sequence (tree path + rollout) and whether its result came from the evaluation cache.
  int bestEvaluation = -1;
  int bestActions = 0;
  std::uint64_t bestStateHash = 0;
  bool bestFromCache = false;
  bool lastFromCache = false;  // the latest evaluation backed up through it was a cache hit

  double mean() const { return visits > 0 ? valueSum / visits : 0.0; }
};

class Tree {
 public:
  Tree();  // only the root

  int size() const { return static_cast<int>(nodes_.size()); }
  const Node& node(int id) const { return nodes_[id]; }
  Node& node(int id) { return nodes_[id]; }
  const Node& root() const { return nodes_[0]; }
  const std::vector<Node>& nodes() const { return nodes_; }

  /// Adds a child of `parent` reached by `action`, whose state has hash `stateHash`.
  int addChild(int parent, const logic::GroundAction& action, std::string actionText,
               std::uint64_t stateHash);
  /// The child of `parent` whose state has this hash, or -1.
  int findChild(int parent, std::uint64_t stateHash) const;
  /// The node ids from the root (included) to `id` (included).
  std::vector<int> path(int id) const;
  /// The actions from the root to `id`.
  std::vector<logic::GroundAction> actions(int id) const;

  /// Back to only the root.
  void clear();

 private:
  std::vector<Node> nodes_;
};

}  // namespace lgp::search
