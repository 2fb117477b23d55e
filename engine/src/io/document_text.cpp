#include "document_text.hpp"

#include <algorithm>

namespace lgp::io::detail {
namespace {

using json = nlohmann::ordered_json;

void write(const json& j, int indent, std::string& out) {
  const auto newline = [&](int level) {
    out += '\n';
    out.append(static_cast<std::size_t>(2 * level), ' ');
  };
  if (j.is_object() && !j.empty()) {
    out += '{';
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ',';
      first = false;
      newline(indent + 1);
      out += json(it.key()).dump();
      out += ": ";
      write(it.value(), indent + 1, out);
    }
    newline(indent);
    out += '}';
  } else if (j.is_array() && !j.empty()) {
    const bool numbers =
        std::all_of(j.begin(), j.end(), [](const json& e) { return e.is_number(); });
    out += '[';
    bool first = true;
    for (const json& e : j) {
      if (!first) out += numbers ? ", " : ",";
      first = false;
      if (!numbers) newline(indent + 1);
      write(e, indent + 1, out);
    }
    if (!numbers) newline(indent);
    out += ']';
  } else {
    out += j.dump();  // scalars, {} and []: nlohmann's own (round-trip numbers, escapes)
  }
}

}  // namespace

std::string documentText(const json& j) {
  std::string out;
  write(j, 0, out);
  out += '\n';
  return out;
}

}  // namespace lgp::io::detail
