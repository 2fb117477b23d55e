#include "lgp/ui/tree_graph.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace lgp::ui {
namespace {

enum Flag : char {
  kShown = 1,
  kOnBest = 2,       // on the path from the root to detail.best
  kOnSelection = 4,  // on the path from the root to detail.selected
  kInSelection = 8,  // in the selection's subtree
  kExpanded = 16,    // in detail.expanded
  kCollapsed = 32,   // in detail.collapsed
  kPinned = 64,      // on the path from the root to an expanded node
};

constexpr std::uint64_t kMaxNodes = 1u << 24;  // the candidates' keys hold ids below it

// What a glyph adds to the width of its row, layout units.
constexpr float kNodeColumn = 2 * kTreeNodeHalfWidth + kTreeTidy.siblingGap;
// An aggregate's: the choice counts it at the width of the label of the node's whole subtree,
// the widest it can be (showing children only shortens its count).
float aggregateColumn(const TreeGraph& g, int node) {
  return 2 * treeAggregateHalfWidth(g.subtreeSize[node] - 1) + kTreeTidy.siblingGap;
}

// Showing child c of p adds c to its row, c's aggregate to the next row (when c has children)
// and takes p's aggregate out of c's row when c was the last child it held.
float rowChange(const TreeGraph& g, int c) {
  const TreeGraph::Scratch& s = g.scratch;
  const int p = s.parent[c];
  return kNodeColumn - (s.hiddenChildren[p] == 1 ? aggregateColumn(g, p) : 0.f);
}
float nextRowChange(const TreeGraph& g, int c) {
  return g.scratch.hiddenChildren[c] > 0 ? aggregateColumn(g, c) : 0.f;
}
void show(TreeGraph& g, int c) {
  TreeGraph::Scratch& s = g.scratch;
  s.rowWidth[s.depth[c]] += rowChange(g, c);
  s.rowWidth[s.depth[c] + 1] += nextRowChange(g, c);
  --s.hiddenChildren[s.parent[c]];
  s.flags[c] |= kShown;
}

// The nodes' few fields the choice reads, packed (a TreeNode is 240 bytes: a pass over
// 100,000 of them streams tens of megabytes); children lists (counting sort by parent: children
// by creation); subtree sizes; the value range; the flags of the paths, the user's choices and
// the scope; and what shows whatever it costs: the root, the paths to the best node, the
// selection and the expanded nodes, every child of an expanded node (never below a collapsed
// one).
void prepare(const std::vector<planner::TreeNode>& nodes, const TreeDetail& detail, TreeGraph& g) {
  TreeGraph::Scratch& s = g.scratch;
  const int n = static_cast<int>(nodes.size());
  assert(static_cast<std::uint64_t>(n) <= kMaxNodes);
  s.parent.resize(n);
  s.depth.resize(n);
  s.visits.resize(n);
  s.first.assign(n + 1, 0);
  s.kids.resize(n);
  s.maxDepth = 0;
  bool anyVisited = false;
  for (int i = 0; i < n; ++i) {
    const planner::TreeNode& t = nodes[i];
    s.parent[i] = t.parent;
    s.depth[i] = t.depth;
    s.visits[i] = t.visits;
    if (i > 0) {
      assert(t.parent >= 0 && t.parent < i);
      assert(t.depth == s.depth[t.parent] + 1);
      ++s.first[t.parent + 1];
    }
    s.maxDepth = std::max(s.maxDepth, t.depth);
    if (t.visits <= 0) continue;
    if (!anyVisited) g.valueLow = g.valueHigh = t.mean;
    g.valueLow = std::min(g.valueLow, t.mean);
    g.valueHigh = std::max(g.valueHigh, t.mean);
    anyVisited = true;
  }
  for (int i = 0; i < n; ++i) s.first[i + 1] += s.first[i];
  for (int i = 1; i < n; ++i) s.kids[s.first[s.parent[i]]++] = i;  // first[p]: p's end ...
  for (int i = n; i > 0; --i) s.first[i] = s.first[i - 1];         // ... back to its start
  s.first[0] = 0;
  g.subtreeSize.assign(n, 1);
  for (int i = n - 1; i > 0; --i) g.subtreeSize[s.parent[i]] += g.subtreeSize[i];

  std::vector<char>& f = s.flags;
  f.assign(n, 0);
  auto markPath = [&](int id, char flag) {
    if (id < 0 || id >= n) return;
    for (int i = id; i >= 0; i = s.parent[i]) f[i] |= flag;
  };
  markPath(detail.best, kOnBest);
  markPath(detail.selected, kOnSelection);
  g.onBestPath.resize(n);
  for (int i = 0; i < n; ++i) g.onBestPath[i] = (f[i] & kOnBest) != 0;
  if (detail.expanded)
    for (int id : *detail.expanded)
      if (id >= 0 && id < n) {
        f[id] |= kExpanded;
        markPath(id, kPinned);
      }
  if (detail.collapsed)
    for (int id : *detail.collapsed)
      if (id >= 0 && id < n) f[id] |= kCollapsed;
  s.around =
      detail.scope == TreeScope::kAroundSelection && detail.selected >= 0 && detail.selected < n;
  s.deepest = detail.maxDepth;
  if (s.around) {
    f[detail.selected] |= kInSelection;
    for (int i = detail.selected + 1; i < n; ++i)
      if (f[s.parent[i]] & kInSelection) f[i] |= kInSelection;
    s.deepest = s.depth[detail.selected] + detail.maxDepth;
  }

  s.hiddenChildren.resize(n);
  for (int i = 0; i < n; ++i) s.hiddenChildren[i] = s.first[i + 1] - s.first[i];
  s.rowWidth.assign(static_cast<std::size_t>(s.maxDepth) + 2, 0.f);
  s.rowWidth[0] = kNodeColumn;
  if (s.hiddenChildren[0] > 0) s.rowWidth[1] = aggregateColumn(g, 0);
  f[0] |= kShown;
  s.forced.assign(1, 0);
  for (int i = 1; i < n; ++i) {  // ids are parents first
    const char fp = f[s.parent[i]];
    if ((fp & kShown) && !(fp & kCollapsed) &&
        ((f[i] & (kOnBest | kOnSelection | kPinned)) || (fp & kExpanded))) {
      show(g, i);
      s.forced.push_back(i);
    }
  }
  s.forcedRowWidth = s.rowWidth;
  s.added.clear();
}

// The nodes added to the forced ones for a budget of `budget` layout units per row (each row's
// glyphs, side by side, fit it): most visited first (shallower first among equals), those the
// scope allows that fit. Undoes the previous call's choice first, so a call costs what it shows,
// not the tree's size. Returns how many it added.
int choose(float budget, TreeGraph& g) {
  TreeGraph::Scratch& s = g.scratch;
  std::vector<char>& f = s.flags;
  for (int c : s.added) {
    f[c] &= ~kShown;
    ++s.hiddenChildren[s.parent[c]];
  }
  s.added.clear();
  s.rowWidth = s.forcedRowWidth;

  auto allowed = [&](int c) {
    if (!s.around) return s.depth[c] <= s.deepest;
    return (f[s.parent[c]] & kOnSelection) || ((f[c] & kInSelection) && s.depth[c] <= s.deepest);
  };
  // One 64-bit key a candidate, the largest first: visits (31 bits), then the depth inverted
  // (8 bits: deeper than 255 ties), then the id inverted (24 bits).
  auto& heap = s.heap;
  heap.clear();
  auto offer = [&](int p) {
    if (f[p] & kCollapsed) return;
    for (int k = s.first[p]; k < s.first[p + 1]; ++k) {
      const int c = s.kids[k];
      if (f[c] & kShown || !allowed(c)) continue;
      const auto visits = static_cast<std::uint64_t>(std::max(0, s.visits[c]));
      const auto shallow = 255u - static_cast<std::uint64_t>(std::min(255, s.depth[c]));
      const auto early = kMaxNodes - 1 - static_cast<std::uint64_t>(c);
      heap.push_back(visits << 32 | shallow << 24 | early);
      std::push_heap(heap.begin(), heap.end());
    }
  };
  for (int p : s.forced) offer(p);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end());
    const int c = static_cast<int>(kMaxNodes - 1 - (heap.back() & (kMaxNodes - 1)));
    heap.pop_back();
    const int d = s.depth[c];
    if (s.rowWidth[d] + rowChange(g, c) > budget ||
        s.rowWidth[d + 1] + nextRowChange(g, c) > budget)
      continue;
    show(g, c);
    s.added.push_back(c);
    offer(c);
  }
  return static_cast<int>(s.added.size());
}

// The glyphs of the chosen nodes, breadth first (a node's shown children by creation, then its
// aggregate), and their tidy layout.
void build(const std::vector<planner::TreeNode>& nodes, TreeGraph& g) {
  TreeGraph::Scratch& s = g.scratch;
  const std::vector<char>& f = s.flags;
  const int n = static_cast<int>(nodes.size());
  g.glyphs.clear();
  g.rowStart.clear();
  g.shown.clear();
  g.glyphOf.assign(n, -1);
  g.aggregateOf.assign(n, -1);
  g.hiddenNodes = g.numAggregates = 0;
  s.parents.clear();
  s.halfWidths.clear();
  auto add = [&](int node, bool aggregate, int parent, int row) {
    TreeGlyph gl;
    gl.node = node;
    gl.aggregate = aggregate;
    gl.parent = parent;
    gl.row = row;
    gl.halfWidth = aggregate ? kTreeAggregateHalfWidth : kTreeNodeHalfWidth;
    g.glyphs.push_back(gl);
    s.parents.push_back(parent);
    s.halfWidths.push_back(gl.halfWidth);
    return static_cast<int>(g.glyphs.size()) - 1;
  };
  add(0, false, -1, 0);
  for (std::size_t q = 0; q < g.glyphs.size(); ++q) {
    if (g.glyphs[q].aggregate) continue;
    const int v = g.glyphs[q].node;
    const int gi = static_cast<int>(q);
    g.glyphOf[v] = gi;
    g.shown.push_back(v);
    const int row = g.glyphs[q].row + 1;
    g.glyphs[q].firstChild = static_cast<int>(g.glyphs.size());
    for (int k = s.first[v]; k < s.first[v + 1]; ++k)
      if (f[s.kids[k]] & kShown) add(s.kids[k], false, gi, row);
    if (s.hiddenChildren[v] > 0) {
      const int a = add(v, true, gi, row);
      TreeGlyph& ag = g.glyphs[a];
      double weighted = 0;
      for (int k = s.first[v]; k < s.first[v + 1]; ++k) {
        const int c = s.kids[k];
        if (f[c] & kShown) continue;
        const planner::TreeNode& t = nodes[c];
        ag.hidden += g.subtreeSize[c];
        ++ag.subtrees;
        if (f[c] & kOnSelection) ag.selection = true;
        if (t.visits <= 0) continue;
        ag.best = ag.visits > 0 ? std::max(ag.best, t.best) : t.best;
        ag.visits += t.visits;
        weighted += t.visits * t.mean;
      }
      if (ag.visits > 0) ag.mean = weighted / ag.visits;
      ag.halfWidth = s.halfWidths[a] = treeAggregateHalfWidth(ag.hidden);
      g.aggregateOf[v] = a;
      g.hiddenNodes += ag.hidden;
      ++g.numAggregates;
    }
    g.glyphs[q].numChildren = static_cast<int>(g.glyphs.size()) - g.glyphs[q].firstChild;
  }

  tidyLayout(s.parents, s.halfWidths, kTreeTidy, &s.tidy, &s.x);
  const int m = static_cast<int>(g.glyphs.size());
  g.minX = s.x[0] - g.glyphs[0].halfWidth;
  g.maxX = s.x[0] + g.glyphs[0].halfWidth;
  for (int i = 0; i < m; ++i) {
    TreeGlyph& gl = g.glyphs[i];
    gl.x = s.x[i];
    g.minX = std::min(g.minX, gl.x - gl.halfWidth);
    g.maxX = std::max(g.maxX, gl.x + gl.halfWidth);
    while (static_cast<int>(g.rowStart.size()) <= gl.row) g.rowStart.push_back(i);
  }
  g.rows = static_cast<int>(g.rowStart.size());
  g.rowStart.push_back(m);
}

}  // namespace

int bestNode(const std::vector<planner::TreeNode>& nodes) {
  int best = -1;
  for (const planner::TreeNode& t : nodes) {
    if (t.visits <= 0) continue;
    if (best < 0 || t.best > nodes[best].best ||
        (t.best == nodes[best].best && t.depth > nodes[best].depth))
      best = t.id;
  }
  return best;
}

void layoutTree(const std::vector<planner::TreeNode>& nodes, const TreeDetail& detail,
                TreeGraph* graph) {
  TreeGraph& g = *graph;
  g.glyphs.clear();
  g.rowStart.clear();
  g.shown.clear();
  g.glyphOf.clear();
  g.aggregateOf.clear();
  g.subtreeSize.clear();
  g.onBestPath.clear();
  g.rows = 0;
  g.minX = g.maxX = 0;
  g.hiddenNodes = g.numAggregates = 0;
  g.valueLow = g.valueHigh = 0;
  if (nodes.empty()) return;
  prepare(nodes, detail, g);
  // Rows that fit do not make a drawing that fits (subtrees keep apart, parents sit over their
  // children's middle). When the drawing at the width's budget is wider than the width, search
  // the budget between one that fits (0: nothing added) and one that does not, the first guess
  // in proportion, and keep the widest drawing that fits: at most seven passes, each O(shown)
  // plus clearing the per-node glyph indices.
  const int first = choose(detail.width, g);
  build(nodes, g);
  float drawn = g.maxX - g.minX;
  if (drawn <= detail.width || first == 0) return;
  float fits = 0, wide = detail.width;
  float budget = detail.width * std::max(0.3f, detail.width / drawn);
  for (int pass = 0; pass < 5; ++pass) {
    const int added = choose(budget, g);
    build(nodes, g);
    drawn = g.maxX - g.minX;
    if (drawn <= detail.width || added == 0)
      fits = budget;
    else
      wide = budget;
    if (wide - fits < 0.5f * kNodeColumn) break;
    budget = 0.5f * (fits + wide);
  }
  if (drawn > detail.width) {  // the last pass was too wide: the best that fitted again
    choose(fits, g);
    build(nodes, g);
  }
}

TreeGraph layoutTree(const std::vector<planner::TreeNode>& nodes, const TreeDetail& detail) {
  TreeGraph g;
  layoutTree(nodes, detail, &g);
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

std::vector<int> sortedNodeOrder(const std::vector<planner::TreeNode>& nodes,
                                 const std::vector<int>& treeOrder, TreeListColumn column,
                                 bool ascending) {
  std::vector<int> out = treeOrder;
  if (column == TreeListColumn::kTree) {
    if (!ascending) std::reverse(out.begin(), out.end());
    return out;
  }
  auto value = [&](int id) -> double {
    const planner::TreeNode& t = nodes[id];
    switch (column) {
      case TreeListColumn::kId:
        return t.id;
      case TreeListColumn::kVisits:
        return t.visits;
      case TreeListColumn::kMean:
        return t.mean;
      case TreeListColumn::kBest:
        return t.best;
      case TreeListColumn::kTree:
        break;
    }
    return 0;
  };
  const bool valued = column == TreeListColumn::kMean || column == TreeListColumn::kBest;
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) {
    if (valued) {
      const bool va = nodes[a].visits > 0, vb = nodes[b].visits > 0;
      if (va != vb) return va;  // the unvisited last
      if (!va) return false;
    }
    return ascending ? value(a) < value(b) : value(a) > value(b);
  });
  return out;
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

float treeAggregateHalfWidth(int hidden) {
  // 7 px a character at the font's 13 px, scaled to 10.4 px, plus 2 px, in a box 95 % of the
  // width of a 13 px column.
  const int chars = hidden < 10 ? 1 : hidden < 100 ? 2 : hidden < 1000 ? 3 : 4;
  return std::max(0.45f, 0.12f + 0.22f * static_cast<float>(chars));
}

void compactCount(int count, char* out, int size) {
  if (count < 1000)
    std::snprintf(out, size, "%d", count);
  else if (count < 9950)
    std::snprintf(out, size, "%.1fk", count / 1000.0);
  else if (count < 999500)
    std::snprintf(out, size, "%dk", static_cast<int>(std::lround(count / 1000.0)));
  else
    std::snprintf(out, size, "%.1fM", count / 1e6);
}

}  // namespace lgp::ui

namespace lgp::ui {

std::vector<std::string> selectionLines(const planner::Snapshot& s, int id) {
  std::vector<std::string> out;
  const std::vector<planner::TreeNode>& nodes = s.nodes;
  if (id < 0 || id >= static_cast<int>(nodes.size())) return out;
  const search::Options& o = s.options;
  if (o.mode == search::Mode::kRandom) {
    out.push_back("random mode: no selection (every iteration is a random sequence)");
    return out;
  }
  const planner::TreeNode& t = nodes[id];
  if (t.parent < 0 || t.parent >= static_cast<int>(nodes.size())) return out;
  const planner::TreeNode& parent = nodes[t.parent];
  const double vmin = s.counters.valueMin, vmax = s.counters.valueMax;
  auto terms = [&](const planner::TreeNode& n) {
    return search::uctTerms(n.mean * n.visits, n.visits, n.inFlight, parent.visits, parent.inFlight,
                            vmin, vmax, o.exploration);
  };
  const search::UctTerms u = terms(t);
  char line[200];
  if (u.unvisited)
    std::snprintf(line, sizeof line, "UCT +inf: never visited, so tried before any sibling");
  else
    std::snprintf(line, sizeof line, "UCT %.4g = value %.4g + exploration %.4g (c = %g)", u.score(),
                  u.exploitation, u.exploration, o.exploration);
  out.push_back(line);
  if (!u.unvisited) {
    std::snprintf(line, sizeof line,
                  "  value: (mean - %.4g) / (%.4g - %.4g); exploration: c sqrt(ln %d / %d)", vmin,
                  vmax, vmin, std::max(1, parent.visits + parent.inFlight), t.visits + t.inFlight);
    out.push_back(line);
  }
  // Its rank among the siblings the selection can still choose (in this snapshot).
  int rank = 1, open = 0, next = -1;
  double nextScore = -std::numeric_limits<double>::infinity();
  for (const planner::TreeNode& n : nodes) {
    if (n.parent != t.parent || n.exhausted) continue;
    ++open;
    const double score = terms(n).score();
    if (n.id != t.id && score > u.score()) ++rank;
    if (score > nextScore) nextScore = score, next = n.id;
  }
  if (t.exhausted)
    std::snprintf(line, sizeof line, "exhausted: the selection skips it (%d of its siblings open)",
                  open);
  else if (next == t.id)
    std::snprintf(line, sizeof line, "rank 1 of %d open children of node %d: chosen next", open,
                  t.parent);
  else
    std::snprintf(line, sizeof line, "rank %d of %d open children of node %d; next: node %d", rank,
                  open, t.parent, next);
  out.push_back(line);
  if (o.mode == search::Mode::kGuided) {
    const int allowed =
        static_cast<int>(std::ceil(1.0 + o.widening * std::sqrt(std::max(0, parent.visits))));
    std::snprintf(line, sizeof line,
                  "widening: node %d has %d children, %d allowed now (fewer than 1 + %g sqrt(%d)), "
                  "%d untried",
                  t.parent, parent.children, allowed, o.widening, parent.visits, parent.untried);
    out.push_back(line);
    out.push_back(
        "prior: none in UCB1; guided mode expands the untried action placing highest first");
  } else {
    out.push_back("prior: none in UCB1; MCTS expands untried actions in random order");
  }
  return out;
}

}  // namespace lgp::ui
