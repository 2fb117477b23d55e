#include "lgp/ui/tree_graph.hpp"

#include <gtest/gtest.h>

namespace lgp::ui {
namespace {

// root 0 -> {1, 2}; 1 -> {3, 4}; 4 -> {5}
std::vector<planner::TreeNode> smallTree() {
  const int parent[] = {-1, 0, 0, 1, 1, 4};
  std::vector<planner::TreeNode> n(6);
  for (int i = 0; i < 6; ++i) {
    n[i].id = i;
    n[i].parent = parent[i];
    n[i].depth = i == 0 ? 0 : n[parent[i]].depth + 1;
    n[i].visits = 1;
    n[i].mean = i;
  }
  return n;
}

TEST(TreeGraph, LeavesTakeColumnsAndParentsAreCentred) {
  const TreeGraph g = layoutTree(smallTree(), TreeScope::kToDepth, 10, -1);
  ASSERT_EQ(g.shown.size(), 6u);
  // Leaves in depth-first order: 3, 5, 2 take columns 0, 1, 2.
  EXPECT_FLOAT_EQ(g.x[3], 0);
  EXPECT_FLOAT_EQ(g.x[5], 1);
  EXPECT_FLOAT_EQ(g.x[2], 2);
  EXPECT_FLOAT_EQ(g.x[4], 1);     // over its only child
  EXPECT_FLOAT_EQ(g.x[1], 0.5);   // between 3 and 4
  EXPECT_FLOAT_EQ(g.x[0], 1.25);  // between 1 and 2
  EXPECT_EQ(g.row[5], 3);
  EXPECT_EQ(g.rows, 4);
  EXPECT_FLOAT_EQ(g.width, 3);
  EXPECT_EQ(g.dfsOrder, (std::vector<int>{0, 1, 3, 4, 5, 2}));
  EXPECT_DOUBLE_EQ(g.valueLow, 0);
  EXPECT_DOUBLE_EQ(g.valueHigh, 5);
}

TEST(TreeGraph, DepthLimitHidesDeeperNodes) {
  const TreeGraph g = layoutTree(smallTree(), TreeScope::kToDepth, 1, -1);
  EXPECT_EQ(g.shown, (std::vector<int>{0, 1, 2}));
  EXPECT_LT(g.x[3], 0);
  EXPECT_FLOAT_EQ(g.x[1], 0);  // a leaf now
  EXPECT_FLOAT_EQ(g.x[2], 1);
}

TEST(TreeGraph, AroundSelectionShowsPathSiblingsAndSubtree) {
  // Selected 4: path 0-1-4, siblings of the path (2, 3), subtree of 4 to depth 1 below (5).
  const TreeGraph g = layoutTree(smallTree(), TreeScope::kAroundSelection, 1, 4);
  EXPECT_EQ(g.shown, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  // Selected 1, one level below it: 5 (two below) is hidden.
  const TreeGraph near = layoutTree(smallTree(), TreeScope::kAroundSelection, 1, 1);
  EXPECT_EQ(near.shown, (std::vector<int>{0, 1, 2, 3, 4}));
  // Selected 2: its ancestor's children are shown, 1's subtree is not.
  const TreeGraph other = layoutTree(smallTree(), TreeScope::kAroundSelection, 3, 2);
  EXPECT_EQ(other.shown, (std::vector<int>{0, 1, 2}));
}

TEST(TreeGraph, PathToRunsFromTheRootToTheNode) {
  planner::Snapshot s;
  s.nodes = smallTree();
  EXPECT_EQ(pathTo(s, 5), (std::vector<int>{0, 1, 4, 5}));
  EXPECT_EQ(pathTo(s, 0), (std::vector<int>{0}));
  EXPECT_TRUE(pathTo(s, 6).empty());  // not in the snapshot
  EXPECT_TRUE(pathTo(s, -1).empty());
  s.nodes[4].parent = 5;  // a corrupt tree: a parent after its child
  EXPECT_TRUE(pathTo(s, 4).empty());
}

TEST(TreeGraph, ValueColoursRunFromLowToHigh) {
  const auto lo = valueColour(0, 0, 1, true), hi = valueColour(1, 0, 1, true);
  const auto grey = valueColour(1, 0, 1, false);
  EXPECT_LT(lo[0] + lo[1], hi[0] + hi[1]);  // yellow is brighter than dark blue
  EXPECT_GT(lo[2], hi[2]);
  EXPECT_FLOAT_EQ(grey[0], grey[1]);
  EXPECT_EQ(valueColour(5, 0, 1, true), hi);  // clamped
}

}  // namespace
}  // namespace lgp::ui
