#include "lgp/levels/bound.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <vector>

#include "lgp/levels/reach.hpp"

namespace lgp::levels {

RewardBound rewardBound(const scene::Scene& scene) {
  RewardBound b;
  // The robot's reach: pieces whose top (where the end effector takes them) lies outside it
  // where they stand are not counted, and a column's top may not rise above its highest point.
  const Reach reach = reachOf(scene);
  const bool bounded = reach.bounded && !scene.tables.empty();
  if (bounded) b.heightBudget = reach.upper.z() + reach.radius - scene.buildSite().topZ();
  double cupHeight = 0;
  std::vector<double> pillarHeights, blockHeights, boardHeights;  // tallest first, below
  for (const scene::Object& o : scene.objects) {
    if (bounded && reach.excess(o.pose.pos + Vec3(0, 0, o.height() / 2)) > 1e-9) {
      ++b.unreachable;
      continue;
    }
    switch (o.kind) {
      case scene::ObjectKind::kCylinder:
        pillarHeights.push_back(o.height());
        break;
      case scene::ObjectKind::kBlock:
        pillarHeights.push_back(o.height());
        blockHeights.push_back(o.height());
        break;
      case scene::ObjectKind::kBoard:
        boardHeights.push_back(o.height());
        break;
      case scene::ObjectKind::kCup:
        b.cup = true;
        cupHeight = o.height();
        break;
    }
  }
  b.pillars = static_cast<int>(pillarHeights.size());
  b.blocks = static_cast<int>(blockHeights.size());
  b.boards = static_cast<int>(boardHeights.size());
  for (auto* v : {&pillarHeights, &blockHeights, &boardHeights})
    std::sort(v->begin(), v->end(), std::greater<>());

  // A column of L pieces alternates pillar (odd positions from the table) and board (even).
  // Its lowest height takes the shortest pillars and the thinnest boards; its top (with the cup
  // on it, the cup's top) must stay within the height budget.
  auto lowest = [&](int len) {
    double h = 0;
    const int p = (len + 1) / 2, q = len / 2;
    for (int i = 0; i < p; ++i) h += pillarHeights[pillarHeights.size() - 1 - i];
    for (int i = 0; i < q; ++i) h += boardHeights[boardHeights.size() - 1 - i];
    return h;
  };
  const int all = std::min(b.pillars, b.boards) * 2 + (b.pillars > b.boards ? 1 : 0);
  // The deepest column (the cup on it where it finds a seat) whose top
  // stays within `budget`.
  auto deepest = [&](double budget) {
    auto fits = [&](int len, double above) { return lowest(len) + above <= budget + 1e-9; };
    int longest = all;
    while (longest > 0 && !fits(longest, 0)) --longest;
    int d = longest;
    if (b.cup) {
      // The cup goes on the column's top board (L even) or top block (L odd, a block on top).
      for (int len = longest; len >= 1; --len) {
        if ((len % 2 == 0 || b.blocks > 0) && fits(len, cupHeight)) {
          d = std::max(d, len + 1);
          break;
        }
      }
    }
    return d;
  };
  b.depth = deepest(b.heightBudget);
  b.piecesDepth = deepest(std::numeric_limits<double>::infinity());

  // The cup's highest seat: k pillars under k boards, or k pillars, the top one a block, under
  // k - 1 boards; the tallest pieces of each kind.
  std::vector<double> pillarSum(pillarHeights.size() + 1, 0.0), boardSum(boardHeights.size() + 1);
  for (size_t i = 0; i < pillarHeights.size(); ++i)
    pillarSum[i + 1] = pillarSum[i] + pillarHeights[i];
  for (size_t i = 0; i < boardHeights.size(); ++i) boardSum[i + 1] = boardSum[i] + boardHeights[i];
  if (b.cup) {
    for (int k = 1; k <= b.pillars; ++k) {
      if (k <= b.boards) b.height = std::max(b.height, pillarSum[k] + boardSum[k]);
      if (b.blocks > 0 && k - 1 <= b.boards) {
        // The k tallest pillars hold a block when the k-th tallest is no taller than the
        // tallest block; otherwise the tallest block replaces the k-th pillar.
        const double pillars = pillarHeights[k - 1] <= blockHeights[0]
                                   ? pillarSum[k]
                                   : pillarSum[k - 1] + blockHeights[0];
        b.height = std::max(b.height, pillars + boardSum[k - 1]);
      }
    }
  }

  // The seat under the height budget, the cup's top within it (an outer bound: the pieces'
  // sums need not meet it exactly).
  if (b.cup) b.height = std::clamp(b.heightBudget - cupHeight, 0.0, b.height);

  const scene::Objective& o = scene.objective;
  if (o.type == scene::ObjectiveType::kCupHeight) {
    b.reward = o.heightReward * b.height;
  } else {
    b.reward = o.depthReward * b.depth +
               o.supportReward * (b.pillars + 4.0 * b.boards + (b.cup ? 1.0 : 0.0));
  }
  return b;
}

}  // namespace lgp::levels
