// libFuzzer target: the PDDL domain reader (parseDomain: the s-expression parser, then the
// domain checks). Any exception other than lgp::InputError, and any crash or sanitizer report,
// is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/logic/domain.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)lgp::logic::parseDomain(text, "fuzz-domain.pddl");
  } catch (const lgp::InputError&) {
  }
  return 0;
}
