#pragma once
// Private to engine/src/scene: finding a quoted YAML string that is never closed. yaml-cpp 0.7
// reads an open double quote as a string running to the end of the file (so `name: "tower3`
// surfaced as a missing 'domain' field) and reports an open single quote as "end of map not
// found"; the scene reader names the quote instead.

#include <optional>
#include <string_view>
#include <utility>

namespace lgp::scene::detail {

struct OpenQuote {
  int line = 0, column = 0;  // 1-based, of the opening quote
  int runsOver = 0;          // 0: never closed; else the first line inside it that looks like a
                             // new field ("domain: ...")
};

/// A quoted scalar (single or double) that the text never closes, or failing that the first
/// one that runs on over a line that looks like a new field (`  key: value`: a quote closed
/// only by an apostrophe further down, e.g. in a comment); nullopt if there is neither.
/// Comments, plain scalars (where a quote is an ordinary character, as in `it's`) and block
/// scalars (`|`, `>`) are skipped.
std::optional<OpenQuote> findUnclosedQuote(std::string_view yaml);

}  // namespace lgp::scene::detail
