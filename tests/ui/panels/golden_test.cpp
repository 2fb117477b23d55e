// Golden images of small fixed views of the headless workbench (tests/golden/workbench_*.png),
// compared with a tolerance; a diff image is written on failure (tests/support/image_compare.hpp).
// Update: LGP_UPDATE_GOLDENS=1 ctest -R WorkbenchGolden, review the PNGs, commit them.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "lgp/render/context.hpp"
#include "lgp/ui/front_ends.hpp"
#include "support/image_compare.hpp"

namespace lgp::ui {
namespace {

class WorkbenchGolden : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
  }
  static HeadlessOptions options(PanelSet panels, int w, int h) {
    HeadlessOptions o;
    o.scenePath = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml";
    o.width = w;
    o.height = h;
    o.rollouts = 50;
    o.seed = 1;
    o.mode = search::Mode::kMcts;  // fifty iterations of UCT: a tree worth drawing
    o.boundStop = false;
    o.panels = panels;
    return o;
  }
};

TEST_F(WorkbenchGolden, ViewportOfSixObjectEndConfiguration) {
  const HeadlessResult r = renderHeadless(options(PanelSet::kViewport, 320, 240));
  EXPECT_EQ(r.iterations, 50);
  EXPECT_TRUE(test::matchesGolden(r.image, "workbench_viewport.png"));
}

TEST_F(WorkbenchGolden, TreePanelAfterFiftyRollouts) {
  const HeadlessResult r = renderHeadless(options(PanelSet::kTree, 320, 240));
  EXPECT_EQ(r.nodes, 51);
  EXPECT_TRUE(test::matchesGolden(r.image, "workbench_tree.png"));
}

// tower6's best candidate's level-3 path (feasible for this seed): at its start (the scene's
// initial configuration, the robot at home), at its first keyframe (the hand on the first object
// it picks) and at its end.
TEST_F(WorkbenchGolden, PathAtStartGraspAndEnd) {
  HeadlessOptions o = options(PanelSet::kViewport, 320, 240);
  o.time = 0.0;
  const HeadlessResult start = renderHeadless(o);
  ASSERT_EQ(start.clipSource, "path (level 3)");
  ASSERT_GE(start.keyframeTimes.size(), 2u);
  EXPECT_GT(start.clipDuration, start.keyframeTimes.back() - 1e-9);
  EXPECT_TRUE(start.notes.empty());
  EXPECT_TRUE(test::matchesGolden(start.image, "workbench_path_start.png"));
  o.time = start.keyframeTimes.front();
  const HeadlessResult grasp = renderHeadless(o);
  EXPECT_TRUE(test::matchesGolden(grasp.image, "workbench_path_grasp.png"));
  o.time = start.clipDuration;
  const HeadlessResult end = renderHeadless(o);
  EXPECT_TRUE(test::matchesGolden(end.image, "workbench_path_end.png"));
  // Three different pictures; past the end is the end, with a note.
  EXPECT_GT(test::compareImages(start.image, grasp.image, 8).differingFraction, 0.005);
  EXPECT_GT(test::compareImages(grasp.image, end.image, 8).differingFraction, 0.005);
  o.time = start.clipDuration + 50;
  const HeadlessResult past = renderHeadless(o);
  ASSERT_EQ(past.notes.size(), 1u);
  EXPECT_NE(past.notes[0].find("past the end of the clip"), std::string::npos) << past.notes[0];
  EXPECT_EQ(test::compareImages(past.image, end.image, 0).differingFraction, 0.0);
}

// A slide video's last frame (issue 23 item 6): the viewport alone, no title bar, no caption,
// the plan's workspace framed, the trails on.
TEST_F(WorkbenchGolden, VideoEndFramesTheWorkspace) {
  HeadlessOptions o = options(PanelSet::kViewport, 320, 180);
  o.framesDir = (std::filesystem::temp_directory_path() / "lgp_golden_video_frames").string();
  std::filesystem::remove_all(o.framesDir);
  o.fps = 2;
  o.caption = false;
  o.trails = true;
  const HeadlessResult r = renderHeadless(o);
  ASSERT_EQ(r.animationSource, "path (level 3)");
  EXPECT_TRUE(test::matchesGolden(r.image, "workbench_video_end.png"));
  std::filesystem::remove_all(o.framesDir);
}

TEST_F(WorkbenchGolden, CandidatesStrip) {
  const HeadlessResult r = renderHeadless(options(PanelSet::kCandidates, 480, 200));
  EXPECT_TRUE(test::matchesGolden(r.image, "workbench_candidates.png"));
}

}  // namespace
}  // namespace lgp::ui
