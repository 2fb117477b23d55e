#pragma once
// A planning problem: the objects and initial atoms of one scene, on a shared Domain.
//
// The Problem is the constant "model" of the symbolic search: built once (from the scene, or
// from a PDDL problem file), then shared read-only between threads. Objects are interned:
// the domain's constants come first (their ObjectId is their index in Domain::constants()),
// then the objects in the order they were added. Build the Problem completely before making a
// Grounder from it.

#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lgp/logic/atom.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::logic {

class Problem {
 public:
  explicit Problem(std::shared_ptr<const Domain> domain, std::string name = "");
  explicit Problem(Domain domain, std::string name = "");

  const Domain& domain() const { return *domain_; }
  const std::string& name() const { return name_; }

  /// Adds an object of a type (name stored lower-case). Throws InputError (field "objects") for a
  /// duplicate or invalid name (spaces, parentheses, ';', a leading '?' or ':'), an unknown type
  /// name or more than kMaxObjects objects.
  ObjectId addObject(std::string_view name, TypeId type);
  ObjectId addObject(std::string_view name, std::string_view typeName);

  int numObjects() const { return static_cast<int>(objects_.size()); }
  const std::string& objectName(ObjectId o) const { return objects_[o].name; }
  TypeId objectType(ObjectId o) const { return objects_[o].type; }
  std::optional<ObjectId> findObject(std::string_view name) const;
  /// True if object `o` is of type `t` or of one of its subtypes.
  bool isA(ObjectId o, TypeId t) const { return domain_->isSubtype(objects_[o].type, t); }
  /// The objects of type `t` and its subtypes, in ObjectId order.
  std::span<const ObjectId> objectsOfType(TypeId t) const { return objectsOfType_[t]; }

  /// The atom (predicate args...) by names, e.g. atom("supports", {"table1", "cyl2"}).
  /// Throws InputError (field "atom") for an unknown predicate or object, a wrong number of
  /// arguments or an argument of the wrong type.
  Atom atom(std::string_view predicate, std::initializer_list<std::string_view> args) const;
  Atom atom(std::string_view predicate, std::span<const std::string_view> args) const;

  /// Initial facts. addInit(Atom) asserts the atom is well formed; the by-name form checks.
  void addInit(Atom a);
  void addInit(std::string_view predicate, std::initializer_list<std::string_view> args);
  const std::vector<Atom>& init() const { return init_; }
  State initialState() const { return State(init_); }

  /// Optional symbolic goal of PDDL problem files (the tower search has none; it optimizes psi).
  void addGoal(Atom a, bool negated) { (negated ? goalNegative_ : goalPositive_).push_back(a); }
  const std::vector<Atom>& goalPositive() const { return goalPositive_; }
  const std::vector<Atom>& goalNegative() const { return goalNegative_; }
  bool goalHolds(const State& s) const;

  /// "(supports table1 cyl2)".
  std::string toString(Atom a) const;

 private:
  struct Object {
    std::string name;
    TypeId type = 0;
  };
  std::shared_ptr<const Domain> domain_;
  std::string name_;
  std::vector<Object> objects_;
  std::unordered_map<std::string, ObjectId> objectIndex_;
  std::vector<std::vector<ObjectId>> objectsOfType_;  // per type, with subtypes
  std::vector<Atom> init_;
  std::vector<Atom> goalPositive_, goalNegative_;
};

/// Parses a PDDL problem: (define (problem NAME) (:domain NAME) (:objects ...) (:init ...)
/// [(:goal ...)]). The domain name must match. Errors as for parseDomain.
Problem parseProblem(const std::string& text, const std::string& fileName, const Domain& domain);
Problem parseProblem(const std::string& text, const std::string& fileName,
                     std::shared_ptr<const Domain> domain);
Problem loadProblem(const std::string& path, std::shared_ptr<const Domain> domain);

/// Every fact of a state as "(supports table1 cyl2)", in the State's canonical order.
std::vector<std::string> facts(const Problem& problem, const State& state);
/// The facts joined by spaces on one line.
std::string toString(const Problem& problem, const State& state);

}  // namespace lgp::logic
