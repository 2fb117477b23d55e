#pragma once
// The fixed layout of the panels. Debian's ImGui 1.86 has no docking, so the windows are placed
// from the display size every frame: the same size gives the same layout, which keeps headless
// snapshots reproducible.

#include <array>
#include <string>

namespace lgp::ui {

enum class PanelId {
  kControls,
  kInspector,
  kViewport,
  kCandidates,
  kTree,
  kSolver,
  kLog,
  kTimeline,
  kCount
};
inline constexpr int kNumPanels = static_cast<int>(PanelId::kCount);

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;  // pixels, top-left origin
  bool empty() const { return w <= 0 || h <= 0; }
};

/// Which panels are shown: all of them, or one filling the display (headless --panel).
enum class PanelSet { kAll, kViewport, kTree, kCandidates };
/// "all", "viewport", "tree", "candidates" -> PanelSet; false for another name.
bool parsePanelSet(const std::string& name, PanelSet* set);

/// Window rectangles for a display of width x height pixels; panels not shown get empty rects.
/// All panels: controls and inspector on the left, viewport, timeline strip and candidates strip
/// in the middle, tree, solver and log on the right.
std::array<Rect, kNumPanels> computeLayout(PanelSet set, float width, float height);

}  // namespace lgp::ui
