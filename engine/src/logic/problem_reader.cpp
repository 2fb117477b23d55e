// parseProblem: (define (problem NAME) (:domain NAME) (:objects ...) (:init ...) [(:goal ...)]).

#include <algorithm>

#include "lgp/core/input_file.hpp"
#include "lgp/logic/limits.hpp"
#include "lgp/logic/problem.hpp"
#include "sexpr.hpp"

namespace lgp::logic {

namespace {

using detail::describe;
using detail::SExpr;

bool isName(const SExpr& e) {
  return e.isSymbol() && !e.text.empty() && e.text[0] != '?' && e.text[0] != ':' && e.text != "-";
}

class ProblemReader {
 public:
  ProblemReader(const std::string& file, std::shared_ptr<const Domain> domain)
      : file_(file), domain_(std::move(domain)) {}

  Problem read(const SExpr& root) {
    if (!root.isForm("define")) fail(root, "problem", "expected (define (problem NAME) ...)");
    if (root.items.size() < 2 || !root.items[1].isForm("problem") ||
        root.items[1].items.size() != 2 || !isName(root.items[1].items[1])) {
      const SExpr& at = root.items.size() < 2 ? root : root.items[1];
      fail(at, "problem",
           "expected (problem NAME) after 'define', got " +
               (root.items.size() < 2 ? std::string("nothing") : describe(at)));
    }
    Problem problem(domain_, root.items[1].items[1].text);

    static const char* kOrder[] = {":domain", ":requirements", ":objects", ":init", ":goal"};
    const SExpr* sections[5] = {};
    for (size_t k = 2; k < root.items.size(); ++k) {
      const SExpr& s = root.items[k];
      if (!s.isList || s.items.empty() || !s.items[0].isSymbol() || s.items[0].text[0] != ':') {
        fail(s, "problem", "expected a section like (:init ...), got " + describe(s));
      }
      const auto* it = std::find(std::begin(kOrder), std::end(kOrder), s.items[0].text);
      if (it == std::end(kOrder)) {
        fail(s.items[0], "problem",
             "unsupported section '" + s.items[0].text +
                 "' (this PDDL subset has :domain, :requirements, :objects, :init and :goal)");
      }
      const SExpr*& slot = sections[it - std::begin(kOrder)];
      if (slot) fail(s, "problem", "section '" + s.items[0].text + "' appears twice");
      slot = &s;
    }
    if (!sections[0]) fail(root, "problem", "missing (:domain NAME)");
    const SExpr& d = *sections[0];
    if (d.items.size() != 2 || !isName(d.items[1])) fail(d, "domain", "expected (:domain NAME)");
    if (d.items[1].text != domain_->name()) {
      fail(d.items[1], "domain",
           "the problem is for domain '" + d.items[1].text + "', but the domain is '" +
               domain_->name() + "'");
    }
    if (sections[1]) readRequirements(*sections[1]);
    if (sections[2]) readObjects(*sections[2], problem);
    if (sections[3]) {
      for (size_t k = 1; k < sections[3]->items.size(); ++k) {
        const SExpr& e = sections[3]->items[k];
        if (e.isForm("not")) {
          fail(e, "init", "the initial state lists true atoms only (closed world): drop the 'not'");
        }
        problem.addInit(readAtom(e, problem, "init"));
      }
    }
    if (sections[4]) {
      const SExpr& g = *sections[4];
      if (g.items.size() != 2) fail(g, "goal", "expected (:goal CONDITION)");
      readGoal(g.items[1], problem, false);
    }
    return problem;
  }

 private:
  [[noreturn]] void fail(const SExpr& at, const std::string& field, const std::string& msg) const {
    detail::fail(file_, at, field, msg);
  }

  void readRequirements(const SExpr& s) {
    for (size_t k = 1; k < s.items.size(); ++k) {
      const SExpr& r = s.items[k];
      if (r.isList || std::find(kSupportedRequirements.begin(), kSupportedRequirements.end(),
                                r.text) == kSupportedRequirements.end()) {
        std::string list;
        for (auto x : kSupportedRequirements) list.append(list.empty() ? "" : " ").append(x);
        fail(r, "requirements",
             "unsupported requirement " + describe(r) + " (supported: " + list + ")");
      }
    }
  }

  void readObjects(const SExpr& s, Problem& problem) {
    for (const auto& tn : detail::parseTypedList(file_, s, 1, "objects")) {
      if (!isName(*tn.name))
        fail(*tn.name, "objects", "expected a name, got " + describe(*tn.name));
      TypeId type = 0;
      if (tn.type) {
        auto t = domain_->findType(tn.type->text);
        if (!t) fail(*tn.type, "objects", "unknown type '" + tn.type->text + "'");
        type = *t;
      }
      if (problem.findObject(tn.name->text)) {
        const bool constant = domain_->findConstant(tn.name->text).has_value();
        fail(*tn.name, "objects",
             "object '" + tn.name->text + "' is declared twice" +
                 (constant ? " (it is a constant of the domain)" : ""));
      }
      if (problem.numObjects() >= kMaxObjects) {
        fail(*tn.name, "objects", "too many objects (at most " + std::to_string(kMaxObjects) + ")");
      }
      problem.addObject(tn.name->text, type);
    }
  }

  Atom readAtom(const SExpr& e, const Problem& problem, const std::string& field) const {
    if (!e.isList || e.items.empty() || !isName(e.items[0])) {
      fail(e, field, "expected a ground atom like (pred obj ...), got " + describe(e));
    }
    const SExpr& head = e.items[0];
    if (head.isSymbol("=")) fail(head, field, "'=' is not allowed here");
    auto pid = domain_->findPredicate(head.text);
    if (!pid) fail(head, field, "unknown predicate '" + head.text + "'");
    const Predicate& p = domain_->predicates()[*pid];
    const int n = static_cast<int>(e.items.size()) - 1;
    if (n != p.arity()) {
      fail(e, field,
           "'" + p.name + "' takes " + std::to_string(p.arity()) + " argument" +
               (p.arity() == 1 ? "" : "s") + ", got " + std::to_string(n));
    }
    std::array<ObjectId, kMaxArity> args{};
    for (int i = 0; i < n; ++i) {
      const SExpr& a = e.items[i + 1];
      if (!isName(a)) fail(a, field, "expected an object name, got " + describe(a));
      auto o = problem.findObject(a.text);
      if (!o) fail(a, field, "unknown object '" + a.text + "'");
      if (!problem.isA(*o, p.parameterTypes[i])) {
        fail(a, field,
             "'" + a.text + "' is a " + domain_->types()[problem.objectType(*o)].name +
                 ", but argument " + std::to_string(i + 1) + " of '" + p.name + "' must be a " +
                 domain_->types()[p.parameterTypes[i]].name);
      }
      args[i] = *o;
    }
    return Atom::make(*pid, std::span<const ObjectId>(args.data(), n));
  }

  void readGoal(const SExpr& e, Problem& problem, bool negated) {
    if (e.isForm("and") && !negated) {
      for (size_t k = 1; k < e.items.size(); ++k) readGoal(e.items[k], problem, false);
      return;
    }
    if (e.isForm("not") && !negated) {
      if (e.items.size() != 2) fail(e, "goal", "'not' takes exactly one atom");
      readGoal(e.items[1], problem, true);
      return;
    }
    if (e.isList && e.items.empty()) return;
    if (e.isList && !e.items.empty() && e.items[0].isSymbol() &&
        (e.items[0].text == "or" || e.items[0].text == "exists" || e.items[0].text == "forall" ||
         e.items[0].text == "imply")) {
      fail(e.items[0], "goal",
           "'" + e.items[0].text +
               "' is not supported in this PDDL subset (a goal is a conjunction of ground atoms "
               "and negated ground atoms)");
    }
    problem.addGoal(readAtom(e, problem, "goal"), negated);
  }

  const std::string& file_;
  std::shared_ptr<const Domain> domain_;
};

}  // namespace

Problem parseProblem(const std::string& text, const std::string& fileName,
                     std::shared_ptr<const Domain> domain) {
  const detail::SExpr root = detail::parseSExpr(text, fileName);
  return ProblemReader(fileName, std::move(domain)).read(root);
}

Problem parseProblem(const std::string& text, const std::string& fileName, const Domain& domain) {
  return parseProblem(text, fileName, std::make_shared<const Domain>(domain));
}

Problem loadProblem(const std::string& path, std::shared_ptr<const Domain> domain) {
  return parseProblem(readTextFile(path, kMaxPddlBytes, "the problem file"), path,
                      std::move(domain));
}

}  // namespace lgp::logic
