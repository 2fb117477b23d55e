// The tree graph: the tidy layout (tidy_layout.hpp), the level of detail (tree_graph.hpp) and
// the view's bounds, culling and tooltip placement (tree_view.hpp).
#include "lgp/ui/tree_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "lgp/ui/tidy_layout.hpp"
#include "lgp/ui/tree_view.hpp"
#include "support/random_tree.hpp"

namespace lgp::ui {
namespace {

constexpr float kEps = 1e-3f;
// Layout x are floats: a tolerance that grows with the coordinate (a 100,000-node tree is
// 20,000 units wide, where a float's step is 0.002).
float tol(float x) { return kEps + 4e-7f * std::abs(x); }

// --- Tidy layout on plain parent arrays ---------------------------------------------------------

struct Plain {
  std::vector<int> parent;
  std::vector<float> half;
};

// A random tree of n nodes, parents first; a third of the nodes hang from the one before them
// (long chains), the rest from any earlier node; widths 0.8 or 1.6.
Plain randomPlain(int n, std::mt19937& rng) {
  Plain t;
  t.parent.assign(n, -1);
  t.half.assign(n, 0.4f);
  for (int i = 1; i < n; ++i) {
    t.parent[i] = rng() % 3 == 0 ? i - 1 : static_cast<int>(rng() % i);
    if (rng() % 4 == 0) t.half[i] = 0.8f;
  }
  return t;
}

std::vector<int> depths(const std::vector<int>& parent) {
  std::vector<int> d(parent.size(), 0);
  for (std::size_t i = 1; i < parent.size(); ++i) d[i] = d[parent[i]] + 1;
  return d;
}

// The smallest gap left between the boxes of neighbours in a row, less the gap they must keep.
float worstRowSlack(const std::vector<int>& parent, const std::vector<float>& half,
                    const std::vector<float>& x, const TidyOptions& o) {
  std::map<int, std::vector<int>> rows;
  const std::vector<int> d = depths(parent);
  for (std::size_t i = 0; i < parent.size(); ++i) rows[d[i]].push_back(static_cast<int>(i));
  float worst = INFINITY;
  for (auto& [depth, r] : rows) {
    std::sort(r.begin(), r.end(), [&](int a, int b) { return x[a] < x[b]; });
    for (std::size_t k = 1; k < r.size(); ++k) {
      const int a = r[k - 1], b = r[k];
      const float gap = parent[a] == parent[b] ? o.siblingGap : o.subtreeGap;
      worst = std::min(worst, x[b] - x[a] - half[a] - half[b] - gap);
    }
  }
  return worst;
}

// The same tree with every node's children in the opposite order, renumbered parents first;
// `id` maps the original ids to the new ones.
Plain mirrored(const Plain& t, std::vector<int>* id) {
  const int n = static_cast<int>(t.parent.size());
  std::vector<std::vector<int>> children(n);
  for (int i = 1; i < n; ++i) children[t.parent[i]].push_back(i);
  Plain m;
  id->assign(n, 0);
  std::vector<int> order{0};
  m.parent.push_back(-1);
  for (std::size_t q = 0; q < order.size(); ++q)
    for (auto it = children[order[q]].rbegin(); it != children[order[q]].rend(); ++it) {
      (*id)[*it] = static_cast<int>(order.size());
      order.push_back(*it);
      m.parent.push_back((*id)[order[q]]);
    }
  m.half.resize(n);
  for (int i = 0; i < n; ++i) m.half[(*id)[i]] = t.half[i];
  return m;
}

TEST(TidyLayout, SiblingsOneApartAndASmallSubtreeCentredBetweenLargerOnes) {
  // Three leaves: sibling distance 0.4 + 0.4 + 0.2.
  const std::vector<float> x = tidyLayout({-1, 0, 0, 0}, std::vector<float>(4, 0.4f));
  EXPECT_NEAR(x[1], -1, kEps);
  EXPECT_NEAR(x[2], 0, kEps);
  EXPECT_NEAR(x[3], 1, kEps);
  // root -> A(1: 4, 5), L(2), B(3: 6, 7). A's and B's children are cousins: 0.8 + 0.6 apart,
  // so B sits 2.4 right of A and the leaf L, pushed aside by that, moves to the middle.
  const std::vector<float> y =
      tidyLayout({-1, 0, 0, 0, 1, 1, 3, 3}, std::vector<float>(8, 0.4f), TidyOptions{0.2f, 0.6f});
  EXPECT_NEAR(y[0], 0, kEps);
  EXPECT_NEAR(y[1], -1.2f, kEps);
  EXPECT_NEAR(y[2], 0, kEps);
  EXPECT_NEAR(y[3], 1.2f, kEps);
  EXPECT_NEAR(y[4], -1.7f, kEps);
  EXPECT_NEAR(y[5], -0.7f, kEps);
  EXPECT_NEAR(y[6], 0.7f, kEps);
  EXPECT_NEAR(y[7], 1.7f, kEps);
}

TEST(TidyLayout, RowsNeverOverlapAndParentsAreCentred) {
  std::mt19937 rng(7);
  const TidyOptions o{0.2f, 0.6f};
  for (int trial = 0; trial < 300; ++trial) {
    const Plain t = randomPlain(2 + static_cast<int>(rng() % 300), rng);
    const std::vector<float> x = tidyLayout(t.parent, t.half, o);
    EXPECT_GE(worstRowSlack(t.parent, t.half, x, o), -kEps) << "trial " << trial;
    std::vector<int> first(t.parent.size(), -1), last(t.parent.size(), -1);
    for (std::size_t i = 1; i < t.parent.size(); ++i) {
      if (first[t.parent[i]] < 0) first[t.parent[i]] = static_cast<int>(i);
      last[t.parent[i]] = static_cast<int>(i);
    }
    for (std::size_t p = 0; p < t.parent.size(); ++p) {
      if (first[p] < 0) continue;
      ASSERT_NEAR(x[p], 0.5f * (x[first[p]] + x[last[p]]), kEps) << trial;
    }
    for (std::size_t i = 1; i < t.parent.size(); ++i) {  // children keep their order
      if (t.parent[i] != t.parent[i - 1]) continue;
      ASSERT_LT(x[i - 1], x[i]);
    }
  }
}

TEST(TidyLayout, MirrorImageIsDrawnMirrored) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Plain t = randomPlain(2 + static_cast<int>(rng() % 200), rng);
    std::vector<int> id;
    const Plain m = mirrored(t, &id);
    const std::vector<float> x = tidyLayout(t.parent, t.half), mx = tidyLayout(m.parent, m.half);
    for (std::size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(x[i], -mx[id[i]], kEps) << trial;
  }
}

TEST(TidyLayout, IdenticalSubtreesAreDrawnTheSameAndRunsRepeat) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    // root -> S, R, S, where S is one random subtree and R another.
    const Plain s = randomPlain(1 + static_cast<int>(rng() % 40), rng);
    const Plain r = randomPlain(1 + static_cast<int>(rng() % 40), rng);
    Plain t{{-1}, {0.4f}};
    std::vector<int> starts;
    for (const Plain* part : {&s, &r, &s}) {
      const int base = static_cast<int>(t.parent.size());
      starts.push_back(base);
      for (std::size_t i = 0; i < part->parent.size(); ++i) {
        t.parent.push_back(i == 0 ? 0 : base + part->parent[i]);
        t.half.push_back(part->half[i]);
      }
    }
    TidyWorkspace ws;
    std::vector<float> x, again;
    tidyLayout(t.parent, t.half, {}, &ws, &x);
    for (std::size_t i = 0; i < s.parent.size(); ++i)
      ASSERT_NEAR(x[starts[0] + i] - x[starts[0]], x[starts[2] + i] - x[starts[2]], kEps);
    tidyLayout(t.parent, t.half, {}, &ws, &again);  // the reused workspace changes nothing
    EXPECT_EQ(x, again);
  }
}

TEST(TidyLayout, DeepAndWideTreesNeedNoStack) {
  const int n = 100000;
  std::vector<int> chain(n), star(n, 0);
  for (int i = 0; i < n; ++i) chain[i] = i - 1;
  star[0] = -1;
  const std::vector<float> half(n, 0.4f);
  const std::vector<float> x = tidyLayout(chain, half);
  EXPECT_FLOAT_EQ(x[n - 1], 0);
  const std::vector<float> y = tidyLayout(star, half);
  EXPECT_NEAR(y[1], -0.5f * (n - 2), 0.05f);
  EXPECT_NEAR(y[n - 1], 0.5f * (n - 2), 0.05f);
}

// --- Level of detail ------------------------------------------------------------------------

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
    n[i].best = i;
  }
  return n;
}

TreeDetail wide(int maxDepth = 100) {
  TreeDetail d;
  d.maxDepth = maxDepth;
  d.width = 1e9f;
  return d;
}

// Every node is shown or in exactly one aggregate: the one of its nearest shown ancestor, whose
// count is the number of such nodes; shown + hidden = all.
void expectAggregatesCountTheHidden(const std::vector<planner::TreeNode>& nodes,
                                    const TreeGraph& g) {
  std::vector<int> holder(nodes.size(), -1);  // the nearest shown ancestor of a hidden node
  std::map<int, int> count;
  for (const planner::TreeNode& t : nodes) {
    if (g.glyphOf[t.id] >= 0) continue;
    ASSERT_GE(t.parent, 0);
    holder[t.id] = g.glyphOf[t.parent] >= 0 ? t.parent : holder[t.parent];
    ++count[holder[t.id]];
  }
  int hidden = 0, aggregates = 0;
  for (const TreeGlyph& gl : g.glyphs) {
    if (!gl.aggregate) continue;
    EXPECT_EQ(gl.hidden, count[gl.node]) << "aggregate under node " << gl.node;
    EXPECT_EQ(g.aggregateOf[gl.node], &gl - g.glyphs.data());
    hidden += gl.hidden;
    ++aggregates;
  }
  EXPECT_EQ(static_cast<int>(count.size()), aggregates);  // no empty aggregate, none missing
  EXPECT_EQ(hidden, g.hiddenNodes);
  EXPECT_EQ(g.shown.size() + g.hiddenNodes, nodes.size());
}

// Glyphs of a row apart by their half widths plus the gap; parents over their children; a
// glyph's row is its parent's plus one; rows are runs, left to right.
void expectTidy(const TreeGraph& g) {
  for (int r = 0; r < g.rows; ++r)
    for (int i = g.rowStart[r]; i < g.rowStart[r + 1]; ++i) {
      const TreeGlyph& a = g.glyphs[i];
      ASSERT_EQ(a.row, r);
      if (i > g.rowStart[r]) {
        const TreeGlyph& b = g.glyphs[i - 1];
        const float gap = a.parent == b.parent ? kTreeTidy.siblingGap : kTreeTidy.subtreeGap;
        ASSERT_GE(a.x - b.x, a.halfWidth + b.halfWidth + gap - tol(a.x)) << "row " << r;
      }
      if (a.parent >= 0) {
        ASSERT_EQ(g.glyphs[a.parent].row + 1, r);
      }
      if (a.numChildren > 0) {
        const float mid =
            0.5f * (g.glyphs[a.firstChild].x + g.glyphs[a.firstChild + a.numChildren - 1].x);
        ASSERT_NEAR(a.x, mid, tol(a.x));
      }
    }
}

TEST(TreeGraph, ASmallTreeThatFitsIsShownWhole) {
  const TreeGraph g = layoutTree(smallTree(), wide());
  EXPECT_EQ(g.shown, (std::vector<int>{0, 1, 2, 3, 4, 5}));  // breadth first
  EXPECT_EQ(g.numAggregates, 0);
  EXPECT_EQ(g.rows, 4);
  expectTidy(g);
  // 3 and 4 are siblings (1 apart), 4 is over 5, 1 between 3 and 4, 2 a sibling of 1.
  const auto x = [&](int id) { return g.glyphs[g.glyphOf[id]].x; };
  EXPECT_NEAR(x(4) - x(3), 1, kEps);
  EXPECT_NEAR(x(5), x(4), kEps);
  EXPECT_NEAR(x(1), 0.5f * (x(3) + x(4)), kEps);
  EXPECT_NEAR(x(2) - x(1), 1, kEps);
  EXPECT_NEAR(x(0), 0, kEps);
  EXPECT_DOUBLE_EQ(g.valueLow, 0);
  EXPECT_DOUBLE_EQ(g.valueHigh, 5);
  EXPECT_EQ(g.subtreeSize, (std::vector<int>{6, 4, 1, 1, 2, 1}));
}

TEST(TreeGraph, TheDepthLimitGathersDeeperNodesIntoAggregates) {
  const TreeGraph g = layoutTree(smallTree(), wide(1));
  EXPECT_EQ(g.shown, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(g.numAggregates, 1);
  const TreeGlyph& a = g.glyphs[g.aggregateOf[1]];
  EXPECT_TRUE(a.aggregate);
  EXPECT_EQ(a.hidden, 3);  // 3, 4 and 5
  EXPECT_EQ(a.subtrees, 2);
  EXPECT_EQ(a.visits, 2);
  EXPECT_DOUBLE_EQ(a.mean, 3.5);  // of 3 and 4, one visit each
  EXPECT_DOUBLE_EQ(a.best, 4);
  EXPECT_EQ(a.row, 2);
  EXPECT_EQ(g.glyphs[a.parent].node, 1);
  expectAggregatesCountTheHidden(smallTree(), g);
  expectTidy(g);
}

TEST(TreeGraph, TheBestPathAndTheSelectionAreShownWhateverTheWidth) {
  const auto nodes = test::randomSearchTree(5000, 3);
  TreeDetail d;
  d.maxDepth = 1;
  d.width = 4;
  d.best = bestNode(nodes);
  d.selected = 4321;
  ASSERT_GT(nodes[d.best].depth, 3);
  ASSERT_GT(nodes[d.selected].depth, 3);
  const TreeGraph g = layoutTree(nodes, d);
  for (int id : {d.best, d.selected})
    for (int i = id; i >= 0; i = nodes[i].parent) {
      EXPECT_GE(g.glyphOf[i], 0) << "node " << i << " on the path to " << id;
      EXPECT_EQ(g.onBestPath[i] != 0, id == d.best || g.onBestPath[i]);
    }
  for (int i = d.best; i >= 0; i = nodes[i].parent) EXPECT_TRUE(g.onBestPath[i]);
  expectAggregatesCountTheHidden(nodes, g);
  expectTidy(g);
  // Only the paths fit: the rest of every node on them is one aggregate each.
  EXPECT_LE(g.shown.size(),
            static_cast<std::size_t>(nodes[d.best].depth + nodes[d.selected].depth + 2));
}

TEST(TreeGraph, AggregatesCountExactlyTheHiddenNodesAtEveryDetail) {
  const auto nodes = test::randomSearchTree(3000, 9);
  for (float width : {2.f, 10.f, 24.f, 60.f, 300.f, 1e9f})
    for (TreeScope scope : {TreeScope::kToDepth, TreeScope::kAroundSelection})
      for (int depth : {1, 3, 8}) {
        TreeDetail d;
        d.scope = scope;
        d.maxDepth = depth;
        d.width = width;
        d.best = bestNode(nodes);
        d.selected = 2000;
        const TreeGraph g = layoutTree(nodes, d);
        SCOPED_TRACE(testing::Message() << "width " << width << " depth " << depth);
        expectAggregatesCountTheHidden(nodes, g);
        expectTidy(g);
      }
}

TEST(TreeGraph, NodesAreAddedMostVisitedFirstWhileTheyFit) {
  const auto nodes = test::randomSearchTree(2000, 4);
  TreeDetail d;
  d.maxDepth = 100;
  d.width = 20;
  const TreeGraph g = layoutTree(nodes, d);
  // Nothing forced: every row, its glyphs side by side, and the whole drawing fit the width.
  for (int r = 0; r < g.rows; ++r) {
    float row = 0;
    for (int i = g.rowStart[r]; i < g.rowStart[r + 1]; ++i)
      row += 2 * g.glyphs[i].halfWidth + kTreeTidy.siblingGap;
    EXPECT_LE(row, d.width + kEps) << "row " << r;
  }
  EXPECT_LE(g.maxX - g.minX, d.width + kEps);
  EXPECT_GT(g.shown.size(), 5u);
  // A root of 30 children with 1-5 leaves each and visits in a random order: at depth 1 every
  // candidate is a child of the root and each costs the same (one column in row 1, its
  // aggregate of fewer than 10 nodes in row 2), so those shown are the most visited.
  std::vector<planner::TreeNode> fan(1);
  std::mt19937 rng(4);
  std::vector<int> visits(30);
  for (int k = 0; k < 30; ++k) visits[k] = 10 + 3 * k;
  std::shuffle(visits.begin(), visits.end(), rng);
  for (int k = 0; k < 30; ++k) {
    planner::TreeNode c;
    c.id = static_cast<int>(fan.size());
    c.parent = 0;
    c.depth = 1;
    c.visits = visits[k];
    fan.push_back(c);
    for (int j = 0; j <= k % 5; ++j) {
      planner::TreeNode l;
      l.id = static_cast<int>(fan.size());
      l.parent = c.id;
      l.depth = 2;
      l.visits = 1;
      fan.push_back(l);
    }
  }
  d.maxDepth = 1;
  d.width = 12;
  const TreeGraph one = layoutTree(fan, d);
  int leastShown = 1 << 30, mostHidden = -1, shown = 0;
  for (const planner::TreeNode& t : fan) {
    if (t.parent != 0) continue;
    if (one.glyphOf[t.id] >= 0) {
      leastShown = std::min(leastShown, t.visits);
      ++shown;
    } else {
      mostHidden = std::max(mostHidden, t.visits);
    }
  }
  EXPECT_GT(shown, 3);
  EXPECT_LT(shown, 30) << "the width must hide some";
  EXPECT_GT(leastShown, mostHidden);
  expectAggregatesCountTheHidden(fan, one);
  // And with the width of a whole tree and no depth limit, every node shows.
  EXPECT_EQ(layoutTree(nodes, wide()).shown.size(), nodes.size());
}

TEST(TreeGraph, ExpandedShowsEveryChildAndCollapsedNone) {
  const auto nodes = test::randomSearchTree(2000, 6);
  std::set<int> expanded{0}, collapsed;
  TreeDetail d;
  d.width = 2;
  d.expanded = &expanded;
  d.best = bestNode(nodes);
  TreeGraph g = layoutTree(nodes, d);
  for (const planner::TreeNode& t : nodes) {
    if (t.parent != 0) continue;
    EXPECT_GE(g.glyphOf[t.id], 0) << t.id;
  }
  EXPECT_EQ(g.aggregateOf[0], -1);
  // An expanded node anywhere shows, with its path and every child, whatever the width.
  int deepExpanded = -1;
  for (const planner::TreeNode& t : nodes)
    if (t.depth == 4 && t.children >= 2) deepExpanded = t.id;
  ASSERT_GE(deepExpanded, 0);
  expanded = {deepExpanded};
  g = layoutTree(nodes, d);
  for (int i = deepExpanded; i >= 0; i = nodes[i].parent) EXPECT_GE(g.glyphOf[i], 0) << i;
  for (const planner::TreeNode& t : nodes) {
    if (t.parent != deepExpanded) continue;
    EXPECT_GE(g.glyphOf[t.id], 0) << t.id;
  }
  EXPECT_EQ(g.aggregateOf[deepExpanded], -1);
  expectAggregatesCountTheHidden(nodes, g);
  expanded = {0};
  // Collapsed wins over the best path and over expanded.
  collapsed = {0};
  d.collapsed = &collapsed;
  g = layoutTree(nodes, d);
  EXPECT_EQ(g.shown, std::vector<int>{0});
  ASSERT_EQ(g.numAggregates, 1);
  EXPECT_EQ(g.glyphs[g.aggregateOf[0]].hidden, 1999);
  EXPECT_EQ(g.glyphs[g.aggregateOf[0]].subtrees, nodes[0].children);
  // A collapsed node deeper down hides only its own subtree.
  const int deep = nodes[d.best].parent;
  collapsed = {deep};
  g = layoutTree(nodes, d);
  EXPECT_GE(g.glyphOf[deep], 0);
  EXPECT_LT(g.glyphOf[d.best], 0);
  EXPECT_EQ(g.glyphs[g.aggregateOf[deep]].hidden, g.subtreeSize[deep] - 1);
  expectAggregatesCountTheHidden(nodes, g);
}

TEST(TreeGraph, AroundSelectionShowsThePathsSiblingsAndTheSubtree) {
  // Selected 4: the path 0-1-4, the children of its ancestors (2, 3), its subtree (5).
  TreeDetail d = wide(1);
  d.scope = TreeScope::kAroundSelection;
  d.selected = 4;
  EXPECT_EQ(layoutTree(smallTree(), d).shown, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  // Selected 1, one level below it: 5 (two below) is gathered.
  d.selected = 1;
  TreeGraph near = layoutTree(smallTree(), d);
  EXPECT_EQ(near.shown, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(near.glyphs[near.aggregateOf[4]].hidden, 1);
  // Selected 2: 1 is its root's child, 1's subtree is not shown.
  d.selected = 2;
  d.maxDepth = 3;
  EXPECT_EQ(layoutTree(smallTree(), d).shown, (std::vector<int>{0, 1, 2}));
}

TEST(TreeGraph, TheSameInputGivesTheSameLayout) {
  const auto nodes = test::randomSearchTree(4000, 8);
  TreeDetail d;
  d.width = 40;
  d.best = bestNode(nodes);
  d.selected = 3999;
  const TreeGraph a = layoutTree(nodes, d);
  TreeGraph b;
  layoutTree(test::randomSearchTree(10, 1), d, &b);  // reused memory from another tree
  layoutTree(nodes, d, &b);
  ASSERT_EQ(a.glyphs.size(), b.glyphs.size());
  for (std::size_t i = 0; i < a.glyphs.size(); ++i) {
    EXPECT_EQ(a.glyphs[i].node, b.glyphs[i].node);
    EXPECT_EQ(a.glyphs[i].x, b.glyphs[i].x);
  }
  EXPECT_EQ(a.shown, b.shown);
}

TEST(TreeGraph, AHundredThousandNodesLayOut) {
  const auto nodes = test::randomSearchTree(100000, 1);
  TreeDetail d;
  d.width = 20;
  d.best = bestNode(nodes);
  d.selected = 99999;
  TreeGraph g;
  layoutTree(nodes, d, &g);
  expectAggregatesCountTheHidden(nodes, g);
  // Everything at once: 100,000 glyphs in their rows.
  layoutTree(nodes, wide(), &g);
  EXPECT_EQ(g.shown.size(), nodes.size());
  EXPECT_EQ(g.numAggregates, 0);
  expectTidy(g);
  int deepest = 0;
  for (const planner::TreeNode& t : nodes) deepest = std::max(deepest, t.depth);
  EXPECT_EQ(g.rows, deepest + 1);
}

TEST(TreeGraph, TheBestNodeIsWhereTheBestValueCameFrom) {
  auto nodes = smallTree();
  nodes[3].best = 9;  // backed up: 1 and 0 share it
  nodes[1].best = nodes[0].best = 9;
  EXPECT_EQ(bestNode(nodes), 3);
  nodes[3].visits = 0;
  EXPECT_EQ(bestNode(nodes), 1);  // the deepest visited node with 9
  EXPECT_EQ(bestNode({}), -1);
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

TEST(TreeGraph, CountsFitInFourCharacters) {
  char s[16];
  const std::pair<int, const char*> cases[] = {
      {7, "7"},      {999, "999"},     {1000, "1.0k"},   {1234, "1.2k"},   {9949, "9.9k"},
      {9950, "10k"}, {123456, "123k"}, {999499, "999k"}, {1234567, "1.2M"}};
  for (const auto& [n, text] : cases) {
    compactCount(n, s, sizeof s);
    EXPECT_STREQ(s, text) << n;
  }
}

// --- The view ---------------------------------------------------------------------------------

// Every glyph's disc or box inside [0, w] x [0, h].
void expectInside(const TreeGraph& g, const TreeView& v, float w, float h) {
  const float r = treeNodeRadius(v);
  for (const TreeGlyph& gl : g.glyphs) {
    const float x = v.px(gl.x), y = v.py(gl.row);
    const float hx = gl.aggregate ? gl.halfWidth * v.column() : r + 4;  // + the selection ring
    ASSERT_GE(x - hx, -kEps);
    ASSERT_LE(x + hx, w + kEps);
    ASSERT_GE(y - r - 4, -kEps);
    ASSERT_LE(y + r + 4, h + kEps);
  }
}

TEST(TreeView, FitFramesEveryGlyphInTheWholePanel) {
  const auto nodes = test::randomSearchTree(20000, 2);
  for (float width : {4.f, 20.f, 200.f, 1e9f}) {
    TreeDetail d;
    d.width = width;
    d.maxDepth = 12;
    d.best = bestNode(nodes);
    const TreeGraph g = layoutTree(nodes, d);
    for (const auto& [w, h] : {std::pair{368.f, 300.f}, {1280.f, 650.f}, {200.f, 120.f}}) {
      const TreeView v = fitTreeView(g, w, h);
      SCOPED_TRACE(testing::Message() << "width " << width << ", panel " << w << "x" << h);
      expectInside(g, v, w, h);
      // The whole panel: the tree spans it across, or Fit stopped at its largest zoom; and down.
      const float across = (g.maxX - g.minX) * v.column();
      EXPECT_TRUE(std::abs(across - (w - 2 * kTreeSideMargin)) < 0.5f ||
                  v.zoomX == kTreeMaxFitZoom);
      const float down = (g.rows - 1) * v.pitch();
      EXPECT_TRUE(std::abs(down - (h - kTreeTopMargin - kTreeBottomMargin)) < 0.5f ||
                  v.zoomY == kTreeMaxFitZoom);
      EXPECT_EQ(clampTreeView(g, v, w, h).panX, v.panX);  // Fit is inside the bounds
    }
  }
  // A tree of one node sits in the middle.
  const TreeGraph one = layoutTree(test::randomSearchTree(1, 1), wide());
  const TreeView v = fitTreeView(one, 300, 200);
  EXPECT_NEAR(v.px(0), 150, kEps);
  expectInside(one, v, 300, 200);
}

TEST(TreeView, APanFarAwayIsClampedBackToTheTree) {
  const auto nodes = test::randomSearchTree(5000, 12);
  TreeDetail d;
  d.width = 30;
  d.best = bestNode(nodes);
  const TreeGraph g = layoutTree(nodes, d);
  const float w = 368, h = 300;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> far(-1e5f, 1e5f), zoom(0.3f, 8.f);
  for (int trial = 0; trial < 500; ++trial) {
    TreeView v = fitTreeView(g, w, h);
    v.zoomX *= zoom(rng);
    v.zoomY *= zoom(rng);
    v.panX = trial % 2 ? far(rng) : v.panX + far(rng) * 1e-3f * w;  // far off, or an empty corner
    v.panY = trial % 3 ? far(rng) : v.panY + far(rng) * 1e-3f * h;
    const TreeView c = clampTreeView(g, v, w, h);
    int inside = 0;
    for (const TreeGlyph& gl : g.glyphs) {
      const float x = c.px(gl.x), y = c.py(gl.row);
      if (x >= 24 - kEps && x <= w - 24 + kEps && y >= 24 - kEps && y <= h - 24 + kEps) ++inside;
    }
    ASSERT_GT(inside, 0) << "trial " << trial;
    const TreeView again = clampTreeView(g, c, w, h);  // a view in bounds stays put
    EXPECT_EQ(again.panX, c.panX);
    EXPECT_EQ(again.panY, c.panY);
  }
}

TEST(TreeView, ZoomStaysWithinBoundsAndKeepsThePointUnderTheMouse) {
  const auto nodes = test::randomSearchTree(3000, 5);
  TreeDetail d;
  d.width = 30;
  const TreeGraph g = layoutTree(nodes, d);
  const float w = 368, h = 300;
  const TreeView fit = fitTreeView(g, w, h);
  const TreeView out = zoomTreeView(g, fit, 1e-3f, 100, 100, w, h);
  EXPECT_FLOAT_EQ(out.zoomX, 0.5f * fit.zoomX);
  EXPECT_FLOAT_EQ(out.zoomY, 0.5f * fit.zoomY);
  const TreeView in = zoomTreeView(g, fit, 1e3f, w / 2, h / 2, w, h);
  EXPECT_FLOAT_EQ(in.zoomX, std::max(kTreeMaxZoom, fit.zoomX));
  // A small step about the root keeps the root where it was.
  const float rx = fit.px(0), ry = fit.py(0);
  const TreeView step = zoomTreeView(g, fit, 1.15f, rx, ry, w, h);
  EXPECT_NEAR(step.px(0), rx, 0.01f);
  EXPECT_NEAR(step.py(0), ry, 0.01f);
  EXPECT_NEAR(step.zoomX, 1.15f * fit.zoomX, 1e-5f);
}

TEST(TreeView, AFrameDrawsExactlyTheGlyphsAndEdgesInThePanel) {
  const auto nodes = test::randomSearchTree(20000, 13);
  const TreeGraph g = layoutTree(nodes, wide(8));
  const float w = 368, h = 300, pad = 10;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<int> glyphs, edges;
  for (int trial = 0; trial < 50; ++trial) {
    TreeView v = fitTreeView(g, w, h);
    v.zoomX = 0.4f + 2 * u(rng);  // columns of 10 to 62 pixels
    v.zoomY *= 1 + 3 * u(rng);
    v.panX = w / 2 - (g.minX + (g.maxX - g.minX) * u(rng)) * v.column();
    v.panY = h / 2 - g.rows * u(rng) * v.pitch();
    visibleGlyphs(g, v, w, h, pad, &glyphs, &edges);
    const float reach = pad + kTreeAggregateHalfWidth * v.column();
    std::vector<int> wantGlyphs, wantEdges;
    for (int i = 0; i < static_cast<int>(g.glyphs.size()); ++i) {
      const TreeGlyph& gl = g.glyphs[i];
      const float x = v.px(gl.x), y = v.py(gl.row);
      if (x >= -reach && x <= w + reach && y >= -pad && y <= h + pad) wantGlyphs.push_back(i);
      if (gl.parent < 0) continue;
      const float px = v.px(g.glyphs[gl.parent].x), py = v.py(gl.row - 1);
      if (std::max(x, px) >= -reach && std::min(x, px) <= w + reach && y >= -pad && py <= h + pad)
        wantEdges.push_back(i);
    }
    // The binary searches may take a glyph on the border either way (rounding); no more.
    auto near = [](const std::vector<int>& a, const std::vector<int>& b) {
      std::vector<int> diff;
      std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(),
                                    std::back_inserter(diff));
      return diff.size() <= 2;
    };
    std::sort(glyphs.begin(), glyphs.end());
    std::sort(edges.begin(), edges.end());
    EXPECT_TRUE(near(glyphs, wantGlyphs)) << glyphs.size() << " vs " << wantGlyphs.size();
    EXPECT_TRUE(near(edges, wantEdges)) << edges.size() << " vs " << wantEdges.size();
    // At most a panel's width of columns per row (and the aggregates reaching in).
    EXPECT_LE(glyphs.size(), static_cast<std::size_t>((w / 10 + 6) * g.rows));
  }
}

TEST(TreeView, TheTooltipKeepsOffTheTreeOrAtLeastTheNodeAndItsNeighbours) {
  std::mt19937 rng(2);
  const float w = 330, h = 150, reachX = 30, reachY = 30;
  const ItemRect display{0, 0, 1280, 720};
  auto inside = [&](const std::array<float, 2>& p) {
    return p[0] >= 0 && p[1] >= 0 && p[0] + w <= 1280 && p[1] + h <= 720;
  };
  // The workbench at 1280x720: the tree's canvas at the right. The tooltip is left of it, at
  // the node's height.
  const ItemRect panel{904, 70, 1272, 370};
  std::uniform_real_distribution<float> ux(panel.x0, panel.x1), uy(panel.y0, panel.y1);
  for (int trial = 0; trial < 1000; ++trial) {
    const float nx = ux(rng), ny = uy(rng);
    const auto p = tooltipPosition(nx, ny, reachX, reachY, w, h, panel, display);
    ASSERT_TRUE(inside(p));
    ASSERT_LE(p[0] + w, panel.x0) << "covers the canvas";
    EXPECT_NEAR(p[1], std::clamp(ny - 0.5f * h, 0.f, 720 - h), 1e-3f);
  }
  // The tree alone fills the display: beside the node's neighbours, never over them.
  for (int trial = 0; trial < 1000; ++trial) {
    const float nx = 1280 * (rng() % 1000) / 1000.f, ny = 720 * (rng() % 1000) / 1000.f;
    const auto p = tooltipPosition(nx, ny, reachX, reachY, w, h, display, display);
    ASSERT_TRUE(inside(p));
    const bool apart = p[0] >= nx + reachX || p[0] + w <= nx - reachX || p[1] >= ny + reachY ||
                       p[1] + h <= ny - reachY;
    ASSERT_TRUE(apart) << nx << ", " << ny;
  }
  // Room below: right below the neighbours, centred on the node; none below: above.
  const auto below = tooltipPosition(600, 100, reachX, reachY, w, h, display, display);
  EXPECT_FLOAT_EQ(below[0], 600 - w / 2);
  EXPECT_FLOAT_EQ(below[1], 100 + reachY + 6);
  const auto above = tooltipPosition(600, 700, reachX, reachY, w, h, display, display);
  EXPECT_FLOAT_EQ(above[1], 700 - reachY - 6 - h);
}

}  // namespace
}  // namespace lgp::ui

namespace lgp::ui {
namespace {

// The list view's sort: by a column either way, stable (ties keep the tree's order), unvisited
// nodes last for mean and best in both directions; the tree column is the depth-first order.
TEST(TreeListSort, ByAColumnStablyWithTheUnvisitedLast) {
  std::vector<planner::TreeNode> n(5);
  const int visits[] = {10, 4, 0, 4, 2};
  const double mean[] = {1.0, 3.0, 0.0, 2.0, 3.0};
  for (int i = 0; i < 5; ++i) {
    n[i].id = i;
    n[i].visits = visits[i];
    n[i].mean = mean[i];
    n[i].best = mean[i] + 1;
  }
  const std::vector<int> tree{0, 3, 1, 4, 2};  // a depth-first order
  EXPECT_EQ(sortedNodeOrder(n, tree, TreeListColumn::kTree, true), tree);
  EXPECT_EQ(sortedNodeOrder(n, tree, TreeListColumn::kId, true), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(sortedNodeOrder(n, tree, TreeListColumn::kVisits, false),
            (std::vector<int>{0, 3, 1, 4, 2}));  // 3 before 1: the tree's order on a tie
  EXPECT_EQ(sortedNodeOrder(n, tree, TreeListColumn::kMean, false),
            (std::vector<int>{1, 4, 3, 0, 2}));  // node 2 unvisited: last
  EXPECT_EQ(sortedNodeOrder(n, tree, TreeListColumn::kBest, true),
            (std::vector<int>{0, 3, 1, 4, 2}));  // ascending, node 2 still last
}

}  // namespace
}  // namespace lgp::ui

namespace lgp::ui {
namespace {

// The node tooltip's selection lines (issue 23 item 11): the UCT terms as the search computes
// them, hand-checked, the rank among the open siblings, the one chosen next, the widening and
// the missing prior said as such.
TEST(SelectionLines, UctTermsRankAndWidening) {
  planner::Snapshot s;
  s.options.mode = search::Mode::kGuided;
  s.options.exploration = 1.0;
  s.options.widening = 0.5;
  s.counters.valueMin = 0.0;
  s.counters.valueMax = 10.0;
  auto node = [&](int id, int parent, int visits, double mean) {
    planner::TreeNode n;
    n.id = id;
    n.parent = parent;
    n.visits = visits;
    n.mean = mean;
    s.nodes.push_back(n);
  };
  node(0, -1, 16, 5.0);
  node(1, 0, 10, 8.0);  // value 0.8, exploration sqrt(ln 16 / 10) = 0.5266: 1.3266
  node(2, 0, 4, 6.0);   // value 0.6, exploration sqrt(ln 16 / 4) = 0.8326: 1.4326, the best
  node(3, 0, 2, 2.0);   // value 0.2, exploration sqrt(ln 16 / 2) = 1.1774: 1.3774
  s.nodes[0].children = 3;
  s.nodes[0].untried = 2;
  const search::UctTerms u = search::uctTerms(8.0 * 10, 10, 0, 16, 0, 0.0, 10.0, 1.0);
  EXPECT_NEAR(u.exploitation, 0.8, 1e-12);
  EXPECT_NEAR(u.exploration, std::sqrt(std::log(16.0) / 10), 1e-12);
  const std::vector<std::string> one = selectionLines(s, 1);
  ASSERT_GE(one.size(), 4u);
  EXPECT_NE(one[0].find("UCT 1.327 = value 0.8 + exploration 0.5266 (c = 1)"), std::string::npos)
      << one[0];
  EXPECT_NE(one[2].find("rank 3 of 3 open children of node 0; next: node 2"), std::string::npos)
      << one[2];
  // 1 + 0.5 sqrt(16) = 3: three children at most, no more growth now.
  EXPECT_NE(one[3].find("has 3 children, 3 allowed now"), std::string::npos) << one[3];
  EXPECT_NE(one.back().find("prior: none"), std::string::npos);
  EXPECT_NE(selectionLines(s, 2)[2].find("rank 1 of 3 open children of node 0: chosen next"),
            std::string::npos);
  // Exhausted: skipped, and the others rank without it.
  s.nodes[2].exhausted = true;
  EXPECT_NE(selectionLines(s, 2)[2].find("exhausted"), std::string::npos);
  EXPECT_NE(selectionLines(s, 3)[2].find("chosen next"), std::string::npos);
  // Never visited: +inf, first.
  node(4, 0, 0, 0.0);
  EXPECT_NE(selectionLines(s, 4)[0].find("UCT +inf"), std::string::npos);
  EXPECT_NE(selectionLines(s, 1)[2].find("next: node 4"), std::string::npos);
  // The root has no selection above it; random mode selects nothing.
  EXPECT_TRUE(selectionLines(s, 0).empty());
  s.options.mode = search::Mode::kRandom;
  ASSERT_EQ(selectionLines(s, 1).size(), 1u);
  EXPECT_NE(selectionLines(s, 1)[0].find("random mode"), std::string::npos);
}

}  // namespace
}  // namespace lgp::ui
