// Help (F1): every shortcut and gesture, the same table docs/workbench.md lists.
#include <imgui.h>

#include <algorithm>

#include "badge_draw.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {

void UiState::recordItem(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  itemRects[name] = ItemRect{a.x, a.y, b.x, b.y};
}

const Shortcut kShortcuts[] = {
    {"Space", "run / pause the search"},
    {"S", "step one iteration"},
    {"Shift+S", "step ten iterations"},
    {"R", "reset the search (new options take full effect)"},
    {"Ctrl+P", "screenshot (PNG) into the export directory"},
    {"Ctrl+E", "export plan JSON, tree JSON, scene file and a screenshot"},
    {"Ctrl+S", "save the session (search, candidates, view) into the export directory"},
    {"Ctrl+O", "open a saved session: its search runs again, its view is restored"},
    {"Ctrl+Q", "quit (a running search is stopped cleanly)"},
    {"F1", "this help"},
    {"Viewport: left drag", "orbit the camera"},
    {"Viewport: right / middle drag", "pan"},
    {"Viewport: wheel", "zoom"},
    {"Home", "reset the camera to the view that fits the scene"},
    {"P", "play / pause the selected candidate's motion (from its end: from the start)"},
    {"Left / Right", "one frame back / forward (held: keeps stepping)"},
    {"[ / ] (Page Up / Page Down)", "previous / next keyframe (a pick or a place)"},
    {"L", "loop the playback"},
    {"T", "trails of the hand and the moved objects"},
    {"F", "the camera follows the hand"},
    {"B", "show / hide the robot"},
    {"M", "closest pairs of the frame (red below the margin, orange within 1 cm of it)"},
    {"Timeline: drag the bar", "scrub; hover a band: its action"},
    {"Viewport: click / double-click", "pick a body / centre the camera on it"},
    {"Tree: drag / wheel", "pan / zoom the graph (it never leaves the panel)"},
    {"Tree: click a node", "select it (inspector, solver)"},
    {"Tree: click a box with a count", "show the nodes it gathers, one by one"},
    {"Tree: double-click a node", "gather its children into one box (again: show them)"},
    {"Tree: Fit / Auto", "frame the whole tree / forget expanded and collapsed nodes"},
    {"Candidates: click / ghost", "show in the viewport / overlay a second one"},
    {"Solver: click / drag a plot", "jump there (Path: frame, Level 1: iteration)"},
    {"Why infeasible: click a row", "flag its bodies red, jump to its slice"},
    {"Inspector: Simulate", "let the end configuration fall, replay it"},
};
const int kNumShortcuts = static_cast<int>(sizeof kShortcuts / sizeof kShortcuts[0]);

void helpWindow(UiState& ui) {
  if (!ui.showHelp) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  // Wide enough for the longest line at 1280x720, and never wider than the display; long lines
  // wrap.
  ImGui::SetNextWindowSize(ImVec2(std::min(680.f, display.x - 20.f), 0), ImGuiCond_Always);
  if (ImGui::Begin("Help", &ui.showHelp, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize)) {
    if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg)) {
      ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, 220);
      ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthStretch);
      for (int i = 0; i < kNumShortcuts; ++i) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(kShortcuts[i].keys);
        ImGui::TableSetColumnIndex(1);
        textWrappedf("%s", kShortcuts[i].what);
      }
      ImGui::EndTable();
    }
    ImGui::Separator();
    levelBadgeLegend();
    ImGui::TextDisabled("Tree nodes: level 1 from the evaluations through the node, levels 2 and");
    ImGui::TextDisabled("3 from the candidates whose sequence passes through it.");
    ImGui::Separator();
    ImGui::TextDisabled("F1 or the close button hides this window.");
  }
  ImGui::End();
}

}  // namespace lgp::ui
