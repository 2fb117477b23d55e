#pragma once
// Private to engine/src/scene: where each field of a scene came from, so that the semantic
// checks (validate.cpp), which see only the Scene values, report the file, line and column.

#include <initializer_list>
#include <string>
#include <unordered_map>
#include <vector>

#include "lgp/scene/scene.hpp"

namespace lgp::scene::detail {

class SourceMap {
 public:
  explicit SourceMap(std::string file = "") : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  /// Records the 1-based line and column of a field path ("objects[3].size[1]"); the first
  /// record of a path wins.
  void add(const std::string& field, int line, int column) {
    marks_.emplace(field, std::pair<int, int>(line, column));
  }
  bool has(const std::string& field) const { return marks_.count(field) > 0; }
  /// The first of the fields that was recorded, else the first one.
  std::string pick(std::initializer_list<std::string> fields) const {
    for (const std::string& f : fields)
      if (has(f)) return f;
    return *fields.begin();
  }
  /// The position of the field, or of its nearest recorded parent ("objects[3]", "objects").
  std::pair<int, int> locate(const std::string& field) const;
  /// Throws InputError(file, line, column, field, message).
  [[noreturn]] void fail(const std::string& field, const std::string& message) const;

 private:
  std::string file_;
  std::unordered_map<std::string, std::pair<int, int>> marks_;
};

/// The semantic checks of validateScene, reporting positions through `where`.
void validate(const Scene& scene, const SourceMap& where);

/// A name of the scene's rules (tables, objects, obstacles, robot links): a letter, then letters,
/// digits, '_' or '-' (names become PDDL constants and frame names).
bool isIdentifier(const std::string& s);

/// Number formatting shared by the writer and the messages: the shortest text that reads back
/// as the same double ("0.1", "1e-05"); -0 is written as 0.
std::string formatNumber(double x);

/// The candidate closest to `word` by edit distance (ignoring case) if it is close enough to be
/// a likely misspelling (at most max(2, length / 3) edits), else "".
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace lgp::scene::detail
