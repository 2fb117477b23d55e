// Damage tracking (damage.hpp): the rectangles it draws are disjoint and bounded, and a
// workbench that draws only the damaged pixels shows, frame after frame, exactly what a full
// redraw of the same draw data shows: while the search runs, a path plays, tooltips come and go,
// the timeline is scrubbed and the camera orbits.
#include "lgp/ui/damage.hpp"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "lgp/render/context.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// Every pixel of `in` is in exactly one rectangle of `out`, which stays inside the display.
void expectCoverDisjoint(const std::vector<PixelRect>& in, const std::vector<PixelRect>& out, int w,
                         int h) {
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_FALSE(out[i].empty());
    EXPECT_GE(out[i].x0, 0);
    EXPECT_GE(out[i].y0, 0);
    EXPECT_LE(out[i].x1, w);
    EXPECT_LE(out[i].y1, h);
    for (size_t j = i + 1; j < out.size(); ++j)
      EXPECT_FALSE(overlap(out[i], out[j])) << i << " " << j;
  }
  for (const PixelRect& r : in)
    for (int y = std::max(0, r.y0); y < std::min(h, r.y1); y += 3)
      for (int x = std::max(0, r.x0); x < std::min(w, r.x1); x += 3) {
        const int n =
            static_cast<int>(std::count_if(out.begin(), out.end(), [&](const PixelRect& o) {
              return x >= o.x0 && x < o.x1 && y >= o.y0 && y < o.y1;
            }));
        ASSERT_EQ(n, 1) << "pixel " << x << "," << y;
      }
}

TEST(MergeRects, DisjointCoveringAndBounded) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<PixelRect> in;
    const int n = 1 + static_cast<int>(rng() % 40);
    for (int i = 0; i < n; ++i) {
      const int x = static_cast<int>(rng() % 300) - 20, y = static_cast<int>(rng() % 200) - 20;
      in.push_back(
          {x, y, x + 1 + static_cast<int>(rng() % 60), y + 1 + static_cast<int>(rng() % 40)});
    }
    const std::vector<PixelRect> out = mergeRects(in, 256, 160, 0.9, 6);
    EXPECT_LE(out.size(), 6u);
    expectCoverDisjoint(in, out, 256, 160);
  }
}

TEST(MergeRects, NearlyEverythingIsTheWholeDisplay) {
  const std::vector<PixelRect> out =
      mergeRects({{0, 0, 100, 90}, {0, 90, 100, 100}}, 100, 100, 0.7);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], (PixelRect{0, 0, 100, 100}));
  EXPECT_TRUE(mergeRects({{5, 5, 5, 9}, {-10, -10, -1, -1}}, 100, 100).empty());
}

class DrawDamageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(320, 200);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas; no GL needed
  }
  void TearDown() override { ImGui::DestroyContext(); }
  // One frame: a window with a text line and, optionally, a tooltip-like second window.
  const ImDrawData& frame(const char* text, bool second) {
    ImGui::GetIO().DeltaTime = 1.f / 60;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::SetNextWindowSize(ImVec2(200, 100));
    ImGui::Begin("a", nullptr, ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoTitleBar);
    ImGui::TextUnformatted("a fixed line");
    ImGui::TextUnformatted(text);
    ImGui::End();
    if (second) {
      ImGui::SetNextWindowPos(ImVec2(250, 150));
      ImGui::SetNextWindowSize(ImVec2(60, 40));
      ImGui::Begin("b", nullptr, ImGuiWindowFlags_NoTitleBar);
      ImGui::End();
    }
    ImGui::Render();
    return *ImGui::GetDrawData();
  }
  DrawDamage damage;
};

TEST_F(DrawDamageTest, OnlyWhatChangedIsDamaged) {
  const std::vector<PixelRect> first = damage.update(frame("123", false), {});
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0], (PixelRect{0, 0, 320, 200}));  // the first frame: everything
  // (ImGui hides a window on its first frame: let it settle.)
  for (int i = 0; i < 3; ++i) damage.update(frame("123", false), {});
  EXPECT_TRUE(damage.update(frame("123", false), {}).empty());
  // Another second line: damage around it only, not the first line, not the far corner.
  const std::vector<PixelRect> text = damage.update(frame("124", false), {});
  ASSERT_FALSE(text.empty());
  long long area = 0;
  for (const PixelRect& r : text) {
    area += r.area();
    EXPECT_LT(r.x1, 250);
  }
  EXPECT_LT(area, 320ll * 200 / 4);
  // A window appearing and leaving damages its tiles only.
  for (int k = 0; k < 3; ++k) {
    const std::vector<PixelRect> b = damage.update(frame("124", k < 2), {});
    if (k == 0) continue;  // hidden on its first frame
    ASSERT_FALSE(b.empty());
    for (const PixelRect& r : b) EXPECT_GE(r.x1, 250);
  }
  // A texture drawn again damages where it is shown; invalidate() everything.
  const ImTextureID font = ImGui::GetIO().Fonts->TexID;
  EXPECT_FALSE(damage.update(frame("124", false), {font}).empty());
  damage.invalidate();
  EXPECT_EQ(damage.update(frame("124", false), {}).size(), 1u);
}

// The workbench's target after each frame equals the same draw data drawn whole.
class WorkbenchDamage : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
    context_ = std::make_unique<render::HeadlessContext>();
    planner::Options o;
    o.search.threads = 1;
    o.search.rollouts = 300;
    o.search.seed = 3;
    o.search.mode = search::Mode::kMcts;
    o.search.boundStop = false;
    WorkbenchConfig config;
    config.headless = true;
    const std::string path = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml";
    wb_ = std::make_unique<Workbench>(scene::loadScene(path), path, o, config);
    target_ = std::make_unique<render::Framebuffer>(kW, kH);
  }
  void TearDown() override {
    wb_.reset();
    target_.reset();
    context_.reset();
  }
  void frame() {
    target_->bind();
    wb_->frame(Workbench::FrameInput{kW, kH, {}, {}});
    ++frames_;
    const render::Image shown = target_->read();
    const render::Image whole = wb_->redrawnInFull();
    ASSERT_EQ(shown.rgba.size(), whole.rgba.size());
    size_t differ = 0;
    for (size_t i = 0; i < shown.rgba.size(); i += 4)
      if (!std::equal(&shown.rgba[i], &shown.rgba[i] + 4, &whole.rgba[i])) ++differ;
    ASSERT_EQ(differ, 0u) << "frame " << frames_ << ": " << differ << " pixels differ";
    drawnAgain_ += wb_->frameTimes().uiPixels;
  }
  static constexpr int kW = 960, kH = 600;
  std::unique_ptr<render::HeadlessContext> context_;
  std::unique_ptr<Workbench> wb_;
  std::unique_ptr<render::Framebuffer> target_;
  int frames_ = 0;
  long long drawnAgain_ = 0;
};

TEST_F(WorkbenchDamage, EveryFrameEqualsAFullRedraw) {
  using K = InputEvent::Kind;
  wb_->apply(Command{Command::Kind::kRun});
  for (int i = 0; i < 40; ++i) ASSERT_NO_FATAL_FAILURE(frame());
  // Wait for a candidate with a motion, then play it (the viewport changes every frame).
  wb_->planner().waitFor(
      [](const planner::Snapshot& s) {
        return std::any_of(s.candidates.begin(), s.candidates.end(),
                           [](const planner::CandidateView& c) {
                             return c.candidate.motions[0] || c.candidate.motions[1];
                           });
      },
      120);
  for (int i = 0; i < 5; ++i) ASSERT_NO_FATAL_FAILURE(frame());
  wb_->queueInput({InputEvent{K::kKey, 0, 0, 0, 0, GLFW_KEY_P}});
  for (int i = 0; i < 40; ++i) ASSERT_NO_FATAL_FAILURE(frame());
  // The mouse sweeps the whole window (hover highlights, tooltips), then drags in the middle
  // (the viewport orbits, or whatever is there moves).
  for (int i = 0; i <= 30; ++i) {
    wb_->queueInput({InputEvent{K::kMouseMove, kW * (i / 30.f), kH * ((i * 7 % 30) / 30.f)}});
    ASSERT_NO_FATAL_FAILURE(frame());
  }
  wb_->queueInput({InputEvent{K::kMouseMove, kW * 0.5f, kH * 0.3f},
                   InputEvent{K::kMouseDown, kW * 0.5f, kH * 0.3f, 0}});
  for (int i = 0; i < 3; ++i) ASSERT_NO_FATAL_FAILURE(frame());
  for (int i = 1; i <= 6; ++i) {
    wb_->queueInput({InputEvent{K::kMouseMove, kW * 0.5f + 15.f * i, kH * 0.3f + 4.f * i}});
    ASSERT_NO_FATAL_FAILURE(frame());
  }
  wb_->queueInput({InputEvent{K::kMouseUp, kW * 0.5f + 90.f, kH * 0.3f + 24.f, 0}});
  // Step frames, jump keyframes, pause and the help window.
  for (int key : {GLFW_KEY_RIGHT, GLFW_KEY_RIGHT_BRACKET, GLFW_KEY_LEFT_BRACKET, GLFW_KEY_SPACE,
                  GLFW_KEY_F1, GLFW_KEY_F1}) {
    wb_->queueInput({InputEvent{K::kKey, 0, 0, 0, 0, key}});
    for (int i = 0; i < 3; ++i) ASSERT_NO_FATAL_FAILURE(frame());
  }
  // Something is drawn again, and much less than everything.
  EXPECT_GT(drawnAgain_, 0);
  EXPECT_LT(drawnAgain_, static_cast<long long>(frames_) * kW * kH);
}

}  // namespace
}  // namespace lgp::ui
