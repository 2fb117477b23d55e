// libFuzzer target: the URDF reader on XML text in memory (scene::parseUrdf: the TinyXML
// pre-check that names file:line, urdfdom's model, our joint/limit/geometry mapping and the
// mesh loads through assimp). The text is "the file" fuzz.urdf in the working directory, so
// relative and package:// mesh names resolve there (usually to nothing: a reported error). Any
// exception other than lgp::InputError, and any crash or sanitizer report, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/scene/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)lgp::scene::parseUrdf(text, "fuzz.urdf");
  } catch (const lgp::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
