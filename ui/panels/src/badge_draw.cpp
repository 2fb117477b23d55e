#include "badge_draw.hpp"

#include <algorithm>

namespace lgp::ui {

void drawLevelBadge(ImDrawList* dl, ImVec2 c, float size, search::LevelStatus s, bool slot) {
  using S = search::LevelStatus;
  const float h = 0.5f * size;
  const ImVec2 a(c.x - h, c.y - h), b(c.x + h, c.y + h);
  switch (s) {
    case S::kPending:
      dl->AddRect(a, b, IM_COL32(175, 175, 185, 255), 0, 0, 1.2f);
      break;
    case S::kRunning:
      dl->AddCircleFilled(c, h * 1.05f, IM_COL32(250, 190, 50, 255), 10);
      break;
    case S::kFeasible:
      dl->AddRectFilled(a, b, IM_COL32(90, 200, 90, 255));
      break;
    case S::kInfeasible:
      dl->AddTriangleFilled(ImVec2(a.x - 0.5f, a.y), ImVec2(b.x + 0.5f, a.y),
                            ImVec2(c.x, b.y + 0.5f), IM_COL32(230, 70, 70, 255));
      break;
    case S::kFailed: {
      const ImU32 m = IM_COL32(225, 90, 225, 255);
      dl->AddLine(a, b, m, 2.f);
      dl->AddLine(ImVec2(a.x, b.y), ImVec2(b.x, a.y), m, 2.f);
      break;
    }
    case S::kNotRequested:
      if (slot) dl->AddCircleFilled(c, 1.3f, IM_COL32(110, 110, 120, 255), 6);
      break;
  }
}

float drawLevelBadges(ImDrawList* dl, ImVec2 topLeft, float size, float gap,
                      const LevelStatuses& statuses, bool slots) {
  for (int l = 0; l < search::kNumLevels; ++l)
    drawLevelBadge(dl, ImVec2(topLeft.x + l * (size + gap) + 0.5f * size, topLeft.y + 0.5f * size),
                   size, statuses[l], slots);
  return search::kNumLevels * size + (search::kNumLevels - 1) * gap;
}

void levelBadgesItem(const LevelStatuses& statuses) {
  const float line = ImGui::GetTextLineHeight();
  const float size = std::max(6.f, line - 6);
  const float gap = 5;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w =
      drawLevelBadges(ImGui::GetWindowDrawList(), ImVec2(p.x, p.y + 0.5f * (line - size)), size,
                      gap, statuses, true);
  ImGui::Dummy(ImVec2(w, line));
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    for (int l = 0; l < search::kNumLevels; ++l)
      ImGui::Text("level %d: %s", l + 1, search::levelStatusName(statuses[l]));
    ImGui::EndTooltip();
  }
}

void levelBadgeLegend() {
  using S = search::LevelStatus;
  const S all[] = {S::kPending, S::kRunning, S::kFeasible, S::kInfeasible, S::kFailed};
  ImGui::TextUnformatted("Level badges (L1 L2 L3, left to right):");
  const float line = ImGui::GetTextLineHeight();
  for (int i = 0; i < 5; ++i) {
    if (i > 0) ImGui::SameLine(0, 14);
    const ImVec2 p = ImGui::GetCursorScreenPos();
    drawLevelBadge(ImGui::GetWindowDrawList(), ImVec2(p.x + 5, p.y + 0.5f * line), 8, all[i], true);
    ImGui::Dummy(ImVec2(12, line));
    ImGui::SameLine(0, 2);
    ImGui::TextUnformatted(search::levelStatusName(all[i]));
  }
}

}  // namespace lgp::ui
