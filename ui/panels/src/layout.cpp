#include "lgp/ui/layout.hpp"

#include <algorithm>
#include <cmath>

namespace lgp::ui {

bool parsePanelSet(const std::string& name, PanelSet* set) {
  if (name == "all")
    *set = PanelSet::kAll;
  else if (name == "viewport")
    *set = PanelSet::kViewport;
  else if (name == "tree")
    *set = PanelSet::kTree;
  else if (name == "candidates")
    *set = PanelSet::kCandidates;
  else
    return false;
  return true;
}

std::array<Rect, kNumPanels> computeLayout(PanelSet set, float width, float height) {
  std::array<Rect, kNumPanels> r{};
  auto at = [&r](PanelId id) -> Rect& { return r[static_cast<int>(id)]; };
  const Rect all{0, 0, width, height};
  switch (set) {
    case PanelSet::kViewport:
      at(PanelId::kViewport) = all;
      return r;
    case PanelSet::kTree:
      at(PanelId::kTree) = all;
      return r;
    case PanelSet::kCandidates:
      at(PanelId::kCandidates) = all;
      return r;
    case PanelSet::kAll:
      break;
  }
  // Side columns keep a readable width on small displays and do not grow without bound on large
  // ones; the viewport takes what is left.
  const float left = std::clamp(0.22f * width, 240.f, 380.f);
  const float right = std::clamp(0.30f * width, 280.f, 560.f);
  const float middle = std::max(1.f, width - left - right);
  const float controlsH = std::round(0.52f * height);
  at(PanelId::kControls) = {0, 0, left, controlsH};
  at(PanelId::kInspector) = {0, controlsH, left, height - controlsH};
  const float stripH = std::clamp(std::round(0.30f * height), 150.f, 260.f);
  // The timeline: a title, a row of buttons, the scrub bar with its phase bands and a line of
  // text; it does not grow with the display.
  const float timelineH = 104.f;
  const float viewportH = std::max(1.f, height - stripH - timelineH);
  at(PanelId::kViewport) = {left, 0, middle, viewportH};
  at(PanelId::kTimeline) = {left, viewportH, middle, height - stripH - viewportH};
  at(PanelId::kCandidates) = {left, height - stripH, middle, stripH};
  const float treeH = std::round(0.52f * height);
  const float solverH = std::round(0.24f * height);
  at(PanelId::kTree) = {left + middle, 0, right, treeH};
  at(PanelId::kSolver) = {left + middle, treeH, right, solverH};
  at(PanelId::kLog) = {left + middle, treeH + solverH, right, height - treeH - solverH};
  return r;
}

}  // namespace lgp::ui
