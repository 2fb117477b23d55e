#pragma once
// Action grounding: every ground action applicable in a state, by unifying the preconditions
// with the state's atoms (never by enumerating all tuples of objects).
//
// Per action schema and state:
//  1. each parameter starts with the objects of its type (a bitset);
//  2. literals with one variable, e.g. (done ?p), (not (done ?b)), (= ?x k), filter that
//     variable's candidates exactly; literals with several variables filter each variable by the
//     values that occur at its position in the state ("arc" projection); an empty set ends it;
//  3. the remaining positive literals are joined by backtracking, cheapest first: a literal with
//     a bound argument is matched against the state's per-(predicate, position, object) index,
//     a literal without one against all atoms of its predicate, or a variable with few candidates
//     is enumerated directly; every bound value must be in its candidate set;
//  4. negative literals, (= ...) and (not (= ...)) with several variables are checked as soon as
//     their variables are bound.
// A negated existential, (not (exists (?o - t) (supports ?x ?o))), is a one-variable literal when
// it has one parameter: ?x loses every object in the projection of (supports _ _) on position 0
// (or, for a narrower t, of the atoms whose ?o is a t); with several it is a step-4 check.
//
// Symmetric schemata: (place-board-on-2 b f ?p1 ?p2 ...) and the same with ?p1, ?p2 swapped are
// distinct actions with the same successor. Both are returned (they are distinct PDDL actions);
// a search that wants distinct children dedupes successors by State::hash() and operator==.
//
// A Grounder owns preallocated scratch: make one per thread and reuse it for every state. Its
// index of the state is updated from the atoms that differ from the state grounded before, so
// successive states that differ by a few atoms (a rollout, a child node) are the cheap case;
// applicableAfter() takes the difference from the action applied, without comparing states.

#include <cstdint>
#include <memory>
#include <vector>

#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::logic {

struct GrounderOptions {
  /// Problems with at most 64 objects match binary join literals one machine word at a time
  /// (row & candidates). false: the general atom-by-atom walk (tests compare the two: same
  /// actions, same order).
  bool oneWordPaths = true;
};

class Grounder {
 public:
  /// Keeps a reference to `problem`, which must outlive the Grounder and not change.
  explicit Grounder(const Problem& problem, GrounderOptions options = {});
  ~Grounder();
  Grounder(const Grounder&) = delete;
  Grounder& operator=(const Grounder&) = delete;
  Grounder(Grounder&&) noexcept;
  Grounder& operator=(Grounder&&) noexcept;

  /// Replaces `out` with every applicable ground action, grouped by schema in Domain order.
  /// No duplicates; within one schema the order is deterministic but unspecified.
  void applicable(const State& state, std::vector<GroundAction>& out);

  /// The same for `next`, which the caller guarantees to be apply(problem(), applied, prev)
  /// where `prev` is the state this Grounder grounded last (applicable or applicableAfter):
  /// the index is then updated from `applied`'s effects, O(effects), instead of by comparing
  /// the two states' atoms. The rollout form; debug builds assert the guarantee.
  void applicableAfter(const State& next, const GroundAction& applied,
                       std::vector<GroundAction>& out);

  const Problem& problem() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience form (builds a Grounder per call: use a Grounder in loops).
std::vector<GroundAction> ground(const Problem& problem, const State& state);

}  // namespace lgp::logic
