#pragma once
// Drawing the level badges (level_badges.hpp) with ImDrawList: one small mark per level, its
// shape and colour by status, so the states stay apart for colour-blind users too:
//   pending     grey hollow square        running     amber disc
//   feasible    green filled square       infeasible  red triangle (pointing down)
//   failed      magenta cross             not requested: nothing (a faint dot in rows)
// Used by the tree graph, the list view, the candidate thumbnails and the help's legend.

#include <imgui.h>

#include "lgp/ui/level_badges.hpp"

namespace lgp::ui {

/// One badge centred at `c`, `size` pixels across. `slot`: draw a faint dot for kNotRequested
/// (rows and thumbnails keep the three slots visible); the graph leaves it empty.
void drawLevelBadge(ImDrawList* dl, ImVec2 c, float size, search::LevelStatus s, bool slot);

/// The three badges side by side from `topLeft`, `size` pixels each with `gap` between them.
/// Returns the width drawn.
float drawLevelBadges(ImDrawList* dl, ImVec2 topLeft, float size, float gap,
                      const LevelStatuses& statuses, bool slots);

/// The badges as an ImGui item at the cursor (one text line high), with a tooltip naming each
/// level's status when hovered.
void levelBadgesItem(const LevelStatuses& statuses);

/// The legend (help window): every status with its badge.
void levelBadgeLegend();

}  // namespace lgp::ui
