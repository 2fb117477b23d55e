// Candidates: the top-K end configurations as rendered thumbnails with their scores, side by
// side, with the level badges (L1 L2 L3). Click shows one in the viewport (and selects its tree
// node); "ghost" overlays a second, whose motion plays in sync; "refine" runs levels 2 and 3 for
// one the refinement did not take.
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "badge_draw.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {

void candidatesPanel(const PanelContext& c, UiState& ui) {
  if (!ImGui::Begin("Candidates", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground |
                        ImGuiWindowFlags_HorizontalScrollbar)) {
    ImGui::End();
    return;
  }
  const std::vector<planner::CandidateView>& cands = c.snapshot.candidates;
  if (cands.empty()) {
    textDisabledWrapped("No candidates yet: run or step the search.");
    ImGui::End();
    return;
  }
  // Thumbnails fill the strip's height less three text lines; rendered at that size from the
  // next frame on.
  const float textH = 3 * ImGui::GetTextLineHeightWithSpacing() + 10;
  ui.thumbnailSize = static_cast<int>(std::clamp(
      ImGui::GetContentRegionAvail().y - textH - ImGui::GetStyle().ScrollbarSize, 48.f, 256.f));
  const float side = static_cast<float>(ui.thumbnailSize);
  for (int i = 0; i < static_cast<int>(cands.size()); ++i) {
    const search::Candidate& cand = cands[i].candidate;
    const search::Level1Result& e = cand.levels.level1;
    ImGui::PushID(i);
    if (i > 0) ImGui::SameLine();
    ImGui::BeginGroup();
    const bool shown = ui.selectedCandidate == i;
    const bool ghost = ui.ghostCandidate == i;
    const ImVec4 border = shown   ? ImVec4(1, 1, 1, 1)
                          : ghost ? ImVec4(0.5f, 0.8f, 1, 1)
                                  : ImVec4(0.3f, 0.3f, 0.35f, 1);
    ImGui::PushStyleColor(ImGuiCol_Button, border);
    ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(2, 2));
    const unsigned tex =
        i < static_cast<int>(ui.thumbnailTextures.size()) ? ui.thumbnailTextures[i] : 0;
    bool clicked = false;
    if (tex != 0) {
      // GL textures are bottom row first: flip v.
      clicked = ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(tex)),
                                   ImVec2(side, side), ImVec2(0, 1), ImVec2(1, 0));
    } else {
      clicked = ImGui::Button("...", ImVec2(side + 4, side + 4));
    }
    ui.recordItem("candidate." + std::to_string(i));
    {
      // The level badges in the thumbnail's top right corner, on a dark backdrop, so the strip
      // keeps its width.
      const ImVec2 hi = ImGui::GetItemRectMax(), lo = ImGui::GetItemRectMin();
      const float size = 7, gap = 3, pad = 3;
      const float w = 3 * size + 2 * gap;
      const ImVec2 a(hi.x - w - 2 * pad - 3, lo.y + 3), b(hi.x - 3, lo.y + 3 + size + 2 * pad);
      ImDrawList* dl = ImGui::GetWindowDrawList();
      dl->AddRectFilled(a, b, IM_COL32(20, 20, 24, 200), 3);
      drawLevelBadges(dl, ImVec2(a.x + pad, a.y + pad), size, gap, candidateLevelStatuses(cand),
                      true);
    }
    ImGui::PopStyleVar();
    ImGui::PopStyleColor();
    if (clicked) {
      ui.selectedCandidate = i;
      ui.candidateChosen = true;
      if (cand.node >= 0) ui.selectedNode = cand.node;
      if (ui.ghostCandidate == i) ui.ghostCandidate = -1;
    }
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::Text("candidate #%d: r - f = %.4g, %d tower levels, %.3f m high, %zu actions", i + 1,
                  e.score, e.depth, e.height, cand.actionTexts.size());
      ImGui::Text("f = %.3g (cost of the end configuration)%s", e.cost,
                  e.feasible() ? "" : ", infeasible");
      for (std::size_t k = 0; k < cand.actionTexts.size(); ++k)
        ImGui::Text("%2zu. %s", k + 1, cand.actionTexts[k].c_str());
      if (cand.actionTexts.empty()) ImGui::TextUnformatted("(no action)");
      const LevelStatuses st = candidateLevelStatuses(cand);
      for (int l = 0; l < search::kNumLevels; ++l) {
        const search::LevelResult& r = cand.levels.at(l + 1);
        ImGui::TextDisabled("level %d: %s%s%s", l + 1, search::levelStatusName(st[l]),
                            r.reason.empty() ? "" : ": ", r.reason.c_str());
      }
      if (cand.refuted())
        ImGui::TextDisabled("refuted: the search went on without it (ranked after the others)");
      // The near-miss repairs tried, with their outcomes (docs/search.md).
      for (const std::string& line : cand.repairs) ImGui::TextDisabled("repair: %s", line.c_str());
      ImGui::EndTooltip();
    }
    // Two short lines so the labels stay within the thumbnail's width.
    ImGui::TextColored(e.feasible() ? ImVec4(0.9f, 0.9f, 0.9f, 1) : ImVec4(1, 0.45f, 0.45f, 1),
                       "#%d %.4g%s", i + 1, e.score, e.feasible() ? "" : " inf");
    ImGui::TextDisabled("%d lv, f %.0e", e.depth, e.cost);
    bool g = ghost;
    if (ImGui::Checkbox("ghost", &g)) ui.ghostCandidate = g ? i : -1;
    ui.recordItem("ghost." + std::to_string(i));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("overlay #%d translucent; its motion plays in sync with the shown one's",
                        i + 1);
    // Levels 2 and 3 on demand for one the refinement did not take.
    if (e.feasible() && cand.levels.level2.status == search::LevelStatus::kNotRequested) {
      ImGui::SameLine();
      if (ImGui::SmallButton("refine")) ui.request(Command::Kind::kRefine, i);
      ui.recordItem("refine." + std::to_string(i));
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("run levels 2 and 3 for #%d", i + 1);
    }
    ImGui::EndGroup();
    ImGui::PopID();
  }
  ImGui::End();
}

}  // namespace lgp::ui
