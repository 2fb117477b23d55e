#include "unclosed_quote.hpp"

#include <cctype>
#include <cstddef>

namespace lgp::scene::detail {

namespace {

// `  name: ...` or `- name: ...`: a line that starts a field.
bool looksLikeField(std::string_view text) {
  std::size_t i = text.find_first_not_of(' ');
  if (i == std::string_view::npos) return false;
  if (text[i] == '-' && i + 1 < text.size() && text[i + 1] == ' ')
    i = text.find_first_not_of(' ', i + 1);
  if (i == std::string_view::npos || !std::isalpha(static_cast<unsigned char>(text[i])))
    return false;
  while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_'))
    ++i;
  return i < text.size() && text[i] == ':' && (i + 1 == text.size() || text[i + 1] == ' ');
}

}  // namespace

std::optional<OpenQuote> findUnclosedQuote(std::string_view y) {
  char quote = 0;  // the open quote character, 0 outside a quoted scalar
  OpenQuote open;
  std::optional<OpenQuote> runOn;  // the first closed quote that ran over a field-like line
  int blockIndent = -1;  // inside a block scalar: the indentation of the line that began it
  int flowDepth = 0;     // inside [ ] or { }
  int line = 0;
  std::size_t begin = 0;
  while (begin <= y.size()) {
    std::size_t end = y.find('\n', begin);
    if (end == std::string_view::npos) end = y.size();
    const std::string_view text = y.substr(begin, end - begin);
    ++line;
    std::size_t indent = 0;
    while (indent < text.size() && text[indent] == ' ') ++indent;
    const bool blank = text.find_first_not_of(" \t\r") == std::string_view::npos;
    if (blockIndent >= 0 && !quote) {
      if (blank || static_cast<int>(indent) > blockIndent) {
        begin = end + 1;
        continue;
      }
      blockIndent = -1;
    }
    if (quote && !open.runsOver && flowDepth == 0 && looksLikeField(text)) open.runsOver = line;
    bool valueStart = quote == 0;  // where a scalar may begin: a quote here opens one
    for (std::size_t i = quote ? 0 : indent; i < text.size(); ++i) {
      const char c = text[i];
      const char next = i + 1 < text.size() ? text[i + 1] : ' ';
      const bool nextIsSpace = next == ' ' || next == '\t' || next == '\r';
      if (quote == '"') {
        if (c == '\\') {
          ++i;
        } else if (c == '"') {
          quote = 0;
          if (open.runsOver && !runOn) runOn = open;
        }
        continue;
      }
      if (quote == '\'') {
        if (c == '\'' && next == '\'') {
          ++i;
        } else if (c == '\'') {
          quote = 0;
          if (open.runsOver && !runOn) runOn = open;
        }
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') continue;
      if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) break;
      if (valueStart && (c == '"' || c == '\'')) {
        quote = c;
        open = OpenQuote{line, static_cast<int>(i) + 1, 0};
        valueStart = false;
      } else if (valueStart && flowDepth == 0 && (c == '|' || c == '>')) {
        blockIndent = static_cast<int>(indent);
        break;
      } else if (valueStart && (c == '&' || c == '!')) {
        while (i + 1 < text.size() && text[i + 1] != ' ') ++i;  // an anchor or tag, then a value
      } else if ((c == ':' || c == '-' || c == '?') && nextIsSpace) {
        valueStart = true;
      } else if (c == '[' || c == '{') {
        if (valueStart) ++flowDepth;
      } else if ((c == ']' || c == '}') && flowDepth > 0) {
        --flowDepth;
        valueStart = false;
      } else if (c == ',' && flowDepth > 0) {
        valueStart = true;
      } else if (c == ':' && flowDepth > 0) {
        valueStart = true;
      } else {
        valueStart = false;
      }
    }
    begin = end + 1;
  }
  if (quote) return OpenQuote{open.line, open.column, 0};
  return runOn;
}

}  // namespace lgp::scene::detail
