#include "lgp/ui/plot.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lgp::ui {

float PlotAxis::xOf(int sample) const {
  if (count <= 1) return 0.5f * (x0 + x1);
  const int s = std::clamp(sample, 0, count - 1);
  return x0 + (x1 - x0) * static_cast<float>(s) / static_cast<float>(count - 1);
}

int PlotAxis::sampleAt(float x) const {
  if (count <= 0) return -1;
  if (count == 1 || x1 <= x0) return 0;
  const float u = (x - x0) / (x1 - x0) * static_cast<float>(count - 1);
  return std::clamp(static_cast<int>(std::lround(u)), 0, count - 1);
}

float PlotRange::yOf(double v) const {
  const double span = high - low;
  const double u = span > 0 ? (v - low) / span : 0.5;
  return std::clamp(yBottom - static_cast<float>(u) * (yBottom - yTop), yTop, yBottom);
}

PlotRange plotRange(const std::vector<double>& values, double reference, float yTop,
                    float yBottom) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  for (double v : values) take(v);
  take(reference);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-12) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double pad = 0.05 * (hi - lo);
  return PlotRange{lo - pad, hi + pad, yTop, yBottom};
}

int frameAtTime(const std::vector<double>& times, double t) {
  if (times.empty()) return -1;
  // upper_bound: the first frame after t; the one before it is the last at or before t.
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  return std::max(0, static_cast<int>(it - times.begin()) - 1);
}

double log10Floor(double v, double floor) { return std::log10(std::max(v, floor)); }

int drawPlot(const char* id, const PlotSpec& spec, float height, float width) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  width = std::max(16.f, width > 0 ? width : ImGui::GetContentRegionAvail().x);
  height = std::max(24.f, height);
  ImGui::InvisibleButton(id, ImVec2(width, height));
  const bool active = ImGui::IsItemActive();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + width, origin.y + height);
  dl->AddRectFilled(origin, end, ImGui::GetColorU32(ImGuiCol_FrameBg));

  // The curve keeps clear of the title row at the top. The value range is written inside the
  // plot's right edge (top: high, bottom: low), or after the title where the plot is too short
  // for two labels.
  const float text = ImGui::GetTextLineHeight();
  const PlotAxis axis{origin.x + 4, end.x - 4, static_cast<int>(spec.values.size())};
  const PlotRange range = plotRange(spec.values, spec.reference, origin.y + text + 5, end.y - 3);
  const ImU32 grey = IM_COL32(140, 140, 150, 255);
  char hiText[24], loText[24];
  std::snprintf(hiText, sizeof hiText, "%.1f", range.high);
  std::snprintf(loText, sizeof loText, "%.1f", range.low);
  float titleRight = end.x - 4;
  if (range.yBottom - range.yTop >= 2 * text) {
    dl->AddText(ImVec2(end.x - ImGui::CalcTextSize(hiText).x - 3, range.yTop - 2), grey, hiText);
    dl->AddText(ImVec2(end.x - ImGui::CalcTextSize(loText).x - 3, range.yBottom - text + 2), grey,
                loText);
  } else {
    char both[56];
    std::snprintf(both, sizeof both, "%s .. %s", loText, hiText);
    // On the title row, unless even the shortest title would not fit beside it: the title
    // says more than the range.
    const float w = ImGui::CalcTextSize(both).x;
    const float room = end.x - w - 8 - origin.x - 4;
    bool fits = ImGui::CalcTextSize(spec.title.c_str()).x <= room;
    for (const std::string& t : spec.shortTitles) fits |= ImGui::CalcTextSize(t.c_str()).x <= room;
    if (fits) {
      dl->AddText(ImVec2(end.x - w - 4, origin.y + 2), grey, both);
      titleRight = end.x - w - 8;
    }
  }
  dl->PushClipRect(origin, end, true);
  if (std::isfinite(spec.reference)) {
    // Dashed, so it does not read as a second curve.
    const float y = range.yOf(spec.reference);
    for (float x = axis.x0; x < axis.x1; x += 8)
      dl->AddLine(ImVec2(x, y), ImVec2(std::min(x + 4, axis.x1), y), IM_COL32(230, 90, 90, 220));
    if (!spec.referenceLabel.empty()) {
      // At the left (the range labels take the right), above the line or below it where the
      // title row would cover it.
      // Not at all where the plot has no room for it.
      const float ly = y - text - 1 < range.yTop ? y + 1 : y - text - 1;
      const float lw = ImGui::CalcTextSize(spec.referenceLabel.c_str()).x;
      if (ly >= origin.y && ly + text <= end.y && axis.x0 + 2 + lw <= end.x)
        dl->AddText(ImVec2(axis.x0 + 2, ly), IM_COL32(230, 110, 110, 255),
                    spec.referenceLabel.c_str());
    }
  }
  const int n = axis.count;
  if (n == 1) {
    dl->AddCircleFilled(ImVec2(axis.xOf(0), range.yOf(spec.values[0])), 2.5f, spec.colour);
  } else if (n > 1) {
    // At most two points per pixel column: a 1000-slice path in a 300-pixel plot would otherwise
    // draw a thousand segments for nothing.
    const int step = std::max(1, static_cast<int>(n / std::max(1.f, 2 * (axis.x1 - axis.x0))));
    std::vector<ImVec2> points;
    points.reserve(n / step + 2);
    for (int i = 0; i < n; i += step)
      if (std::isfinite(spec.values[i]))
        points.emplace_back(axis.xOf(i), range.yOf(spec.values[i]));
    if ((n - 1) % step != 0 && std::isfinite(spec.values[n - 1]))
      points.emplace_back(axis.xOf(n - 1), range.yOf(spec.values[n - 1]));
    if (points.size() >= 2)
      dl->AddPolyline(points.data(), static_cast<int>(points.size()), spec.colour, 0, 1.5f);
  }
  if (spec.cursor >= 0 && spec.cursor < n) {
    const float x = axis.xOf(spec.cursor);
    dl->AddLine(ImVec2(x, origin.y + text + 2), ImVec2(x, end.y), IM_COL32(255, 255, 255, 200),
                1.f);
    if (std::isfinite(spec.values[spec.cursor]))
      dl->AddCircleFilled(ImVec2(x, range.yOf(spec.values[spec.cursor])), 3.f,
                          IM_COL32(255, 255, 255, 255));
  }
  dl->PopClipRect();
  // The longest title that fits beside the range; the whole one in the tooltip.
  std::string title = spec.title;
  const float room = titleRight - origin.x - 4;
  if (ImGui::CalcTextSize(title.c_str()).x > room) {
    title.clear();
    for (const std::string& t : spec.shortTitles)
      if (ImGui::CalcTextSize(t.c_str()).x <= room) {
        title = t;
        break;
      }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.title.c_str());
  }
  dl->AddText(ImVec2(origin.x + 4, origin.y + 2), IM_COL32(225, 225, 225, 255), title.c_str());
  if (active && n > 0) return axis.sampleAt(ImGui::GetIO().MousePos.x);
  return -1;
}

}  // namespace lgp::ui
