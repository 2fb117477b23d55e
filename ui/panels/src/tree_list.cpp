// The list view of the search tree: every node in depth-first order, indented by depth, with
// ImGuiListClipper so only the visible rows are submitted (stays fast with 20000 nodes).
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "badge_draw.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/tree_graph.hpp"

namespace lgp::ui {

void treeList(const PanelContext& c, UiState& ui) {
  const std::vector<planner::TreeNode>& nodes = c.snapshot.nodes;
  // Depth-first order, recomputed when the tree changes (children follow creation order).
  static std::vector<int> order;
  static std::uint64_t key = ~0ull, keyGeneration = 0;
  static std::size_t keySize = 0;
  // The action column as wide as the longest action at its depth's indent (by bytes, measured
  // once: the font is monospaced, and wider text would only scroll); the table scrolls sideways.
  static float actionWidth = 0;
  if (key != c.snapshot.version || keySize != nodes.size() || keyGeneration != ui.generation) {
    std::size_t longest = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i].action.size() + 2 * nodes[i].depth >
          nodes[longest].action.size() + 2 * nodes[longest].depth)
        longest = i;
    actionWidth = nodes.empty()
                      ? 60.f
                      : std::max(60.f, ImGui::CalcTextSize(nodes[longest].action.c_str()).x +
                                           nodes[longest].depth * 8.f + 12.f);
    std::vector<std::vector<int>> children(nodes.size());
    for (std::size_t i = 1; i < nodes.size(); ++i)
      if (nodes[i].parent >= 0) children[nodes[i].parent].push_back(static_cast<int>(i));
    order.clear();
    std::vector<int> stack;
    if (!nodes.empty()) stack.push_back(0);
    while (!stack.empty()) {
      const int id = stack.back();
      stack.pop_back();
      order.push_back(id);
      for (auto it = children[id].rbegin(); it != children[id].rend(); ++it) stack.push_back(*it);
    }
    key = c.snapshot.version;
    keySize = nodes.size();
    keyGeneration = ui.generation;
  }
  // A click on a header sorts by that column (again: the other way, a third time: back to the
  // tree's order); sorted, the rows are a flat list without the depth's indent.
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX |
                                ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersOuter |
                                ImGuiTableFlags_Resizable | ImGuiTableFlags_Sortable |
                                ImGuiTableFlags_SortTristate;
  if (!ImGui::BeginTable("nodes", 7, flags)) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  // The numbers first, where they are seen without scrolling; the action last, as wide as it is.
  // Each as wide as its header with the sort arrow, or as "-0.00e-00": every number that "%.3g"
  // prints but the exponents of three digits (a mean of -1.68e-10 read "-1.68e-1" in a column
  // sized for "-00.000").
  const float number = ImGui::CalcTextSize("-0.00e-00").x;
  auto width = [number](const char* header, bool sorts) {
    return std::max(number, ImGui::CalcTextSize(header).x + (sorts ? ImGui::GetFontSize() : 0.f));
  };
  ImGui::TableSetupColumn("id", ImGuiTableColumnFlags_WidthFixed, width("id", true));
  ImGui::TableSetupColumn("visits", ImGuiTableColumnFlags_WidthFixed, width("visits", true));
  ImGui::TableSetupColumn("mean", ImGuiTableColumnFlags_WidthFixed, width("mean", true));
  ImGui::TableSetupColumn("best", ImGuiTableColumnFlags_WidthFixed, width("best", true));
  ImGui::TableSetupColumn("L1 L2 L3",
                          ImGuiTableColumnFlags_WidthFixed | ImGuiTableColumnFlags_NoSort,
                          width("L1 L2 L3", false));
  ImGui::TableSetupColumn("mark", ImGuiTableColumnFlags_WidthFixed | ImGuiTableColumnFlags_NoSort,
                          width("mark", false));
  ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthFixed | ImGuiTableColumnFlags_NoSort,
                          actionWidth);
  ImGui::TableHeadersRow();
  TreeListColumn column = TreeListColumn::kTree;
  bool ascending = true;
  if (const ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs();
      specs && specs->SpecsCount > 0) {
    constexpr TreeListColumn kColumns[] = {TreeListColumn::kId, TreeListColumn::kVisits,
                                           TreeListColumn::kMean, TreeListColumn::kBest};
    const int index = specs->Specs[0].ColumnIndex;
    if (index >= 0 && index < 4) column = kColumns[index];
    ascending = specs->Specs[0].SortDirection != ImGuiSortDirection_Descending;
  }
  static std::vector<int> sorted;
  static std::uint64_t sortedKey = ~0ull;
  static std::size_t sortedSize = 0;
  static TreeListColumn sortedColumn = TreeListColumn::kTree;
  static bool sortedAscending = true;
  if (sortedKey != key || sortedSize != order.size() || sortedColumn != column ||
      sortedAscending != ascending) {
    sorted = sortedNodeOrder(nodes, order, column, ascending);
    sortedKey = key;
    sortedSize = order.size();
    sortedColumn = column;
    sortedAscending = ascending;
  }
  const bool indent = column == TreeListColumn::kTree;
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(sorted.size()));
  while (clipper.Step()) {
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const planner::TreeNode& t = nodes[sorted[row]];
      ImGui::PushID(t.id);
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      const bool selected = t.id == ui.selectedNode;
      char id[16];
      std::snprintf(id, sizeof id, "%d", t.id);
      if (ImGui::Selectable(id, selected, ImGuiSelectableFlags_SpanAllColumns))
        ui.selectedNode = t.id;
      if (ImGui::IsItemHovered()) ui.hoveredNode = t.id;
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%d", t.visits);
      ImGui::TableSetColumnIndex(2);
      if (t.visits > 0) ImGui::Text("%.3g", t.mean);
      ImGui::TableSetColumnIndex(3);
      if (t.visits > 0) ImGui::Text("%.3g", t.best);
      ImGui::TableSetColumnIndex(4);
      levelBadgesItem(nodeLevelStatuses(t, c.candidateLevels));
      ImGui::TableSetColumnIndex(5);
      ImGui::Text("%s%s", t.bestFromCache ? "C" : "", t.exhausted ? "X" : "");
      ImGui::TableSetColumnIndex(6);
      const float inset = indent ? t.depth * 8.f + 1.f : 1.f;
      ImGui::Indent(inset);
      ImGui::TextUnformatted(t.id == 0 ? "(root)" : t.action.c_str());
      ImGui::Unindent(inset);
      ImGui::PopID();
    }
  }
  ImGui::EndTable();
}

}  // namespace lgp::ui
