#pragma once
// A planning domain in a PDDL subset: :strips :typing :negative-preconditions :equality
// :existential-preconditions (the last only negated: "nothing matches this atom").
//
//   (define (domain NAME)
//     (:requirements :strips :typing ...)         ; others are rejected, naming the supported ones
//     (:types a b - c  c - object)                 ; a hierarchy rooted at `object`
//     (:constants k1 - a)                          ; objects every problem of the domain has
//     (:predicates (p ?x - a ?y - c) ...)          ; at most kMaxArity arguments
//     (:action NAME :parameters (?x - a ...)       ; at most kMaxParameters
//                   :precondition (and L ...)      ; L: atom, (not atom), (= t t), (not (= t t)),
//                                                  ;    (not (exists (?o - t ...) atom))
//                   :effect (and E ...)))          ; E: atom (add) or (not atom) (delete)
//
// The requirement flags are checked against the supported list; as in most planners, the
// constructs a domain uses are not cross-checked against the flags it declares.
// Names are case-insensitive, as in PDDL: they are stored lower-case. Comments run from ';' to
// the end of the line. Every error is an lgp::InputError naming file, line, column and the
// field, e.g. "tower.pddl:61:65: 'action place-board-on-2: precondition': unknown predicate 'fre'".

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lgp/logic/atom.hpp"

namespace lgp::logic {

/// A position in a source file (1-based; 0 when built programmatically).
struct SourceLocation {
  int line = 0;
  int column = 0;
};

struct Type {
  std::string name;
  TypeId parent = 0;  // the root `object` (id 0) is its own parent
};

struct Predicate {
  std::string name;
  std::vector<std::string> parameterNames;  // "?below", ... (for messages only)
  std::vector<TypeId> parameterTypes;       // size = arity <= kMaxArity
  int arity() const { return static_cast<int>(parameterTypes.size()); }
};

/// An argument of a literal or effect inside an action: a parameter, a domain constant, or a
/// variable of a negated existential, (not (exists (?o - t) (supports ?x ?o))): `Any` matches
/// every object of type t. `Any` terms occur only in such literals, each at most once per atom.
struct Term {
  enum class Kind : std::uint8_t { kVariable, kConstant, kAny };
  Kind kind = Kind::kVariable;
  std::uint16_t index = 0;  // Variable: index into Action::parameterNames; Constant: its
                            // ObjectId; Any: the TypeId its objects must have
  bool isVariable() const { return kind == Kind::kVariable; }
  friend bool operator==(const Term&, const Term&) = default;
};

/// A predicate applied to terms, e.g. (supports ?from ?b).
struct AtomPattern {
  PredicateId predicate = 0;
  std::uint8_t arity = 0;
  std::array<Term, kMaxArity> args{};
};

/// One conjunct of a precondition. (not (exists (?o - t) (p ?x ?o))) is a negated Atom literal
/// whose pattern holds an `Any` term: no atom of the state matches it.
struct Literal {
  enum class Kind : std::uint8_t { kAtom, kEquality };
  Kind kind = Kind::kAtom;
  bool negated = false;  // (not ...)
  AtomPattern atom;      // Equality: arity 2, args are the two compared terms
  SourceLocation where;
};

struct Action {
  std::string name;
  std::vector<std::string> parameterNames;  // "?b", "?from", ...
  std::vector<TypeId> parameterTypes;
  std::vector<Literal> precondition;       // a conjunction
  std::vector<AtomPattern> addEffects;     // applied after the deletes: an atom both deleted and
  std::vector<AtomPattern> deleteEffects;  // added holds afterwards (PDDL semantics)
  SourceLocation where;
  int numParameters() const { return static_cast<int>(parameterTypes.size()); }
};

struct Constant {
  std::string name;
  TypeId type = 0;
};

/// The requirement flags this subset accepts, in the order they are listed in messages.
inline constexpr std::array<std::string_view, 5> kSupportedRequirements = {
    ":strips", ":typing", ":negative-preconditions", ":equality", ":existential-preconditions"};

class Domain {
 public:
  Domain();  // only the root type `object`

  const std::string& name() const { return name_; }
  void setName(std::string name) { name_ = std::move(name); }
  /// The file it was read from ("" when built programmatically), for messages.
  const std::string& fileName() const { return fileName_; }
  void setFileName(std::string f) { fileName_ = std::move(f); }

  /// Where the (define ...), (:types ...) and (:predicates ...) lists start in fileName() ({0, 0}
  /// where absent or built programmatically), for checks made later (e.g. the tower domain's).
  struct Sections {
    SourceLocation define, types, predicates;
  };
  const Sections& sections() const { return sections_; }
  void setSections(const Sections& s) { sections_ = s; }

  const std::vector<std::string>& requirements() const { return requirements_; }
  const std::vector<Type>& types() const { return types_; }
  const std::vector<Predicate>& predicates() const { return predicates_; }
  const std::vector<Constant>& constants() const { return constants_; }
  const std::vector<Action>& actions() const { return actions_; }

  // Lookups by (case-insensitive) name.
  std::optional<TypeId> findType(std::string_view name) const;
  std::optional<PredicateId> findPredicate(std::string_view name) const;
  std::optional<int> findAction(std::string_view name) const;
  std::optional<ObjectId> findConstant(std::string_view name) const;

  /// True if `t` is `ancestor` or one of its subtypes.
  bool isSubtype(TypeId t, TypeId ancestor) const;

  // Building (the parser uses these; names must be new and lower-case: asserted).
  void addRequirement(std::string r) { requirements_.push_back(std::move(r)); }
  TypeId addType(std::string name, TypeId parent);
  void setTypeParent(TypeId t, TypeId parent) { types_[t].parent = parent; }
  PredicateId addPredicate(Predicate p);
  ObjectId addConstant(std::string name, TypeId type);
  int addAction(Action a);

 private:
  std::string name_;
  std::string fileName_;
  Sections sections_;
  std::vector<std::string> requirements_;
  std::vector<Type> types_;
  std::vector<Predicate> predicates_;
  std::vector<Constant> constants_;
  std::vector<Action> actions_;
  std::unordered_map<std::string, TypeId> typeIndex_;
  std::unordered_map<std::string, PredicateId> predicateIndex_;
  std::unordered_map<std::string, ObjectId> constantIndex_;
  std::unordered_map<std::string, int> actionIndex_;
};

/// Parses a domain from PDDL text; `fileName` is used in error messages only.
/// Throws lgp::InputError for syntax errors (unbalanced parentheses, unexpected tokens), an
/// unsupported requirement or construct, an unknown predicate, type or constant, a wrong number
/// of arguments, an undeclared variable, a type clash and a duplicate name, and for input beyond
/// the limits of lgp/logic/limits.hpp (size, nesting, name length, numbers of types, constants,
/// predicates and actions), naming the limit.
Domain parseDomain(const std::string& text, const std::string& fileName);

/// Reads and parses a domain file: a regular text file of at most kMaxPddlBytes (a directory,
/// FIFO or device is named as such and not opened).
Domain loadDomain(const std::string& path);

/// Lower-case copy (ASCII): how names are compared.
std::string lowerCase(std::string_view s);

}  // namespace lgp::logic
