// Search tree panel: the MCTS tree as a graph drawn with ImDrawList (no node-editor library in
// Debian), pan and zoom, value colours, marks, badges, tooltip, click to select; or the list view.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "badge_draw.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/tree_graph.hpp"

namespace lgp::ui {
namespace {

ImU32 toU32(const std::array<float, 4>& c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3]));
}

constexpr float kColumn = 26.f;  // pixels per layout column at zoom 1
constexpr float kRow = 44.f;     // pixels per depth row at zoom 1

void toolbar(UiState& ui, const TreeGraph& g) {
  int view = ui.treeAsList ? 1 : 0;
  ImGui::RadioButton("graph", &view, 0);
  ImGui::SameLine();
  ImGui::RadioButton("list", &view, 1);
  ui.treeAsList = view == 1;
  if (ui.treeAsList) return;
  ImGui::SameLine();
  int scope = ui.treeScope == TreeScope::kToDepth ? 0 : 1;
  ImGui::SetNextItemWidth(130);
  if (ImGui::Combo("##scope", &scope, "to depth\0around selection\0")) {
    ui.treeScope = scope == 0 ? TreeScope::kToDepth : TreeScope::kAroundSelection;
    ui.treeFitRequested = true;
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  if (ImGui::SliderInt("depth", &ui.treeMaxDepth, 1, 30)) ui.treeFitRequested = true;
  ImGui::SameLine();
  if (ImGui::Button("Fit")) ui.treeFitRequested = ui.treeAutoFit = true;
  ImGui::SameLine();
  ImGui::TextDisabled("%zu shown", g.shown.size());
}

void tooltip(const planner::TreeNode& t, const LevelStatuses& levels) {
  ImGui::BeginTooltip();
  ImGui::Text("node %d, depth %d", t.id, t.depth);
  ImGui::TextUnformatted(t.action.empty() ? "(root)" : t.action.c_str());
  ImGui::Text("visits %d, in flight %d", t.visits, t.inFlight);
  if (t.visits > 0) ImGui::Text("mean %.4g, best %.4g", t.mean, t.best);
  ImGui::Text("children %d, untried %d%s%s", t.children, t.untried, t.terminal ? ", terminal" : "",
              t.exhausted ? ", exhausted" : "");
  const search::LevelStats& l1 = t.levels[0];
  if (l1.evaluations > 0)
    ImGui::Text("level 1: %d evals, best %s, r %.4g, f %.3g, viol %.2g", l1.evaluations,
                l1.feasible ? "feasible" : "INFEASIBLE", l1.reward, l1.cost, l1.violation);
  for (int l = 1; l < search::kNumLevels; ++l)
    if (levels[l] != search::LevelStatus::kNotRequested)
      ImGui::Text("level %d (candidates through it): %s", l + 1,
                  search::levelStatusName(levels[l]));
  if (t.visits > 0) {
    // The search's own account (TreeNode::bestActions, bestFromCache), no guess.
    ImGui::Text("best: %d actions%s", t.bestActions,
                t.bestStateHash == t.stateHash ? " (the node's own state)" : "");
    if (t.bestFromCache)
      ImGui::TextUnformatted("best from the cache: its final state had been solved before");
    if (t.lastFromCache) ImGui::TextUnformatted("latest evaluation from the cache");
  }
  ImGui::EndTooltip();
}

void graph(const PanelContext& c, UiState& ui, const TreeGraph& g) {
  const std::vector<planner::TreeNode>& nodes = c.snapshot.nodes;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  if (size.x < 8 || size.y < 8) return;
  ImGui::InvisibleButton("canvas", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  ui.recordItem("tree.canvas");
  ImGuiIO& io = ImGui::GetIO();

  if ((ui.treeFitRequested || ui.treeAutoFit) && g.width > 0) {
    // Fit the shown part into the panel, never magnifying beyond 1.5x.
    const float zx = (size.x - 20) / std::max(1.f, g.width * kColumn);
    const float zy = (size.y - 30) / std::max(1.f, g.rows * kRow);  // rows keep >= 28 px
    ui.treeZoom = std::clamp(std::min(zx, zy), 0.05f, 1.5f);
    ui.treePanX = 0.5f * (size.x - (g.width - 1) * kColumn * ui.treeZoom);
    ui.treePanY = 18;
    ui.treeFitRequested = false;
  }
  if (ImGui::IsItemActive() && (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
                                ImGui::IsMouseDragging(ImGuiMouseButton_Middle) ||
                                ImGui::IsMouseDragging(ImGuiMouseButton_Left))) {
    ui.treeAutoFit = false;  // the user placed the view: stop following the growing tree
    ui.treePanX += io.MouseDelta.x;
    ui.treePanY += io.MouseDelta.y;
  }
  if (hovered && io.MouseWheel != 0) {
    // Zoom about the mouse: the layout point under it stays put.
    ui.treeAutoFit = false;
    const float old = ui.treeZoom;
    ui.treeZoom = std::clamp(old * std::pow(1.15f, io.MouseWheel), 0.02f, 4.f);
    const float mx = io.MousePos.x - origin.x, my = io.MousePos.y - origin.y;
    ui.treePanX = mx - (mx - ui.treePanX) * ui.treeZoom / old;
    ui.treePanY = my - (my - ui.treePanY) * ui.treeZoom / old;
  }

  const float z = ui.treeZoom;
  // Rows stay at least 28 px apart when a wide tree is zoomed out, so depth stays readable.
  const float rowPixels = std::max(28.f, kRow * z);
  auto pos = [&](int id) {
    return ImVec2(origin.x + ui.treePanX + g.x[id] * kColumn * z,
                  origin.y + ui.treePanY + g.row[id] * rowPixels);
  };
  const float radius = std::clamp(7.f * z, 3.f, 10.f);
  // Few segments for small circles: thousands of nodes otherwise cost the software rasterizer
  // more vertices than pixels.
  const int segments = radius < 5 ? 8 : 12;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  const ImVec2 lo(origin.x - 20, origin.y - 20), hi(origin.x + size.x + 20, origin.y + size.y + 20);
  auto visible = [&](ImVec2 p) { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; };

  std::vector<char> onPath(nodes.size(), 0);
  for (int id : ui.lastPath)
    if (id >= 0 && id < static_cast<int>(nodes.size())) onPath[id] = 1;

  // Edges first, so nodes cover their ends; an edge is skipped when both ends are off screen.
  for (int id : g.shown) {
    for (int ch : g.children[id]) {
      const ImVec2 a = pos(id), b = pos(ch);
      if (!visible(a) && !visible(b)) continue;
      const bool hot = onPath[id] && onPath[ch];
      dl->AddLine(a, b, hot ? IM_COL32(255, 200, 60, 255) : IM_COL32(110, 110, 120, 160),
                  hot ? 3.f : 1.f);
    }
  }
  ui.nodesOnScreen.clear();
  int hoveredId = -1;
  for (int id : g.shown) {
    const ImVec2 p = pos(id);
    if (!visible(p)) continue;
    const planner::TreeNode& t = nodes[id];
    dl->AddCircleFilled(
        p, radius, toU32(valueColour(t.mean, g.valueLow, g.valueHigh, t.visits > 0)), segments);
    const search::LevelStats& l1 = t.levels[0];
    if (l1.evaluations > 0 && !l1.feasible) {  // infeasible: a red cross over the node
      const float r = radius * 0.8f;
      dl->AddLine(ImVec2(p.x - r, p.y - r), ImVec2(p.x + r, p.y + r), IM_COL32(255, 60, 60, 255),
                  2);
      dl->AddLine(ImVec2(p.x - r, p.y + r), ImVec2(p.x + r, p.y - r), IM_COL32(255, 60, 60, 255),
                  2);
    }
    if (t.bestFromCache)  // its value came from the cache: a small cyan square at the upper right
      dl->AddRectFilled(ImVec2(p.x + radius * 0.5f, p.y - radius * 1.3f),
                        ImVec2(p.x + radius * 1.3f, p.y - radius * 0.5f),
                        IM_COL32(80, 220, 240, 255));
    if (onPath[id]) dl->AddCircle(p, radius + 2, IM_COL32(255, 200, 60, 255), segments, 2.f);
    if (id == ui.selectedNode) dl->AddCircle(p, radius + 4, IM_COL32(255, 255, 255, 255), 0, 2.5f);
    // Per-level badges under the node, levels 1-3 left to right (badge_draw.hpp): level 1 from
    // the node's evaluations, levels 2 and 3 from the candidates through it.
    if (z > 0.45f)
      drawLevelBadges(dl, ImVec2(p.x - radius, p.y + radius + 2), 5.f, 1.5f,
                      nodeLevelStatuses(t, c.candidateLevels), false);
    ui.nodesOnScreen[id] = NodeOnScreen{p.x, p.y, radius};
    const float dx = io.MousePos.x - p.x, dy = io.MousePos.y - p.y;
    if (hovered && dx * dx + dy * dy <= (radius + 2) * (radius + 2)) hoveredId = id;
  }
  dl->PopClipRect();

  ui.hoveredNode = hoveredId;
  if (hoveredId >= 0) {
    tooltip(nodes[hoveredId], nodeLevelStatuses(nodes[hoveredId], c.candidateLevels));
    // A click selects only when the mouse did not move (a drag pans).
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 9.f)
      ui.selectedNode = hoveredId;
  }
}

}  // namespace

void treePanel(const PanelContext& c, UiState& ui) {
  if (!ImGui::Begin("Search tree", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground)) {
    ImGui::End();
    return;
  }
  // The layout is O(nodes): recompute it only when the tree or what is shown changed.
  static TreeGraph g;
  static std::array<std::uint64_t, 6> key{};
  const std::array<std::uint64_t, 6> now{ui.generation,
                                         c.snapshot.version,
                                         c.snapshot.nodes.size(),
                                         static_cast<std::uint64_t>(ui.treeScope),
                                         static_cast<std::uint64_t>(ui.treeMaxDepth),
                                         static_cast<std::uint64_t>(ui.selectedNode + 1)};
  if (now != key) {
    g = layoutTree(c.snapshot.nodes, ui.treeScope, ui.treeMaxDepth, ui.selectedNode);
    key = now;
  }
  toolbar(ui, g);
  if (c.snapshot.totalNodes > static_cast<int>(c.snapshot.nodes.size()))
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "showing the first %zu of %d nodes",
                       c.snapshot.nodes.size(), c.snapshot.totalNodes);
  if (ui.treeAsList)
    treeList(c, ui);
  else
    graph(c, ui, g);
  ImGui::End();
}

}  // namespace lgp::ui
