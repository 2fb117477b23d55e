#pragma once
// A symbolic state: a set of ground atoms, stored canonically as a sorted vector of packed keys.
//
// Two states with the same atoms have equal vectors and the same hash() whatever the order the
// atoms came in, so the search can key transposition tables and evaluation caches by State.
// hash() is the sum over atoms of atomHash(atom) (mod 2^64): order-independent and updated in
// O(changed atoms) by apply().

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "lgp/logic/atom.hpp"

namespace lgp::logic {

class State {
 public:
  State() = default;
  /// Any order; duplicates are removed.
  explicit State(std::vector<Atom> atoms);

  /// All atoms, sorted by (predicate, arg0, arg1, ...).
  std::span<const Atom> atoms() const { return atoms_; }
  /// All atoms of one predicate, e.g. every (supports X Y), sorted by arguments.
  std::span<const Atom> atoms(PredicateId p) const;
  /// The atoms of `p` whose first argument is `first`, e.g. every (supports table1 Y).
  std::span<const Atom> atoms(PredicateId p, ObjectId first) const;
  /// Membership by binary search: O(log size).
  bool holds(Atom a) const;

  std::size_t size() const { return atoms_.size(); }
  bool empty() const { return atoms_.empty(); }
  std::uint64_t hash() const { return hash_; }

  friend bool operator==(const State& a, const State& b) {
    return a.hash_ == b.hash_ && a.atoms_ == b.atoms_;
  }

 private:
  friend class StateBuilder;
  std::vector<Atom> atoms_;
  std::uint64_t hash_ = 0;
};

/// Writes a State from an already sorted, duplicate-free sequence without re-sorting (used by
/// apply to reuse the output's storage). Not for general use: the invariant is asserted.
class StateBuilder {
 public:
  static std::vector<Atom>& atoms(State& s) { return s.atoms_; }
  static void setHash(State& s, std::uint64_t h) { s.hash_ = h; }
};

}  // namespace lgp::logic

template <>
struct std::hash<lgp::logic::State> {
  std::size_t operator()(const lgp::logic::State& s) const noexcept { return s.hash(); }
};
