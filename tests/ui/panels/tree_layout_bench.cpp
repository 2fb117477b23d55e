// Google Benchmark of the tree graph (docs/benchmarks.md, "Tree layout"): the tidy layout alone,
// layoutTree at the level of detail of the 1280x720 tree panel and with every node shown, and a
// frame's culling, on random MCTS-like trees (tests/support/random_tree.hpp: 1-12 successors a
// node, depth up to 40). The TreeGraph is reused from one call to the next, as the panel does.
//
//   build/tests/tree_layout_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "lgp/ui/tidy_layout.hpp"
#include "lgp/ui/tree_graph.hpp"
#include "lgp/ui/tree_view.hpp"
#include "support/random_tree.hpp"

namespace lgp::ui {
namespace {

const std::vector<planner::TreeNode>& tree(int size) {
  static std::map<int, std::unique_ptr<std::vector<planner::TreeNode>>> cache;
  auto& t = cache[size];
  if (!t) t = std::make_unique<std::vector<planner::TreeNode>>(test::randomSearchTree(size, 1));
  return *t;
}

// The panel at 1280x720: 384 px wide, less the margins, at Fit's smallest zoom (tree.cpp).
TreeDetail panelDetail(const std::vector<planner::TreeNode>& nodes) {
  TreeDetail d;
  d.maxDepth = 6;
  d.width = 26;
  d.best = bestNode(nodes);
  d.selected = static_cast<int>(nodes.size()) - 1;
  return d;
}

TreeDetail everything() {
  TreeDetail d;
  d.maxDepth = 1000;
  d.width = 1e9f;
  return d;
}

void BM_TidyLayout(benchmark::State& state) {
  const auto& nodes = tree(static_cast<int>(state.range(0)));
  std::vector<int> parent(nodes.size());
  for (const planner::TreeNode& t : nodes) parent[t.id] = t.parent;
  const std::vector<float> half(nodes.size(), kTreeNodeHalfWidth);
  TidyWorkspace ws;
  std::vector<float> x;
  for (auto _ : state) {
    tidyLayout(parent, half, kTreeTidy, &ws, &x);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_LayoutTreePanel(benchmark::State& state) {
  const auto& nodes = tree(static_cast<int>(state.range(0)));
  const TreeDetail d = panelDetail(nodes);
  TreeGraph g;
  for (auto _ : state) {
    layoutTree(nodes, d, &g);
    benchmark::DoNotOptimize(g.glyphs.data());
  }
  state.counters["glyphs"] = static_cast<double>(g.glyphs.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_LayoutTreeEverything(benchmark::State& state) {
  const auto& nodes = tree(static_cast<int>(state.range(0)));
  TreeGraph g;
  for (auto _ : state) {
    layoutTree(nodes, everything(), &g);
    benchmark::DoNotOptimize(g.glyphs.data());
  }
  state.counters["glyphs"] = static_cast<double>(g.glyphs.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_BestNode(benchmark::State& state) {
  const auto& nodes = tree(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(bestNode(nodes));
}

// What a frame spends finding what to draw with every node shown, zoomed to columns of 20 px
// in a 368x300 canvas centred on the tree.
void BM_VisibleGlyphs(benchmark::State& state) {
  const auto& nodes = tree(static_cast<int>(state.range(0)));
  TreeGraph g;
  layoutTree(nodes, everything(), &g);
  TreeView v = fitTreeView(g, 368, 300);
  v.zoomX = 20 / kTreeColumnPixels;
  v.panX = 184 - 0.5f * (g.minX + g.maxX) * v.column();
  std::vector<int> glyphs, edges;
  for (auto _ : state) {
    visibleGlyphs(g, v, 368, 300, 20, &glyphs, &edges);
    benchmark::DoNotOptimize(glyphs.data());
  }
  state.counters["drawn"] = static_cast<double>(glyphs.size() + edges.size());
}

BENCHMARK(BM_TidyLayout)->Arg(1000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LayoutTreePanel)->Arg(1000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LayoutTreeEverything)
    ->Arg(1000)
    ->Arg(20000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BestNode)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VisibleGlyphs)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lgp::ui

BENCHMARK_MAIN();
