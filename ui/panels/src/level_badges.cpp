#include "lgp/ui/level_badges.hpp"

#include "lgp/ui/tree_graph.hpp"

namespace lgp::ui {

namespace {
int rank(search::LevelStatus s) {
  using S = search::LevelStatus;
  switch (s) {
    case S::kFeasible:
      return 5;
    case S::kRunning:
      return 4;
    case S::kPending:
      return 3;
    case S::kInfeasible:
      return 2;
    case S::kFailed:
      return 1;
    case S::kNotRequested:
      break;
  }
  return 0;
}
}  // namespace

search::LevelStatus strongerStatus(search::LevelStatus a, search::LevelStatus b) {
  return rank(a) >= rank(b) ? a : b;
}

LevelStatuses candidateLevelStatuses(const search::Candidate& c) {
  return {c.levels.level1.status, c.levels.level2.status, c.levels.level3.status};
}

std::unordered_map<int, LevelStatuses> candidateStatusesByNode(const planner::Snapshot& s) {
  std::unordered_map<int, LevelStatuses> out;
  for (const planner::CandidateView& v : s.candidates) {
    const LevelStatuses c = candidateLevelStatuses(v.candidate);
    for (int id : pathTo(s, v.candidate.node)) {
      auto [it, fresh] = out.try_emplace(id, c);
      if (fresh) continue;
      for (int l = 0; l < search::kNumLevels; ++l)
        it->second[l] = strongerStatus(it->second[l], c[l]);
    }
  }
  return out;
}

LevelStatuses nodeLevelStatuses(const planner::TreeNode& n,
                                const std::unordered_map<int, LevelStatuses>& byNode) {
  using S = search::LevelStatus;
  LevelStatuses out{};
  out.fill(S::kNotRequested);
  const auto it = byNode.find(n.id);
  for (int l = 0; l < search::kNumLevels; ++l) {
    if (n.levels[l].evaluations > 0)
      out[l] = n.levels[l].feasible ? S::kFeasible : S::kInfeasible;
    else if (it != byNode.end())
      out[l] = it->second[l];
  }
  return out;
}

}  // namespace lgp::ui
