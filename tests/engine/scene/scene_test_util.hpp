#pragma once
// Shared by the scene tests: where the fixtures and shipped scenes are, and reading them.

#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"

namespace lgp::test {

inline std::string sourcePath(const std::string& rel) {
  return std::string(LGP_SOURCE_DIR) + "/" + rel;
}
inline std::string fixture(const std::string& name) {
  return sourcePath("tests/data/scenes/" + name + ".yaml");
}
inline std::string shippedScene(const std::string& name) {
  return sourcePath("assets/scenes/" + name + ".yaml");
}

/// The text with its 1-based line `n` replaced.
inline std::string replaceLine(const std::string& text, int n, const std::string& line) {
  std::istringstream in(text);
  std::string out, l;
  for (int i = 1; std::getline(in, l); ++i) out += (i == n ? line : l) + "\n";
  return out;
}

/// Runs f, expects an InputError and returns it (a default one if none was thrown).
inline InputError expectInputError(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no lgp::InputError was thrown";
  return InputError("", "");
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "in: " << (text)

}  // namespace lgp::test
