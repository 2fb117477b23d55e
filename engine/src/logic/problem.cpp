#include "lgp/logic/problem.hpp"

#include <array>
#include <cassert>
#include <cctype>

#include "lgp/core/error.hpp"

namespace lgp::logic {

Problem::Problem(std::shared_ptr<const Domain> domain, std::string name)
    : domain_(std::move(domain)), name_(lowerCase(name)) {
  assert(domain_);
  objectsOfType_.resize(domain_->types().size());
  for (const Constant& c : domain_->constants()) addObject(c.name, c.type);
}

Problem::Problem(Domain domain, std::string name)
    : Problem(std::make_shared<const Domain>(std::move(domain)), std::move(name)) {}

namespace {

// Names must survive printing and re-parsing: "(supports table1 cyl2)".
bool isPddlName(std::string_view s) {
  if (s.empty() || s == "-" || s[0] == '?' || s[0] == ':') return false;
  for (char c : s) {
    if (c == '(' || c == ')' || c == ';' || std::isspace(static_cast<unsigned char>(c))) {
      return false;
    }
  }
  return true;
}

}  // namespace

ObjectId Problem::addObject(std::string_view name, TypeId type) {
  std::string key = lowerCase(name);
  assert(type < domain_->types().size());
  if (!isPddlName(key)) {
    throw InputError("objects", "'" + key +
                                    "' is not a valid object name (no spaces, parentheses or "
                                    "';', and no leading '?' or ':')");
  }
  if (objectIndex_.count(key))
    throw InputError("objects", "object '" + key + "' is declared twice");
  if (numObjects() >= kMaxObjects) {
    throw InputError("objects", "too many objects (at most " + std::to_string(kMaxObjects) + ")");
  }
  const auto id = static_cast<ObjectId>(objects_.size());
  objectIndex_.emplace(key, id);
  objects_.push_back(Object{std::move(key), type});
  for (TypeId t = type;; t = domain_->types()[t].parent) {
    objectsOfType_[t].push_back(id);
    if (t == 0) break;
  }
  return id;
}

ObjectId Problem::addObject(std::string_view name, std::string_view typeName) {
  auto t = domain_->findType(typeName);
  if (!t) {
    throw InputError("objects", "unknown type '" + lowerCase(typeName) + "' of object '" +
                                    lowerCase(name) + "'");
  }
  return addObject(name, *t);
}

std::optional<ObjectId> Problem::findObject(std::string_view name) const {
  auto it = objectIndex_.find(lowerCase(name));
  if (it == objectIndex_.end()) return std::nullopt;
  return it->second;
}

Atom Problem::atom(std::string_view predicate, std::initializer_list<std::string_view> args) const {
  return atom(predicate, std::span<const std::string_view>(args.begin(), args.size()));
}

Atom Problem::atom(std::string_view predicate, std::span<const std::string_view> args) const {
  auto p = domain_->findPredicate(predicate);
  if (!p) throw InputError("atom", "unknown predicate '" + lowerCase(predicate) + "'");
  const Predicate& pred = domain_->predicates()[*p];
  if (static_cast<int>(args.size()) != pred.arity()) {
    throw InputError("atom", "'" + pred.name + "' takes " + std::to_string(pred.arity()) +
                                 " arguments, got " + std::to_string(args.size()));
  }
  std::array<ObjectId, kMaxArity> ids{};
  for (size_t i = 0; i < args.size(); ++i) {
    auto o = findObject(args[i]);
    if (!o) throw InputError("atom", "unknown object '" + lowerCase(args[i]) + "'");
    if (!isA(*o, pred.parameterTypes[i])) {
      throw InputError("atom", "'" + objectName(*o) + "' is a " +
                                   domain_->types()[objectType(*o)].name + ", but argument " +
                                   std::to_string(i + 1) + " of '" + pred.name + "' must be a " +
                                   domain_->types()[pred.parameterTypes[i]].name);
    }
    ids[i] = *o;
  }
  return Atom::make(*p, std::span<const ObjectId>(ids.data(), args.size()));
}

void Problem::addInit(Atom a) {
  assert(a.predicate() < domain_->predicates().size());
  init_.push_back(a);
}

void Problem::addInit(std::string_view predicate, std::initializer_list<std::string_view> args) {
  init_.push_back(atom(predicate, args));
}

bool Problem::goalHolds(const State& s) const {
  for (Atom a : goalPositive_) {
    if (!s.holds(a)) return false;
  }
  for (Atom a : goalNegative_) {
    if (s.holds(a)) return false;
  }
  return true;
}

std::string Problem::toString(Atom a) const {
  const Predicate& p = domain_->predicates()[a.predicate()];
  std::string s = "(" + p.name;
  for (int i = 0; i < p.arity(); ++i) s.append(" ").append(objects_[a.arg(i)].name);
  s.append(")");
  return s;
}

std::vector<std::string> facts(const Problem& problem, const State& state) {
  std::vector<std::string> out;
  out.reserve(state.size());
  for (Atom a : state.atoms()) out.push_back(problem.toString(a));
  return out;
}

std::string toString(const Problem& problem, const State& state) {
  std::string s;
  for (Atom a : state.atoms()) s.append(s.empty() ? "" : " ").append(problem.toString(a));
  return s;
}

}  // namespace lgp::logic
