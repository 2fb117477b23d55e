// The Controls panel's problem fields: a failed Load says why beside the field (not only in the
// log) and keeps the old problem; Generate leaves the path field empty (its hint says the
// problem is not saved); Browse opens the file browser, whose listing is checked on its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lgp/render/context.hpp"
#include "lgp/render/framebuffer.hpp"
#include "lgp/ui/file_browser.hpp"
#include "lgp/ui/workbench.hpp"

namespace lgp::ui {
namespace {

namespace fs = std::filesystem;

TEST(FileBrowser, DirectoriesFirstThenTheFilesOfTheKindSorted) {
  const fs::path d = fs::temp_directory_path() / "lgp_file_browser_test";
  fs::remove_all(d);
  fs::create_directories(d / "zeta");
  fs::create_directories(d / "alpha");
  fs::create_directories(d / ".hidden");
  for (const char* f : {"b.yaml", "A.YML", "notes.txt", ".secret.yaml"})
    std::ofstream(d / f) << "x";
  std::string error = "stale";
  const std::vector<BrowserEntry> e = listDirectory(d.string(), {".yaml", ".yml"}, &error);
  EXPECT_TRUE(error.empty());
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].name, "alpha");
  EXPECT_TRUE(e[0].directory);
  EXPECT_EQ(e[1].name, "zeta");
  EXPECT_EQ(e[2].name, "A.YML");  // case-insensitive extension
  EXPECT_FALSE(e[2].directory);
  EXPECT_EQ(e[3].name, "b.yaml");
  // Directory mode: no files at all.
  EXPECT_EQ(listDirectory(d.string(), {}, &error).size(), 2u);
  EXPECT_TRUE(listDirectory((d / "missing").string(), {".yaml"}, &error).empty());
  EXPECT_NE(error.find("cannot read the directory"), std::string::npos) << error;
  fs::remove_all(d);
}

class WorkbenchControls : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
    context_ = std::make_unique<render::HeadlessContext>();
    planner::Options o;
    o.search.threads = 1;
    o.search.rollouts = 5;
    WorkbenchConfig config;
    config.headless = true;
    const std::string path = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml";
    wb_ = std::make_unique<Workbench>(scene::loadScene(path), path, o, config);
    target_ = std::make_unique<render::Framebuffer>(1280, 720);
  }
  void TearDown() override {
    wb_.reset();
    target_.reset();
    context_.reset();
  }
  void frame() {
    target_->bind();
    wb_->frame(Workbench::FrameInput{1280, 720, {}, {}});
  }
  std::unique_ptr<render::HeadlessContext> context_;
  std::unique_ptr<Workbench> wb_;
  std::unique_ptr<render::Framebuffer> target_;
};

TEST_F(WorkbenchControls, ALoadErrorIsShownBesideTheFieldAndGenerateSaysUnsaved) {
  UiState& ui = wb_->ui();
  frame();
  const std::string before = wb_->snapshot().sceneName;
  ui.scenePath = "/nonexistent/scene.yaml";
  wb_->apply(Command{Command::Kind::kLoadScene});
  EXPECT_NE(ui.problemError.find("/nonexistent/scene.yaml"), std::string::npos) << ui.problemError;
  frame();
  frame();
  EXPECT_TRUE(ui.itemRects.count("controls.problemError"));  // drawn beside the field
  EXPECT_EQ(wb_->snapshot().sceneName, before);              // the old problem stays
  // A good load clears it.
  ui.scenePath = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml";
  wb_->apply(Command{Command::Kind::kLoadScene});
  EXPECT_TRUE(ui.problemError.empty());
  // Generate: no file behind the problem, the field empty (its hint says so).
  ui.generateObjects = 4;
  wb_->apply(Command{Command::Kind::kGenerate});
  EXPECT_TRUE(ui.scenePath.empty());
  EXPECT_TRUE(ui.problemError.empty());
  // Load with the empty field: an error that says what to do.
  wb_->apply(Command{Command::Kind::kLoadScene});
  EXPECT_NE(ui.problemError.find("no scene file given"), std::string::npos) << ui.problemError;
}

TEST_F(WorkbenchControls, BrowseOpensTheFileBrowser) {
  UiState& ui = wb_->ui();
  frame();
  frame();
  ASSERT_TRUE(ui.itemRects.count("controls.browse"));
  const ItemRect r = ui.itemRects.at("controls.browse");
  wb_->queueInput(clickAt(r.cx(), r.cy()));
  for (int i = 0; i < 6; ++i) frame();
  EXPECT_TRUE(ui.browsingScene);
  // It lists the scene's directory.
  EXPECT_EQ(fs::path(ui.browseDir), fs::path(LGP_SOURCE_DIR) / "assets" / "scenes");
}

// One click on Load must not throw a search away: with more than the root in the tree, Load
// asks first (Cancel keeps the search and its scene); with none, it loads at once.
TEST_F(WorkbenchControls, LoadAsksBeforeItDiscardsASearch) {
  UiState& ui = wb_->ui();
  frame();
  frame();
  auto click = [&](const std::string& item) {
    ASSERT_TRUE(ui.itemRects.count(item)) << item;
    const ItemRect r = ui.itemRects.at(item);
    wb_->queueInput(clickAt(r.cx(), r.cy()));
    for (int i = 0; i < 6; ++i) frame();
  };
  // No search yet: the root alone. Load goes ahead.
  ui.scenePath = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml";
  click("controls.load");
  EXPECT_FALSE(ui.discardPending.has_value());
  EXPECT_EQ(wb_->snapshot().sceneName, "tower6");
  // A search of 5 iterations, then Load of another scene: the question, no load.
  wb_->apply(Command{Command::Kind::kRun});
  wb_->planner().waitFor(
      [](const planner::Snapshot& s) {
        return s.totalNodes > 1 && s.state != planner::RunState::kRunning;
      },
      60);
  for (int i = 0; i < 3; ++i) frame();
  ASSERT_GT(wb_->snapshot().totalNodes, 1);
  const int nodes = wb_->snapshot().totalNodes;
  ui.scenePath = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml";
  click("controls.load");
  ASSERT_TRUE(ui.discardPending.has_value());
  EXPECT_EQ(wb_->snapshot().sceneName, "tower6");
  EXPECT_EQ(wb_->snapshot().totalNodes, nodes);
  // Cancel: the search stays.
  click("discard.cancel");
  EXPECT_FALSE(ui.discardPending.has_value());
  EXPECT_EQ(wb_->snapshot().sceneName, "tower6");
  EXPECT_EQ(wb_->snapshot().totalNodes, nodes);
  // Again, and yes: tower3 is loaded.
  click("controls.load");
  ASSERT_TRUE(ui.discardPending.has_value());
  click("discard.yes");
  EXPECT_FALSE(ui.discardPending.has_value());
  EXPECT_EQ(wb_->snapshot().sceneName, "tower3");
}

}  // namespace
}  // namespace lgp::ui
