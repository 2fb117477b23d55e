// Log: planner messages (state changes, failures) and the workbench's own (loads, exports,
// errors), filterable by text and level; ImGuiListClipper over the matching lines.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "lgp/ui/panels.hpp"
#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {

void UiState::addLog(LogLevel level, std::string text) {
  log.push_back(LogEntry{time, level, std::move(text)});
  while (log.size() > kMaxLog) log.pop_front();
}

void logPanel(const PanelContext&, UiState& ui) {
  if (!ImGui::Begin("Log", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground)) {
    ImGui::End();
    return;
  }
  // The filter takes what the level boxes and "clear" leave of the row (60 - 160 pixels).
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float others = checkboxWidth("info") + checkboxWidth("warn") + checkboxWidth("error") +
                       buttonWidth("clear") + 4 * spacing;
  ImGui::SetNextItemWidth(std::clamp(ImGui::GetContentRegionAvail().x - others, 60.f, 160.f));
  ImGui::InputTextWithHint("##filter", "filter", ui.logFilter, sizeof ui.logFilter);
  ImGui::SameLine();
  ImGui::Checkbox("info", &ui.logShowInfo);
  ImGui::SameLine();
  ImGui::Checkbox("warn", &ui.logShowWarnings);
  ImGui::SameLine();
  ImGui::Checkbox("error", &ui.logShowErrors);
  ImGui::SameLine();
  if (ImGui::SmallButton("clear")) ui.log.clear();

  std::vector<int> shown;
  shown.reserve(ui.log.size());
  for (int i = 0; i < static_cast<int>(ui.log.size()); ++i) {
    const LogEntry& e = ui.log[i];
    const bool level = (e.level == LogLevel::kInfo && ui.logShowInfo) ||
                       (e.level == LogLevel::kWarning && ui.logShowWarnings) ||
                       (e.level == LogLevel::kError && ui.logShowErrors);
    if (level && (ui.logFilter[0] == '\0' || e.text.find(ui.logFilter) != std::string::npos))
      shown.push_back(i);
  }
  ImGui::BeginChild("lines", ImVec2(0, 0), true, ImGuiWindowFlags_HorizontalScrollbar);
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(shown.size()));
  while (clipper.Step()) {
    for (int k = clipper.DisplayStart; k < clipper.DisplayEnd; ++k) {
      const LogEntry& e = ui.log[shown[k]];
      const ImVec4 colour = e.level == LogLevel::kError     ? ImVec4(1, 0.45f, 0.45f, 1)
                            : e.level == LogLevel::kWarning ? ImVec4(1, 0.85f, 0.4f, 1)
                                                            : ImVec4(0.85f, 0.85f, 0.85f, 1);
      ImGui::TextColored(colour, "%7.2f  %s", e.time, e.text.c_str());
      // Long lines scroll sideways; the tooltip has the whole line where it is cut.
      if (ImGui::IsItemHovered() &&
          ImGui::GetItemRectMax().x > ImGui::GetWindowPos().x + ImGui::GetWindowWidth())
        ImGui::SetTooltip("%s", e.text.c_str());
    }
  }
  // Follow new lines while the view is at the bottom.
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace lgp::ui
