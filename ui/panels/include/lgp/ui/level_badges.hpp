#pragma once
// Where levels 1-3 stand for a tree node, as the badges on the tree, the list view and the
// candidate thumbnails show it. Level 1 comes from the node's own statistics (every evaluation
// backed up through it); levels 2 and 3 run on the planner's best candidates only, so a node
// shows the statuses of the candidates whose sequence passes through it. Pure functions of the
// snapshot: the Workbench keeps the map per snapshot version, the panels only draw.

#include <array>
#include <unordered_map>

#include "lgp/planner/snapshot.hpp"

namespace lgp::ui {

/// One status per level (index 0: level 1).
using LevelStatuses = std::array<search::LevelStatus, search::kNumLevels>;

/// The status a node shows when several candidates pass through it: the most hopeful one.
/// Order: feasible, running, pending, infeasible, failed, not requested.
search::LevelStatus strongerStatus(search::LevelStatus a, search::LevelStatus b);

/// For every node on the path from the root to a candidate's node (Candidate::node), the
/// strongest status of each level over the candidates through it. O(candidates x depth).
std::unordered_map<int, LevelStatuses> candidateStatusesByNode(const planner::Snapshot& s);

/// The badges of node `n`: a level whose tree statistics have evaluations is feasible or
/// infeasible by them (level 1 always, today); otherwise the candidates' status through the
/// node (`byNode`, from candidateStatusesByNode), else not requested.
LevelStatuses nodeLevelStatuses(const planner::TreeNode& n,
                                const std::unordered_map<int, LevelStatuses>& byNode);

/// The statuses of one candidate (LevelResults), level 1 first.
LevelStatuses candidateLevelStatuses(const search::Candidate& c);

}  // namespace lgp::ui
