#include "lgp/ui/layout.hpp"

#include <gtest/gtest.h>

namespace lgp::ui {
namespace {

bool overlap(const Rect& a, const Rect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

TEST(Layout, AllPanelsTileTheDisplay) {
  for (const auto& [w, h] : {std::pair{1280.f, 720.f}, {800.f, 600.f}, {1920.f, 1080.f}}) {
    const auto r = computeLayout(PanelSet::kAll, w, h);
    float area = 0;
    for (int i = 0; i < kNumPanels; ++i) {
      EXPECT_FALSE(r[i].empty()) << "panel " << i;
      EXPECT_GE(r[i].x, 0);
      EXPECT_LE(r[i].x + r[i].w, w + 0.5f);
      EXPECT_LE(r[i].y + r[i].h, h + 0.5f);
      area += r[i].w * r[i].h;
      for (int j = 0; j < i; ++j) EXPECT_FALSE(overlap(r[i], r[j])) << i << " " << j;
    }
    EXPECT_NEAR(area, w * h, 1.0) << w << "x" << h;
  }
}

TEST(Layout, OnePanelFillsTheDisplay) {
  const auto r = computeLayout(PanelSet::kTree, 320, 240);
  const Rect& t = r[static_cast<int>(PanelId::kTree)];
  EXPECT_EQ(t.w, 320);
  EXPECT_EQ(t.h, 240);
  EXPECT_TRUE(r[static_cast<int>(PanelId::kViewport)].empty());
  PanelSet s;
  EXPECT_TRUE(parsePanelSet("candidates", &s));
  EXPECT_EQ(s, PanelSet::kCandidates);
  EXPECT_FALSE(parsePanelSet("trees", &s));
}

}  // namespace
}  // namespace lgp::ui
