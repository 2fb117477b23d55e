// Golden images of small fixed views of the headless workbench (tests/golden/workbench_*.png),
// compared with a tolerance; a diff image is written on failure (tests/support/image_compare.hpp).
// Update: LGP_UPDATE_GOLDENS=1 ctest -R WorkbenchGolden, review the PNGs, commit them.
#include <gtest/gtest.h>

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

TEST_F(WorkbenchGolden, CandidatesStrip) {
  const HeadlessResult r = renderHeadless(options(PanelSet::kCandidates, 480, 200));
  EXPECT_TRUE(test::matchesGolden(r.image, "workbench_candidates.png"));
}

}  // namespace
}  // namespace lgp::ui
