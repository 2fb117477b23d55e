// parseDomain: the PDDL domain subset, from s-expressions to a Domain, with an InputError at
// the first problem (file, line, column, field, what was expected).

#include <algorithm>
#include <unordered_map>

#include "lgp/logic/domain.hpp"
#include "lgp/logic/limits.hpp"
#include "sexpr.hpp"

namespace lgp::logic {

namespace {

using detail::describe;
using detail::SExpr;

std::string supportedRequirementsList() {
  std::string s;
  for (auto r : kSupportedRequirements) s.append(s.empty() ? "" : " ").append(r);
  return s;
}

bool isKeyword(const SExpr& e) { return e.isSymbol() && !e.text.empty() && e.text[0] == ':'; }
bool isVariable(const SExpr& e) { return e.isSymbol() && e.text.size() > 1 && e.text[0] == '?'; }
bool isName(const SExpr& e) {
  return e.isSymbol() && !e.text.empty() && e.text[0] != '?' && e.text[0] != ':' && e.text != "-";
}

class DomainReader {
 public:
  explicit DomainReader(const std::string& file) : file_(file) { domain_.setFileName(file); }

  Domain read(const SExpr& root) {
    if (!root.isForm("define")) fail(root, "domain", "expected (define (domain NAME) ...)");
    if (root.items.size() < 2 || !root.items[1].isForm("domain") ||
        root.items[1].items.size() != 2 || !isName(root.items[1].items[1])) {
      const SExpr& at = root.items.size() < 2 ? root : root.items[1];
      fail(at, "domain",
           "expected (domain NAME) after 'define', got " +
               (root.items.size() < 2 ? std::string("nothing") : describe(at)));
    }
    domain_.setName(root.items[1].items[1].text);

    // Declarations first, whatever their order in the file, then the actions that use them.
    static const char* kOrder[] = {":requirements", ":types", ":constants", ":predicates"};
    const SExpr* sections[4] = {nullptr, nullptr, nullptr, nullptr};
    std::vector<const SExpr*> actions;
    for (size_t k = 2; k < root.items.size(); ++k) {
      const SExpr& s = root.items[k];
      if (!s.isList || s.items.empty() || !isKeyword(s.items[0])) {
        fail(s, "domain", "expected a section like (:predicates ...), got " + describe(s));
      }
      const std::string& key = s.items[0].text;
      if (key == ":action") {
        actions.push_back(&s);
        continue;
      }
      const auto* it = std::find(std::begin(kOrder), std::end(kOrder), key);
      if (it == std::end(kOrder)) {
        fail(s.items[0], "domain",
             "unsupported section '" + key +
                 "' (this PDDL subset has :requirements, :types, :constants, :predicates and "
                 ":action)");
      }
      const SExpr*& slot = sections[it - std::begin(kOrder)];
      if (slot) {
        fail(s, "domain",
             "section '" + key + "' appears twice (first at line " + std::to_string(slot->line) +
                 ")");
      }
      slot = &s;
    }
    Domain::Sections where;
    where.define = {root.line, root.column};
    if (sections[1]) where.types = {sections[1]->line, sections[1]->column};
    if (sections[3]) where.predicates = {sections[3]->line, sections[3]->column};
    domain_.setSections(where);
    if (sections[0]) readRequirements(*sections[0]);
    if (sections[1]) readTypes(*sections[1]);
    if (sections[2]) readConstants(*sections[2]);
    if (sections[3]) readPredicates(*sections[3]);
    for (const SExpr* a : actions) readAction(*a);
    return std::move(domain_);
  }

 private:
  [[noreturn]] void fail(const SExpr& at, const std::string& field, const std::string& msg) const {
    detail::fail(file_, at, field, msg);
  }

  void readRequirements(const SExpr& s) {
    for (size_t k = 1; k < s.items.size(); ++k) {
      const SExpr& r = s.items[k];
      if (!isKeyword(r))
        fail(r, "requirements", "expected a flag like :strips, got " + describe(r));
      if (std::find(kSupportedRequirements.begin(), kSupportedRequirements.end(), r.text) ==
          kSupportedRequirements.end()) {
        fail(r, "requirements",
             "unsupported requirement '" + r.text + "' (supported: " + supportedRequirementsList() +
                 ")");
      }
      domain_.addRequirement(r.text);
    }
  }

  void readTypes(const SExpr& s) {
    const auto list = detail::parseTypedList(file_, s, 1, "types");
    // A parent named only after '-' is declared implicitly (as a subtype of object).
    std::unordered_map<std::string, const SExpr*> declared;
    for (const auto& tn : list) {
      if (!isName(*tn.name))
        fail(*tn.name, "types", "expected a type name, got " + describe(*tn.name));
      const std::string& name = tn.name->text;
      if (name == "object") {
        if (tn.type && tn.type->text != "object") {
          fail(*tn.type, "types", "the root type 'object' cannot have a parent");
        }
        continue;
      }
      if (declared.count(name)) {
        fail(*tn.name, "types",
             "type '" + name + "' is declared twice (first at line " +
                 std::to_string(declared[name]->line) + ")");
      }
      declared.emplace(name, tn.name);
      if (static_cast<int>(domain_.types().size()) >= kMaxTypes) {
        fail(*tn.name, "types", "too many types (at most " + std::to_string(kMaxTypes) + ")");
      }
      domain_.addType(name, 0);
    }
    for (const auto& tn : list) {
      if (tn.type && !domain_.findType(tn.type->text)) {
        if (static_cast<int>(domain_.types().size()) >= kMaxTypes) {
          fail(*tn.type, "types", "too many types (at most " + std::to_string(kMaxTypes) + ")");
        }
        domain_.addType(tn.type->text, 0);
      }
    }
    for (const auto& tn : list) {
      if (!tn.type || tn.name->text == "object") continue;
      domain_.setTypeParent(*domain_.findType(tn.name->text), *domain_.findType(tn.type->text));
    }
    // Reject cycles: every chain must reach the root within #types steps.
    for (const auto& tn : list) {
      TypeId t = *domain_.findType(tn.name->text);
      for (size_t steps = 0; t != 0; ++steps) {
        if (steps > domain_.types().size()) {
          fail(*tn.name, "types", "type '" + tn.name->text + "' is its own ancestor");
        }
        t = domain_.types()[t].parent;
      }
    }
  }

  TypeId typeOf(const detail::TypedName& tn, const std::string& field) const {
    if (!tn.type) return 0;
    auto t = domain_.findType(tn.type->text);
    if (!t) fail(*tn.type, field, "unknown type '" + tn.type->text + "'");
    return *t;
  }

  void readConstants(const SExpr& s) {
    for (const auto& tn : detail::parseTypedList(file_, s, 1, "constants")) {
      if (!isName(*tn.name))
        fail(*tn.name, "constants", "expected a name, got " + describe(*tn.name));
      if (domain_.findConstant(tn.name->text)) {
        fail(*tn.name, "constants", "constant '" + tn.name->text + "' is declared twice");
      }
      if (static_cast<int>(domain_.constants().size()) >= kMaxObjects) {
        fail(*tn.name, "constants",
             "too many constants (at most " + std::to_string(kMaxObjects) + ")");
      }
      domain_.addConstant(tn.name->text, typeOf(tn, "constants"));
    }
  }

  void readPredicates(const SExpr& s) {
    for (size_t k = 1; k < s.items.size(); ++k) {
      const SExpr& p = s.items[k];
      if (!p.isList || p.items.empty() || !isName(p.items[0])) {
        fail(p, "predicates",
             "expected a predicate declaration like (name ?x - type), got " + describe(p));
      }
      const std::string& name = p.items[0].text;
      const std::string field = "predicate " + name;
      if (name == "=" || name == "not" || name == "and" || name == "or" || name == "exists" ||
          name == "forall" || name == "imply" || name == "when") {
        fail(p.items[0], field, "'" + name + "' is reserved and cannot be a predicate");
      }
      if (domain_.findPredicate(name)) {
        fail(p.items[0], field, "predicate '" + name + "' is declared twice");
      }
      Predicate pred;
      pred.name = name;
      for (const auto& tn : detail::parseTypedList(file_, p, 1, field)) {
        if (!isVariable(*tn.name)) {
          fail(*tn.name, field, "expected a variable like ?x, got " + describe(*tn.name));
        }
        pred.parameterNames.push_back(tn.name->text);
        pred.parameterTypes.push_back(typeOf(tn, field));
      }
      if (pred.arity() > kMaxArity) {
        fail(p, field,
             "predicates of more than " + std::to_string(kMaxArity) +
                 " arguments are not supported");
      }
      if (static_cast<int>(domain_.predicates().size()) >= kMaxPredicates) {
        fail(p, field, "too many predicates (at most " + std::to_string(kMaxPredicates) + ")");
      }
      domain_.addPredicate(std::move(pred));
    }
  }

  void readAction(const SExpr& s) {
    if (s.items.size() < 2 || !isName(s.items[1])) {
      fail(s.items.size() < 2 ? s : s.items[1], "action",
           "expected an action name after ':action'");
    }
    Action a;
    a.name = s.items[1].text;
    a.where = {s.line, s.column};
    const std::string field = "action " + a.name;
    if (static_cast<int>(domain_.actions().size()) >= kMaxActions) {
      fail(s, field, "too many actions (at most " + std::to_string(kMaxActions) + ")");
    }
    if (auto prev = domain_.findAction(a.name)) {
      fail(s.items[1], field,
           "action '" + a.name + "' is defined twice (first at line " +
               std::to_string(domain_.actions()[*prev].where.line) + ")");
    }
    const SExpr* parts[3] = {nullptr, nullptr, nullptr};  // parameters, precondition, effect
    static const char* kKeys[] = {":parameters", ":precondition", ":effect"};
    for (size_t k = 2; k < s.items.size(); k += 2) {
      const SExpr& key = s.items[k];
      const auto* it = std::find_if(std::begin(kKeys), std::end(kKeys),
                                    [&](const char* x) { return key.isSymbol(x); });
      if (it == std::end(kKeys)) {
        fail(key, field,
             "unexpected " + describe(key) + " (expected :parameters, :precondition or :effect)");
      }
      if (k + 1 >= s.items.size()) fail(key, field, "'" + key.text + "' needs a value");
      const SExpr*& slot = parts[it - std::begin(kKeys)];
      if (slot) fail(key, field, "'" + key.text + "' appears twice");
      slot = &s.items[k + 1];
    }
    if (parts[0]) readParameters(*parts[0], a, field + ": parameters");
    if (parts[1]) readCondition(*parts[1], a, field + ": precondition", false);
    if (parts[2]) readEffect(*parts[2], a, field + ": effect", false);
    domain_.addAction(std::move(a));
  }

  void readParameters(const SExpr& s, Action& a, const std::string& field) {
    if (!s.isList) fail(s, field, "expected a parameter list like (?x - type), got " + describe(s));
    for (const auto& tn : detail::parseTypedList(file_, s, 0, field)) {
      if (!isVariable(*tn.name)) {
        fail(*tn.name, field, "expected a variable like ?x, got " + describe(*tn.name));
      }
      if (std::find(a.parameterNames.begin(), a.parameterNames.end(), tn.name->text) !=
          a.parameterNames.end()) {
        fail(*tn.name, field, "parameter '" + tn.name->text + "' is declared twice");
      }
      if (a.numParameters() == kMaxParameters) {
        fail(*tn.name, field,
             "actions of more than " + std::to_string(kMaxParameters) +
                 " parameters are not supported");
      }
      a.parameterNames.push_back(tn.name->text);
      a.parameterTypes.push_back(typeOf(tn, field));
    }
  }

  // The variables of a (not (exists (?o - t ...) atom)) being read: name, type, uses.
  struct Quantified {
    std::string name;
    TypeId type = 0;
    const SExpr* where = nullptr;
    int uses = 0;
  };

  Term readTerm(const SExpr& e, const Action& a, const std::string& field,
                std::vector<Quantified>* quantified = nullptr) const {
    if (e.isList) fail(e, field, "expected a variable or constant, got " + describe(e));
    if (e.text[0] == '?') {
      if (quantified) {
        for (Quantified& q : *quantified) {
          if (q.name != e.text) continue;
          if (++q.uses > 1) {
            fail(e, field,
                 "'" + e.text +
                     "' appears twice in the atom (a variable of a negated 'exists' may appear "
                     "once)");
          }
          return Term{Term::Kind::kAny, q.type};
        }
      }
      auto it = std::find(a.parameterNames.begin(), a.parameterNames.end(), e.text);
      if (it == a.parameterNames.end()) {
        std::string params;
        for (const auto& p : a.parameterNames) params.append(params.empty() ? "" : " ").append(p);
        fail(e, field,
             "undeclared variable '" + e.text +
                 "' (parameters: " + (params.empty() ? "none" : params) + ")");
      }
      return Term{Term::Kind::kVariable, static_cast<std::uint16_t>(it - a.parameterNames.begin())};
    }
    auto c = domain_.findConstant(e.text);
    if (!c) fail(e, field, "unknown constant '" + e.text + "'");
    return Term{Term::Kind::kConstant, *c};
  }

  // An atom (p t1 .. tn): known predicate, right arity, declared terms of compatible types.
  // `add`: an add effect, whose variables must have the predicate's types or narrower ones
  // (a wider one would assert ill-typed atoms, e.g. (free ?x) of a table).
  AtomPattern readAtom(const SExpr& e, const Action& a, const std::string& field,
                       std::vector<Quantified>* quantified = nullptr, bool add = false) const {
    const SExpr& head = e.items[0];
    if (!isName(head)) fail(head, field, "expected a predicate name, got " + describe(head));
    auto pid = domain_.findPredicate(head.text);
    if (!pid) fail(head, field, "unknown predicate '" + head.text + "'");
    const Predicate& p = domain_.predicates()[*pid];
    const int n = static_cast<int>(e.items.size()) - 1;
    if (n != p.arity()) {
      fail(e, field,
           "'" + p.name + "' takes " + std::to_string(p.arity()) + " argument" +
               (p.arity() == 1 ? "" : "s") + ", got " + std::to_string(n));
    }
    AtomPattern at;
    at.predicate = *pid;
    at.arity = static_cast<std::uint8_t>(n);
    for (int i = 0; i < n; ++i) {
      const SExpr& arg = e.items[i + 1];
      at.args[i] = readTerm(arg, a, field, quantified);
      const Term& t = at.args[i];
      const TypeId want = p.parameterTypes[i];
      const TypeId have = t.kind == Term::Kind::kVariable ? a.parameterTypes[t.index]
                          : t.kind == Term::Kind::kAny    ? t.index
                                                          : domain_.constants()[t.index].type;
      // In a test, a variable of a supertype may still match; disjoint types never can.
      const bool narrower = domain_.isSubtype(have, want);
      const bool ok =
          narrower || (!add && t.kind != Term::Kind::kConstant && domain_.isSubtype(want, have));
      if (!ok) {
        fail(arg, field,
             "'" + arg.text + "' is a " + domain_.types()[have].name + ", but argument " +
                 std::to_string(i + 1) + " of '" + p.name + "' must be a " +
                 domain_.types()[want].name +
                 (add && domain_.isSubtype(want, have) ? " (an add effect asserts it)" : ""));
      }
    }
    return at;
  }

  void rejectUnsupported(const SExpr& head, const std::string& field, const char* what) const {
    static const char* kUnsupported[] = {"or",       "imply",    "exists", "forall", "when",
                                         "increase", "decrease", "assign", "either"};
    for (const char* u : kUnsupported) {
      if (head.isSymbol(u)) {
        fail(head, field,
             "'" + head.text + "' is not supported in this PDDL subset (" + what + ")");
      }
    }
  }

  // readCondition and readEffect recurse into (and ...) and (not ...): parseSExpr bounds the
  // depth of the tree by kMaxPddlNesting, and with it this recursion.
  void readCondition(const SExpr& e, Action& a, const std::string& field, bool negated) {
    if (!e.isList) fail(e, field, "expected a literal like (pred ?x), got " + describe(e));
    if (e.items.empty()) {
      if (negated) fail(e, field, "'(not ())' is not a literal");
      return;  // () : no precondition
    }
    const SExpr& head = e.items[0];
    if (negated && head.isSymbol("exists")) {
      readNegatedExists(e, a, field);
      return;
    }
    rejectUnsupported(head, field,
                      "a precondition is a conjunction of atoms, negated atoms, (= ...) and "
                      "(not (exists (?v - type) atom))");
    if (head.isSymbol("and")) {
      if (negated) fail(head, field, "'(not (and ...))' is not supported: negate atoms only");
      for (size_t k = 1; k < e.items.size(); ++k) readCondition(e.items[k], a, field, false);
      return;
    }
    if (head.isSymbol("not")) {
      if (negated) fail(head, field, "double negation is not supported");
      if (e.items.size() != 2) fail(e, field, "'not' takes exactly one literal");
      readCondition(e.items[1], a, field, true);
      return;
    }
    Literal lit;
    lit.negated = negated;
    lit.where = {e.line, e.column};
    if (head.isSymbol("=")) {
      if (e.items.size() != 3) {
        fail(e, field, "'=' takes 2 arguments, got " + std::to_string(e.items.size() - 1));
      }
      lit.kind = Literal::Kind::kEquality;
      lit.atom.arity = 2;
      lit.atom.args[0] = readTerm(e.items[1], a, field);
      lit.atom.args[1] = readTerm(e.items[2], a, field);
    } else {
      lit.atom = readAtom(e, a, field);
    }
    a.precondition.push_back(lit);
  }

  // (not (exists (?o - t ...) (p ...))): no atom matches, the ?o standing for any object of t.
  void readNegatedExists(const SExpr& e, Action& a, const std::string& field) {
    if (e.items.size() != 3 || !e.items[1].isList) {
      fail(e, field, "expected (exists (?v - type ...) (predicate ...))");
    }
    std::vector<Quantified> quantified;
    for (const auto& tn : detail::parseTypedList(file_, e.items[1], 0, field)) {
      if (!isVariable(*tn.name)) {
        fail(*tn.name, field, "expected a variable like ?x, got " + describe(*tn.name));
      }
      const std::string& name = tn.name->text;
      if (std::find(a.parameterNames.begin(), a.parameterNames.end(), name) !=
          a.parameterNames.end()) {
        fail(*tn.name, field, "'" + name + "' is already a parameter of the action");
      }
      for (const Quantified& q : quantified) {
        if (q.name == name) fail(*tn.name, field, "'" + name + "' is declared twice");
      }
      quantified.push_back({name, typeOf(tn, field), tn.name, 0});
    }
    if (quantified.empty()) fail(e.items[1], field, "'exists' declares no variable");
    const SExpr& body = e.items[2];
    if (!body.isList || body.items.empty() || body.items[0].isSymbol("and") ||
        body.items[0].isSymbol("not") || body.items[0].isSymbol("=") ||
        body.items[0].isSymbol("exists")) {
      fail(body, field,
           "the body of a negated 'exists' must be one atom like (supports ?x ?o), got " +
               describe(body));
    }
    rejectUnsupported(body.items[0], field, "the body of a negated 'exists' is one atom");
    Literal lit;
    lit.negated = true;
    lit.where = {e.line, e.column};
    lit.atom = readAtom(body, a, field, &quantified);
    for (const Quantified& q : quantified) {
      if (q.uses == 0) fail(*q.where, field, "'" + q.name + "' does not appear in the atom");
    }
    a.precondition.push_back(lit);
  }

  void readEffect(const SExpr& e, Action& a, const std::string& field, bool negated) {
    if (!e.isList) fail(e, field, "expected an effect like (pred ?x), got " + describe(e));
    if (e.items.empty()) {
      if (negated) fail(e, field, "'(not ())' is not an effect");
      return;
    }
    const SExpr& head = e.items[0];
    rejectUnsupported(head, field, "an effect is a conjunction of atoms and negated atoms");
    if (head.isSymbol("and")) {
      if (negated) fail(head, field, "'(not (and ...))' is not an effect: negate atoms only");
      for (size_t k = 1; k < e.items.size(); ++k) readEffect(e.items[k], a, field, false);
      return;
    }
    if (head.isSymbol("not")) {
      if (negated) fail(head, field, "double negation is not supported");
      if (e.items.size() != 2) fail(e, field, "'not' takes exactly one atom");
      readEffect(e.items[1], a, field, true);
      return;
    }
    if (head.isSymbol("=")) fail(head, field, "'=' cannot be an effect");
    AtomPattern at = readAtom(e, a, field, nullptr, /*add=*/!negated);
    (negated ? a.deleteEffects : a.addEffects).push_back(at);
  }

  const std::string& file_;
  Domain domain_;
};

}  // namespace

Domain parseDomain(const std::string& text, const std::string& fileName) {
  const detail::SExpr root = detail::parseSExpr(text, fileName);
  return DomainReader(fileName).read(root);
}

}  // namespace lgp::logic
