#pragma once
// How the laid-out tree (tree_graph.hpp) maps onto the panel: pan and zoom, Fit, the bounds that
// keep the tree in view, which glyphs and edges a frame must draw, and where the hover tooltip
// goes. Plain values, so tests check them without an ImGui context.

#include <array>
#include <vector>

#include "lgp/ui/tree_graph.hpp"

namespace lgp::ui {

constexpr float kTreeColumnPixels = 26.f;  // pixels per layout unit at zoom 1
constexpr float kTreeRowPixels = 44.f;     // pixels per row at zoom 1
constexpr float kTreeMaxFitZoom = 1.5f;    // Fit never magnifies a small tree beyond this
constexpr float kTreeMaxZoom = 4.f;        // the wheel stops here (or at Fit's zoom if larger)
// Fit leaves these margins, pixels: the node rings above, the badges and labels below.
constexpr float kTreeSideMargin = 14.f, kTreeTopMargin = 16.f, kTreeBottomMargin = 22.f;

/// Layout to panel pixels (from the panel's top left): x -> panX + x * column(),
/// row -> panY + row * pitch().
struct TreeView {
  float panX = 0, panY = 0;    // where layout x 0 and row 0 are, pixels
  float zoomX = 1, zoomY = 1;  // multipliers of kTreeColumnPixels and kTreeRowPixels

  float column() const { return kTreeColumnPixels * zoomX; }
  float pitch() const { return kTreeRowPixels * zoomY; }
  float px(float x) const { return panX + x * column(); }
  float py(int row) const { return panY + static_cast<float>(row) * pitch(); }
};

/// Radius of a node's disc, pixels: a third of a column or of a row, 2 to 9.
float treeNodeRadius(const TreeView& v);

/// The whole tree inside a width x height panel with the margins above, centred; rows spread
/// over the height (at most kTreeMaxFitZoom), columns over the width (the same cap).
TreeView fitTreeView(const TreeGraph& g, float width, float height);

/// `v` bounded so the tree cannot be lost: each zoom within [half of Fit's, max(kTreeMaxZoom,
/// Fit's)], then the smallest pan that brings some glyph's centre at least 24 px (a quarter of
/// the panel when smaller) inside the panel, when none is.
TreeView clampTreeView(const TreeGraph& g, TreeView v, float width, float height);

/// `v` zoomed by `factor` about the panel point (mx, my), bounded (clampTreeView): the layout
/// point under it stays put unless a bound stops it.
TreeView zoomTreeView(const TreeGraph& g, TreeView v, float factor, float mx, float my, float width,
                      float height);

/// The glyphs whose centres lie within `pad` pixels of the panel, and the edges (by their child
/// glyph) whose segments' boxes meet the panel grown by `pad`: what a frame draws. Per row a
/// binary search, so a frame costs what it shows, not the tree's size.
void visibleGlyphs(const TreeGraph& g, const TreeView& v, float width, float height, float pad,
                   std::vector<int>* glyphs, std::vector<int>* edges);

/// Top left of a w x h tooltip for the node at (nx, ny), all in display pixels, that covers
/// none of the tree where it can and never the node and its neighbours (within reachX, reachY
/// of it), inside `display`: beside the canvas at the node's height (left, else right: the
/// tree's panel is at the right of the workbench), else below the neighbours, above them, right
/// of them, left of them; else the corner of the display farthest from the node.
std::array<float, 2> tooltipPosition(float nx, float ny, float reachX, float reachY, float w,
                                     float h, const ItemRect& canvas, const ItemRect& display);

}  // namespace lgp::ui
