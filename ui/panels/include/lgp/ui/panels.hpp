#pragma once
// The workbench's panels. Each is a function of the latest snapshot and the UI state: it draws
// one ImGui window (Begin ... End, placed by the caller with SetNextWindowPos/Size) and asks for
// changes through UiState::request. Main thread only, inside an ImGui frame.

#include <unordered_map>

#include "lgp/planner/snapshot.hpp"
#include "lgp/ui/level_badges.hpp"
#include "lgp/ui/ui_state.hpp"

namespace lgp::ui {

/// What a panel may read besides the UI state: the snapshot, and the statuses of levels 2 and 3
/// of the candidates through each node (candidateStatusesByNode of that snapshot; the badges
/// take level 1 from the node itself, nodeLevelStatuses).
struct PanelContext {
  const planner::Snapshot& snapshot;
  const std::unordered_map<int, LevelStatuses>& candidateLevels;
};

void controlsPanel(const PanelContext& c, UiState& ui);    // controls.cpp
void treePanel(const PanelContext& c, UiState& ui);        // tree.cpp (graph) + tree_list.cpp
void inspectorPanel(const PanelContext& c, UiState& ui);   // inspector.cpp
void candidatesPanel(const PanelContext& c, UiState& ui);  // candidates.cpp
void viewportPanel(const PanelContext& c, UiState& ui);    // viewport.cpp
void timelinePanel(const PanelContext& c, UiState& ui);    // timeline.cpp
void solverPanel(const PanelContext& c, UiState& ui);      // solver.cpp
void logPanel(const PanelContext& c, UiState& ui);         // log.cpp
void helpWindow(UiState& ui);                              // help.cpp
void exportWindow(UiState& ui);    // controls.cpp: what the last export wrote
void browserWindows(UiState& ui);  // controls.cpp: the scene and export-directory browsers

/// The list view of the tree (inside the tree panel's window), ImGuiListClipper over the nodes
/// in depth-first order.
void treeList(const PanelContext& c, UiState& ui);

/// Why candidate `index` of the snapshot has no clip to play: what its levels 2 and 3 are doing
/// ("Level 2 infeasible: collision at slice 3: ...", "Level 3 running", ...).
std::string motionStatusText(const planner::Snapshot& s, int index);

/// Play / pause ui.clip (P, the play button); playing from the clip's end starts it over.
void togglePlayback(UiState& ui);

/// The keyboard shortcuts (help window and docs/workbench.md list the same).
struct Shortcut {
  const char* keys;
  const char* what;
};
extern const Shortcut kShortcuts[];
extern const int kNumShortcuts;

/// "r - f" of the snapshot's best candidate as text, "-" when there is none.
std::string bestScoreText(const planner::Snapshot& s);

}  // namespace lgp::ui
