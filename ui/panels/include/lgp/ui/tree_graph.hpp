#pragma once
// The search tree as a drawable graph, at a level of detail the panel can show: which nodes are
// drawn one by one, which are gathered into aggregates (one glyph for the hidden children of a
// shown node, labelled with how many nodes it stands for), and where each glyph goes (a tidy
// layout, tidy_layout.hpp: one row per depth). Pure functions of the snapshot's nodes and the
// user's choices, so the tree panel only draws, and tests check it without a GL context.

#include <array>
#include <cstdint>
#include <set>
#include <vector>

#include "lgp/planner/snapshot.hpp"
#include "lgp/ui/tidy_layout.hpp"
#include "lgp/ui/ui_state.hpp"

namespace lgp::ui {

/// What decides the level of detail.
struct TreeDetail {
  TreeScope scope = TreeScope::kToDepth;
  // kToDepth: nodes down to this depth may be shown; kAroundSelection: the children of the
  // selection's ancestors and the selection's subtree down to this many levels below it.
  int maxDepth = 6;
  int selected = -1;  // node id, -1 none: its path from the root is always shown
  int best = -1;      // node id, -1 none: its path from the root is always shown (bestNode())
  // The width the panel can show, in layout units (a node is 1 wide with its gap): nodes are
  // added, most visited first, while the drawing stays within it (the paths and the user's
  // expansions are shown whatever they cost).
  float width = 24;
  const std::set<int>* expanded = nullptr;   // these nodes and every child of them are shown
  const std::set<int>* collapsed = nullptr;  // no child of these nodes is shown (wins over all)
};

/// One thing drawn: a node, or an aggregate standing for the hidden children of a shown node
/// (with their whole subtrees).
struct TreeGlyph {
  int node = -1;           // the node drawn; an aggregate: the shown node whose children it holds
  bool aggregate = false;  // drawn as a labelled aggregate, a child of `node`
  int parent = -1;         // glyph index of the parent, -1: the root
  int firstChild = 0;      // children: glyphs [firstChild, firstChild + numChildren), left to
  int numChildren = 0;     // right (an aggregate is the last)
  int row = 0;             // its depth (an aggregate: its node's depth + 1)
  float x = 0;             // layout units: nodes 1 apart between siblings
  float halfWidth = 0;     // layout units
  // Aggregates only: what they stand for.
  int hidden = 0;          // nodes (subtrees of `subtrees` children of `node`)
  int subtrees = 0;        // children of `node` gathered
  int visits = 0;          // of those children, summed
  double mean = 0;         // their visit-weighted mean value (visits > 0)
  double best = 0;         // the best value among them (visits > 0)
  bool selection = false;  // the selected node is among the hidden ones
};

struct TreeGraph {
  std::vector<TreeGlyph> glyphs;  // breadth first: parents before children, a row left to right
  std::vector<int> rowStart;      // row r holds glyphs [rowStart[r], rowStart[r + 1])
  std::vector<int> glyphOf;       // per node id: its glyph, -1 hidden
  std::vector<int> aggregateOf;   // per node id: the glyph of the aggregate of its children, -1
  std::vector<int> shown;         // node ids drawn one by one, parents before children
  std::vector<int> subtreeSize;   // per node id: nodes in its subtree, itself included
  std::vector<char> onBestPath;   // per node id: on the path from the root to TreeDetail::best
  int rows = 0;                   // rows used (rowStart has rows + 1 entries)
  float minX = 0, maxX = 0;       // extent of the glyphs, half widths included, layout units
  int hiddenNodes = 0;            // nodes in aggregates; shown.size() + hiddenNodes = nodes
  int numAggregates = 0;
  double valueLow = 0, valueHigh = 0;  // range of the visited nodes' mean values

  // Memory layoutTree reuses from one call to the next (not part of the result).
  struct Scratch {
    std::vector<int> parent, depth, visits, first, kids, hiddenChildren, forced, added;
    std::vector<char> flags;
    std::vector<float> rowWidth, forcedRowWidth;
    int maxDepth = 0, deepest = 0;
    bool around = false;
    std::vector<int> parents;  // of the glyphs
    std::vector<float> halfWidths, x;
    std::vector<std::uint64_t> heap;
    TidyWorkspace tidy;
  } scratch;
};

// Glyph sizes and gaps of the layout, in layout units.
constexpr float kTreeNodeHalfWidth = 0.4f;
constexpr float kTreeAggregateHalfWidth = 1.0f;  // the widest aggregate's (a 4-character count)
constexpr TidyOptions kTreeTidy{0.2f, 0.6f};     // sibling gap, subtree gap

/// Lays out `nodes` (a snapshot's: ids are indices, parents before children) at `detail` into
/// `graph`, reusing its memory. The root is always shown; then the paths to `detail.best` and
/// `detail.selected` and the expanded nodes, and every child of an expanded node (nothing below
/// a collapsed node); then, most visited first, nodes the
/// scope allows while each row, and the whole drawing, fit `detail.width`. A shown node's other
/// children become one aggregate. O(nodes + shown * log(shown)); at most 2^24 nodes.
void layoutTree(const std::vector<planner::TreeNode>& nodes, const TreeDetail& detail,
                TreeGraph* graph);
TreeGraph layoutTree(const std::vector<planner::TreeNode>& nodes, const TreeDetail& detail);

/// The node the best value came from: the deepest visited node whose best value is the highest
/// (values back up as maxima, so its ancestors share it; ties: the lowest id). -1: none visited.
int bestNode(const std::vector<planner::TreeNode>& nodes);

/// The list view's columns that sort, and the rows in a column's order: `treeOrder` (the
/// depth-first order) sorted stably by the column, ascending or descending; nodes without
/// visits (mean and best meaningless) last in either direction for mean and best.
enum class TreeListColumn { kTree, kId, kVisits, kMean, kBest };
std::vector<int> sortedNodeOrder(const std::vector<planner::TreeNode>& nodes,
                                 const std::vector<int>& treeOrder, TreeListColumn column,
                                 bool ascending);

/// The node ids from the root to `id` within the snapshot's nodes (empty if id is not there).
std::vector<int> pathTo(const planner::Snapshot& s, int id);

/// Why the search's selection would or would not go through node `id` (the node tooltip): its
/// UCT score as the search computes it (search::uctTerms: the normalized value plus the
/// exploration term, with the exploration constant), its rank among its parent's children that
/// are not exhausted and the one chosen next, and in guided mode the progressive widening of
/// the parent. UCB1 has no prior: the lines say so, and how guided mode orders new children
/// instead. Random mode: one line, it does not select. The root: its own visits only.
std::vector<std::string> selectionLines(const planner::Snapshot& s, int id);

/// Colour of a value on the scale [low, high]: dark blue (low) through teal to yellow (high);
/// unvisited nodes are grey. RGBA in 0..1.
std::array<float, 4> valueColour(double value, double low, double high, bool visited);

/// Half the width of an aggregate of `hidden` nodes, layout units: room for its count
/// (compactCount) at 10 px or more at Fit's smallest zoom (0.5).
float treeAggregateHalfWidth(int hidden);

/// A count in at most four characters: 999, 1.2k, 12k, 123k, 1.2M.
void compactCount(int count, char* out, int size);

}  // namespace lgp::ui
