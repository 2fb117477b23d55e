#include "lgp/ui/node_states.hpp"

#include "lgp/logic/ground_action.hpp"

namespace lgp::ui {

namespace {
constexpr char kDuplicate = 1;  // duplicate_ bits
constexpr char kSettled = 2;
}  // namespace

NodeStates::NodeStates(const logic::Problem& problem) : problem_(problem) {}

void NodeStates::update(const planner::Snapshot& s) {
  const int n = static_cast<int>(s.nodes.size());
  // Fewer nodes or iterations than before means the tree was reset: the ids no longer name the
  // same sequences.
  if (n < size() || s.counters.iterations < lastIterations_) clear();
  lastIterations_ = s.counters.iterations;
  if (states_.empty() && n > 0) {
    states_.push_back(problem_.initialState());
    duplicate_.push_back(0);
  }
  for (int i = size(); i < n; ++i) {
    const planner::TreeNode& node = s.nodes[i];
    logic::State st;
    if (node.parent >= 0 && node.parent < i)
      st = logic::apply(problem_, node.groundAction, states_[node.parent]);
    states_.push_back(std::move(st));
    duplicate_.push_back(0);
  }
  // Terminal flags appear once a node has been expanded, so duplicates are checked on every
  // update for nodes that just became terminal (cheap: a hash lookup per terminal node).
  for (int i = 0; i < n; ++i) {
    if (!s.nodes[i].terminal || (duplicate_[i] & kSettled)) continue;
    auto [it, inserted] = terminalByHash_.emplace(states_[i].hash(), i);
    const bool dup = !inserted && it->second != i && states_[it->second] == states_[i];
    duplicate_[i] = static_cast<char>(kSettled | (dup ? kDuplicate : 0));
  }
  levels_ = candidateStatusesByNode(s);
}

void NodeStates::clear() {
  states_.clear();
  duplicate_.clear();
  terminalByHash_.clear();
  levels_.clear();
  lastIterations_ = 0;
}

std::vector<int> pathTo(const planner::Snapshot& s, int id) {
  std::vector<int> path;
  const int n = static_cast<int>(s.nodes.size());
  for (int i = id; i >= 0 && i < n; i = s.nodes[i].parent) {
    path.push_back(i);
    if (s.nodes[i].parent >= i) break;  // parents come first: anything else is corrupt
  }
  if (path.empty() || path.back() != 0) return {};
  return {path.rbegin(), path.rend()};
}

}  // namespace lgp::ui
