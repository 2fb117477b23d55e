// libFuzzer target: the plan reader on JSON text in memory (io::parsePlan: the SAX pass with its
// limits, the document tree, every field's checks, the trajectory's consistency), what `lgp
// verify` and the workbench's Open read. Any exception other than lgp::InputError, and any crash
// or sanitizer report, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/io/plan_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)lgp::io::parsePlan(text, "fuzz-plan.json");
  } catch (const lgp::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
