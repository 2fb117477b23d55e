#pragma once
// A tidy drawing of a rooted, ordered tree (Reingold-Tilford, in the linear-time form of
// Buchheim, Juenger and Leipert, "Improving Walker's Algorithm to Run in Linear Time", GD 2002):
// one row per depth; in a row, nodes keep their order and never overlap; a parent sits midway
// between its first and last child; each subtree is drawn the same wherever it occurs; a tree
// and its mirror image give mirrored drawings; subtrees are packed as close as their contours
// allow, the smaller ones between two larger ones spaced evenly. Written by hand: no Debian 12
// library offers it (OGDF, which has one, is packaged only as Tulip's runtime, without headers;
// Graphviz's dot is a layered layout, far from linear at 100,000 nodes).
// Iterative throughout: the input's depth and width never reach the call stack.

#include <vector>

namespace lgp::ui {

struct TidyOptions {
  // Gaps between the boxes of neighbours in a row, in the caller's units (a node's width is
  // its caller's choice; the tree graph draws a node 0.8 wide).
  float siblingGap = 0.2f;  // between children of one parent
  float subtreeGap = 0.6f;  // between nodes of different parents (neighbouring subtrees)
};

/// What the layout works in, kept by a caller that lays out often: the memory stays allocated
/// between calls (on this machine first-touching ~6 MB of fresh pages for 100,000 nodes cost as
/// much as the walk itself). Its contents are internal.
struct TidyWorkspace {
  struct Node {  // one node's state under the paper's names, breadth-first ids
    double prelim, mod, change, shift, mid;
    int parent, first, count, thread, ancestor;
    float half;
  };
  std::vector<Node> nodes;
  std::vector<int> first, kids, order;
  std::vector<double> modSum;
};

/// The x of each node's centre into `x` (resized to the nodes). `parent[i]` is i's parent (-1:
/// the root, node 0 and only it) and is less than i; the children of a node are ordered by
/// index. `halfWidth[i]` (>= 0): half of i's width. Nodes on one row (one depth) are apart by at
/// least the sum of their half widths plus the gap. The root is at x 0. O(nodes) time and memory.
void tidyLayout(const std::vector<int>& parent, const std::vector<float>& halfWidth,
                const TidyOptions& options, TidyWorkspace* workspace, std::vector<float>* x);

/// The same with a workspace of its own.
std::vector<float> tidyLayout(const std::vector<int>& parent, const std::vector<float>& halfWidth,
                              const TidyOptions& options = {});

}  // namespace lgp::ui
