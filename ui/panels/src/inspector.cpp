// Node inspector: the selected node's action sequence (the playing clip's action marked), its
// symbolic state, the level-1 numbers backed up through it and the evaluation that gave them
// (Planner::inspect), a re-run of that evaluation's final state with every constraint's
// violation and timings, "Why infeasible" (the worst terms of every level that
// failed, explain.hpp) and the physics replay of the selected candidate.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "lgp/ui/explain.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/plot.hpp"
#include "lgp/ui/text_fit.hpp"
#include "lgp/ui/tree_graph.hpp"

namespace lgp::ui {
namespace {

const ImVec4 kRed(1, 0.4f, 0.4f, 1), kGreen(0.4f, 0.9f, 0.4f, 1), kAmber(1, 0.75f, 0.3f, 1);
const ImVec4 kPlaying(1, 0.85f, 0.35f, 1);

// The action the playing clip is at (its phase at playback.time), "" when none.
std::string playingAction(const UiState& ui) {
  if (!ui.clip || ui.clip->empty()) return "";
  const int f = frameAtTime(ui.clip->times, ui.playback.time);
  for (const ClipPhase& ph : ui.clip->phases)
    if (f >= ph.first && f <= ph.last) return ph.label;
  return "";
}

// One action of a list, marked when the clip plays it.
// Long actions wrap at spaces under their text, not under the number.
void actionLine(std::size_t number, const std::string& action, const std::string& playing) {
  char head[32];
  std::snprintf(head, sizeof head, "%2zu. ", number);
  const float indent = ImGui::CalcTextSize(head).x;
  if (!playing.empty() && action == playing)
    textWrappedColoured(kPlaying, head + action + "  <", indent);
  else
    textWrapped(head + action, indent);
}

// A tree node's label: the longest of `labels` that fits the row beside its arrow.
bool fittedTreeNode(const char* id, std::initializer_list<std::string> labels) {
  const float room = ImGui::GetContentRegionAvail().x - ImGui::GetTreeNodeToLabelSpacing();
  std::string label = firstThatFits(labels, room);
  if (label.empty()) label = *(labels.end() - 1);
  return ImGui::TreeNode(id, "%s", label.c_str());
}

// "Why infeasible": each failed level's reason, then its worst terms as two-line rows; a click
// selects a row (highlight its bodies, jump the timeline to its slice).
// The rows explain the configuration on display (their bodies are highlighted on it): a
// candidate's levels (with the node's re-run when the node is the candidate's), or a node's
// re-run alone.
void explainSection(const planner::Snapshot& s, UiState& ui) {
  const Display& d = ui.display;
  const int k = d.source == DisplaySource::kCandidate ? d.candidate : -1;
  const planner::CandidateView* cand =
      k >= 0 && k < static_cast<int>(s.candidates.size()) ? &s.candidates[k] : nullptr;
  const NodeInspection* in =
      ui.inspection && ui.inspection->node == ui.selectedNode ? &*ui.inspection : nullptr;
  const Explanation e = explain(cand, in);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  if (cand)
    textWrappedf("candidate #%d (in the viewport)%s", k + 1,
                 in ? " and this node's level-1 re-run" : "");
  else if (in && d.node == in->node)
    textWrappedf("node %d's level-1 re-run (in the viewport)", in->node);
  if (e.levels.empty())
    textWrappedf("%s", cand || in ? "Every level solved so far is feasible."
                                  : "No candidate and no re-run to explain.");
  ImGui::PopStyleColor();
  if (e.levels.empty()) return;
  const float line = ImGui::GetTextLineHeightWithSpacing();
  for (const ExplainLevel& l : e.levels) {
    ImGui::PushID(l.level);
    ImGui::TextColored(
        l.status == search::LevelStatus::kFailed ? ImVec4(0.9f, 0.5f, 0.9f, 1) : kRed,
        "Level %d %s", l.level, search::levelStatusName(l.status));
    textWrappedf("%s", l.reason.c_str());
    if (l.count == 0 && l.level > 1) ImGui::TextDisabled("  (no terms recorded)");
    for (int i = l.first; i < l.first + l.count; ++i) {
      const ExplainRow& r = e.rows[i];
      ImGui::PushID(i);
      const ImVec2 at = ImGui::GetCursorScreenPos();
      const bool selected = ui.playback.violation == i;
      // The two lines are drawn over the selectable, not submitted as items: an overlapping
      // item would make the row need a frame of hover before it takes a click.
      if (ImGui::Selectable("##row", selected, 0,
                            ImVec2(0, 2 * line - ImGui::GetStyle().ItemSpacing.y)))
        selectExplainRow(ui, e.rows, selected ? -1 : i);
      ui.recordItem("explain.row." + std::to_string(i));
      if (ImGui::IsItemHovered() && !r.label.empty()) ImGui::SetTooltip("%s", r.label.c_str());
      // Both lines elided to the row (the tooltip has the term's whole label).
      const float width = ImGui::GetItemRectSize().x;
      char text[256];
      std::snprintf(text, sizeof text, "L%d %s %s%s%s", r.level, r.type.c_str(), r.term.c_str(),
                    r.names.empty() ? "" : ": ", r.names.c_str());
      ImDrawList* dl = ImGui::GetWindowDrawList();
      dl->AddText(at, ImGui::GetColorU32(ImGuiCol_Text), elide(text, width).c_str());
      char where[32] = "end configuration";
      if (r.slice >= 0)
        std::snprintf(where, sizeof where, "%s %d", r.level == 2 ? "keyframe" : "slice", r.slice);
      std::snprintf(text, sizeof text, "   %s: %s vs %s", where, r.valueText.c_str(),
                    r.toleranceText.c_str());
      dl->AddText(ImVec2(at.x, at.y + line),
                  ImGui::ColorConvertFloat4ToU32(selected ? kAmber : ImVec4(0.65f, 0.65f, 0.7f, 1)),
                  elide(text, width).c_str());
      ImGui::PopID();
    }
    ImGui::PopID();
  }
}

void physicsLine(const planner::Snapshot&, UiState& ui) {
  // Simulate takes the configuration on display (ui.display), which the line above names.
  const bool can = ui.display.source != DisplaySource::kScene && !ui.physicsPending;
  if (!can) ImGui::BeginDisabled();
  if (ImGui::Button(ui.physicsPending ? "Simulating ..." : "Simulate"))
    ui.request(Command::Kind::kSimulate);
  ui.recordItem("inspector.simulate");
  if (!can) ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Let go of the configuration on display under gravity for 3 s\n"
        "(the physics verifier) and replay it on the timeline.");
  // A replay belongs to what is on display (the Workbench drops it when that changes).
  if (ui.physicsClip) {
    const Clip& c = *ui.physicsClip;
    sameLineIfFits(ImGui::CalcTextSize(c.caption.c_str()).x);
    ImGui::TextColored(c.caption == "stands" ? kGreen : kRed, "%s", c.caption.c_str());
  }
}

void inspectionSection(const NodeInspection& in, UiState& ui) {
  if (!in.error.empty()) {
    textWrappedColoured(ImVec4(1, 0.4f, 0.4f, 1), "re-run failed: " + in.error);
    return;
  }
  const levels::EndSpaceResult& r = in.level1.result;
  textWrappedf("re-ran the %s", in.source.c_str());
  const std::vector<std::string>& actions = in.evaluation.actionTexts;
  const std::string n = std::to_string(actions.size());
  if (fittedTreeNode("seq", {"solved sequence (" + n + " actions)", "sequence (" + n + ")", n})) {
    const std::string playing = playingAction(ui);
    for (std::size_t i = 0; i < actions.size(); ++i) actionLine(i + 1, actions[i], playing);
    ImGui::TreePop();
  }
  textWrappedf("r %.4g   f %.4g   r - f %.4g", r.reward, r.cost, r.score);
  ImGui::TextColored(r.feasible ? kGreen : kRed, "%s", r.feasible ? "feasible" : "INFEASIBLE");
  char violations[96];
  std::snprintf(violations, sizeof violations, "max eq %.2g, ineq %.2g", r.maxEqViolation,
                r.maxIneqViolation);
  sameLineIfFits(ImGui::CalcTextSize(violations).x);
  textWrapped(violations);
  textWrappedf("%s, %d Newton iterations",
               std::string(optim::terminationName(r.report.termination)).c_str(),
               r.report.iterations);
  if (ui.showTimings)
    textWrappedf("build %.3f ms, solve %.3f ms (evaluate %.3f, linear %.3f)",
                 in.level1.buildSeconds * 1e3, in.level1.solveSeconds * 1e3,
                 r.report.secondsEvaluate * 1e3, r.report.secondsLinear * 1e3);
  ImGui::Checkbox("only violated", &ui.inspectorOnlyViolated);
  if (ui.inspectorOnlyViolated &&
      std::none_of(in.level1.terms.begin(), in.level1.terms.end(),
                   [](const levels::TermReport& t) { return t.violation > 1e-3; })) {
    textDisabledWrapped("No term is violated (every constraint holds within 1e-3).");
    return;
  }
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
    textElided(t.label);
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

// The best evaluation through the node, as the planner describes it, and its sequence.
void bestEvaluationSection(const SelectedNodeInfo& info, UiState& ui) {
  const planner::NodeEvaluation& e = info.answer;
  if (!e.evaluated) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    textWrappedf("%s", bestEvaluationText(e).c_str());
    ImGui::PopStyleColor();
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, e.feasible ? kGreen : kRed);
  textWrappedf("%s", bestEvaluationText(e).c_str());
  ImGui::PopStyleColor();
  char value[32];
  std::snprintf(value, sizeof value, "%.4g", e.value);
  const std::string n = std::to_string(e.actionTexts.size());
  if (fittedTreeNode("best", {"its sequence (" + n + " actions), value " + value,
                              "its sequence (" + n + " actions)", "sequence (" + n + ")", n})) {
    const std::string playing = playingAction(ui);
    for (std::size_t i = 0; i < e.actionTexts.size(); ++i)
      actionLine(i + 1, e.actionTexts[i], playing);
    ImGui::TreePop();
  }
}

}  // namespace

std::string bestEvaluationText(const planner::NodeEvaluation& e) {
  if (!e.evaluated) return "nothing to re-run: " + e.reason;
  std::string s = "best evaluation through this node: " + std::to_string(e.actions.size()) +
                  " actions, " + (e.feasible ? "feasible" : "infeasible");
  if (e.fromCache) s += ", from the cache";
  return s + " (" + e.source() + ")";
}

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
    textWrappedf("Click a node of the search tree (or a candidate) to inspect it.");
    // The viewport shows a candidate all the same (the best, until one is picked): its actions.
    if (ui.selectedCandidate >= 0 && ui.selectedCandidate < static_cast<int>(s.candidates.size())) {
      const search::Candidate& cand = s.candidates[ui.selectedCandidate].candidate;
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      textWrappedf("In the viewport: candidate #%d, %zu actions%s:", ui.selectedCandidate + 1,
                   cand.actionTexts.size(), ui.candidateChosen ? "" : " (the best so far)");
      ImGui::PopStyleColor();
      const std::string playing = playingAction(ui);
      for (std::size_t i = 0; i < cand.actionTexts.size(); ++i)
        actionLine(i + 1, cand.actionTexts[i], playing);
    }
    ImGui::End();
    return;
  }
  const planner::TreeNode& t = s.nodes[id];
  // The backed-up values (r - f, less the penalty where infeasible) are the search's; the
  // level-1 line is the best solve through the node, feasible or not.
  if (t.visits > 0)
    textWrappedf("node %d: %d actions, %d visits, mean %.4g, best %.4g", t.id, t.depth, t.visits,
                 t.mean, t.best);
  else
    textWrappedf("node %d: %d actions, not visited yet", t.id, t.depth);
  const search::LevelStats& l1 = t.levels[0];
  if (l1.evaluations > 0) {
    textWrappedf("level 1 (best of %d): %s, r %.4g, f %.3g, violation %.2g", l1.evaluations,
                 l1.feasible ? "feasible" : "INFEASIBLE", l1.reward, l1.cost, l1.violation);
    if (ui.showTimings) ImGui::Text("solved in %.3f ms", l1.seconds * 1e3);
  }
  // What the viewport, the explain rows' highlights and Simulate refer to.
  {
    const Display& d = ui.display;
    const std::string shown =
        "In the viewport: " + d.label + (d.note.empty() ? "" : " (" + d.note + ")");
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    textWrappedf("%s", shown.c_str());
    ImGui::PopStyleColor();
  }
  const SelectedNodeInfo* info =
      ui.nodeInfo && ui.nodeInfo->answer.node == id ? &*ui.nodeInfo : nullptr;
  if (info) bestEvaluationSection(*info, ui);
  const bool busy = ui.inspectionPending;
  const bool disabled = busy || !info || !info->answer.evaluated;
  if (disabled) ImGui::BeginDisabled();
  if (ImGui::Button(busy ? "Re-running level 1 ..." : "Re-run level 1"))
    ui.request(Command::Kind::kRerunLevel1);
  ui.recordItem("inspector.rerun");
  if (disabled) ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Solve level 1 again, with the trace on, for the final state of the node's best\n"
        "evaluation (with the search's seed: the same numbers).");
  sameLineIfFits(buttonWidth(ui.physicsPending ? "Simulating ..." : "Simulate"));
  physicsLine(s, ui);
  // First after the buttons: for an infeasible plan it is the question the inspector answers.
  if (ImGui::CollapsingHeader("Why infeasible", ImGuiTreeNodeFlags_DefaultOpen))
    explainSection(s, ui);

  // A candidate picked in the strip selects the tree node its sequence went through; its whole
  // sequence (the tree's part and the rollout's) is what the user picked, so it comes first.
  const bool candidateShown = ui.candidateChosen && ui.selectedCandidate >= 0 &&
                              ui.selectedCandidate < static_cast<int>(s.candidates.size()) &&
                              s.candidates[ui.selectedCandidate].candidate.node == id;
  if (candidateShown) {
    const search::Candidate& cand = s.candidates[ui.selectedCandidate].candidate;
    char title[96];
    std::snprintf(title, sizeof title, "Candidate #%d's actions (%zu)###candidateActions",
                  ui.selectedCandidate + 1, cand.actionTexts.size());
    if (ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen)) {
      const std::string playing = playingAction(ui);
      if (!playing.empty()) textWrappedColoured(kPlaying, "playing: " + playing);
      for (std::size_t i = 0; i < cand.actionTexts.size(); ++i)
        actionLine(i + 1, cand.actionTexts[i], playing);
      if (cand.actionTexts.empty()) ImGui::TextDisabled("(none)");
    }
  }
  if (ImGui::CollapsingHeader("Actions from the root",
                              candidateShown ? 0 : ImGuiTreeNodeFlags_DefaultOpen)) {
    const std::vector<int> path = pathTo(s, id);
    const std::string playing = playingAction(ui);
    if (!playing.empty()) textWrappedColoured(kPlaying, "playing: " + playing);
    if (path.size() <= 1) ImGui::TextDisabled("(none: the root)");
    for (std::size_t i = 1; i < path.size(); ++i) actionLine(i, s.nodes[path[i]].action, playing);
  }

  if (ImGui::CollapsingHeader("Symbolic state", ImGuiTreeNodeFlags_DefaultOpen) && info) {
    const std::vector<std::string>& facts = info->facts;  // of the node's own state
    const float lines = std::min<float>(static_cast<float>(facts.size()), 6.f);
    ImGui::BeginChild("facts", ImVec2(0, lines * ImGui::GetTextLineHeightWithSpacing() + 4), true,
                      ImGuiWindowFlags_HorizontalScrollbar);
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
