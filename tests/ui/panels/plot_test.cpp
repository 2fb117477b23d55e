#include "lgp/ui/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lgp::ui {
namespace {

TEST(Plot, FramesMapToPixelsAndBack) {
  // 11 frames over 100..200 px: 10 px per frame.
  const PlotAxis a{100, 200, 11};
  EXPECT_FLOAT_EQ(a.xOf(0), 100);
  EXPECT_FLOAT_EQ(a.xOf(10), 200);
  EXPECT_FLOAT_EQ(a.xOf(3), 130);
  EXPECT_FLOAT_EQ(a.xOf(-5), 100);  // clamped
  EXPECT_FLOAT_EQ(a.xOf(50), 200);
  for (int f = 0; f < 11; ++f) EXPECT_EQ(a.sampleAt(a.xOf(f)), f);
  EXPECT_EQ(a.sampleAt(134), 3);  // nearest: 3.4 frames in
  EXPECT_EQ(a.sampleAt(136), 4);
  EXPECT_EQ(a.sampleAt(0), 0);     // left of the plot: the first frame
  EXPECT_EQ(a.sampleAt(999), 10);  // right of it: the last
  EXPECT_EQ((PlotAxis{100, 200, 0}).sampleAt(150), -1);
  EXPECT_EQ((PlotAxis{100, 200, 1}).sampleAt(180), 0);
  EXPECT_FLOAT_EQ((PlotAxis{100, 200, 1}).xOf(0), 150);
}

TEST(Plot, ValuesMapToRowsWithTheReferenceInside) {
  // Values -6 .. -2 and a tolerance at -3: the range covers both, padded by 5 %.
  const PlotRange r = plotRange({-6, -4, -2, NAN}, -3, 10, 110);
  EXPECT_NEAR(r.low, -6.2, 1e-12);
  EXPECT_NEAR(r.high, -1.8, 1e-12);
  EXPECT_FLOAT_EQ(r.yOf(r.high), 10);
  EXPECT_FLOAT_EQ(r.yOf(r.low), 110);
  EXPECT_NEAR(r.yOf(-4), 60, 1e-4);  // the middle
  EXPECT_FLOAT_EQ(r.yOf(100), 10);   // clamped
  // A tolerance above every value still shows.
  const PlotRange t = plotRange({-6, -5}, 0, 0, 100);
  EXPECT_GE(t.high, 0.0);
  // A constant curve gets a range of 1 (+ padding) around it.
  const PlotRange k = plotRange({2, 2, 2}, NAN, 0, 100);
  EXPECT_NEAR(k.high - k.low, 1.1, 1e-12);
  EXPECT_FLOAT_EQ(k.yOf(2), 50);
}

TEST(Plot, FrameAtTimeIsTheLastFrameNotAfterIt) {
  const std::vector<double> times{0.0, 0.1, 0.2, 0.5};
  EXPECT_EQ(frameAtTime(times, -1), 0);
  EXPECT_EQ(frameAtTime(times, 0), 0);
  EXPECT_EQ(frameAtTime(times, 0.0999), 0);
  EXPECT_EQ(frameAtTime(times, 0.1), 1);
  EXPECT_EQ(frameAtTime(times, 0.49), 2);
  EXPECT_EQ(frameAtTime(times, 0.5), 3);
  EXPECT_EQ(frameAtTime(times, 7), 3);
  EXPECT_EQ(frameAtTime({}, 0), -1);
  EXPECT_DOUBLE_EQ(log10Floor(0.001, 1e-9), -3);
  EXPECT_DOUBLE_EQ(log10Floor(0, 1e-9), -9);
  EXPECT_DOUBLE_EQ(log10Floor(-4, 1e-9), -9);
}

}  // namespace
}  // namespace lgp::ui
