// Search tree panel: the MCTS tree as a graph drawn with ImDrawList (no node-editor library in
// Debian) at a level of detail the panel can show (tree_graph.hpp: nodes one by one, the rest
// in aggregates), pan and zoom bounded so the tree stays in view (tree_view.hpp), value
// colours, marks, badges, a tooltip beside the node, click to select or to expand an aggregate,
// double-click to collapse; or the list view.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "badge_draw.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/text_fit.hpp"
#include "lgp/ui/tree_graph.hpp"
#include "lgp/ui/tree_view.hpp"

namespace lgp::ui {
namespace {

ImU32 toU32(const std::array<float, 4>& c, float scale = 1.f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0] * scale, c[1] * scale, c[2] * scale, c[3]));
}

// The level of detail assumes Fit may shrink a column to this zoom (16 px) before it gathers
// more nodes into aggregates: node discs of 5 px, room for a four-character count.
constexpr float kMinFitZoom = 0.5f;

const ImU32 kLastPathColour = IM_COL32(255, 200, 60, 255);
const ImU32 kBestPathColour = IM_COL32(150, 230, 160, 220);
const ImU32 kEdgeColour = IM_COL32(110, 110, 120, 160);

void changeDetail(UiState& ui, int node, bool expand) {
  if (expand) {
    ui.treeExpanded.insert(node);
    ui.treeCollapsed.erase(node);
  } else {
    ui.treeCollapsed.insert(node);
    ui.treeExpanded.erase(node);
  }
  ++ui.treeDetailRevision;
}

void toolbar(UiState& ui, const TreeGraph& g, int total) {
  int view = ui.treeAsList ? 1 : 0;
  ImGui::RadioButton("graph", &view, 0);
  ImGui::SameLine();
  ImGui::RadioButton("list", &view, 1);
  ui.treeAsList = view == 1;
  if (ui.treeAsList) return;
  // Each item on the row while it fits, else on the next (the panel is 307 px at 1024x600).
  sameLineIfFits(130);
  int scope = ui.treeScope == TreeScope::kToDepth ? 0 : 1;
  ImGui::SetNextItemWidth(130);
  if (ImGui::Combo("##scope", &scope, "to depth\0around selection\0")) {
    ui.treeScope = scope == 0 ? TreeScope::kToDepth : TreeScope::kAroundSelection;
    ui.treeFitRequested = true;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Which nodes may be shown one by one (as far as the panel's width allows):\n"
        "to depth: nodes down to the depth limit, most visited first;\n"
        "around selection: the children of the selection's ancestors and its subtree\n"
        "down to the limit below it.\n"
        "The paths to the best node and to the selection always show; the rest is\n"
        "gathered into aggregates labelled with their node counts.");
  sameLineIfFits(90);
  ImGui::SetNextItemWidth(90);
  if (ImGui::SliderInt("##depth", &ui.treeMaxDepth, 1, 40, "depth %d")) ui.treeFitRequested = true;

  if (ImGui::Button("Fit")) ui.treeFitRequested = ui.treeAutoFit = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Frame the whole tree (and follow it as it grows)");
  const int sel = ui.selectedNode;
  const bool valid = sel >= 0 && sel < static_cast<int>(g.glyphOf.size());
  sameLineIfFits(buttonWidth("Collapse"));
  ImGui::BeginDisabled(!valid);
  if (ImGui::Button("Collapse") && valid) changeDetail(ui, sel, false);
  ui.recordItem("tree.collapse");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Gather the selected node's children into one aggregate\n(or double-click a node)");
  sameLineIfFits(buttonWidth("Expand"));
  if (ImGui::Button("Expand") && valid) changeDetail(ui, sel, true);
  ui.recordItem("tree.expand");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Show every child of the selected node\n(or click an aggregate)");
  ImGui::EndDisabled();
  sameLineIfFits(buttonWidth("Auto"));
  ImGui::BeginDisabled(ui.treeExpanded.empty() && ui.treeCollapsed.empty());
  if (ImGui::Button("Auto")) {
    ui.treeExpanded.clear();
    ui.treeCollapsed.clear();
    ++ui.treeDetailRevision;
    ui.treeFitRequested = true;
  }
  ui.recordItem("tree.auto");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Forget the expanded and collapsed nodes");
  ImGui::EndDisabled();
  char shown[64];
  std::snprintf(shown, sizeof shown, "%zu of %d shown", g.shown.size(), total);
  sameLineIfFits(ImGui::CalcTextSize(shown).x);
  ImGui::TextDisabled("%s", shown);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%zu nodes drawn one by one, %d in %d aggregates", g.shown.size(),
                      g.hiddenNodes, g.numAggregates);
}

void nodeTooltip(const planner::Snapshot& s, const planner::TreeNode& t,
                 const LevelStatuses& levels) {
  ImGui::Text("node %d, depth %d", t.id, t.depth);
  ImGui::TextUnformatted(t.action.empty() ? "(root)" : t.action.c_str());
  ImGui::Text("visits %d, in flight %d", t.visits, t.inFlight);
  if (t.visits > 0) ImGui::Text("mean %.4g, best %.4g", t.mean, t.best);
  for (const std::string& line : selectionLines(s, t.id)) ImGui::TextUnformatted(line.c_str());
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
}

void aggregateTooltip(const TreeGlyph& a, const planner::TreeNode& parent) {
  ImGui::Text("%d nodes in %d subtree%s", a.hidden, a.subtrees, a.subtrees == 1 ? "" : "s");
  ImGui::Text("children of node %d (%s)", parent.id,
              parent.action.empty() ? "root" : parent.action.c_str());
  ImGui::Text("visits %d", a.visits);
  if (a.visits > 0) ImGui::Text("mean %.4g, best %.4g", a.mean, a.best);
  if (a.selection) ImGui::TextUnformatted("the selected node is among them");
  ImGui::TextDisabled("click: show them one by one");
}

void graph(const PanelContext& c, UiState& ui, const TreeGraph& g) {
  const std::vector<planner::TreeNode>& nodes = c.snapshot.nodes;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  if (size.x < 8 || size.y < 8 || g.glyphs.empty()) return;
  ImGui::InvisibleButton("canvas", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  ui.recordItem("tree.canvas");
  ImGuiIO& io = ImGui::GetIO();

  TreeView v{ui.treePanX, ui.treePanY, ui.treeZoom, ui.treeZoomY};
  if (ui.treeAnchor >= 0 && ui.treeAnchor < static_cast<int>(g.glyphOf.size()) &&
      g.glyphOf[ui.treeAnchor] >= 0) {
    // Keep the node the user clicked where it was while its neighbourhood was laid out anew.
    const TreeGlyph& a = g.glyphs[g.glyphOf[ui.treeAnchor]];
    v.panX += ui.treeAnchorX - v.px(a.x);
    v.panY += ui.treeAnchorY - v.py(a.row);
  }
  ui.treeAnchor = -1;
  if (ui.treeFitRequested || ui.treeAutoFit) {
    v = fitTreeView(g, size.x, size.y);
    ui.treeFitRequested = false;
  }
  if (ImGui::IsItemActive() && (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
                                ImGui::IsMouseDragging(ImGuiMouseButton_Middle) ||
                                ImGui::IsMouseDragging(ImGuiMouseButton_Left))) {
    ui.treeAutoFit = false;  // the user placed the view: stop following the growing tree
    v.panX += io.MouseDelta.x;
    v.panY += io.MouseDelta.y;
  }
  if (hovered && io.MouseWheel != 0) {
    ui.treeAutoFit = false;
    v = zoomTreeView(g, v, std::pow(1.15f, io.MouseWheel), io.MousePos.x - origin.x,
                     io.MousePos.y - origin.y, size.x, size.y);
  }
  v = clampTreeView(g, v, size.x, size.y);
  ui.treePanX = v.panX;
  ui.treePanY = v.panY;
  ui.treeZoom = v.zoomX;
  ui.treeZoomY = v.zoomY;

  const float radius = treeNodeRadius(v);
  const float col = v.column(), pitch = v.pitch();
  auto pos = [&](const TreeGlyph& gl) {
    return ImVec2(origin.x + v.px(gl.x), origin.y + v.py(gl.row));
  };
  // Few segments for small circles: thousands of nodes otherwise cost the software rasterizer
  // more vertices than pixels.
  const int segments = radius < 5 ? 8 : 12;
  static std::vector<int> visible, edges;
  visibleGlyphs(g, v, size.x, size.y, radius + 12, &visible, &edges);

  // The latest iteration's path: its nodes, and the aggregates it went into.
  static std::vector<char> onLast;
  onLast.assign(nodes.size(), 0);
  for (int id : ui.lastPath)
    if (id >= 0 && id < static_cast<int>(nodes.size())) onLast[id] = 1;
  auto lastInto = [&](const TreeGlyph& gl) {  // the path runs through this glyph
    if (!gl.aggregate) return onLast[gl.node] != 0;
    for (int id : ui.lastPath)
      if (id > 0 && id < static_cast<int>(nodes.size()) && nodes[id].parent == gl.node &&
          g.glyphOf[id] < 0)
        return true;
    return false;
  };

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  // Edges first, so glyphs cover their ends: plain, then the best path, then the latest path.
  for (int pass = 0; pass < 3; ++pass) {
    for (int i : edges) {
      const TreeGlyph& ch = g.glyphs[i];
      const TreeGlyph& pa = g.glyphs[ch.parent];
      const bool best = !ch.aggregate && g.onBestPath[ch.node];
      const bool last = onLast[pa.node] && lastInto(ch);
      const int kind = last ? 2 : best ? 1 : 0;
      if (kind != pass) continue;
      const ImU32 colour = pass == 2 ? kLastPathColour : pass == 1 ? kBestPathColour : kEdgeColour;
      dl->AddLine(pos(pa), pos(ch), colour, pass == 2 ? 3.f : pass == 1 ? 2.f : 1.f);
    }
  }

  ui.nodesOnScreen.clear();
  ui.aggregatesOnScreen.clear();
  int hoveredGlyph = -1;
  const bool badges = pitch >= 30 && col >= 14;
  for (int i : visible) {
    const TreeGlyph& gl = g.glyphs[i];
    const ImVec2 p = pos(gl);
    if (gl.aggregate) {
      // A rounded box as wide as its column allows, in the colour of the mean value of what
      // it holds, its outline in the colour of their best; the count inside when it fits.
      const float hw = std::min(gl.halfWidth * col * 0.95f, 40.f);
      const float hh = std::clamp(radius + 1, 5.f, 9.f);
      const auto fill = valueColour(gl.mean, g.valueLow, g.valueHigh, gl.visits > 0);
      const auto edge = valueColour(gl.best, g.valueLow, g.valueHigh, gl.visits > 0);
      const ImVec2 lo(p.x - hw, p.y - hh), hi(p.x + hw, p.y + hh);
      dl->AddRectFilled(lo, hi, toU32(fill, 0.55f), hh);
      dl->AddRect(lo, hi, toU32(edge), hh, 0, 1.5f);
      if (gl.selection)
        dl->AddRect(ImVec2(lo.x - 3, lo.y - 3), ImVec2(hi.x + 3, hi.y + 3),
                    IM_COL32(255, 255, 255, 255), hh + 3, 0, 2.f);
      // The count, at the font's size where it fits, smaller down to 9 px, else rounded to
      // thousands ("3k" for 3.1k), else not at all (the tooltip has it). Inside the rounded
      // ends: the outline's arcs and its 1.5 px line take part of each side (the full width
      // put the first and last digits under them).
      char label[16], rounded[16];
      compactCount(gl.hidden, label, sizeof label);
      std::snprintf(rounded, sizeof rounded, "%dk", (gl.hidden + 500) / 1000);
      const float room = 2 * hw - 0.6f * hh - 3;
      for (const char* text : {static_cast<const char*>(label), gl.hidden >= 1000 ? rounded : ""}) {
        if (!*text) break;
        const ImVec2 ts = ImGui::CalcTextSize(text);
        const float fontSize = std::min(1.f, room / ts.x) * ImGui::GetFontSize();
        if (fontSize < 9.f) continue;
        const float k = fontSize / ImGui::GetFontSize();
        dl->AddText(ImGui::GetFont(), fontSize,
                    ImVec2(p.x - 0.5f * k * ts.x, p.y - 0.5f * k * ts.y),
                    IM_COL32(255, 255, 255, 255), text);
        break;
      }
      ui.aggregatesOnScreen[gl.node] = NodeOnScreen{p.x, p.y, hh};
      if (hovered && io.MousePos.x >= lo.x - 2 && io.MousePos.x <= hi.x + 2 &&
          io.MousePos.y >= lo.y - 2 && io.MousePos.y <= hi.y + 2)
        hoveredGlyph = i;
      continue;
    }
    const planner::TreeNode& t = nodes[gl.node];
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
    if (onLast[gl.node]) dl->AddCircle(p, radius + 2, kLastPathColour, segments, 2.f);
    if (gl.node == ui.selectedNode)
      dl->AddCircle(p, radius + 4, IM_COL32(255, 255, 255, 255), 0, 2.5f);
    // Per-level badges under the node, levels 1-3 left to right (badge_draw.hpp): level 1 from
    // the node's evaluations, levels 2 and 3 from the candidates through it.
    if (badges)
      drawLevelBadges(dl, ImVec2(p.x - radius, p.y + radius + 2), 5.f, 1.5f,
                      nodeLevelStatuses(t, c.candidateLevels), false);
    ui.nodesOnScreen[gl.node] = NodeOnScreen{p.x, p.y, radius};
    const float dx = io.MousePos.x - p.x, dy = io.MousePos.y - p.y;
    if (hovered && dx * dx + dy * dy <= (radius + 2) * (radius + 2)) hoveredGlyph = i;
  }
  dl->PopClipRect();

  // A click (the mouse did not move: a drag pans) selects a node or expands an aggregate; a
  // double-click on a node gathers its children into an aggregate, or shows them again: the
  // node of its first click, wherever the re-layout after that click moved it. A change of the
  // layout keeps the clicked node where it was, unless the view follows the tree (Fit).
  static int clickNode = -1;
  static double clickTime = -1e9;
  static bool secondRelease = false;  // the release that ends a double-click selects nothing
  bool click = hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
               io.MouseDragMaxDistanceSqr[0] < 9.f;
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && secondRelease) {
    click = false;
    secondRelease = false;
  }
  auto anchor = [&](int node) {
    ui.treeAnchor = node;
    ui.treeAnchorX = v.px(g.glyphs[g.glyphOf[node]].x);
    ui.treeAnchorY = v.py(g.glyphs[g.glyphOf[node]].row);
  };
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && clickNode >= 0 &&
      clickNode < static_cast<int>(g.glyphOf.size()) && g.glyphOf[clickNode] >= 0 &&
      ImGui::GetTime() - clickTime <= io.MouseDoubleClickTime) {
    const TreeGlyph& d = g.glyphs[g.glyphOf[clickNode]];
    const bool open = d.numChildren > (g.aggregateOf[clickNode] >= 0 ? 1 : 0);
    if (open || g.subtreeSize[clickNode] > 1) {
      changeDetail(ui, clickNode, !open);
      anchor(clickNode);
    }
    clickNode = -1;
    secondRelease = true;
  }

  ui.hoveredNode = -1;
  if (hoveredGlyph < 0) return;
  const TreeGlyph& h = g.glyphs[hoveredGlyph];
  if (h.aggregate && click) {
    changeDetail(ui, h.node, true);
    anchor(h.node);
    clickNode = -1;  // a second click on what came out of it is no double-click
  } else if (click) {
    ui.selectedNode = h.node;
    anchor(h.node);
    clickNode = h.node;
    clickTime = ImGui::GetTime();
  }
  if (!h.aggregate) ui.hoveredNode = h.node;

  // The tooltip goes beside the panel at the node's height, covering none of the tree; where
  // the display has no room for that, it keeps off the glyph, its neighbours in the row (a
  // column and a half each side) and the rows half a pitch above and below (tree_view.hpp).
  static ImVec2 tipSize(320, 150);  // the last one's: it is placed before it is sized
  const ImVec2 p = pos(h);
  const float reachX = std::max(1.5f * col, h.halfWidth * col) + radius;
  const float reachY = 0.5f * pitch + radius + 4;
  const ItemRect canvas{origin.x, origin.y, origin.x + size.x, origin.y + size.y};
  const auto at = tooltipPosition(p.x, p.y, reachX, reachY, tipSize.x, tipSize.y, canvas,
                                  ItemRect{0, 0, io.DisplaySize.x, io.DisplaySize.y});
  ImGui::SetNextWindowPos(ImVec2(at[0], at[1]));
  ImGui::BeginTooltip();
  if (h.aggregate)
    aggregateTooltip(h, nodes[h.node]);
  else
    nodeTooltip(c.snapshot, nodes[h.node], nodeLevelStatuses(nodes[h.node], c.candidateLevels));
  tipSize = ImGui::GetWindowSize();
  ui.itemRects["tree.tooltip"] = ItemRect{at[0], at[1], at[0] + tipSize.x, at[1] + tipSize.y};
  ImGui::EndTooltip();
}

}  // namespace

void treePanel(const PanelContext& c, UiState& ui) {
  if (!ImGui::Begin("Search tree", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground)) {
    ImGui::End();
    return;
  }
  const std::vector<planner::TreeNode>& nodes = c.snapshot.nodes;
  if (ui.treeDetailGeneration != ui.generation) {  // a new tree: node ids mean other nodes
    ui.treeExpanded.clear();
    ui.treeCollapsed.clear();
    ui.treeDetailGeneration = ui.generation;
    ui.treeRevealed = -1;
    ++ui.treeDetailRevision;
  }
  if (ui.selectedNode != ui.treeRevealed) {  // a new selection shows, whatever was collapsed
    if (ui.selectedNode >= 0 && ui.selectedNode < static_cast<int>(nodes.size()))
      for (int a = nodes[ui.selectedNode].parent; a >= 0; a = nodes[a].parent)
        if (ui.treeCollapsed.erase(a)) ++ui.treeDetailRevision;
    ui.treeRevealed = ui.selectedNode;
  }

  // The best node: the best candidate's, else where the best value came from (once per
  // snapshot: it reads every node).
  static std::array<std::uint64_t, 3> bestKey{~0ull, 0, 0};
  static int best = -1;
  const std::array<std::uint64_t, 3> bestNow{ui.generation, c.snapshot.version, nodes.size()};
  if (bestNow != bestKey) {
    best = -1;
    if (!c.snapshot.candidates.empty()) best = c.snapshot.candidates.front().candidate.node;
    if (best < 0 || best >= static_cast<int>(nodes.size())) best = bestNode(nodes);
    bestKey = bestNow;
  }

  // The layout is O(nodes): redone only when the tree or the level of detail changed.
  static TreeGraph g;
  static std::array<std::uint64_t, 9> key{};
  TreeDetail detail;
  detail.scope = ui.treeScope;
  detail.maxDepth = ui.treeMaxDepth;
  detail.selected = ui.selectedNode;
  detail.best = best;
  const float avail = ImGui::GetContentRegionAvail().x - 2 * kTreeSideMargin;
  detail.width = std::max(4.f, std::floor(avail / (kTreeColumnPixels * kMinFitZoom)));
  detail.expanded = &ui.treeExpanded;
  detail.collapsed = &ui.treeCollapsed;
  const std::array<std::uint64_t, 9> now{ui.generation,
                                         c.snapshot.version,
                                         nodes.size(),
                                         static_cast<std::uint64_t>(ui.treeScope),
                                         static_cast<std::uint64_t>(ui.treeMaxDepth),
                                         static_cast<std::uint64_t>(ui.selectedNode + 1),
                                         static_cast<std::uint64_t>(best + 1),
                                         static_cast<std::uint64_t>(detail.width),
                                         ui.treeDetailRevision};
  if (now != key) {
    layoutTree(nodes, detail, &g);
    key = now;
  }
  toolbar(ui, g, static_cast<int>(nodes.size()));
  if (c.snapshot.totalNodes > static_cast<int>(nodes.size()))
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "first %zu of %d nodes while it runs",
                       nodes.size(), c.snapshot.totalNodes);
  if (ui.treeAsList)
    treeList(c, ui);
  else
    graph(c, ui, g);
  ImGui::End();
}

}  // namespace lgp::ui
