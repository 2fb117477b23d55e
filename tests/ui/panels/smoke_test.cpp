// Every panel headless for a few hundred frames with scripted input: keys step and run the
// search, clicks select tree nodes and candidates, drags scrub the solver trace and orbit the
// camera. Asserts what a user would see: the selection follows the clicks, nothing failed, no
// error in the log, and the frames are not blank.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "lgp/render/context.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

class WorkbenchSmoke : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
    context_ = std::make_unique<render::HeadlessContext>();
    planner::Options o;
    o.search.threads = 1;
    o.search.rollouts = 400;
    o.search.seed = 2;
    o.search.mode = search::Mode::kMcts;  // a tree that keeps growing while the UI steps it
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

  // One frame; every 25th is checked for content.
  void frame() {
    target_->bind();
    wb_->frame(Workbench::FrameInput{kW, kH, {}, {}});
    if (++frames_ % 25 == 0) expectNotBlank();
  }
  // Frames until the scripted input is consumed, plus `extra`.
  void drain(int extra = 2) {
    for (int guard = 0; wb_->inputPending() && guard < 100; ++guard) frame();
    for (int i = 0; i < extra; ++i) frame();
  }
  void key(int k, bool shift = false) {
    InputEvent e{InputEvent::Kind::kKey};
    e.key = k;
    e.shift = shift;
    wb_->queueInput({e});
    drain();
  }
  void drag(float x0, float y0, float x1, float y1, int button = 0) {
    using K = InputEvent::Kind;
    std::vector<InputEvent> ev{{K::kMouseMove, x0, y0}, {K::kMouseDown, x0, y0, button}};
    for (int i = 1; i <= 4; ++i)
      ev.push_back({K::kMouseMove, x0 + (x1 - x0) * i / 4, y0 + (y1 - y0) * i / 4});
    ev.push_back({K::kMouseUp, x1, y1, button});
    // Moves between button changes are applied one per frame only when separated: queue them
    // as separate batches so ImGui sees the drag progress.
    for (const InputEvent& e : ev) {
      wb_->queueInput({e});
      drain(1);
    }
  }
  void waitPaused(int iterations) {
    const auto s = wb_->planner().waitFor(
        [iterations](const planner::Snapshot& x) {
          return x.counters.iterations >= iterations && x.state != planner::RunState::kRunning;
        },
        60);
    ASSERT_GE(s->counters.iterations, iterations);
    drain(2);
  }
  void expectNotBlank() {
    const render::Image img = target_->read();
    std::set<std::uint32_t> colours;
    for (std::size_t p = 0; p < img.rgba.size(); p += 4 * 37)
      colours.insert(img.rgba[p] | img.rgba[p + 1] << 8 | img.rgba[p + 2] << 16);
    EXPECT_GT(colours.size(), 40u) << "frame " << frames_ << " looks blank";
  }

  static constexpr int kW = 1280, kH = 720;
  std::unique_ptr<render::HeadlessContext> context_;
  std::unique_ptr<Workbench> wb_;
  std::unique_ptr<render::Framebuffer> target_;
  int frames_ = 0;
};

TEST_F(WorkbenchSmoke, EveryPanelWithScriptedInput) {
  UiState& ui = wb_->ui();
  for (int i = 0; i < 5; ++i) frame();
  key(GLFW_KEY_S);  // step 1
  waitPaused(1);
  EXPECT_EQ(wb_->snapshot().counters.iterations, 1);
  EXPECT_FALSE(ui.lastPath.empty());
  key(GLFW_KEY_S, /*shift=*/true);  // step 10
  waitPaused(11);
  EXPECT_EQ(wb_->snapshot().counters.iterations, 11);
  key(GLFW_KEY_SPACE);  // run ...
  for (int i = 0; i < 20; ++i) frame();
  key(GLFW_KEY_SPACE);  // ... and pause (or it finished its budget meanwhile)
  waitPaused(12);

  // Click three tree nodes: the selection follows each click.
  ui.treeFitRequested = true;
  frame();
  int clicked = 0;
  for (const int want : {1, 2, 3}) {
    auto it = ui.nodesOnScreen.find(want);
    if (it == ui.nodesOnScreen.end()) continue;
    wb_->queueInput(clickAt(it->second.x, it->second.y));
    drain();
    EXPECT_EQ(ui.selectedNode, want);
    ++clicked;
  }
  EXPECT_GT(clicked, 0) << "no node of the tree was on screen";

  // Select the best candidate (its thumbnail selects its deepest node: a real structure, not a
  // first placement that starts at its optimum), re-run level 1 for it, then scrub the solver
  // trace from its end to its start.
  ASSERT_TRUE(ui.itemRects.count("candidate.0"));
  {
    const ItemRect c = ui.itemRects["candidate.0"];
    wb_->queueInput(clickAt(c.cx(), c.cy()));
    drain();
    EXPECT_EQ(ui.selectedNode, wb_->snapshot().candidates.front().candidate.node);
  }
  ASSERT_TRUE(ui.itemRects.count("inspector.rerun"));
  const ItemRect rerun = ui.itemRects["inspector.rerun"];
  wb_->queueInput(clickAt(rerun.cx(), rerun.cy()));
  drain(3);
  ASSERT_TRUE(ui.inspection.has_value());
  EXPECT_TRUE(ui.inspection->error.empty()) << ui.inspection->error;
  EXPECT_EQ(ui.inspection->node, ui.selectedNode);
  EXPECT_FALSE(ui.inspection->level1.terms.empty());
  ASSERT_GT(ui.inspection->level1.result.report.trace.size(), 2u);
  {
    ASSERT_TRUE(ui.itemRects.count("solver.slider"));
    const ItemRect s = ui.itemRects["solver.slider"];
    EXPECT_EQ(ui.solverIteration,
              static_cast<int>(ui.inspection->level1.result.report.trace.size()) - 1);
    drag(s.x1 - 3, s.cy(), s.x0 - 20, s.cy());
    EXPECT_EQ(ui.solverIteration, 0);
  }

  // Candidates: click the second, overlay the first as ghosts. The refinement thread goes on
  // while the search is paused and may reorder the candidates (a refuted one moves down, the
  // picked one is followed to its new place): wait until it is done, so that the thumbnail
  // clicked is the one read.
  wb_->planner().waitFor(
      [](const planner::Snapshot& x) {
        return x.state != planner::RunState::kRunning && x.refining == 0;
      },
      120);
  drain(2);
  const int candidates = static_cast<int>(wb_->snapshot().candidates.size());
  ASSERT_GE(candidates, 2);
  const ItemRect c1 = ui.itemRects["candidate.1"];
  wb_->queueInput(clickAt(c1.cx(), c1.cy()));
  drain();
  EXPECT_EQ(ui.selectedCandidate, 1);
  const ItemRect g0 = ui.itemRects["ghost.0"];
  wb_->queueInput(clickAt(g0.x0 + 8, g0.cy()));
  drain();
  EXPECT_EQ(ui.ghostCandidate, 0);

  // Playback: the best candidate's motion (levels 2 and 3 run beside the search). A selection
  // shows its end; P plays from the start, the arrows step frames, the brackets keyframes, a
  // drag on the timeline scrubs.
  {
    // The ranking and the clips must hold still for the keys below: pause the search and wait
    // until the refinement of the best candidates is done (else a level-3 path replacing the
    // level-2 keyframes, or a new best, changes the clip between two key presses).
    wb_->planner().pause();
    const auto s = wb_->planner().waitFor(
        [](const planner::Snapshot& x) {
          if (x.candidates.empty() || x.state == planner::RunState::kRunning) return false;
          const search::Candidate& c = x.candidates.front().candidate;
          return x.refining == 0 && (c.motions[1] || c.motions[0] || c.trajectory);
        },
        120);
    drain(2);
    const ItemRect c0 = ui.itemRects["candidate.0"];
    wb_->queueInput(clickAt(c0.cx(), c0.cy()));
    drain();
    ASSERT_FALSE(s->candidates.empty());
    drain(2);
    ASSERT_TRUE(ui.clip) << "no level-2 or 3 motion for the best candidate";
    const Clip& clip = *ui.clip;
    ASSERT_GT(clip.numFrames(), 2);
    EXPECT_DOUBLE_EQ(ui.playback.time, clip.duration());
    EXPECT_FALSE(ui.playback.playing);
    key(GLFW_KEY_P);
    EXPECT_TRUE(ui.playback.playing);
    EXPECT_GT(ui.playback.time, 0.0);
    EXPECT_LT(ui.playback.time, clip.duration());
    key(GLFW_KEY_P);
    EXPECT_FALSE(ui.playback.playing);
    const double paused = ui.playback.time;
    for (int i = 0; i < 3; ++i) frame();
    EXPECT_EQ(ui.playback.time, paused);
    key(GLFW_KEY_RIGHT);
    EXPECT_GT(ui.playback.time, paused);
    EXPECT_EQ(ui.playback.time, stepFrame(clip, paused, 1));
    key(GLFW_KEY_LEFT);
    key(GLFW_KEY_LEFT);
    EXPECT_LT(ui.playback.time, paused);
    ASSERT_FALSE(clip.keyframes.empty());
    key(GLFW_KEY_RIGHT_BRACKET);
    const double keyframe = ui.playback.time;
    EXPECT_NE(std::find_if(clip.keyframes.begin(), clip.keyframes.end(),
                           [&](int k) { return clip.times[k] == keyframe; }),
              clip.keyframes.end());
    key(GLFW_KEY_PAGE_DOWN);
    EXPECT_GE(ui.playback.time, keyframe);
    key(GLFW_KEY_LEFT_BRACKET);
    EXPECT_LE(ui.playback.time, keyframe);
    // Toggles: loop, trails, follow, robot, pairs; each key flips its flag.
    const Playback before = ui.playback;
    for (int k : {GLFW_KEY_L, GLFW_KEY_T, GLFW_KEY_F, GLFW_KEY_B, GLFW_KEY_M}) key(k);
    EXPECT_NE(ui.playback.loop, before.loop);
    EXPECT_NE(ui.playback.trails, before.trails);
    EXPECT_NE(ui.playback.follow, before.follow);
    EXPECT_NE(ui.playback.showRobot, before.showRobot);
    EXPECT_NE(ui.playback.markers, before.markers);
    key(GLFW_KEY_B);  // the robot back
    EXPECT_TRUE(ui.playback.showRobot);
    // A drag on the scrub bar from its start to its middle: time follows the mouse.
    ASSERT_TRUE(ui.itemRects.count("timeline.scrub"));
    const ItemRect bar = ui.itemRects["timeline.scrub"];
    drag(bar.x0 + 1, bar.cy(), bar.cx(), bar.cy());
    EXPECT_NEAR(ui.playback.time, 0.5 * clip.duration(), 0.02 * clip.duration());
    // The play button plays (trails, follow and pairs on: the viewport renders every frame).
    const double scrubbed = ui.playback.time;
    const ItemRect play = ui.itemRects["timeline.play"];
    wb_->queueInput(clickAt(play.cx(), play.cy()));
    drain(5);
    EXPECT_TRUE(ui.playback.playing);
    EXPECT_NE(ui.playback.time, scrubbed);
    EXPECT_GT(wb_->frameTimes().viewsRendered, 0);
    key(GLFW_KEY_P);
    EXPECT_FALSE(ui.playback.playing);
  }

  // Viewport: a drag orbits, a click picks a body.
  const ItemRect v = ui.itemRects["viewport.image"];
  const float azimuth = ui.camera.azimuth;
  drag(v.cx() - 60, v.cy(), v.cx() + 60, v.cy());
  EXPECT_NE(ui.camera.azimuth, azimuth);
  // Home resets the camera to the view that fits the scene.
  key(GLFW_KEY_HOME);
  EXPECT_FLOAT_EQ(ui.camera.azimuth, azimuth);
  // Tree: the wheel zooms, the list view and the around-selection scope draw.
  const ItemRect t = ui.itemRects["tree.canvas"];
  const float zoom = ui.treeZoom;
  wb_->queueInput(
      {{InputEvent::Kind::kMouseMove, t.cx(), t.cy()}, {InputEvent::Kind::kWheel, 0, 0, 0, 2.f}});
  drain();
  EXPECT_GT(ui.treeZoom, zoom);
  ui.treeScope = TreeScope::kAroundSelection;
  for (int i = 0; i < 10; ++i) frame();
  ui.treeAsList = true;
  for (int i = 0; i < 10; ++i) frame();
  ui.treeAsList = false;
  key(GLFW_KEY_F1);
  EXPECT_TRUE(ui.showHelp);
  for (int i = 0; i < 10; ++i) frame();
  key(GLFW_KEY_F1);
  EXPECT_FALSE(ui.showHelp);

  // Run to the end of the budget while drawing, then reset.
  key(GLFW_KEY_SPACE);
  for (int i = 0; frames_ < 300 || (i < 2000 && wb_->busy()); ++i) frame();
  key(GLFW_KEY_R);
  wb_->planner().waitFor([](const planner::Snapshot& s) { return s.totalNodes == 1; }, 30);
  drain(5);
  EXPECT_EQ(wb_->snapshot().totalNodes, 1);
  EXPECT_EQ(ui.selectedNode, -1);

  EXPECT_GE(frames_, 300);
  EXPECT_NE(wb_->snapshot().state, planner::RunState::kFailed) << wb_->snapshot().message;
  for (const LogEntry& e : ui.log) EXPECT_NE(e.level, LogLevel::kError) << e.text;
}

// The tree graph at a level of detail: a click on an aggregate shows its nodes, a double-click
// on a node gathers its children again, the tooltip keeps off the hovered node, and no drag or
// wheel loses the tree.
TEST_F(WorkbenchSmoke, TreeAggregatesExpandCollapseAndTheViewStaysBounded) {
  UiState& ui = wb_->ui();
  wb_->apply(Command{Command::Kind::kStep, 200});
  waitPaused(200);
  ui.treeFitRequested = true;
  drain(3);
  ASSERT_FALSE(ui.aggregatesOnScreen.empty()) << "200 nodes in a 384-pixel panel: aggregates";
  const ItemRect canvas = ui.itemRects["tree.canvas"];
  auto inCanvas = [&](const NodeOnScreen& p) {
    return p.x >= canvas.x0 && p.x <= canvas.x1 && p.y >= canvas.y0 && p.y <= canvas.y1;
  };
  for (const auto& [id, p] : ui.nodesOnScreen) EXPECT_TRUE(inCanvas(p)) << "Fit: node " << id;
  for (const auto& [id, p] : ui.aggregatesOnScreen) EXPECT_TRUE(inCanvas(p)) << "Fit: " << id;

  // Click the aggregate that holds the most: its node's children all show.
  int parent = -1;
  for (const auto& [id, p] : ui.aggregatesOnScreen)
    if (parent < 0 || id < parent) parent = id;  // the shallowest: the root's, else one near it
  const NodeOnScreen a = ui.aggregatesOnScreen[parent];
  wb_->queueInput(clickAt(a.x, a.y));
  drain(3);
  EXPECT_TRUE(ui.treeExpanded.count(parent));
  EXPECT_FALSE(ui.aggregatesOnScreen.count(parent));
  for (const planner::TreeNode& t : wb_->snapshot().nodes) {
    if (t.parent != parent) continue;
    EXPECT_TRUE(ui.nodesOnScreen.count(t.id)) << "child " << t.id;
  }

  // Hover that node: the tooltip is beside it, off its disc.
  ASSERT_TRUE(ui.nodesOnScreen.count(parent));
  NodeOnScreen n = ui.nodesOnScreen[parent];
  wb_->queueInput({{InputEvent::Kind::kMouseMove, n.x, n.y}});
  drain(3);
  EXPECT_EQ(ui.hoveredNode, parent);
  ASSERT_TRUE(ui.itemRects.count("tree.tooltip"));
  const ItemRect tip = ui.itemRects["tree.tooltip"];
  EXPECT_TRUE(tip.x0 > n.x + n.radius || tip.x1 < n.x - n.radius || tip.y0 > n.y + n.radius ||
              tip.y1 < n.y - n.radius)
      << "tooltip " << tip.x0 << "," << tip.y0 << " - " << tip.x1 << "," << tip.y1
      << " over the node at " << n.x << "," << n.y;
  EXPECT_LE(tip.x1, canvas.x0) << "at 1280x720 the tooltip is beside the tree, not over it";

  // Double-click it: its children are one aggregate again.
  std::vector<InputEvent> twice = clickAt(n.x, n.y);
  for (const InputEvent& e : clickAt(n.x, n.y)) twice.push_back(e);
  wb_->queueInput(twice);
  drain(3);
  EXPECT_TRUE(ui.treeCollapsed.count(parent));
  EXPECT_FALSE(ui.treeExpanded.count(parent));
  EXPECT_TRUE(ui.aggregatesOnScreen.count(parent));
  EXPECT_EQ(ui.selectedNode, parent);

  // Drag the tree far off, several times, and zoom far out: part of it stays in the canvas.
  for (int i = 0; i < 4; ++i) drag(canvas.cx(), canvas.cy(), canvas.x1 + 400, canvas.y1 + 300);
  EXPECT_FALSE(ui.treeAutoFit);
  auto anyInside = [&] {
    for (const auto& [id, p] : ui.nodesOnScreen)
      if (inCanvas(p)) return true;
    for (const auto& [id, p] : ui.aggregatesOnScreen)
      if (inCanvas(p)) return true;
    return false;
  };
  EXPECT_TRUE(anyInside()) << "pan " << ui.treePanX << ", " << ui.treePanY;
  const float zoom = ui.treeZoom;
  wb_->queueInput({{InputEvent::Kind::kMouseMove, canvas.cx(), canvas.cy()},
                   {InputEvent::Kind::kWheel, 0, 0, 0, -40.f}});
  drain();
  EXPECT_LT(ui.treeZoom, zoom);
  EXPECT_GT(ui.treeZoom, 0.05f * zoom);
  EXPECT_TRUE(anyInside());
  // The Expand button shows every child of the selection; Auto forgets it all and fits.
  const ItemRect expand = ui.itemRects["tree.expand"];
  wb_->queueInput(clickAt(expand.cx(), expand.cy()));
  drain(2);
  EXPECT_TRUE(ui.treeExpanded.count(parent));
  const ItemRect autoButton = ui.itemRects["tree.auto"];
  wb_->queueInput(clickAt(autoButton.cx(), autoButton.cy()));
  drain(2);
  EXPECT_TRUE(ui.treeExpanded.empty());
  EXPECT_TRUE(ui.treeCollapsed.empty());
  EXPECT_TRUE(anyInside());
}

}  // namespace
}  // namespace lgp::ui
