#pragma once
// Line plots over frames or solver iterations, drawn with ImDrawList (ImGui::PlotLines draws no
// cursor and no reference line): a curve, an optional horizontal reference (the tolerance), a
// vertical cursor at one sample, and the sample under a click or drag returned to the caller so
// a plot can move the timeline. The mapping between samples and pixels is a plain value, so
// tests check it without an ImGui context.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace lgp::ui {

/// Samples 0 .. count-1 spread evenly over [x0, x1] pixels: sample 0 at x0, the last at x1 (a
/// single sample sits in the middle).
struct PlotAxis {
  float x0 = 0, x1 = 1;  // pixels, x0 < x1
  int count = 0;         // samples

  /// The pixel column of a sample (clamped to the samples).
  float xOf(int sample) const;
  /// The sample nearest to pixel column x, clamped to [0, count - 1]; -1 when there are none.
  int sampleAt(float x) const;
};

/// Values low .. high onto pixel rows: high at yTop, low at yBottom.
struct PlotRange {
  double low = 0, high = 1;
  float yTop = 0, yBottom = 1;  // pixels, yTop < yBottom

  float yOf(double v) const;  // clamped into [yTop, yBottom]
};

/// The range a plot of `values` (non-finite entries ignored) and `reference` (NaN: none) uses:
/// their extremes padded by 5 %, at least 1 wide around a constant curve.
PlotRange plotRange(const std::vector<double>& values, double reference, float yTop, float yBottom);

/// The frame shown at time t of a clip with these frame times (rising): the last frame f with
/// times[f] <= t, 0 before the first frame, -1 when there are no frames.
int frameAtTime(const std::vector<double>& times, double t);

/// log10(max(v, floor)): the plots show orders of magnitude; zero and negative values sit at
/// the floor.
double log10Floor(double v, double floor);

struct PlotSpec {
  std::string title;  // drawn at the top left, e.g. "cost 0.0412 (final, log y)"
  // Shorter titles, longest first, for a plot too narrow for `title` (the first that fits is
  // drawn; the tooltip then shows the whole title).
  std::vector<std::string> shortTitles;
  std::vector<double> values;  // one per sample, in the plot's units (log10 where wanted)
  double reference = std::numeric_limits<double>::quiet_NaN();  // horizontal line, NaN: none
  std::string referenceLabel;         // drawn at the line's right end ("tolerance")
  int cursor = -1;                    // sample marked by a vertical line, -1 none
  std::uint32_t colour = 0xFFE0B060;  // the curve, ImGui's ABGR (IM_COL32 order)
};

/// Draws `spec` as one ImGui item `height` pixels high and `width` wide (0: the available width;
/// main thread, inside a window). Returns the sample under the mouse while the plot is clicked
/// or dragged (left button), else -1. `id` must be unique within the window.
int drawPlot(const char* id, const PlotSpec& spec, float height, float width = 0);

}  // namespace lgp::ui
