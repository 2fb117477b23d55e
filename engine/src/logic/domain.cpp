#include "lgp/logic/domain.hpp"

#include <cassert>
#include <cctype>

#include "lgp/core/input_file.hpp"
#include "lgp/logic/limits.hpp"

namespace lgp::logic {

std::string lowerCase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

namespace {

template <class Map>
auto findIn(const Map& map, std::string_view name) -> std::optional<typename Map::mapped_type> {
  auto it = map.find(lowerCase(name));
  if (it == map.end()) return std::nullopt;
  return it->second;
}

}  // namespace

Domain::Domain() {
  types_.push_back(Type{"object", 0});
  typeIndex_.emplace("object", 0);
}

std::optional<TypeId> Domain::findType(std::string_view name) const {
  return findIn(typeIndex_, name);
}
std::optional<PredicateId> Domain::findPredicate(std::string_view name) const {
  return findIn(predicateIndex_, name);
}
std::optional<int> Domain::findAction(std::string_view name) const {
  return findIn(actionIndex_, name);
}
std::optional<ObjectId> Domain::findConstant(std::string_view name) const {
  return findIn(constantIndex_, name);
}

bool Domain::isSubtype(TypeId t, TypeId ancestor) const {
  // Hierarchies are shallow; the parser has rejected cycles.
  for (;;) {
    if (t == ancestor) return true;
    if (t == 0) return false;
    t = types_[t].parent;
  }
}

TypeId Domain::addType(std::string name, TypeId parent) {
  assert(!typeIndex_.count(name));
  const auto id = static_cast<TypeId>(types_.size());
  typeIndex_.emplace(name, id);
  types_.push_back(Type{std::move(name), parent});
  return id;
}

PredicateId Domain::addPredicate(Predicate p) {
  assert(!predicateIndex_.count(p.name) && p.arity() <= kMaxArity);
  assert(static_cast<int>(predicates_.size()) < kMaxPredicates);
  const auto id = static_cast<PredicateId>(predicates_.size());
  predicateIndex_.emplace(p.name, id);
  predicates_.push_back(std::move(p));
  return id;
}

ObjectId Domain::addConstant(std::string name, TypeId type) {
  assert(!constantIndex_.count(name));
  const auto id = static_cast<ObjectId>(constants_.size());
  constantIndex_.emplace(name, id);
  constants_.push_back(Constant{std::move(name), type});
  return id;
}

int Domain::addAction(Action a) {
  assert(!actionIndex_.count(a.name) && a.numParameters() <= kMaxParameters);
  const int id = static_cast<int>(actions_.size());
  actionIndex_.emplace(a.name, id);
  actions_.push_back(std::move(a));
  return id;
}

Domain loadDomain(const std::string& path) {
  return parseDomain(readTextFile(path, kMaxPddlBytes, "the domain file"), path);
}

}  // namespace lgp::logic
