// The headless run's exports: what the GUI saves is a scene `lgp plan` reads with the options in
// effect, the plan and tree JSON documents; bad flags are errors naming the flag.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/render/context.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/ui/front_ends.hpp"

namespace lgp::ui {
namespace {

namespace fs = std::filesystem;

class WorkbenchExport : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
    // One folder per test: ctest runs the tests of this file as parallel processes.
    dir_ = fs::path(LGP_BINARY_DIR) / "tests" / "workbench_export" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path dir_;
};

TEST_F(WorkbenchExport, WritesSceneWithOptionsPlanAndTree) {
  HeadlessOptions o;
  o.scenePath = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml";
  o.rollouts = 7;
  o.seed = 4;
  o.mode = search::Mode::kMcts;  // runs all 7 (the default stops at tower3's bound)
  o.boundStop = false;
  o.width = 320;
  o.height = 240;
  o.exportDir = dir_.string();
  const HeadlessResult r = renderHeadless(o);
  // The scene, its domain copied beside it (self-contained), plan, tree and the screenshot.
  ASSERT_EQ(r.exported.size(), 5u);
  for (const std::string& f : r.exported) EXPECT_TRUE(fs::is_regular_file(f)) << f;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "tower3-tower.pddl"));
  const scene::Scene s = scene::loadScene((dir_ / "tower3-scene.yaml").string());
  EXPECT_EQ(s.planner.rollouts, 7);
  EXPECT_EQ(s.planner.seed, 4u);
  EXPECT_EQ(s.planner.threads, 1);
  EXPECT_EQ(s.objects.size(), 3u);
  const std::string plan = readFile((dir_ / "tower3-plan.json").string());
  EXPECT_NE(plan.find("\"format\": \"lgp-plan\""), std::string::npos) << plan.substr(0, 200);
  EXPECT_NE(plan.find("\"iterations\": 7"), std::string::npos);
  const std::string tree = readFile((dir_ / "tower3-tree.json").string());
  EXPECT_NE(tree.find("\"format\": \"lgp-snapshot\""), std::string::npos);
  EXPECT_NE(tree.find("\"nodes\""), std::string::npos);
}

// Self-contained: the exported directory moved elsewhere still loads and plans; linked (the
// originals by relative paths) it does not find its domain once moved one level deeper.
TEST_F(WorkbenchExport, ASelfContainedExportMovesAsAWhole) {
  for (const bool self : {true, false}) {
    const fs::path out = dir_ / (self ? "self" : "linked");
    fs::create_directories(out);
    HeadlessOptions o;
    o.scenePath = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml";
    o.rollouts = 3;
    o.width = 160;
    o.height = 120;
    o.exportDir = out.string();
    o.exportSelfContained = self;
    renderHeadless(o);
    const fs::path moved = dir_ / "moved" / "deeper" / (self ? "self" : "linked");
    fs::create_directories(moved.parent_path());
    fs::rename(out, moved);
    const std::string scene = (moved / "tower6-scene.yaml").string();
    if (self) {
      const scene::Scene s = scene::loadScene(scene);
      EXPECT_EQ(fs::path(s.domain).parent_path(), fs::absolute(moved).lexically_normal());
      EXPECT_EQ(s.objects.size(), 6u);
    } else {
      EXPECT_THROW(scene::loadScene(scene), InputError);
    }
  }
}

TEST_F(WorkbenchExport, BadFlagsNameTheFlagAndWriteNothing) {
  HeadlessOptions o;
  o.scenePath = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml";
  o.snapshot = (dir_ / "x.png").string();
  auto fieldOf = [](const HeadlessOptions& h) {
    try {
      runHeadless(h);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("(no error)");
  };
  HeadlessOptions bad = o;
  bad.select = "first";
  EXPECT_EQ(fieldOf(bad), "--select");
  bad = o;
  bad.select = "999";
  EXPECT_EQ(fieldOf(bad), "--select");
  bad = o;
  bad.width = 8;
  EXPECT_EQ(fieldOf(bad), "--size");
  bad = o;
  bad.rollouts = -1;
  EXPECT_EQ(fieldOf(bad), "--rollouts");
  bad = o;
  bad.snapshot = (dir_ / "missing" / "x.png").string();
  EXPECT_EQ(fieldOf(bad), "--snapshot");
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace lgp::ui
