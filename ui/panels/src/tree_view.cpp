#include "lgp/ui/tree_view.hpp"

#include <algorithm>
#include <cmath>

namespace lgp::ui {
namespace {

// Glyphs [begin, end) of row r, left to right.
std::pair<int, int> rowRange(const TreeGraph& g, int r) {
  return {g.rowStart[r], g.rowStart[r + 1]};
}

// First glyph of [begin, end) for which pred holds (pred false then true along the row).
template <class Pred>
int partition(int begin, int end, Pred pred) {
  while (begin < end) {
    const int mid = begin + (end - begin) / 2;
    if (pred(mid))
      end = mid;
    else
      begin = mid + 1;
  }
  return begin;
}

}  // namespace

float treeNodeRadius(const TreeView& v) {
  return std::clamp(std::min(0.32f * v.column(), 0.3f * v.pitch()), 2.f, 9.f);
}

TreeView fitTreeView(const TreeGraph& g, float width, float height) {
  TreeView v;
  if (g.glyphs.empty()) return v;
  const float span = std::max(1e-3f, g.maxX - g.minX);
  const float w = std::max(1.f, width - 2 * kTreeSideMargin);
  v.zoomX = std::min(kTreeMaxFitZoom, w / (span * kTreeColumnPixels));
  v.panX = 0.5f * width - 0.5f * (g.minX + g.maxX) * v.column();
  const float h = std::max(1.f, height - kTreeTopMargin - kTreeBottomMargin);
  if (g.rows > 1) v.zoomY = std::min(kTreeMaxFitZoom, h / ((g.rows - 1) * kTreeRowPixels));
  v.panY = kTreeTopMargin + 0.5f * (h - (g.rows - 1) * v.pitch());
  return v;
}

TreeView clampTreeView(const TreeGraph& g, TreeView v, float width, float height) {
  if (g.glyphs.empty()) return v;
  const TreeView fit = fitTreeView(g, width, height);
  v.zoomX = std::clamp(v.zoomX, 0.5f * fit.zoomX, std::max(kTreeMaxZoom, fit.zoomX));
  v.zoomY = std::clamp(v.zoomY, 0.5f * fit.zoomY, std::max(kTreeMaxZoom, fit.zoomY));
  const float mx = std::min(24.f, 0.25f * width), my = std::min(24.f, 0.25f * height);
  // Per row, the glyphs nearest to the band [mx, width - mx] are the two around its left end
  // (or the first inside it); the smallest move over all rows wins. A move aims 2 px further in
  // than the band, so rounding leaves the moved view in bounds.
  const float left = (mx - v.panX) / v.column(), right = (width - mx - v.panX) / v.column();
  const float in = 2;
  float bestDx = 0, bestDy = 0, bestCost = INFINITY;
  for (int r = 0; r < g.rows; ++r) {
    const float y = v.py(r);
    const float dy = y < my ? my + in - y : y > height - my ? height - my - in - y : 0;
    const auto [b, e] = rowRange(g, r);
    const int k = partition(b, e, [&](int i) { return g.glyphs[i].x >= left; });
    for (const int i : {k - 1, k}) {
      if (i < b || i >= e) continue;
      const float x = g.glyphs[i].x;
      const float dx = x < left    ? (left - x) * v.column() + in
                       : x > right ? (right - x) * v.column() - in
                                   : 0;
      if (dx == 0 && dy == 0) return v;
      const float cost = std::abs(dx) + std::abs(dy);
      if (cost < bestCost) {
        bestCost = cost;
        bestDx = dx;
        bestDy = dy;
      }
    }
  }
  v.panX += bestDx;
  v.panY += bestDy;
  return v;
}

TreeView zoomTreeView(const TreeGraph& g, TreeView v, float factor, float mx, float my, float width,
                      float height) {
  const TreeView fit = fitTreeView(g, width, height);
  const float zx =
      std::clamp(v.zoomX * factor, 0.5f * fit.zoomX, std::max(kTreeMaxZoom, fit.zoomX));
  const float zy =
      std::clamp(v.zoomY * factor, 0.5f * fit.zoomY, std::max(kTreeMaxZoom, fit.zoomY));
  v.panX = mx - (mx - v.panX) * zx / v.zoomX;
  v.panY = my - (my - v.panY) * zy / v.zoomY;
  v.zoomX = zx;
  v.zoomY = zy;
  return clampTreeView(g, v, width, height);
}

void visibleGlyphs(const TreeGraph& g, const TreeView& v, float width, float height, float pad,
                   std::vector<int>* glyphs, std::vector<int>* edges) {
  glyphs->clear();
  edges->clear();
  if (g.glyphs.empty()) return;
  const float pitch = std::max(1e-6f, v.pitch());
  const int r0 = std::max(0, static_cast<int>(std::ceil((-pad - v.panY) / pitch)));
  const int r1 =
      std::min(g.rows - 1, static_cast<int>(std::floor((height + pad - v.panY) / pitch)));
  // Glyph centres within pad of the panel, or an aggregate's wider box reaching into it.
  const float left = (-pad - v.panX) / v.column() - kTreeAggregateHalfWidth;
  const float right = (width + pad - v.panX) / v.column() + kTreeAggregateHalfWidth;
  for (int r = r0; r <= r1; ++r) {
    const auto [b, e] = rowRange(g, r);
    const int k0 = partition(b, e, [&](int i) { return g.glyphs[i].x >= left; });
    const int k1 = partition(k0, e, [&](int i) { return g.glyphs[i].x > right; });
    for (int i = k0; i < k1; ++i) glyphs->push_back(i);
  }
  // An edge from row r - 1 to row r meets the band of rows when r is in [r0, r1 + 1]; along a
  // row both its ends move right, so the edges that meet [left, right] are one run.
  for (int r = std::max(1, r0); r <= std::min(g.rows - 1, r1 + 1); ++r) {
    const auto [b, e] = rowRange(g, r);
    auto lo = [&](int i) { return std::min(g.glyphs[i].x, g.glyphs[g.glyphs[i].parent].x); };
    auto hi = [&](int i) { return std::max(g.glyphs[i].x, g.glyphs[g.glyphs[i].parent].x); };
    const int k0 = partition(b, e, [&](int i) { return hi(i) >= left; });
    const int k1 = partition(k0, e, [&](int i) { return lo(i) > right; });
    for (int i = k0; i < k1; ++i) edges->push_back(i);
  }
}

std::array<float, 2> tooltipPosition(float nx, float ny, float reachX, float reachY, float w,
                                     float h, const ItemRect& canvas, const ItemRect& display) {
  constexpr float kGap = 6;
  auto fits = [&](const std::array<float, 2>& p) {
    return p[0] >= display.x0 && p[1] >= display.y0 && p[0] + w <= display.x1 &&
           p[1] + h <= display.y1;
  };
  const float cx = std::clamp(nx - 0.5f * w, display.x0, std::max(display.x0, display.x1 - w));
  const float cy = std::clamp(ny - 0.5f * h, display.y0, std::max(display.y0, display.y1 - h));
  const std::array<std::array<float, 2>, 6> tries{{{canvas.x0 - kGap - w, cy},
                                                   {canvas.x1 + kGap, cy},
                                                   {cx, ny + reachY + kGap},
                                                   {cx, ny - reachY - kGap - h},
                                                   {nx + reachX + kGap, cy},
                                                   {nx - reachX - kGap - w, cy}}};
  for (const auto& p : tries)
    if (fits(p)) return p;
  return {nx < display.cx() ? display.x1 - w : display.x0,
          ny < display.cy() ? display.y1 - h : display.y0};
}

}  // namespace lgp::ui
