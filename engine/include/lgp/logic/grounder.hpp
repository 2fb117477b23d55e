#pragma once
// Action grounding: every ground action applicable in a state, by unifying the preconditions
// with the state's atoms (never by enumerating all tuples of objects).
//
// Per action schema and state:
//  1. each parameter starts with the objects of its type (a bitset);
//  2. literals with one variable, e.g. (done ?p), (not (done ?b)), (= ?x k), filter that
//     variable's candidates exactly; literals with several variables filter each variable by the
//     values that occur at its position in the state ("arc" projection); an empty set ends it;
//  3. the bit join, for a schema whose positive literals over several parameters are all binary
//     predicates kept as bit relations (every schema of the tower domain up to 1024 objects):
//     one parameter at a time, its candidates masked by the relation's rows for the parameters
//     bound before it, (p ?x ?y) by the row of ?x's value, (not (p ?x ?y)) by its complement,
//     (= ?x ?y) and (not (= ?x ?y)) by ?x's bit; the fewest candidates first, then always a
//     parameter that shares a literal with a bound one. Parameters that share no literal,
//     directly or through others, form independent components ((?b ?from) and (?p1 ?p2 ?d ?db)
//     of place-board-on-2): the actions are their product, in lexicographic order, so
//     countApplicable() multiplies the components' counts and applicableAt(k) takes the k-th
//     by mixed-radix digits without listing the others;
//  4. otherwise the remaining positive literals are joined by backtracking, cheapest first: a
//     literal with a bound argument is matched against the state's per-(predicate, position,
//     object) index, a literal without one against all atoms of its predicate, or a variable
//     with few candidates is enumerated directly; every bound value must be in its candidate set;
//  5. other literals with several variables (negated atoms of higher arity, negated
//     existentials with several parameters) are tested as soon as their variables are bound.
// A negated existential, (not (exists (?o - t) (supports ?x ?o))), is a one-variable literal when
// it has one parameter: ?x loses every object in the projection of (supports _ _) on position 0
// (or, for a narrower t, of the atoms whose ?o is a t); with several it is a step-5 test.
//
// Symmetric schemata: (place-board-on-2 b f ?p1 ?p2 ...) and the same with ?p1, ?p2 swapped are
// distinct actions with the same successor. Both are returned (they are distinct PDDL actions);
// a search that wants distinct children dedupes successors by State::hash() and operator==.
//
// A Grounder owns preallocated scratch: make one per thread and reuse it for every state. Its
// index of the state is updated from the atoms that differ from the state grounded before, so
// successive states that differ by a few atoms (a rollout, a child node) are the cheap case;
// applicableAfter() and countApplicableAfter() take the difference from the action applied and
// never build the successor as a State (currentState() does, on demand).

#include <cstdint>
#include <memory>
#include <vector>

#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::logic {

struct GrounderOptions {
  /// Schemas whose positive literals over several parameters are all binary predicates kept as
  /// bit relations (every binary predicate of a problem with at most 1024 objects) are grounded
  /// by the bit join: one parameter at a time, its candidates masked by the rows of the
  /// literals it shares with parameters bound before it. false: every schema takes the general
  /// join by backtracking over atoms (tests compare the two: the same actions).
  bool bitJoins = true;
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

  /// The same for the successor apply(problem(), applied, prev) of the state `prev` this
  /// Grounder grounded or counted last, which `applied` must apply in: the index is updated
  /// from `applied`'s effects, O(effects), and the successor is never built as a State
  /// (currentState() builds it on demand). The rollout form.
  void applicableAfter(const GroundAction& applied, std::vector<GroundAction>& out);

  /// How many actions applicable() would return, without listing them: the bit join counts
  /// each schema's independent parameter groups and multiplies. Prepares applicableAt().
  std::size_t countApplicable(const State& state);
  /// The same for the successor by `applied` of the state grounded or counted last (see
  /// applicableAfter).
  std::size_t countApplicableAfter(const GroundAction& applied);
  /// The k-th action (k < the last count) of the list applicable() returns for the state
  /// counted last: a uniform k gives a uniform random applicable action (the rollout form).
  /// Valid until the next call that grounds or counts another state.
  GroundAction applicableAt(std::size_t k);

  /// The state grounded or counted last (after applicableAfter or countApplicableAfter: the
  /// successor), into `out`.
  void currentState(State& out);

  const Problem& problem() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience form (builds a Grounder per call: use a Grounder in loops).
std::vector<GroundAction> ground(const Problem& problem, const State& state);

}  // namespace lgp::logic
