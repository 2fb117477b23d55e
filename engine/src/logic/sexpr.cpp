#include "sexpr.hpp"

#include <cctype>
#include <cstdio>

#include "lgp/core/input_file.hpp"
#include "lgp/logic/limits.hpp"

namespace lgp::logic::detail {

namespace {

bool isDelimiter(char c) {
  return c == '(' || c == ')' || c == ';' || std::isspace(static_cast<unsigned char>(c));
}

// Keywords such as :effect appear after the head only in these lists; sections such as
// (:goal ...) only directly inside (define ...).
bool keywordsAllowedIn(const SExpr& list) {
  return list.isForm(":action") || list.isForm(":requirements");
}

// A list that holds a keyword it should not: where a ')' went missing, e.g. a precondition
// "(and (p ?x)" left open swallows the ":effect" that follows it.
const SExpr* findSwallowed(const SExpr& list, const SExpr** keyword) {
  auto isKeyword = [](const SExpr& e) {
    return e.isSymbol() && e.text.size() > 1 && e.text[0] == ':';
  };
  for (size_t k = 1; k < list.items.size(); ++k) {
    const SExpr& e = list.items[k];
    // A bare keyword, or a section such as (:goal ...) anywhere but directly in (define ...).
    const SExpr* kw =
        isKeyword(e) && !keywordsAllowedIn(list) ? &e
        : e.isList && !e.items.empty() && isKeyword(e.items[0]) && !list.isForm("define")
            ? &e.items[0]
            : nullptr;
    if (kw) {
      *keyword = kw;
      return &list;
    }
  }
  for (const SExpr& e : list.items) {
    if (!e.isList) continue;
    if (const SExpr* hit = findSwallowed(e, keyword)) return hit;
  }
  return nullptr;
}

}  // namespace

void fail(const std::string& file, const SExpr& at, const std::string& field,
          const std::string& message) {
  throw InputError(file, at.line, at.column, field, message);
}

SExpr parseSExpr(std::string_view text, const std::string& fileName) {
  checkText(text, fileName, kMaxPddlBytes);
  // An explicit stack of open lists: the innermost unclosed '(' is what an error names.
  std::vector<SExpr> stack;
  std::vector<SExpr> top;
  int line = 1, column = 1;
  size_t i = 0;
  auto advance = [&](char c) {
    ++i;
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  };
  auto push = [&](SExpr e) {
    if (stack.empty()) {
      top.push_back(std::move(e));
    } else {
      stack.back().items.push_back(std::move(e));
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(c);
    } else if (c == ';') {
      while (i < text.size() && text[i] != '\n') advance(text[i]);
    } else if (c == '(') {
      // Bounded depth: the tree's destructor and the readers' walks recurse over it.
      if (static_cast<int>(stack.size()) >= kMaxPddlNesting) {
        throw InputError(fileName, line, column, "",
                         "this '(' is nested more than " + std::to_string(kMaxPddlNesting) +
                             " lists deep (the nesting limit of the PDDL reader)");
      }
      SExpr list;
      list.isList = true;
      list.line = line;
      list.column = column;
      stack.push_back(std::move(list));
      advance(c);
    } else if (c == ')') {
      if (stack.empty()) {
        throw InputError(fileName, line, column, "",
                         "unbalanced parentheses: ')' without a matching '('");
      }
      SExpr done = std::move(stack.back());
      stack.pop_back();
      push(std::move(done));
      advance(c);
    } else {
      SExpr sym;
      sym.line = line;
      sym.column = column;
      while (i < text.size() && !isDelimiter(text[i])) {
        const unsigned char b = static_cast<unsigned char>(text[i]);
        if (b >= 0x80) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "0x%02x", b);
          throw InputError(fileName, line, column, "",
                           std::string("unexpected byte ") + hex +
                               ": names are ASCII letters, digits and punctuation");
        }
        if (sym.text.size() >= kMaxPddlNameLength) {
          throw InputError(fileName, sym.line, sym.column, "",
                           "a name longer than " + std::to_string(kMaxPddlNameLength) +
                               " characters (the name length limit): '" + printable(sym.text, 20) +
                               "'");
        }
        sym.text.push_back(static_cast<char>(std::tolower(b)));
        advance(text[i]);
      }
      push(std::move(sym));
    }
  }
  if (!stack.empty()) {
    for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
      const SExpr* keyword = nullptr;
      if (const SExpr* culprit = findSwallowed(*it, &keyword)) {
        throw InputError(fileName, culprit->line, culprit->column, "",
                         "unbalanced parentheses: this '(' is probably never closed: '" +
                             keyword->text + "' at line " + std::to_string(keyword->line) +
                             ", column " + std::to_string(keyword->column) + " ended up inside it");
      }
    }
    const SExpr& open = stack.back();
    throw InputError(fileName, open.line, open.column, "",
                     "unbalanced parentheses: this '(' is never closed");
  }
  if (top.empty()) throw InputError(fileName, 1, 1, "", "empty input: expected (define ...)");
  if (top.size() > 1) {
    throw InputError(fileName, top[1].line, top[1].column, "",
                     "unexpected " + describe(top[1]) + " after the end of the definition");
  }
  return std::move(top[0]);
}

std::string describe(const SExpr& e) {
  // Appended, not `"'" + printable(...) + "'"`: GCC 12 warns falsely on that (-Wrestrict,
  // its bug 105329), and CI builds with warnings as errors.
  std::string out = "'";
  if (!e.isList) {
    out += printable(e.text);
  } else if (e.items.empty()) {
    out += "()";
  } else if (e.items[0].isSymbol()) {
    out += "(";
    out += printable(e.items[0].text);
    out += " ...)";
  } else {
    out += "(( ...) ...)";
  }
  out += "'";
  return out;
}

std::vector<TypedName> parseTypedList(const std::string& file, const SExpr& list, size_t begin,
                                      const std::string& field) {
  std::vector<TypedName> out;
  size_t untypedFrom = 0;  // first element of `out` still waiting for its type
  for (size_t k = begin; k < list.items.size(); ++k) {
    const SExpr& e = list.items[k];
    if (e.isList) {
      fail(file, e, field, "expected a name, got " + describe(e));
    }
    if (e.text == "-") {
      if (k + 1 >= list.items.size()) fail(file, e, field, "'-' must be followed by a type");
      const SExpr& t = list.items[k + 1];
      if (t.isForm("either")) {
        fail(file, t, field, "'(either ...)' types are not supported in this PDDL subset");
      }
      if (t.isList || t.text == "-") fail(file, t, field, "expected a type name after '-'");
      if (untypedFrom == out.size()) fail(file, e, field, "'-' must follow at least one name");
      for (size_t j = untypedFrom; j < out.size(); ++j) out[j].type = &t;
      untypedFrom = out.size();
      ++k;
      continue;
    }
    out.push_back(TypedName{&e, nullptr});
  }
  return out;
}

}  // namespace lgp::logic::detail
