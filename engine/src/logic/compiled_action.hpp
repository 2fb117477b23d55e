#pragma once
// Internal to the grounder: action schemas compiled against a problem and its state index.
//
// A schema's precondition literals are sorted by how many parameters they mention (none: a
// test per state; one: an exact filter on that parameter's candidates; several: joined), the
// candidate filters become a short program over bitsets whose addresses never change, and a
// schema whose joins are all bit relations gets the bit join's plans: its independent parameter
// groups (components) and, per component and first parameter, the order of the rest with each
// literal placed at the level of its later parameter. See grounder.hpp for the algorithm.

#include <array>
#include <cstdint>
#include <vector>

#include "lgp/logic/atom.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/problem.hpp"
#include "state_index.hpp"

namespace lgp::logic::detail {

// A precondition literal compiled against the parameter list.
struct CompiledLiteral {
  PredicateId predicate = 0;
  std::uint8_t arity = 0;
  bool negated = false;
  bool equality = false;
  std::array<std::int8_t, kMaxArity> var{};    // parameter index, kConstant or kAny
  std::array<ObjectId, kMaxArity> constant{};  // where var == kConstant
  std::array<TypeId, kMaxArity> anyType{};     // where var == kAny: the objects it matches
  std::uint16_t varMask = 0;                   // parameters it mentions
  int singleVar = -1;                          // the one parameter, if exactly one
  bool hasAny = false;         // (not (exists (?o ...) atom)): negated, some var == kAny
  bool anyRestricted = false;  // some kAny position is narrower than the predicate's type
};

constexpr std::int8_t kConstant = -1;
constexpr std::int8_t kAny = -2;

// A literal over two parameters that the bit join applies as a mask on the later one's
// candidates: (p ?x ?y) and (not (p ?x ?y)) for a bit relation p, with the row of the value of
// the earlier one; (= ?x ?y) and (not (= ?x ?y)) with its bit.
struct BitLiteral {
  enum class Kind : std::uint8_t { kHolds, kNotHolds, kEqual, kNotEqual };
  PredicateId predicate = 0;         // Holds, NotHolds
  std::array<std::int8_t, 2> var{};  // the parameters at positions 0 and 1
  Kind kind = Kind::kHolds;
};

// A BitLiteral placed at the level of its later parameter.
struct BitMask {
  const std::uint64_t* rows = nullptr;  // Holds, NotHolds: the relation's rows, `words` each
  std::int8_t other = 0;                // the parameter bound at an earlier level
};

// One level of an order: a parameter, its masks and the literals tested once it is bound.
struct BitLevel {
  std::int8_t var = 0;
  // Into BitOrder::masks, by kind: Holds from maskBegin, then NotHolds from notHolds, Equal from
  // equal, NotEqual from notEqual up to maskEnd.
  std::uint8_t maskBegin = 0, notHolds = 0, equal = 0, notEqual = 0, maskEnd = 0;
  std::uint8_t checkBegin = 0, checkEnd = 0;  // into BitOrder::checks
};

// The levels of one component, starting from one of its parameters.
struct BitOrder {
  std::vector<BitLevel> levels;
  std::vector<BitMask> masks;
  std::vector<std::uint8_t> checks;  // indices into CompiledAction::multi
};

// Parameters that share no literal, directly or through others, are independent: the
// applicable actions are the product of the components' bindings.
struct BitComponent {
  std::vector<std::int8_t> vars;  // ascending
  std::vector<BitOrder> orders;   // per entry of vars: the order that starts there
  std::uint8_t levelBase = 0;     // where its levels start among the schema's (scratch rows)
  // Components of different schemas with the same literals over the same types (up to the
  // parameters' names) have the same bindings in every state, e.g. (?p ?from) of both
  // place-pillar-on-* actions: they share a class, counted once per state.
  std::uint32_t shared = 0;  // index into the Grounder's component classes
};

// One step of filter(), compiled against the state index: the bitsets of projections of bit
// relations and of types never move, so most steps are an AND with a fixed pointer.
struct FilterOp {
  enum class Kind : std::uint8_t {
    kAnd,         // candidates &= bits (a positive projection, or a join literal's)
    kAndNot,      // candidates &= ~bits (a negated projection)
    kUnary,       // a one-variable literal evaluated per state (constants, lazy, narrow types)
    kProjection,  // candidates &= a lazy predicate's projection on `pos`, built per state
  };
  Kind kind = Kind::kAnd;
  std::int8_t var = 0;
  bool checkEmpty = false;              // an empty set ends the schema here (one-variable literals)
  std::uint8_t pos = 0;                 // Projection
  const std::uint64_t* bits = nullptr;  // And, AndNot
  const CompiledLiteral* literal = nullptr;  // Unary, Projection
};

struct CompiledAction {
  int numParameters = 0;
  std::array<TypeId, kMaxParameters> types{};
  bool never = false;                   // e.g. (not (= ?x ?x)), or a parameter type without objects
  std::vector<CompiledLiteral> ground;  // no variables: one test per state
  std::vector<CompiledLiteral> unary;   // one variable: exact candidate filters
  std::vector<CompiledLiteral> join;    // positive atoms over >= 2 variables
  std::vector<CompiledLiteral> multi;   // negative atoms, (in)equalities over >= 2 variables

  std::array<const std::uint64_t*, kMaxParameters> typeBits{};  // per parameter
  std::vector<FilterOp> filter;                                 // steps 1-2, after compileFilter()

  // The bit join (GrounderOptions::bitJoins), when every join literal is a bit relation.
  bool bitJoin = false;
  std::vector<BitComponent> components;
};

/// Compiles one literal of a schema's precondition.
CompiledLiteral compileLiteral(const Domain& d, const Literal& l);

/// Sorts the schema's literals into ground, unary, join and multi; `never` for a schema that can
/// never apply in `problem` (a parameter type without objects, (not (= ?x ?x)), ...).
CompiledAction compileAction(const Problem& problem, const Action& action);

/// filter()'s steps for `c`: pointers into `typeBits` (per type, `words` words each) and into the
/// projections of the bit relations, which stay where they are; per state only lazy predicates
/// and literals with a constant or a narrowed existential are evaluated. `c` must not move
/// afterwards (the steps point into its literal vectors).
void compileFilter(CompiledAction& c, const std::vector<std::uint64_t>& typeBits, int words,
                   StateIndex& index);

/// The bit join's components and orders for `c`, if every join literal of it is a bit relation
/// (binary, not lazy); otherwise `c.bitJoin` stays false.
void compileBitJoin(CompiledAction& c, const StateIndex& index);

/// Everything that determines a component's bindings in a state, its parameters renumbered 0..
/// in ascending order: equal keys (of components of different schemas) mean equal bindings.
std::vector<std::uint64_t> componentKey(const CompiledAction& c, const BitComponent& bc);

}  // namespace lgp::logic::detail
