#pragma once
// The text of every JSON document the io module writes (plan, snapshot, plan with verification):
// indented like nlohmann's dump(2), except that an array of numbers stays on one line. A pose,
// a robot configuration or a slice's body poses would otherwise take a line per number: a
// 100-object plan with its path was 147 MB that way, 52 MB this way, and past the reader's size
// limit the first way (io/limits.hpp).

#include <nlohmann/json.hpp>
#include <string>

namespace lgp::io::detail {

/// The document's text, ending in a newline.
std::string documentText(const nlohmann::ordered_json& j);

}  // namespace lgp::io::detail
