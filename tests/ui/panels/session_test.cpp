// Sessions (issue 23 item 11): Save writes the search and the view; Open, in a workbench that
// shows another scene, replays the search to the same tree and candidates, refines what was
// refined, restores the view and says that it matches; `lgp verify` reads the session's plan; a
// bad session file is an error naming the file and field, and the search shown is kept.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/io/plan_reader.hpp"
#include "lgp/io/session_json.hpp"
#include "lgp/render/context.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

namespace fs = std::filesystem;
constexpr int kW = 1280, kH = 720;

class WorkbenchSession : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
    context_ = std::make_unique<render::HeadlessContext>();
    target_ = std::make_unique<render::Framebuffer>(kW, kH);
    dir_ = fs::path(LGP_BINARY_DIR) / "tests" / "workbench_session" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    wb_.reset();
    target_.reset();
    context_.reset();
  }
  static std::string scene(const std::string& name) {
    return std::string(LGP_SOURCE_DIR) + "/assets/scenes/" + name;
  }
  void open(const std::string& path, int rollouts) {
    planner::Options o;
    o.search.threads = 1;
    o.search.rollouts = rollouts;
    o.search.seed = 2;
    o.search.mode = search::Mode::kMcts;
    o.search.boundStop = false;
    o.search.seconds = 1e9;
    WorkbenchConfig config;
    config.headless = true;
    config.exportDir = dir_.string();
    wb_.reset();  // one ImGui context at a time
    wb_ = std::make_unique<Workbench>(scene::loadScene(path), path, o, config);
  }
  void run() {
    wb_->planner().start();
    const auto s = wb_->planner().waitFor(
        [](const planner::Snapshot& x) {
          return x.state == planner::RunState::kFinished && x.refining == 0;
        },
        600);
    ASSERT_EQ(s->state, planner::RunState::kFinished) << s->message;
    for (int i = 0; i < 3; ++i) frame();
  }
  void frame() {
    target_->bind();
    wb_->frame(Workbench::FrameInput{kW, kH, {}, {}});
  }
  bool logged(const std::string& text) const {
    for (const LogEntry& e : wb_->ui().log)
      if (e.text.find(text) != std::string::npos) return true;
    return false;
  }
  std::unique_ptr<render::HeadlessContext> context_;
  std::unique_ptr<render::Framebuffer> target_;
  std::unique_ptr<Workbench> wb_;
  fs::path dir_;
};

TEST_F(WorkbenchSession, OpenReplaysTheSearchAndRestoresTheView) {
  open(scene("tower6.yaml"), 40);
  run();
  const planner::Snapshot saved = wb_->snapshot();
  ASSERT_GE(saved.candidates.size(), 3u);
  // A view worth restoring: candidate #2 shown with #1 as its ghost, part-way into its motion,
  // its keyframes, trails on, the camera moved, and candidate #3 refined on request.
  UiState& ui = wb_->ui();
  ui.selectedCandidate = 1;
  ui.candidateChosen = true;
  ui.ghostCandidate = 0;
  ui.playback.trails = true;
  ui.playback.showKeyframes = true;
  ui.camera.azimuth = 1.25f;
  ui.camera.distance = 3.5f;
  const bool third = saved.candidates[2].candidate.levels.level1.feasible();
  if (third) wb_->apply(Command{Command::Kind::kRefine, 2});
  wb_->planner().waitFor(
      [&](const planner::Snapshot& x) {
        return x.refining == 0 && (!third || x.candidates[2].candidate.levels.level3.solved());
      },
      600);
  for (int i = 0; i < 3; ++i) frame();
  ASSERT_TRUE(ui.clip);
  ui.playback.time = 0.5 * ui.clip->duration();
  const double time = ui.playback.time;
  const planner::Snapshot before = wb_->snapshot();
  const std::string file = wb_->saveSession(wb_->sessionFileName());
  EXPECT_EQ(file, (dir_ / "tower6-session.json").string());

  // `lgp verify`'s reader takes the session's plan.
  const io::PlanDocument plan = io::readPlan(file);
  ASSERT_TRUE(plan.best);
  EXPECT_EQ(plan.candidates.size(), before.candidates.size());

  // Another workbench, another scene: the session brings tower6's search back.
  open(scene("tower3.yaml"), 5);
  run();
  wb_->openSession(file);
  EXPECT_TRUE(wb_->sessionReplaying());
  wb_->finishSession();
  for (int i = 0; i < 3; ++i) frame();
  const planner::Snapshot& s = wb_->snapshot();
  EXPECT_TRUE(logged("restored: the same 40 iterations"));
  EXPECT_EQ(s.counters.iterations, 40);
  EXPECT_EQ(s.totalNodes, before.totalNodes);
  ASSERT_EQ(s.candidates.size(), before.candidates.size());
  for (size_t i = 0; i < s.candidates.size(); ++i) {
    EXPECT_EQ(s.candidates[i].candidate.stateHash, before.candidates[i].candidate.stateHash) << i;
    EXPECT_EQ(s.candidates[i].candidate.levels.level3.status,
              before.candidates[i].candidate.levels.level3.status)
        << i;
  }
  if (third) {
    EXPECT_TRUE(s.candidates[2].candidate.levels.level3.solved());
  }
  EXPECT_EQ(wb_->ui().selectedCandidate, 1);
  EXPECT_EQ(wb_->ui().ghostCandidate, 0);
  EXPECT_TRUE(wb_->ui().playback.trails);
  EXPECT_TRUE(wb_->ui().playback.showKeyframes);
  EXPECT_FLOAT_EQ(wb_->ui().camera.azimuth, 1.25f);
  EXPECT_FLOAT_EQ(wb_->ui().camera.distance, 3.5f);
  ASSERT_TRUE(wb_->ui().clip);
  EXPECT_EQ(wb_->ui().clip->source, ClipSource::kKeyframes);
  EXPECT_NEAR(wb_->ui().playback.time, time, 1e-9);
}

TEST_F(WorkbenchSession, ABadSessionIsAnErrorAndKeepsTheSearch) {
  open(scene("tower3.yaml"), 5);
  run();
  const int nodes = wb_->snapshot().totalNodes;
  const std::string file = wb_->saveSession((dir_ / "good.json").string());
  std::string text = readFile(file);
  const std::string bad = (dir_ / "bad.json").string();
  // A field out of range: named with the file.
  const std::string field = "\"time\": ";
  const size_t at = text.find(field);
  ASSERT_NE(at, std::string::npos);
  std::string badTime = text;
  badTime.replace(at + field.size(), 1, "-");
  writeFileAtomic(bad, badTime);
  try {
    wb_->openSession(bad);
    FAIL() << "a negative time was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.field(), "view.time");
  }
  // Not JSON: the line and column.
  writeFileAtomic(bad, text.substr(0, text.size() / 2));
  EXPECT_THROW(wb_->openSession(bad), InputError);
  // Not a session.
  writeFileAtomic(bad, "{\"format\": \"lgp-plan\"}");
  EXPECT_THROW(wb_->openSession(bad), InputError);
  EXPECT_FALSE(wb_->sessionReplaying());
  frame();
  EXPECT_EQ(wb_->snapshot().totalNodes, nodes);
  // Through the UI the error goes beside the fields and into the log.
  wb_->ui().sessionPath = bad;
  wb_->apply(Command{Command::Kind::kOpenSession});
  EXPECT_NE(wb_->ui().problemError.find("bad.json"), std::string::npos) << wb_->ui().problemError;
  // Saving into an export directory that is missing: made when its parent exists (issue 23
  // item 7), else an error beside the export fields.
  wb_->ui().exportDir = (dir_ / "new").string();
  wb_->apply(Command{Command::Kind::kSaveSession});
  EXPECT_TRUE(wb_->ui().exportError.empty()) << wb_->ui().exportError;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "new" / "tower3-session.json"));
  wb_->ui().exportDir = (dir_ / "missing" / "deeper").string();
  wb_->apply(Command{Command::Kind::kSaveSession});
  EXPECT_NE(wb_->ui().exportError.find("does not exist"), std::string::npos)
      << wb_->ui().exportError;
}

}  // namespace
}  // namespace lgp::ui
