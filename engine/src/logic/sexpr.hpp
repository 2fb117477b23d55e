#pragma once
// Internal: the s-expression layer under the PDDL readers. Tokens are '(', ')' and symbols
// (lower-cased, as PDDL names are case-insensitive); ';' starts a comment to the end of line.

#include <string>
#include <string_view>
#include <vector>

#include "lgp/core/error.hpp"

namespace lgp::logic::detail {

struct SExpr {
  bool isList = false;
  std::string text;  // a symbol's text, lower-case; empty for a list
  int line = 0;      // of the symbol or of the list's '('
  int column = 0;
  std::vector<SExpr> items;  // a list's elements

  bool isSymbol() const { return !isList; }
  bool isSymbol(std::string_view s) const { return !isList && text == s; }
  /// A list whose first element is the symbol `head`.
  bool isForm(std::string_view head) const {
    return isList && !items.empty() && items[0].isSymbol(head);
  }
};

/// Parses exactly one top-level s-expression. Throws InputError (empty field) for an unclosed
/// '(' (at that '('), a stray ')', an empty text or text after the expression, and for input
/// beyond the limits of lgp/logic/limits.hpp: more than kMaxPddlBytes, a byte no text has
/// (checkText), a '(' nested deeper than kMaxPddlNesting (so the tree it returns is at most that
/// deep, and recursion over it is bounded), a name longer than kMaxPddlNameLength or a non-ASCII
/// byte in a name.
SExpr parseSExpr(std::string_view text, const std::string& fileName);

/// How an s-expression is shown in messages: a symbol's text or "(head ...)".
std::string describe(const SExpr& e);

/// Throws InputError at `at`.
[[noreturn]] void fail(const std::string& file, const SExpr& at, const std::string& field,
                       const std::string& message);

/// A "typed list" element: `name` and its type symbol (nullptr: untyped, i.e. `object`).
struct TypedName {
  const SExpr* name = nullptr;
  const SExpr* type = nullptr;
};
/// Parses `a b - t c - u d` from items[begin..]. Rejects (either ...) and a dangling '-'.
std::vector<TypedName> parseTypedList(const std::string& file, const SExpr& list, size_t begin,
                                      const std::string& field);

}  // namespace lgp::logic::detail
