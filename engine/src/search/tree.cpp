#include "lgp/search/tree.hpp"

#include <algorithm>
#include <utility>

namespace lgp::search {

Tree::Tree() { clear(); }

void Tree::clear() {
  nodes_.clear();
  nodes_.emplace_back();
}

int Tree::addChild(int parent, const logic::GroundAction& action, std::string actionText,
                   std::uint64_t stateHash) {
  const int id = size();
  Node n;
  n.parent = parent;
  n.depth = nodes_[parent].depth + 1;
  n.action = action;
  n.actionText = std::move(actionText);
  n.stateHash = stateHash;
  nodes_.push_back(std::move(n));
  nodes_[parent].children.push_back(id);
  return id;
}

int Tree::findChild(int parent, std::uint64_t stateHash) const {
  for (int c : nodes_[parent].children)
    if (nodes_[c].stateHash == stateHash) return c;
  return -1;
}

std::vector<int> Tree::path(int id) const {
  std::vector<int> out;
  for (int n = id; n >= 0; n = nodes_[n].parent) out.push_back(n);
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<logic::GroundAction> Tree::actions(int id) const {
  std::vector<logic::GroundAction> out;
  for (int n = id; n > 0; n = nodes_[n].parent) out.push_back(nodes_[n].action);
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace lgp::search
