// Every panel's text fits at the default 1280x720 and at 1024x600: the workbench is rendered
// headless in the states a user sees (after a search of tower12 with its paths, the tree as a
// graph and as a list, each solver tab, the help, export and browser windows, a path playing,
// an infeasible node) and TextAudit (text_audit.hpp) lists every line whose characters a window,
// a cell, a button or a canvas cuts off. Cuts at the edge of a window that scrolls that way are
// allowed (a scrollbar shows there is more); every other cut fails with the window and the line.
#include "lgp/ui/text_fit.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>

#include "lgp/render/context.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/ui/text_audit.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

// The audit itself, on text drawn by hand into a clip rectangle of known size.
class TextAuditTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(400, 300);
    io.DeltaTime = 1.f / 60;
    audit_ = std::make_unique<TextAudit>(io.Fonts);
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  void TearDown() override {
    audit_.reset();
    ImGui::DestroyContext();
  }
  // "hello world" at x0 inside a window, clipped to [clipX0, clipX1] horizontally.
  std::vector<ClippedText> draw(float x0, float clipX0, float clipX1, bool fineClip) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(400, 300));
    ImGui::Begin("audit", nullptr, ImGuiWindowFlags_NoDecoration);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    // A triangle first (3 indices, as a combo's arrow): the glyphs' quads after it are found.
    dl->AddTriangleFilled(ImVec2(10, 10), ImVec2(20, 10), ImVec2(15, 20), 0xffffffff);
    const ImVec4 clip(clipX0, 50, clipX1, 80);
    if (fineClip) {
      dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(x0, 60), 0xffffffff, "hello world",
                  nullptr, 0, &clip);
    } else {
      dl->PushClipRect(ImVec2(clip.x, clip.y), ImVec2(clip.z, clip.w));
      dl->AddText(ImVec2(x0, 60), 0xffffffff, "hello world");
      dl->PopClipRect();
    }
    ImGui::End();
    ImGui::Render();
    return audit_->find(*ImGui::GetDrawData());
  }
  float width(const char* s) { return ImGui::CalcTextSize(s).x; }
  std::unique_ptr<TextAudit> audit_;
};

TEST_F(TextAuditTest, TextInsideItsClipIsNotReported) {
  for (bool fine : {false, true}) {
    ImGui::NewFrame();
    const float w = width("hello world");
    ImGui::EndFrame();
    EXPECT_TRUE(draw(100, 99, 100 + w + 1, fine).empty()) << "fine clip " << fine;
  }
}

TEST_F(TextAuditTest, EveryCutIsFoundWhereverTheEdgeFalls) {
  // The edge at every pixel across the line, including inside the space and between letters,
  // where ImGui emits no glyph at all for what follows: each is a cut on the right.
  ImGui::NewFrame();
  const float w = width("hello world");
  const float inkEnd = width("hello worl") + 1;  // the "d" starts here
  ImGui::EndFrame();
  for (bool fine : {false, true}) {
    for (float edge = 101; edge < 100 + inkEnd; edge += 1) {
      const std::vector<ClippedText> c = draw(100, 90, edge, fine);
      ASSERT_EQ(c.size(), 1u) << "edge " << edge << " fine " << fine;
      EXPECT_EQ(c[0].text, "helloworld");  // the space has no ink and draws no glyph
      EXPECT_TRUE(c[0].right);
      EXPECT_FALSE(c[0].left);
      EXPECT_EQ(c[0].window, "audit");
      EXPECT_FALSE(c[0].scrollsHorizontally);
    }
    // Cut on the left: the line starts before the clip.
    const std::vector<ClippedText> l = draw(100, 110, 100 + w + 5, fine);
    ASSERT_EQ(l.size(), 1u);
    EXPECT_TRUE(l[0].left);
    EXPECT_FALSE(l[0].right);
  }
}

// Wrapping and eliding, measured with ImGui's default font (7 px a character).
class TextFit : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(400, 300);
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    ImGui::NewFrame();
    ch_ = ImGui::CalcTextSize("x").x;
  }
  void TearDown() override {
    ImGui::EndFrame();
    ImGui::DestroyContext();
  }
  float ch_ = 0;
};

TEST_F(TextFit, WrapsAtSpacesNeverInsideANumber) {
  // ImGui's TextWrapped breaks after '.', giving "best score 40." and "5".
  const auto lines = wrapAtSpaces("best score 40.5", 13 * ch_);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "best score");
  EXPECT_EQ(lines[1], "40.5");
  // Every line fits; nothing is lost but the spaces broken at.
  const std::string text = "level 1 (best of 5): feasible, r 29.5, f 3.3e-14, violation 0";
  std::string joined;
  for (const std::string& l : wrapAtSpaces(text, 20 * ch_)) {
    EXPECT_LE(ImGui::CalcTextSize(l.c_str()).x, 20 * ch_) << l;
    joined += (joined.empty() ? "" : " ") + l;
  }
  EXPECT_EQ(joined, text);
  // Later lines narrower (a hanging indent); '\n' breaks; a word longer than a line is cut.
  const auto indented = wrapAtSpaces("aaa bbb ccc", 7 * ch_, 3 * ch_);
  EXPECT_EQ(indented, (std::vector<std::string>{"aaa bbb", "ccc"}));
  EXPECT_EQ(wrapAtSpaces("one\ntwo", 100 * ch_), (std::vector<std::string>{"one", "two"}));
  const auto cut = wrapAtSpaces("/a/very/long/path.yaml", 8 * ch_);
  EXPECT_EQ(cut, (std::vector<std::string>{"/a/very/", "long/pat", "h.yaml"}));
}

TEST_F(TextFit, ElidesWithDotsAndPicksTheLongestThatFits) {
  EXPECT_EQ(elide("short", 10 * ch_), "short");
  const std::string e = elide("(place-cup-on-block cup board3 block1)", 12 * ch_);
  EXPECT_EQ(e, "(place-cu...");
  EXPECT_LE(ImGui::CalcTextSize(e.c_str()).x, 12 * ch_);
  EXPECT_EQ(elide("abcdef", 2 * ch_), "");
  EXPECT_EQ(firstThatFits({"carry cyl3", "carry", "c"}, 6 * ch_), "carry");
  EXPECT_EQ(firstThatFits({"carry cyl3", "carry", "c"}, 0.5f * ch_), "");
}

// The workbench in each state at both sizes.
class WorkbenchTextFit : public ::testing::TestWithParam<std::pair<int, int>> {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
    context_ = std::make_unique<render::HeadlessContext>();
    const std::string path = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower12.yaml";
    scene::Scene scene = scene::loadScene(path);
    planner::Options o;
    o.search = planner::searchOptionsFromScene(scene);
    o.search.threads = 1;
    o.search.rollouts = 200;
    o.search.seconds = 1e9;
    const planner::RefineOptions refine = o.refine;
    o.refine.levels = 1;
    WorkbenchConfig config;
    config.headless = true;
    config.textAudit = true;
    wb_ = std::make_unique<Workbench>(std::move(scene), path, o, config);
    wb_->ui().showTimings = true;  // the frame time and search time rows are part of the panel
    wb_->planner().start();
    wb_->planner().waitFor(
        [](const planner::Snapshot& s) { return s.state == planner::RunState::kFinished; }, 1e9);
    planner::Options later = o;
    planner::fitToScene(later.search, wb_->scene());
    later.refine = refine;
    wb_->planner().setOptions(later);
    wb_->planner().waitFor(
        [&](const planner::Snapshot& s) {
          return s.levels == refine.levels && s.refining == 0 &&
                 s.state != planner::RunState::kRunning;
        },
        1e9);
    const auto [w, h] = GetParam();
    target_ = std::make_unique<render::Framebuffer>(w, h);
    frame();
    ASSERT_FALSE(wb_->snapshot().candidates.empty());
    wb_->ui().selectedNode = wb_->snapshot().candidates.front().candidate.node;
    wb_->apply(Command{Command::Kind::kRerunLevel1});
    wb_->finishInspection();
    frames(3);
  }
  void TearDown() override {
    wb_.reset();
    target_.reset();
    context_.reset();
  }
  void frame() {
    target_->bind();
    const auto [w, h] = GetParam();
    wb_->frame(Workbench::FrameInput{w, h, {}, {}});
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) frame();
  }
  // Every window that scrolls vertically at `fraction` of its range (0: the top), applied at
  // their next Begin.
  static void scrollEveryWindow(float fraction) {
    for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
      if (w->ScrollMax.y > 0) ImGui::SetScrollY(w, fraction * w->ScrollMax.y);
  }
  // Every cut that no scrollbar accounts for, with the windows scrolled to the top, the middle
  // and the bottom (what lies below a window's edge is not drawn until it is scrolled to).
  void expectAllTextFits(const std::string& state) {
    std::ostringstream cuts;
    std::set<std::string> seen;
    for (float fraction : {0.f, 0.5f, 1.f}) {
      scrollEveryWindow(fraction);
      frames(2);
      for (const ClippedText& c : wb_->clippedText()) {
        const bool horizontal = (c.left || c.right) && !c.scrollsHorizontally;
        const bool vertical = (c.top || c.bottom) && !c.scrollsVertically;
        if (std::getenv("LGP_AUDIT_ALL"))
          std::printf("all [%s] %s sx %d sy %d r %d b %d\n", c.window.c_str(), c.text.c_str(),
                      c.scrollsHorizontally, c.scrollsVertically, c.right, c.bottom);
        if (!horizontal && !vertical) continue;
        if (!seen.insert(c.window + "|" + c.text).second) continue;
        cuts << "\n  [" << c.window << "] \"" << c.text << "\" at (" << c.x << ", " << c.y
             << ") cut on the" << (c.left ? " left" : "") << (c.right ? " right" : "")
             << (c.top ? " top" : "") << (c.bottom ? " bottom" : "");
      }
    }
    scrollEveryWindow(0);
    frames(2);
    EXPECT_TRUE(seen.empty()) << state << " at " << GetParam().first << "x" << GetParam().second
                              << ": " << seen.size() << " lines cut:" << cuts.str();
  }
  std::unique_ptr<render::HeadlessContext> context_;
  std::unique_ptr<Workbench> wb_;
  std::unique_ptr<render::Framebuffer> target_;
};

TEST_P(WorkbenchTextFit, EveryPanelAfterASearchWithItsPaths) {
  expectAllTextFits("the best candidate selected, tree graph, level 1");
  for (SolverTab tab : {SolverTab::kLevel2, SolverTab::kLevel3, SolverTab::kPath}) {
    wb_->ui().solverTabRequest = tab;
    frames(3);
    expectAllTextFits("solver tab " + std::to_string(static_cast<int>(tab)));
  }
  wb_->ui().treeAsList = true;
  frames(3);
  expectAllTextFits("tree as a list");
  wb_->ui().playback.time = 0.5 * (wb_->ui().clip ? wb_->ui().clip->duration() : 0);
  frames(2);
  expectAllTextFits("the path half played");
}

TEST_P(WorkbenchTextFit, HelpExportAndBrowserWindows) {
  wb_->ui().showHelp = true;
  frames(3);
  expectAllTextFits("help window");
  wb_->ui().showHelp = false;
  wb_->ui().exported = {"./tower12-plan.json", "./tower12-tree.json", "./tower12.yaml",
                        "./tower12-tower.pddl", "./tower12-screenshot.png"};
  wb_->ui().showExported = true;
  frames(3);
  expectAllTextFits("exported window");
  wb_->ui().showExported = false;
  wb_->ui().browsingScene = true;
  frames(3);
  expectAllTextFits("scene browser");
}

TEST_P(WorkbenchTextFit, AnInfeasibleNodeExplained) {
  const planner::Snapshot& s = wb_->snapshot();
  int infeasible = -1;
  for (const auto& n : s.nodes)
    if (n.visits > 0 && n.levels[0].evaluations > 0 && !n.levels[0].feasible) infeasible = n.id;
  if (infeasible < 0) GTEST_SKIP() << "the search found no infeasible node";
  wb_->ui().selectedNode = infeasible;
  frames(1);
  wb_->apply(Command{Command::Kind::kRerunLevel1});
  wb_->finishInspection();
  frames(3);
  expectAllTextFits("an infeasible node re-run");
}

TEST_P(WorkbenchTextFit, NothingSelectedAndAFreshSearch) {
  // The hints a first look shows: no node selected (each solver tab), then a reset search.
  wb_->ui().selectedNode = -1;
  wb_->ui().inspection.reset();
  frames(2);
  for (SolverTab tab : {SolverTab::kLevel1, SolverTab::kLevel2, SolverTab::kPath}) {
    wb_->ui().solverTabRequest = tab;
    frames(3);
    expectAllTextFits("no node selected, solver tab " + std::to_string(static_cast<int>(tab)));
  }
  wb_->apply(Command{Command::Kind::kReset});
  wb_->planner().waitFor(
      [](const planner::Snapshot& s) { return s.state != planner::RunState::kRunning; }, 60);
  frames(3);
  expectAllTextFits("after Reset");
}

INSTANTIATE_TEST_SUITE_P(Sizes, WorkbenchTextFit,
                         ::testing::Values(std::pair{1280, 720}, std::pair{1024, 600}),
                         [](const auto& info) {
                           return std::to_string(info.param.first) + "x" +
                                  std::to_string(info.param.second);
                         });

}  // namespace
}  // namespace lgp::ui
