// libFuzzer target: the scene reader on YAML text in memory (parseScene: yaml-cpp, field checks,
// validation). The text is the file fuzz-scene.yaml in the working directory, so relative
// domain and mesh paths resolve there (usually to nothing: a reported error). Any exception
// other than lgp::InputError, and any crash or sanitizer report, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)lgp::scene::parseScene(text, "fuzz-scene.yaml");
  } catch (const lgp::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
