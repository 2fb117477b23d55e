// The MP4 writer: frame count, size, codec, reproducible bytes, no file on failure.
#include "lgp/render/video.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace lgp::render {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lgp_video_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A square moving across a gradient: frame k differs from frame k - 1.
Image movingSquare(int w, int h, int k) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.at(x, y);
      const bool square = x >= 4 * k && x < 4 * k + 16 && y >= 10 && y < 26;
      p[0] = square ? 250 : static_cast<std::uint8_t>(x * 2);
      p[1] = square ? 30 : static_cast<std::uint8_t>(y * 3);
      p[2] = 90;
      p[3] = 255;
    }
  return img;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path writeClip(const fs::path& path, int frames, const VideoOptions& options = {}) {
  VideoWriter w(path.string(), 96, 64, options);
  for (int k = 0; k < frames; ++k) w.add(movingSquare(96, 64, k));
  EXPECT_EQ(w.frames(), frames);
  w.finish();
  return path;
}

TEST(Video, HasTheFramesSizeAndRateWritten) {
  const fs::path dir = scratchDir("count");
  VideoOptions o;
  o.fps = 24;
  writeClip(dir / "a.mp4", 17, o);
  const VideoInfo info = probeVideo((dir / "a.mp4").string());
  EXPECT_EQ(info.frames, 17);
  EXPECT_EQ(info.width, 96);
  EXPECT_EQ(info.height, 64);
  EXPECT_NEAR(info.fps, 24.0, 1e-9);
  EXPECT_TRUE(info.codec == "h264" || info.codec == "mpeg4") << info.codec;
  EXPECT_FALSE(fs::exists(dir / "a.mp4.tmp"));
}

TEST(Video, SameFramesGiveTheSameBytes) {
  const fs::path dir = scratchDir("reproducible");
  writeClip(dir / "a.mp4", 12);
  writeClip(dir / "b.mp4", 12);
  const std::string a = bytes(dir / "a.mp4"), b = bytes(dir / "b.mp4");
  EXPECT_GT(a.size(), 100u);
  EXPECT_EQ(a, b);
}

TEST(Video, Mpeg4EncoderWorksToo) {
  const fs::path dir = scratchDir("mpeg4");
  VideoOptions o;
  o.codec = "mpeg4";
  writeClip(dir / "a.mp4", 5, o);
  const VideoInfo info = probeVideo((dir / "a.mp4").string());
  EXPECT_EQ(info.frames, 5);
  EXPECT_EQ(info.codec, "mpeg4");
}

TEST(Video, OddSizesDropTheLastColumnAndRow) {
  const fs::path dir = scratchDir("odd");
  VideoWriter w((dir / "a.mp4").string(), 33, 21);
  Image img(33, 21);
  for (auto& c : img.rgba) c = 200;
  w.add(img);
  w.finish();
  const VideoInfo info = probeVideo((dir / "a.mp4").string());
  EXPECT_EQ(info.width, 32);
  EXPECT_EQ(info.height, 20);
  EXPECT_EQ(info.frames, 1);
}

TEST(Video, NoFileUnlessFinished) {
  const fs::path dir = scratchDir("unfinished");
  {
    VideoWriter w((dir / "a.mp4").string(), 96, 64);
    w.add(movingSquare(96, 64, 0));
  }
  EXPECT_FALSE(fs::exists(dir / "a.mp4"));
  EXPECT_FALSE(fs::exists(dir / "a.mp4.tmp"));
}

TEST(Video, BadInputThrowsNamingThePath) {
  const fs::path dir = scratchDir("bad");
  const std::string p = (dir / "a.mp4").string();
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([&] { VideoWriter w(p, 1, 64); }).find(p), std::string::npos);
  VideoOptions o;
  o.fps = 0;
  EXPECT_NE(message([&] { VideoWriter w(p, 96, 64, o); }).find("fps"), std::string::npos);
  o = {};
  o.codec = "vp9";
  EXPECT_NE(message([&] { VideoWriter w(p, 96, 64, o); }).find("vp9"), std::string::npos);
  EXPECT_NE(message([&] {
              VideoWriter w(p, 96, 64);
              w.add(movingSquare(64, 64, 0));
            }).find("frame 0"),
            std::string::npos);
  EXPECT_NE(message([&] {
              VideoWriter w(p, 96, 64);
              w.finish();
            }).find("no frames"),
            std::string::npos);
  EXPECT_NE(
      message([&] { VideoWriter w((dir / "missing" / "a.mp4").string(), 96, 64); }).find("missing"),
      std::string::npos);
  EXPECT_NE(message([&] { probeVideo((dir / "nothing.mp4").string()); }).find("nothing.mp4"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
}  // namespace lgp::render
