#include "lgp/ui/tree_graph.hpp"

#include <algorithm>
#include <cmath>

namespace lgp::ui {

TreeGraph layoutTree(const std::vector<planner::TreeNode>& nodes, TreeScope scope, int maxDepth,
                     int selected) {
  TreeGraph g;
  const int n = static_cast<int>(nodes.size());
  g.x.assign(n, -1.f);
  g.row.assign(n, -1);
  g.children.resize(n);
  if (n == 0) return g;

  std::vector<std::vector<int>> all(n);
  bool anyVisited = false;
  for (int i = 1; i < n; ++i)
    if (nodes[i].parent >= 0 && nodes[i].parent < i) all[nodes[i].parent].push_back(i);
  for (const planner::TreeNode& t : nodes) {
    if (t.visits <= 0) continue;
    if (!anyVisited) g.valueLow = g.valueHigh = t.mean;
    g.valueLow = std::min(g.valueLow, t.mean);
    g.valueHigh = std::max(g.valueHigh, t.mean);
    anyVisited = true;
  }

  // Visibility: parents are decided before children because ids follow creation order.
  std::vector<char> show(n, 0);
  if (scope == TreeScope::kAroundSelection && selected > 0 && selected < n) {
    std::vector<char> onPath(n, 0), inSubtree(n, 0);
    for (int i = selected; i >= 0; i = nodes[i].parent) onPath[i] = 1;
    const int base = nodes[selected].depth;
    for (int i = 0; i < n; ++i) {
      const int p = nodes[i].parent;
      inSubtree[i] = i == selected || (p >= 0 && inSubtree[p]);
      show[i] =
          onPath[i] || (p >= 0 && onPath[p]) || (inSubtree[i] && nodes[i].depth <= base + maxDepth);
    }
  } else {
    for (int i = 0; i < n; ++i) show[i] = nodes[i].depth <= maxDepth;
  }

  // Depth-first order (iterative: trees can be 100 deep) of all nodes, and the tidy layout of
  // the shown ones on the way: a shown leaf takes the next column, a parent the middle of its
  // first and last shown child.
  float next = 0;
  std::vector<std::pair<int, size_t>> stack{{0, 0}};
  g.dfsOrder.reserve(n);
  g.dfsOrder.push_back(0);
  while (!stack.empty()) {
    auto& [id, k] = stack.back();
    if (k < all[id].size()) {
      const int c = all[id][k++];
      g.dfsOrder.push_back(c);
      stack.push_back({c, 0});
      continue;
    }
    if (show[id]) {
      for (int c : all[id])
        if (show[c]) g.children[id].push_back(c);
      if (g.children[id].empty()) {
        g.x[id] = next;
        next += 1;
      } else {
        g.x[id] = 0.5f * (g.x[g.children[id].front()] + g.x[g.children[id].back()]);
      }
      g.row[id] = nodes[id].depth;
      g.rows = std::max(g.rows, g.row[id] + 1);
    }
    stack.pop_back();
  }
  for (int i = 0; i < n; ++i)
    if (show[i]) g.shown.push_back(i);
  g.width = next;
  return g;
}

std::array<float, 4> valueColour(double value, double low, double high, bool visited) {
  if (!visited) return {0.45f, 0.45f, 0.48f, 1.f};
  const double t = high > low ? std::clamp((value - low) / (high - low), 0.0, 1.0) : 1.0;
  // Three stops of a viridis-like ramp: readable on the dark theme and for colour-blind users.
  const float stops[3][3] = {{0.23f, 0.18f, 0.55f}, {0.13f, 0.57f, 0.55f}, {0.99f, 0.88f, 0.15f}};
  const double s = t * 2;
  const int k = std::min(1, static_cast<int>(s));
  const float f = static_cast<float>(s - k);
  std::array<float, 4> c{};
  for (int j = 0; j < 3; ++j) c[j] = stops[k][j] + f * (stops[k + 1][j] - stops[k][j]);
  c[3] = 1.f;
  return c;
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
