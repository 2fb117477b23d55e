// The analysis panels headless (issue 12): the physics replay of the selected candidate through
// the Simulate button, and a "Why infeasible" row selected with a scripted click. Assert what a
// user sees: the verdict, the clip the timeline gets, the bodies highlighted, where it jumps.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "lgp/core/file.hpp"
#include "lgp/render/context.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/ui/explain.hpp"
#include "lgp/ui/tree_graph.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

class WorkbenchAnalysis : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
    context_ = std::make_unique<render::HeadlessContext>();
    target_ = std::make_unique<render::Framebuffer>(kW, kH);
  }
  void TearDown() override {
    wb_.reset();
    target_.reset();
    context_.reset();
  }
  // A finished search of `scene` (one thread, `rollouts` iterations), refinement included.
  void plan(const std::string& scene, int rollouts, search::Mode mode, bool boundStop) {
    planner::Options o;
    o.search.threads = 1;
    o.search.rollouts = rollouts;
    o.search.seed = 1;
    o.search.mode = mode;
    o.search.boundStop = boundStop;
    o.search.seconds = 1e9;
    WorkbenchConfig config;
    config.headless = true;
    const std::string path = std::string(LGP_SOURCE_DIR) + "/assets/scenes/" + scene;
    wb_ = std::make_unique<Workbench>(scene::loadScene(path), path, o, config);
    wb_->planner().start();
    const auto s = wb_->planner().waitFor(
        [](const planner::Snapshot& x) {
          return (x.state == planner::RunState::kFinished && x.refining == 0) ||
                 x.state == planner::RunState::kFailed;
        },
        600);
    ASSERT_EQ(s->state, planner::RunState::kFinished) << s->message;
    for (int i = 0; i < 3; ++i) frame();
  }
  void frame() {
    target_->bind();
    wb_->frame(Workbench::FrameInput{kW, kH, {}, {}});
  }
  void click(const std::string& item) {
    ASSERT_TRUE(wb_->ui().itemRects.count(item)) << item << " was not drawn";
    ItemRect r = wb_->ui().itemRects.at(item);
    // Below the bottom of its panel: scroll it into view first, as a user would.
    for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
      if (w->ParentWindow || r.cx() < w->Pos.x || r.cx() > w->Pos.x + w->Size.x) continue;
      if (r.y0 < w->Pos.y || r.y0 > w->Pos.y + w->Size.y + 200) continue;
      const float below = r.y1 - (w->InnerRect.Max.y - 4);
      if (below <= 0) break;
      ImGui::SetScrollY(w, w->Scroll.y + below);
      frame();
      frame();
      r = wb_->ui().itemRects.at(item);
      break;
    }
    wb_->queueInput(clickAt(r.cx(), r.cy()));
    for (int guard = 0; wb_->inputPending() && guard < 20; ++guard) frame();
    frame();
  }
  bool logged(const std::string& text) const {
    for (const LogEntry& e : wb_->ui().log)
      if (e.text.find(text) != std::string::npos) return true;
    return false;
  }

  static constexpr int kW = 1280, kH = 720;
  std::unique_ptr<render::HeadlessContext> context_;
  std::unique_ptr<Workbench> wb_;
  std::unique_ptr<render::Framebuffer> target_;
};

TEST_F(WorkbenchAnalysis, SimulateReplaysTheEndConfigurationThatStands) {
  plan("tower3.yaml", 30, search::Mode::kGuided, true);
  UiState& ui = wb_->ui();
  ASSERT_FALSE(wb_->snapshot().candidates.empty());
  ASSERT_EQ(ui.selectedCandidate, 0);  // the best, followed until the user picks one
  ui.selectedNode = wb_->snapshot().candidates[0].candidate.node;
  frame();
  click("inspector.simulate");  // the button queues Command::kSimulate
  wb_->finishPhysics();
  ASSERT_TRUE(ui.physicsClip);
  const Clip& c = *ui.physicsClip;
  EXPECT_EQ(c.source, ClipSource::kPhysics);
  EXPECT_EQ(c.caption, "stands");
  EXPECT_EQ(c.candidate, 0);
  // 3 s at 60 samples per second, the start included; every body in every frame.
  EXPECT_EQ(c.numFrames(), 181);
  EXPECT_NEAR(c.duration(), 3.0, 1e-9);
  EXPECT_EQ(c.bodies.front().size(), static_cast<std::size_t>(wb_->snapshot().model->size()));
  ASSERT_EQ(c.phases.size(), 1u);
  EXPECT_EQ(c.phases[0].label, "physics: stands");
  // The robot stands where the plan left it: its last keyframe when levels 2/3 recorded one.
  // The robot stands where the plan left it (its last keyframe), in every frame.
  const VecX end = endRobot(wb_->snapshot().candidates[0]);
  ASSERT_EQ(end.size(), wb_->snapshot().model->robot.coordinates()) << "tower3 has a robot";
  ASSERT_EQ(c.robot.size(), c.times.size());
  EXPECT_EQ(c.robot.back(), end);
  // It plays from the start (the frame after the command advanced it by one frame time).
  EXPECT_TRUE(ui.playback.showPhysics);
  EXPECT_TRUE(ui.playback.playing);
  EXPECT_LT(ui.playback.time, 0.1);
  EXPECT_TRUE(ui.playback.highlightBodies.empty());  // nothing fell
  EXPECT_TRUE(logged("physics replay of candidate #1: stands")) << "verdict not logged";
  for (int i = 0; i < 5; ++i) frame();
  EXPECT_FALSE(ui.physicsPending);
  EXPECT_EQ(ui.clip, ui.physicsClip);  // the timeline plays the replay
  // Another selection drops the replay.
  ui.selectedCandidate = -1;
  ui.candidateChosen = true;
  frame();
  EXPECT_FALSE(ui.physicsClip);
  EXPECT_FALSE(ui.playback.showPhysics);
}

// Nodes that no candidate passes through and whose best evaluation was infeasible, explained by
// another state than their own (a rollout beyond them or a descendant's): issue #13's case.
std::vector<int> infeasibleOffThePaths(const planner::Snapshot& s) {
  std::vector<char> onCandidate(s.nodes.size(), 0);
  for (const planner::CandidateView& c : s.candidates)
    for (int id : pathTo(s, c.candidate.node)) onCandidate[id] = 1;
  std::vector<int> out;
  for (const planner::TreeNode& n : s.nodes)
    if (!onCandidate[n.id] && n.visits > 0 && !n.levels[0].feasible &&
        n.bestStateHash != n.stateHash)
      out.push_back(n.id);
  return out;
}

// Issue #13: "Re-run level 1" on such a node used to solve the node's own, mostly empty state
// ("feasible, nothing placed") while its tooltip said infeasible. Clicked in the inspector, the
// re-run now solves the final state of the node's best evaluation: infeasible, with violations,
// the inspector naming that sequence.
TEST_F(WorkbenchAnalysis, RerunOfANodeOffTheCandidatesPathsSolvesItsInfeasibleBestEvaluation) {
  plan("tower6.yaml", 60, search::Mode::kMcts, false);
  UiState& ui = wb_->ui();
  const planner::Snapshot& s = wb_->snapshot();
  const std::vector<int> nodes = infeasibleOffThePaths(s);
  ASSERT_FALSE(nodes.empty()) << "no infeasible node off the candidates' paths";
  for (std::size_t k = 0; k < nodes.size() && k < 3; ++k) {
    const planner::TreeNode& t = s.nodes[nodes[k]];
    ui.selectedNode = t.id;
    frame();  // the inspector shows the planner's account of the node
    ASSERT_TRUE(ui.nodeInfo);
    ASSERT_EQ(ui.nodeInfo->answer.node, t.id);
    ASSERT_TRUE(ui.nodeInfo->answer.evaluated) << ui.nodeInfo->answer.reason;
    click("inspector.rerun");
    wb_->finishInspection();
    frame();
    ASSERT_TRUE(ui.inspection) << "node " << t.id << ": the button did not re-run";
    const NodeInspection& in = *ui.inspection;
    ASSERT_EQ(in.node, t.id);
    ASSERT_TRUE(in.error.empty()) << in.error;
    EXPECT_FALSE(in.level1.result.feasible) << "node " << t.id << ": " << in.source;
    EXPECT_FALSE(in.violations.empty()) << "node " << t.id;
    EXPECT_GT(in.level1.result.report.iterations, 0) << "something was placed and solved";
    // What was re-run: the best evaluation's final state and sequence, as the inspector says.
    EXPECT_EQ(in.evaluation.stateHash, t.bestStateHash);
    EXPECT_EQ(static_cast<int>(in.evaluation.actionTexts.size()), t.bestActions);
    EXPECT_NE(in.facts, ui.nodeInfo->facts) << "the node's own state was re-run";
    const std::string want = "best evaluation through this node: " + std::to_string(t.bestActions) +
                             " actions, infeasible";
    EXPECT_EQ(in.source.rfind(want, 0), 0u) << in.source;
    EXPECT_EQ(in.source.find("from the cache") != std::string::npos, t.bestFromCache) << in.source;
    EXPECT_TRUE(logged("level-1 re-run of node " + std::to_string(t.id) + ": r - f = "));
    EXPECT_NEAR(in.level1.result.score - s.options.infeasiblePenalty, t.best, 1e-6)
        << "the re-run reproduces the node's value";
  }
}

// Issue #23 item 2: selecting a node shows its configuration, and everything that refers to
// "the configuration on display" (the caption, the explain rows, Simulate) refers to it. A
// node off the candidates' paths is solved on demand (its best evaluation re-run); the viewport
// then shows that end configuration, the caption names the node, and Simulate simulates it
// (the replay starts from its poses, not candidate #1's). Picking a candidate again shows it.
TEST_F(WorkbenchAnalysis, SelectingANodeShowsItsConfigurationEverywhere) {
  plan("tower6.yaml", 60, search::Mode::kMcts, false);
  UiState& ui = wb_->ui();
  const planner::Snapshot& s = wb_->snapshot();
  const std::vector<int> nodes = infeasibleOffThePaths(s);
  ASSERT_FALSE(nodes.empty()) << "no infeasible node off the candidates' paths";
  ASSERT_FALSE(s.candidates.empty());
  const int id = nodes.front();
  ui.selectedNode = id;
  frame();  // the inspector asks for the node; the display asks for its re-run
  EXPECT_EQ(ui.display.source, DisplaySource::kCandidate) << "shown before its solve is in";
  EXPECT_EQ(ui.display.note, "solving node " + std::to_string(id) + " ...");
  wb_->finishInspection();
  frame();
  ASSERT_TRUE(ui.inspection);
  ASSERT_EQ(ui.inspection->node, id);
  EXPECT_EQ(ui.display.source, DisplaySource::kNode);
  EXPECT_EQ(ui.display.node, id);
  EXPECT_EQ(ui.display.label.rfind("node " + std::to_string(id) + ": r - f = ", 0), 0u)
      << ui.display.label;
  EXPECT_NE(ui.display.label.find("(infeasible)"), std::string::npos) << ui.display.label;
  EXPECT_TRUE(ui.display.note.empty()) << ui.display.note;
  // The explain rows are the node's re-run alone (no candidate's levels 2 and 3 mixed in).
  for (const ExplainRow& r : explainRows(nullptr, &*ui.inspection)) EXPECT_EQ(r.level, 1);
  // Simulate simulates what is shown: the replay starts from the node's end configuration.
  frame();
  click("inspector.simulate");
  wb_->finishPhysics();
  frame();
  ASSERT_TRUE(ui.physicsClip) << "no replay";
  EXPECT_TRUE(logged("physics replay of node " + std::to_string(id) + ": "));
  const std::vector<Pose>& shown = ui.inspection->level1.iteratePoses.back();
  const std::vector<Pose>& start = ui.physicsClip->bodies.front();
  ASSERT_EQ(start.size(), shown.size());
  double off = 0;  // from the node's poses, and from candidate #1's
  double offBest = 0;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    off = std::max(off, (start[i].pos - shown[i].pos).norm());
    offBest = std::max(offBest, (start[i].pos - s.candidates[0].poses[i].pos).norm());
  }
  EXPECT_LT(off, 1e-9);
  EXPECT_GT(offBest, 0.01) << "the node's configuration is candidate #1's: a weak test";
  // The solver slider (with the replay paused: playing leaves the slider): an iterate of the
  // node, named as such.
  ui.playback.playing = false;
  ui.solverScrubbed = true;
  ui.solverIteration = 0;
  frame();
  EXPECT_EQ(ui.display.source, DisplaySource::kIterate);
  EXPECT_EQ(ui.display.label.rfind(
                "level-1 re-run of node " + std::to_string(id) + " after iteration 0 of ", 0),
            0u)
      << ui.display.label;
  // A candidate picked in the strip is shown again, and the node's replay is dropped.
  click("candidate.0");
  frame();
  EXPECT_EQ(ui.display.source, DisplaySource::kCandidate);
  EXPECT_EQ(ui.display.candidate, 0);
  EXPECT_EQ(ui.display.label, "candidate #1");
  EXPECT_FALSE(ui.physicsClip) << "the node's replay outlived its selection";
}

// Issue #23 item 3: the tree export holds every node, also while the search runs (whose
// snapshots hold only the first snapshotNodes): the export pauses it for one whole snapshot,
// writes that, and the search goes on.
TEST_F(WorkbenchAnalysis, TheTreeExportHoldsEveryNodeWhileTheSearchRuns) {
  planner::Options o;
  o.search.threads = 1;
  o.search.rollouts = 100000000;
  o.search.seed = 1;
  o.search.mode = search::Mode::kMcts;
  o.search.boundStop = false;
  o.search.seconds = 1e9;
  o.snapshotNodes = 5;
  WorkbenchConfig config;
  config.headless = true;
  const auto dir = std::filesystem::path(LGP_BINARY_DIR) / "tests" / "workbench_tree_export";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  config.exportDir = dir.string();
  const std::string path = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml";
  wb_ = std::make_unique<Workbench>(scene::loadScene(path), path, o, config);
  wb_->planner().start();
  const auto running =
      wb_->planner().waitFor([](const planner::Snapshot& x) { return x.totalNodes > 30; }, 60);
  ASSERT_GT(running->totalNodes, 30);
  frame();
  ASSERT_EQ(wb_->snapshot().state, planner::RunState::kRunning);
  ASSERT_EQ(wb_->snapshot().nodes.size(), 5u);
  const std::vector<std::string> files = wb_->exportAll(render::Image());
  const std::string tree = (dir / "tower6-tree.json").string();
  ASSERT_TRUE(std::find(files.begin(), files.end(), tree) != files.end());
  const std::string text = readFile(tree);
  std::size_t ids = 0;
  for (std::size_t at = text.find("\"parent\""); at != std::string::npos;
       at = text.find("\"parent\"", at + 1))
    ++ids;
  EXPECT_GT(ids, 30u) << "the export holds only the running snapshot's nodes";
  EXPECT_NE(text.find("\"total_nodes\": " + std::to_string(ids)), std::string::npos)
      << "every node of the tree it was taken from";
  // Issue #23 item 10: the latest iteration lights one path, root to the leaf its backup
  // ended at, however many iterations ran between two snapshots.
  wb_->planner().pause();
  wb_->planner().waitFor(
      [](const planner::Snapshot& x) { return x.state == planner::RunState::kPaused; }, 60);
  frame();
  const planner::Snapshot& paused = wb_->snapshot();
  const std::vector<int>& lit = wb_->ui().lastPath;
  ASSERT_FALSE(lit.empty());
  EXPECT_EQ(lit.front(), 0);
  EXPECT_EQ(lit.back(), paused.counters.lastLeaf);
  for (std::size_t k = 1; k < lit.size(); ++k)
    EXPECT_EQ(paused.nodes[static_cast<std::size_t>(lit[k])].parent, lit[k - 1]) << "not one path";
  wb_->planner().start();
  // The search goes on.
  const auto after = wb_->planner().waitFor(
      [&](const planner::Snapshot& x) {
        return x.state == planner::RunState::kRunning && x.totalNodes > static_cast<int>(ids);
      },
      60);
  EXPECT_EQ(after->state, planner::RunState::kRunning);
  wb_->planner().stop();
}

TEST_F(WorkbenchAnalysis, ExplainRowHighlightsTheBodiesOfAnInfeasibleLevelOne) {
  // MCTS without the bound stop explores structures level 1 cannot build.
  plan("tower6.yaml", 60, search::Mode::kMcts, false);
  UiState& ui = wb_->ui();
  const planner::Snapshot& s = wb_->snapshot();
  // A node whose best evaluation was infeasible and that no candidate passes through: its
  // re-run solves that evaluation's final state, infeasible.
  const std::vector<int> nodes = infeasibleOffThePaths(s);
  ASSERT_FALSE(nodes.empty()) << "no infeasible node off the candidates' paths";
  ui.selectedNode = nodes.front();
  wb_->apply(Command{Command::Kind::kRerunLevel1});
  wb_->finishInspection();
  frame();
  frame();  // the rows' rectangles settle once the inspector's new content is laid out
  ASSERT_TRUE(ui.inspection);
  ASSERT_EQ(ui.inspection->node, ui.selectedNode);
  ASSERT_FALSE(ui.inspection->level1.result.feasible);
  ASSERT_FALSE(ui.inspection->violations.empty());
  const std::vector<int> bodies = ui.inspection->violations.front().bodies;
  ASSERT_FALSE(bodies.empty());
  // The first row of the list is the re-run's worst term.
  const int k = ui.selectedCandidate;
  const planner::CandidateView* cand = k >= 0 ? &s.candidates[k] : nullptr;
  const std::vector<ExplainRow> rows = explainRows(cand, &*ui.inspection);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().level, 1);
  ui.playback.time = 0.0;
  click("explain.row.0");
  EXPECT_EQ(ui.playback.violation, 0);
  EXPECT_EQ(ui.playback.highlightBodies, bodies);
  EXPECT_FALSE(ui.playback.playing);
  // Level 1 solved the end configuration: the timeline is at the end of the candidate's path.
  ASSERT_TRUE(ui.pathClip) << "the selected candidate has no clip";
  EXPECT_DOUBLE_EQ(ui.playback.time, ui.pathClip->times.back());
  // A second click on the row clears it.
  click("explain.row.0");
  EXPECT_EQ(ui.playback.violation, -1);
  EXPECT_TRUE(ui.playback.highlightBodies.empty());
}

}  // namespace
}  // namespace lgp::ui

namespace lgp::ui {
namespace {

// Pixels of `region` (window pixels) whose channels differ by more than 24 between two frames.
int changedIn(const render::Image& a, const render::Image& b, const ItemRect& region) {
  int n = 0;
  for (int y = static_cast<int>(region.y0); y < static_cast<int>(region.y1); ++y)
    for (int x = static_cast<int>(region.x0); x < static_cast<int>(region.x1); ++x) {
      const std::uint8_t* p = a.at(x, y);
      const std::uint8_t* q = b.at(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(q[c])) > 24) {
          ++n;
          break;
        }
    }
  return n;
}

// The Level 1 solver slider moves the end configuration in the viewport: at iteration 0 the
// pieces stand where the solve started, not where it ended; playing the timeline leaves it.
TEST_F(WorkbenchAnalysis, SolverSliderShowsTheIterateInTheViewport) {
  plan("tower6.yaml", 30, search::Mode::kGuided, true);
  UiState& ui = wb_->ui();
  ASSERT_FALSE(wb_->snapshot().candidates.empty());
  ui.selectedNode = wb_->snapshot().candidates[0].candidate.node;
  wb_->apply(Command{Command::Kind::kRerunLevel1});
  wb_->finishInspection();
  for (int i = 0; i < 3; ++i) frame();
  ASSERT_TRUE(ui.inspection);
  const int n = static_cast<int>(ui.inspection->level1.iteratePoses.size());
  ASSERT_GT(n, 2);
  EXPECT_FALSE(ui.solverScrubbed);
  const render::Image end = target_->read();
  ASSERT_TRUE(ui.itemRects.count("solver.slider"));
  ASSERT_TRUE(ui.itemRects.count("viewport.image"));
  const ItemRect slider = ui.itemRects.at("solver.slider");
  wb_->queueInput(clickAt(slider.x0 + 2, slider.cy()));  // the left end: iteration 0
  for (int guard = 0; wb_->inputPending() && guard < 20; ++guard) frame();
  frame();
  EXPECT_TRUE(ui.solverScrubbed);
  EXPECT_EQ(ui.solverIteration, 0);
  const render::Image first = target_->read();
  EXPECT_GT(changedIn(end, first, ui.itemRects.at("viewport.image")), 300)
      << "the viewport did not show iteration 0";
  // Playing the timeline shows the clip again.
  ui.playback.playing = true;
  frame();
  EXPECT_FALSE(ui.solverScrubbed);
}

}  // namespace
}  // namespace lgp::ui
