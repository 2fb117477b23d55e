// Headless animation output (--frames DIR, --video OUT.mp4): the frames differ where the robot
// moves, the video holds exactly the frames written, the same run gives the same bytes, and bad
// output paths fail before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  // The end held for HeadlessOptions::holdSeconds (1 s at 4 fps) after the clip's frames.
  EXPECT_EQ(r.holdFrames, 4);
  EXPECT_EQ(v.frames, r.animationFrames + r.holdFrames);
  EXPECT_EQ(v.width, 160);
  EXPECT_EQ(v.height, 120);
  EXPECT_NEAR(v.fps, 4.0, 1e-9);
  EXPECT_EQ(v.codec, r.videoCodec == "libx264" ? "h264" : "mpeg4");
}

// Pixels of a body's colour: saturated (the floor, its grid and the sky are greys).
int colouredPixels(const render::Image& image) {
  int n = 0;
  for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    const int r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2];
    n += std::max({r, g, b}) - std::min({r, g, b}) > 40;
  }
  return n;
}

// The slide's picture (issue 23 item 6): the viewport alone fills the image without a title
// bar, the default camera of an animation frames the plan's workspace (its bodies fill far more
// of the picture than with the whole scene framed), --no-caption leaves the picture alone, an
// explicit pose is used as given, and --hold 0 ends the video on the clip's last frame.
TEST_F(Animation, TheViewportAloneFramesTheWorkspaceWithoutChrome) {
  const fs::path dir = scratch("framing");
  HeadlessOptions o = options();
  o.width = 320;
  o.height = 180;
  o.framesDir = (dir / "workspace").string();
  o.caption = false;
  const HeadlessResult workspace = renderHeadless(o);
  ASSERT_EQ(workspace.itemRects.count("viewport.image"), 1u);
  const ItemRect& image = workspace.itemRects.at("viewport.image");
  EXPECT_EQ(image.x0, 0.f);
  EXPECT_EQ(image.y0, 0.f);
  EXPECT_EQ(image.x1, 320.f);
  EXPECT_EQ(image.y1, 180.f);
  o.framesDir = (dir / "scene").string();
  o.camera = CameraView{};
  o.camera->frame = CameraView::Frame::kScene;
  const HeadlessResult scene = renderHeadless(o);
  // The distance itself may be larger: the workspace holds the hand's whole path, which rises
  // 5 cm over every pick and place (level 3's approach), while the scene framing holds only the
  // bodies. What a viewer sees is the pixels the bodies cover.
  EXPECT_GT(colouredPixels(workspace.image), 1.5 * colouredPixels(scene.image))
      << colouredPixels(workspace.image) << " against " << colouredPixels(scene.image);
  // The caption writes over the picture where it is on.
  o.caption = true;
  o.framesDir = (dir / "captioned").string();
  const HeadlessResult captioned = renderHeadless(o);
  EXPECT_GT(changedPixels(captioned.image, scene.image), 50);
  // A pose: exactly that camera, whatever the plan.
  std::string why;
  CameraView pose;
  ASSERT_TRUE(parseCameraView("90,30,3.5,0.1,0.2,0.3", &pose, &why)) << why;
  o.camera = pose;
  o.framesDir.clear();
  o.video = (dir / "pose.mp4").string();
  o.holdSeconds = 0;
  const HeadlessResult posed = renderHeadless(o);
  EXPECT_FLOAT_EQ(posed.camera.distance, 3.5f);
  EXPECT_FLOAT_EQ(posed.camera.azimuth, static_cast<float>(M_PI / 2));
  EXPECT_FLOAT_EQ(posed.camera.elevation, static_cast<float>(M_PI / 6));
  EXPECT_TRUE(posed.camera.target.isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.3f)));
  EXPECT_EQ(posed.holdFrames, 0);
  EXPECT_EQ(render::probeVideo(o.video).frames, posed.animationFrames);
}

// --follow: the camera's target moves with the hand (and ends near it), its distance and
// direction kept; without it the target stays where the framing put it.
TEST_F(Animation, FollowMovesTheTargetWithTheHand) {
  const fs::path dir = scratch("follow");
  HeadlessOptions o = options();
  o.framesDir = (dir / "still").string();
  const HeadlessResult still = renderHeadless(o);
  o.framesDir = (dir / "follow").string();
  o.follow = true;
  const HeadlessResult followed = renderHeadless(o);
  EXPECT_TRUE(followed.notes.empty());
  EXPECT_FLOAT_EQ(followed.camera.distance, still.camera.distance);
  EXPECT_FLOAT_EQ(followed.camera.azimuth, still.camera.azimuth);
  EXPECT_GT((followed.camera.target - still.camera.target).norm(), 0.02f);
  // Frames differ from the still camera's wherever the view moved.
  int differing = 0;
  for (int k = 0; k < followed.animationFrames; k += 4) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05d.png", k);
    differing += changedPixels(render::readPng((dir / "still" / name).string()),
                               render::readPng((dir / "follow" / name).string())) > 100;
  }
  EXPECT_GE(differing, followed.animationFrames / 8);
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
  o.fps = 4;
  o.holdSeconds = -1;
  EXPECT_THROW(renderHeadless(o), InputError);
  o.holdSeconds = 1;
  o.panels = PanelSet::kTree;
  o.trails = true;  // no viewport to draw them in
  EXPECT_THROW(renderHeadless(o), InputError);
  EXPECT_FALSE(fs::exists(dir / "frames"));
}

}  // namespace
}  // namespace lgp::ui
