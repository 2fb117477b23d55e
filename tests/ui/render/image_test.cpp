// PNG round trip and the golden-image helper the renderer and panel tests share.
#include "lgp/render/image.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/image_compare.hpp"

namespace lgp::render {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test under the build tree's temp area.
fs::path scratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lgp_render_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 255 / std::max(w - 1, 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / std::max(h - 1, 1));
      p[2] = static_cast<std::uint8_t>((x * 7 + y * 13) & 255);
      p[3] = static_cast<std::uint8_t>(x % 2 ? 255 : 128);
    }
  return img;
}

TEST(Png, WriteReadRoundTripIsExact) {
  const fs::path dir = scratchDir("roundtrip");
  const Image img = gradient(37, 21);  // odd width: no row padding assumptions
  const std::string path = (dir / "g.png").string();
  writePng(path, img);
  EXPECT_FALSE(fs::exists(path + ".tmp"));  // written via a temporary, then renamed
  const Image back = readPng(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgba, img.rgba);
  // Top row first: the first pixel of the file is (0, 0) of the image.
  EXPECT_EQ(back.at(0, 20)[1], 255);
}

TEST(Png, ErrorsNameThePath) {
  const fs::path dir = scratchDir("errors");
  const std::string missing = (dir / "nope.png").string();
  try {
    readPng(missing);
    FAIL() << "readPng of a missing file did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string bad = (dir / "no_such_dir" / "x.png").string();
  try {
    writePng(bad, gradient(4, 4));
    FAIL() << "writePng into a missing directory did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(writePng((dir / "empty.png").string(), Image{}), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "empty.png"));
}

TEST(ImageCompare, CountsPixelsOverThreshold) {
  const Image a = gradient(10, 10);
  Image b = a;
  auto d = test::compareImages(a, b, 0);
  EXPECT_TRUE(d.sameSize);
  EXPECT_EQ(d.differingPixels, 0);
  EXPECT_EQ(d.maxDelta, 0);
  b.at(3, 4)[2] = static_cast<std::uint8_t>(b.at(3, 4)[2] ^ 0x20);  // off by 32 in one channel
  b.at(5, 5)[0] = static_cast<std::uint8_t>(b.at(5, 5)[0] + (b.at(5, 5)[0] < 250 ? 3 : -3));
  d = test::compareImages(a, b, 8);
  EXPECT_EQ(d.differingPixels, 1);  // the off-by-3 pixel is within threshold
  EXPECT_EQ(d.maxDelta, 32);
  EXPECT_NEAR(d.differingFraction, 0.01, 1e-12);
  EXPECT_GT(d.diff.at(3, 4)[0], 128);  // marked red in the diff image
  EXPECT_EQ(d.diff.at(3, 4)[1], 0);
  EXPECT_EQ(test::compareImages(a, b, 40).differingPixels, 0);
  EXPECT_FALSE(test::compareImages(a, gradient(10, 11), 8).sameSize);
}

TEST(ImageCompare, MissingGoldenFailsUpdateWritesItMismatchWritesDiff) {
  const fs::path dir = scratchDir("golden");
  const std::string golden = (dir / "helper_golden.png").string();
  const Image img = gradient(16, 12);
  // This test drives the variable itself; give the caller's value back afterwards so a
  // LGP_UPDATE_GOLDENS=1 run of the whole binary still updates the real goldens.
  const char* callerValue = std::getenv("LGP_UPDATE_GOLDENS");
  struct Restore {
    std::string value;
    bool had;
    ~Restore() {
      if (had)
        setenv("LGP_UPDATE_GOLDENS", value.c_str(), 1);
      else
        unsetenv("LGP_UPDATE_GOLDENS");
    }
  } restore{callerValue ? callerValue : "", callerValue != nullptr};

  unsetenv("LGP_UPDATE_GOLDENS");
  const auto missing = test::matchesGolden(img, golden);
  EXPECT_FALSE(missing);
  EXPECT_NE(std::string(missing.message()).find("LGP_UPDATE_GOLDENS=1"), std::string::npos);

  setenv("LGP_UPDATE_GOLDENS", "1", 1);
  EXPECT_TRUE(test::matchesGolden(img, golden));
  unsetenv("LGP_UPDATE_GOLDENS");
  ASSERT_TRUE(fs::exists(golden));
  EXPECT_TRUE(test::matchesGolden(img, golden));

  // Change a 4x4 block (16 of 192 pixels, beyond the default 0.5%): fails, with artefacts.
  Image changed = img;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) changed.at(x, y)[0] = static_cast<std::uint8_t>(~img.at(x, y)[0]);
  const fs::path diff = fs::path(test::goldenDiffDir()) / "helper_golden.diff.png";
  fs::remove(diff);
  const auto mismatch = test::matchesGolden(changed, golden);
  EXPECT_FALSE(mismatch);
  EXPECT_TRUE(fs::exists(diff)) << mismatch.message();
  EXPECT_NE(std::string(mismatch.message()).find("16 pixels"), std::string::npos)
      << mismatch.message();
  // A tolerance that allows it passes.
  test::ImageTolerance loose;
  loose.maxDifferingFraction = 0.1;
  loose.maxMeanDelta = 50;
  EXPECT_TRUE(test::matchesGolden(changed, golden, loose));
}

}  // namespace
}  // namespace lgp::render
