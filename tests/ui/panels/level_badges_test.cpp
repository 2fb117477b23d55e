#include "lgp/ui/level_badges.hpp"

#include <gtest/gtest.h>

namespace lgp::ui {
namespace {

using S = search::LevelStatus;

planner::TreeNode node(int id, int parent, int depth) {
  planner::TreeNode n;
  n.id = id;
  n.parent = parent;
  n.depth = depth;
  return n;
}

planner::CandidateView candidate(int node, S l1, S l2, S l3) {
  planner::CandidateView v;
  v.candidate.node = node;
  v.candidate.levels.level1.status = l1;
  v.candidate.levels.level2.status = l2;
  v.candidate.levels.level3.status = l3;
  return v;
}

// root 0 -> 1 -> 2, root 0 -> 3 -> 4; candidate A ends at node 2 (level 2 running, 3 pending),
// candidate B at node 3 (level 2 feasible, level 3 infeasible); node 4 has no candidate.
planner::Snapshot snapshot() {
  planner::Snapshot s;
  s.nodes = {node(0, -1, 0), node(1, 0, 1), node(2, 1, 2), node(3, 0, 1), node(4, 3, 2)};
  s.nodes[2].levels[0].evaluations = 3;  // level 1 from the tree's statistics
  s.nodes[2].levels[0].feasible = true;
  s.nodes[4].levels[0].evaluations = 1;
  s.nodes[4].levels[0].feasible = false;
  s.candidates = {candidate(2, S::kFeasible, S::kRunning, S::kPending),
                  candidate(3, S::kFeasible, S::kFeasible, S::kInfeasible)};
  return s;
}

TEST(LevelBadges, PerNodeFromTheCandidatesThroughIt) {
  const planner::Snapshot s = snapshot();
  const auto byNode = candidateStatusesByNode(s);
  EXPECT_EQ(byNode.size(), 4u);  // 0, 1, 2 (A) and 3 (B, root shared); node 4 none
  auto of = [&](int id) { return nodeLevelStatuses(s.nodes[id], byNode); };
  EXPECT_EQ(of(2), (LevelStatuses{S::kFeasible, S::kRunning, S::kPending}));
  EXPECT_EQ(of(1), (LevelStatuses{S::kFeasible, S::kRunning, S::kPending}));  // A's path
  EXPECT_EQ(of(3), (LevelStatuses{S::kFeasible, S::kFeasible, S::kInfeasible}));
  // The root sees both: the more hopeful status of each level.
  EXPECT_EQ(of(0), (LevelStatuses{S::kFeasible, S::kFeasible, S::kPending}));
  // Node 4: its own level-1 evaluations, no candidate through it.
  EXPECT_EQ(of(4), (LevelStatuses{S::kInfeasible, S::kNotRequested, S::kNotRequested}));
  EXPECT_EQ(candidateLevelStatuses(s.candidates[1].candidate),
            (LevelStatuses{S::kFeasible, S::kFeasible, S::kInfeasible}));
}

TEST(LevelBadges, StatusOrder) {
  EXPECT_EQ(strongerStatus(S::kFeasible, S::kRunning), S::kFeasible);
  EXPECT_EQ(strongerStatus(S::kPending, S::kRunning), S::kRunning);
  EXPECT_EQ(strongerStatus(S::kInfeasible, S::kPending), S::kPending);
  EXPECT_EQ(strongerStatus(S::kFailed, S::kInfeasible), S::kInfeasible);
  EXPECT_EQ(strongerStatus(S::kNotRequested, S::kFailed), S::kFailed);
}

}  // namespace
}  // namespace lgp::ui
