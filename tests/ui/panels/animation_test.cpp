// Headless animation output (--frames DIR, --video OUT.mp4): the frames differ where the robot
// moves, the video holds exactly the frames written, the same run gives the same bytes, and bad
// output paths fail before any work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/render/context.hpp"
#include "lgp/render/image.hpp"
#include "lgp/render/video.hpp"
#include "lgp/ui/front_ends.hpp"

namespace lgp::ui {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lgp_animation_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Pixels whose channels differ by more than 24 between two frames.
int changedPixels(const render::Image& a, const render::Image& b) {
  int n = 0;
  for (size_t i = 0; i + 3 < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > 24) {
        ++n;
        break;
      }
  return n;
}

class Animation : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!render::HeadlessContext::available(&why)) GTEST_SKIP() << "no EGL context: " << why;
  }
  // tower3: three pieces, a short plan; the viewport alone, small, few frames per second.
  static HeadlessOptions options() {
    HeadlessOptions o;
    o.scenePath = std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml";
    o.width = 160;
    o.height = 120;
    o.rollouts = 30;
    o.seed = 1;
    o.panels = PanelSet::kViewport;
    o.fps = 4;
    return o;
  }
};

TEST_F(Animation, FramesDifferWhereTheRobotMovesAndTheVideoHasThemAll) {
  const fs::path dir = scratch("frames");
  HeadlessOptions o = options();
  o.framesDir = (dir / "frames").string();
  o.video = (dir / "plan.mp4").string();
  const HeadlessResult r = renderHeadless(o);
  ASSERT_GT(r.animationFrames, 4);
  EXPECT_EQ(r.animationSource, std::string("path (level 3)"));
  // Every frame on disk, numbered from 0, nothing else.
  int files = 0;
  for (const auto& e : fs::directory_iterator(o.framesDir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, r.animationFrames);
  std::vector<render::Image> frames;
  for (int k = 0; k < r.animationFrames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05d.png", k);
    frames.push_back(render::readPng((fs::path(o.framesDir) / name).string()));
    EXPECT_EQ(frames.back().width, 160);
  }
  // The robot moves through the path: most consecutive frames differ, and the start and the end
  // differ a lot (the objects have been moved).
  int moving = 0;
  for (size_t k = 1; k < frames.size(); ++k) moving += changedPixels(frames[k - 1], frames[k]) > 20;
  EXPECT_GE(moving, static_cast<int>(frames.size()) / 2);
  EXPECT_GT(changedPixels(frames.front(), frames.back()), 200);
  const render::VideoInfo v = render::probeVideo(o.video);
  EXPECT_EQ(v.frames, r.animationFrames);
  EXPECT_EQ(v.width, 160);
  EXPECT_EQ(v.height, 120);
  EXPECT_NEAR(v.fps, 4.0, 1e-9);
  EXPECT_EQ(v.codec, r.videoCodec == "libx264" ? "h264" : "mpeg4");
}

TEST_F(Animation, SameSeedSameBytes) {
  const fs::path dir = scratch("bytes");
  HeadlessOptions o = options();
  o.fps = 2;
  o.video = (dir / "a.mp4").string();
  renderHeadless(o);
  o.video = (dir / "b.mp4").string();
  renderHeadless(o);
  EXPECT_EQ(bytes(dir / "a.mp4"), bytes(dir / "b.mp4"));
}

TEST_F(Animation, BadOutputPathsFailBeforeAnyWork) {
  const fs::path dir = scratch("bad");
  HeadlessOptions o = options();
  o.video = (dir / "missing" / "a.mp4").string();
  EXPECT_THROW(renderHeadless(o), InputError);
  o.video.clear();
  { std::ofstream(dir / "file") << "x"; }
  o.framesDir = (dir / "file").string();
  EXPECT_THROW(renderHeadless(o), InputError);
  o.framesDir = (dir / "no" / "such" / "dir").string();
  EXPECT_THROW(renderHeadless(o), InputError);
  o.framesDir = (dir / "frames").string();
  o.fps = 0;
  EXPECT_THROW(renderHeadless(o), InputError);
  EXPECT_FALSE(fs::exists(dir / "frames"));
}

}  // namespace
}  // namespace lgp::ui
