#pragma once
// A random search tree shaped like an MCTS tree, for the tree graph's tests and benchmark: each
// iteration walks down from the root (to the child of highest mean plus noise, or a random one)
// and adds one child where it stops; every node gets 1-12 successors when created and none
// below depth 40; the rollout value (the leaf's quality, a random walk down the tree, plus
// noise) backs up as mean and best. Ids follow creation, parents first, as in a Snapshot.
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "lgp/planner/snapshot.hpp"

namespace lgp::test {

inline std::vector<planner::TreeNode> randomSearchTree(int size, std::uint64_t seed,
                                                       int maxBranching = 12, int maxDepth = 40) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> branching(1, maxBranching);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<planner::TreeNode> nodes;
  std::vector<double> quality;
  std::vector<std::vector<int>> children;
  nodes.reserve(size);
  auto create = [&](int parent) {
    planner::TreeNode t;
    t.id = static_cast<int>(nodes.size());
    t.parent = parent;
    t.depth = parent < 0 ? 0 : nodes[parent].depth + 1;
    t.untried = t.depth < maxDepth ? branching(rng) : 0;
    t.terminal = t.untried == 0;
    nodes.push_back(t);
    quality.push_back(parent < 0 ? 0.0 : quality[parent] + noise(rng));
    children.emplace_back();
    if (parent >= 0) {
      children[parent].push_back(t.id);
      --nodes[parent].untried;
      ++nodes[parent].children;
    }
    return t.id;
  };
  create(-1);
  std::vector<int> path;
  while (static_cast<int>(nodes.size()) < size) {
    path.assign(1, 0);
    int v = 0;
    // Down while the node is full (or, half the time, though it is not): a deep, uneven tree.
    while (!children[v].empty() && (nodes[v].untried == 0 || unit(rng) < 0.5)) {
      int next = children[v][rng() % children[v].size()];
      if (unit(rng) < 0.7)
        for (int c : children[v])
          if (nodes[c].mean + 0.3 * noise(rng) > nodes[next].mean) next = c;
      v = next;
      path.push_back(v);
    }
    if (nodes[v].untried > 0) path.push_back(create(v));
    const double value = quality[path.back()] + 0.5 * noise(rng);
    for (int id : path) {
      planner::TreeNode& t = nodes[id];
      t.mean = (t.mean * t.visits + value) / (t.visits + 1);
      t.best = t.visits == 0 ? value : std::max(t.best, value);
      ++t.visits;
    }
  }
  return nodes;
}

}  // namespace lgp::test
