// Node inspector: the selected node's action sequence, its symbolic state, the level-1 numbers
// backed up through it, and a re-run of level 1 with every constraint's violation and timings.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "lgp/logic/problem.hpp"
#include "lgp/ui/panels.hpp"

namespace lgp::ui {
namespace {

void inspectionSection(const NodeInspection& in, UiState& ui) {
  if (!in.error.empty()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "re-run failed: %s", in.error.c_str());
    return;
  }
  const levels::EndSpaceResult& r = in.level1.result;
  ImGui::TextWrapped("%s", in.source.c_str());
  if (ImGui::TreeNode("seq", "solved sequence (%zu actions)", in.actions.size())) {
    for (std::size_t i = 0; i < in.actions.size(); ++i)
      ImGui::Text("%2zu. %s", i + 1, in.actions[i].c_str());
    ImGui::TreePop();
  }
  ImGui::Text("r %.4g   f %.4g   r - f %.4g", r.reward, r.cost, r.score);
  ImGui::TextColored(r.feasible ? ImVec4(0.4f, 0.9f, 0.4f, 1) : ImVec4(1, 0.4f, 0.4f, 1), "%s",
                     r.feasible ? "feasible" : "INFEASIBLE");
  ImGui::SameLine();
  ImGui::Text("max eq %.2g, ineq %.2g", r.maxEqViolation, r.maxIneqViolation);
  ImGui::Text("%s, %d Newton iterations",
              std::string(optim::terminationName(r.report.termination)).c_str(),
              r.report.iterations);
  if (ui.showTimings)
    ImGui::Text("build %.3f ms, solve %.3f ms (evaluate %.3f, linear %.3f)",
                in.level1.buildSeconds * 1e3, in.level1.solveSeconds * 1e3,
                r.report.seconds_evaluate * 1e3, r.report.seconds_linear * 1e3);
  ImGui::Checkbox("only violated", &ui.inspectorOnlyViolated);
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersOuter | ImGuiTableFlags_Resizable;
  if (!ImGui::BeginTable("terms", 4, flags,
                         ImVec2(0, std::max(80.f, ImGui::GetContentRegionAvail().y))))
    return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("term", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthFixed, 34);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthFixed, 62);
  ImGui::TableSetupColumn("violation", ImGuiTableColumnFlags_WidthFixed, 62);
  ImGui::TableHeadersRow();
  int row = 0;
  for (const levels::TermReport& t : in.level1.terms) {
    const bool constraint =
        t.info.type == optim::TermType::kEq || t.info.type == optim::TermType::kIneq;
    const bool violated = t.violation > 1e-3;
    if (ui.inspectorOnlyViolated && !violated) continue;
    ImGui::PushID(row++);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(t.label.c_str());
    ImGui::TableSetColumnIndex(1);
    ImGui::TextUnformatted(std::string(optim::termTypeName(t.info.type)).c_str());
    ImGui::TableSetColumnIndex(2);
    ImGui::Text("%.3g", t.value);
    ImGui::TableSetColumnIndex(3);
    if (constraint)
      ImGui::TextColored(violated ? ImVec4(1, 0.4f, 0.4f, 1) : ImVec4(0.6f, 0.6f, 0.6f, 1), "%.2g",
                         t.violation);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace

void inspectorPanel(const PanelContext& c, UiState& ui) {
  if (!ImGui::Begin("Node inspector", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground)) {
    ImGui::End();
    return;
  }
  const planner::Snapshot& s = c.snapshot;
  const int id = ui.selectedNode;
  if (id < 0 || id >= static_cast<int>(s.nodes.size())) {
    ImGui::TextDisabled("Click a node of the search tree (or a candidate) to inspect it.");
    ImGui::End();
    return;
  }
  const planner::TreeNode& t = s.nodes[id];
  if (t.visits > 0)
    ImGui::TextWrapped("node %d, depth %d, visits %d, mean %.4g, best %.4g", t.id, t.depth,
                       t.visits, t.mean, t.best);
  else
    ImGui::TextWrapped("node %d, depth %d, not visited yet", t.id, t.depth);
  const search::LevelStats& l1 = t.levels[0];
  if (l1.evaluations > 0) {
    ImGui::TextWrapped("level 1 best of %d: %s, r %.4g, f %.3g, violation %.2g", l1.evaluations,
                       l1.feasible ? "feasible" : "INFEASIBLE", l1.reward, l1.cost, l1.violation);
    if (ui.showTimings) ImGui::Text("solved in %.3f ms", l1.seconds * 1e3);
  }
  const bool busy = ui.inspectionPending;
  if (busy) ImGui::BeginDisabled();
  if (ImGui::Button(busy ? "Re-running level 1 ..." : "Re-run level 1"))
    ui.request(Command::Kind::kRerunLevel1);
  ui.recordItem("inspector.rerun");
  if (busy) ImGui::EndDisabled();

  if (ImGui::CollapsingHeader("Actions from the root", ImGuiTreeNodeFlags_DefaultOpen)) {
    const std::vector<int> path = pathTo(s, id);
    if (path.size() <= 1) ImGui::TextDisabled("(none: the root)");
    for (std::size_t i = 1; i < path.size(); ++i)
      ImGui::Text("%2zu. %s", i, s.nodes[path[i]].action.c_str());
  }
  if (ImGui::CollapsingHeader("Symbolic state", ImGuiTreeNodeFlags_DefaultOpen) &&
      id < c.nodeStates.size()) {
    const std::vector<std::string> facts =
        logic::facts(c.nodeStates.problem(), c.nodeStates.state(id));
    const float lines = std::min<float>(static_cast<float>(facts.size()), 6.f);
    ImGui::BeginChild("facts", ImVec2(0, lines * ImGui::GetTextLineHeightWithSpacing() + 4), true);
    for (const std::string& f : facts) ImGui::TextUnformatted(f.c_str());
    ImGui::EndChild();
  }
  if (ui.inspection && ui.inspection->node == id) {
    if (ImGui::CollapsingHeader("Level 1 re-run", ImGuiTreeNodeFlags_DefaultOpen))
      inspectionSection(*ui.inspection, ui);
  }
  ImGui::End();
}

}  // namespace lgp::ui
