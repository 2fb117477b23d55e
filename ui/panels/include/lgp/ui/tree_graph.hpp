#pragma once
// The search tree as a drawable graph: which nodes are shown (to a depth, or around the
// selection), a tidy layout (leaves side by side, parents centred over their children, one row
// per depth) and the colour scale of node values. Pure functions of the snapshot's nodes, so the
// tree panel only draws, and tests check the layout without a GL context.

#include <array>
#include <vector>

#include "lgp/planner/snapshot.hpp"
#include "lgp/ui/ui_state.hpp"

namespace lgp::ui {

struct TreeGraph {
  std::vector<int> shown;  // node ids drawn, parents before children
  std::vector<float> x;    // per node id: column in layout units (leaves 1 apart); -1 hidden
  std::vector<int> row;    // per node id: row (its depth); -1 hidden
  float width = 0;         // columns used
  int rows = 0;            // rows used
  std::vector<std::vector<int>> children;  // per node id, the shown children
  std::vector<int> dfsOrder;           // every node id in depth-first order (children by creation)
  double valueLow = 0, valueHigh = 0;  // range of the visited nodes' mean values
};

/// Which nodes are shown and where. kToDepth: depth <= maxDepth. kAroundSelection: the path to
/// `selected`, the children of every node on it (the selection's own included), and its subtree
/// to maxDepth levels below it.
TreeGraph layoutTree(const std::vector<planner::TreeNode>& nodes, TreeScope scope, int maxDepth,
                     int selected);

/// The node ids from the root to `id` within the snapshot's nodes (empty if id is not there).
std::vector<int> pathTo(const planner::Snapshot& s, int id);

/// Colour of a value on the scale [low, high]: dark blue (low) through teal to yellow (high);
/// unvisited nodes are grey. RGBA in 0..1.
std::array<float, 4> valueColour(double value, double low, double high, bool visited);

}  // namespace lgp::ui
