#pragma once
// Golden-image comparison for renderer and panel tests (in the spirit of Magnum's
// CompareImageToFile). A pixel differs when any channel is off by more than a threshold; an image
// matches when few enough pixels differ and the mean channel error is small. On a mismatch the
// actual image and a diff image are written under <build>/tests/golden-diff/ for inspection.
//
// LGP_UPDATE_GOLDENS=1 in the environment rewrites the golden with the actual image instead of
// comparing (then review the PNG and commit it). Header-only: link lgp_render for PNG coding.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "lgp/render/image.hpp"

namespace lgp::test {

struct ImageTolerance {
  int channelThreshold = 8;             // 0..255; larger per-channel deltas count as differing
  double maxDifferingFraction = 0.005;  // of all pixels
  double maxMeanDelta = 1.0;            // mean absolute channel delta over all channels, 0..255
};

struct ImageDiff {
  bool sameSize = false;
  int differingPixels = 0;
  double differingFraction = 0;
  int maxDelta = 0;      // largest channel delta
  double meanDelta = 0;  // mean absolute channel delta
  render::Image diff;    // differing pixels red (brightness = delta), others a dim grey copy
};

/// Per-pixel comparison of two images of the same size (sameSize false otherwise).
inline ImageDiff compareImages(const render::Image& actual, const render::Image& expected,
                               int channelThreshold) {
  ImageDiff d;
  d.sameSize = actual.width == expected.width && actual.height == expected.height &&
               actual.rgba.size() == expected.rgba.size();
  if (!d.sameSize) return d;
  d.diff = render::Image(actual.width, actual.height);
  long long sum = 0;
  const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    int pixelMax = 0;
    for (int c = 0; c < 4; ++c) {
      const int delta = std::abs(int(actual.rgba[p * 4 + c]) - int(expected.rgba[p * 4 + c]));
      pixelMax = std::max(pixelMax, delta);
      sum += delta;
    }
    d.maxDelta = std::max(d.maxDelta, pixelMax);
    std::uint8_t* out = d.diff.rgba.data() + p * 4;
    if (pixelMax > channelThreshold) {
      ++d.differingPixels;
      out[0] = static_cast<std::uint8_t>(std::min(255, 128 + pixelMax));
      out[1] = out[2] = 0;
    } else {
      const int grey = (actual.rgba[p * 4] + actual.rgba[p * 4 + 1] + actual.rgba[p * 4 + 2]) / 9;
      out[0] = out[1] = out[2] = static_cast<std::uint8_t>(grey);
    }
    out[3] = 255;
  }
  d.differingFraction = pixels ? double(d.differingPixels) / double(pixels) : 0.0;
  d.meanDelta = pixels ? double(sum) / double(pixels * 4) : 0.0;
  return d;
}

/// Where goldens live: <source>/tests/golden/<name>, unless name is an absolute path.
inline std::string goldenPath(const std::string& name) {
  if (std::filesystem::path(name).is_absolute()) return name;
  return std::string(LGP_SOURCE_DIR) + "/tests/golden/" + name;
}

/// Where mismatch artefacts go: <build>/tests/golden-diff/.
inline std::string goldenDiffDir() { return std::string(LGP_BINARY_DIR) + "/tests/golden-diff"; }

inline bool updateGoldensRequested() {
  const char* v = std::getenv("LGP_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

/// EXPECT_TRUE(matchesGolden(image, "render_primitives.png")).
inline ::testing::AssertionResult matchesGolden(const render::Image& actual,
                                                const std::string& name,
                                                const ImageTolerance& tol = {}) {
  const std::string golden = goldenPath(name);
  if (updateGoldensRequested()) {
    std::filesystem::create_directories(std::filesystem::path(golden).parent_path());
    render::writePng(golden, actual);
    std::cout << "[ golden ] LGP_UPDATE_GOLDENS=1: wrote " << golden << "\n";
    return ::testing::AssertionSuccess();
  }
  const std::string stem = std::filesystem::path(name).stem().string();
  const std::string dir = goldenDiffDir();
  auto saveActual = [&] {
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/" + stem + ".actual.png";
    render::writePng(path, actual);
    return path;
  };
  if (!std::filesystem::exists(golden)) {
    return ::testing::AssertionFailure()
           << "golden " << golden << " does not exist; actual image written to " << saveActual()
           << "; run with LGP_UPDATE_GOLDENS=1 to create it";
  }
  const render::Image expected = render::readPng(golden);
  const ImageDiff d = compareImages(actual, expected, tol.channelThreshold);
  if (!d.sameSize) {
    return ::testing::AssertionFailure()
           << "size " << actual.width << "x" << actual.height << " differs from golden " << golden
           << " (" << expected.width << "x" << expected.height << "); actual written to "
           << saveActual();
  }
  const bool ok =
      d.differingFraction <= tol.maxDifferingFraction && d.meanDelta <= tol.maxMeanDelta;
  if (ok) {
    return ::testing::AssertionSuccess()
           << d.differingPixels << " pixels over threshold, max delta " << d.maxDelta;
  }
  const std::string actualPath = saveActual();
  const std::string diffPath = dir + "/" + stem + ".diff.png";
  render::writePng(diffPath, d.diff);
  return ::testing::AssertionFailure()
         << "image differs from golden " << golden << ": " << d.differingPixels << " pixels ("
         << 100.0 * d.differingFraction << "%, allowed " << 100.0 * tol.maxDifferingFraction
         << "%) over channel threshold " << tol.channelThreshold << ", mean delta " << d.meanDelta
         << " (allowed " << tol.maxMeanDelta << "), max delta " << d.maxDelta
         << ".\n  actual: " << actualPath << "\n  diff:   " << diffPath
         << "\n  If the change is intended: LGP_UPDATE_GOLDENS=1 rerun, review, commit the PNG.";
}

}  // namespace lgp::test
