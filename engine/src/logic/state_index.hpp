#pragma once
// Internal to the grounder: per-state indices over one State's atoms, built lazily.
//
// For each (predicate, argument position) "slot" it offers, on first use per state:
//  - the projection: the set of objects occurring at that position (a bitset) and its size;
//  - the atoms with a given object at that position: for position 0 a contiguous range of the
//    state (atoms are sorted by predicate, then arg0) found through a per-predicate offset table,
//    for other positions a bucket of a counting-sort index (CSR).
// Nothing is allocated per state once the buffers have grown to the largest state seen.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "lgp/logic/atom.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::logic::detail {

class StateIndex {
 public:
  /// Atoms `first..last` of the state, or through `indices` (atom positions) when not null.
  struct Range {
    const std::uint32_t* indices;
    std::uint32_t first, last;
    std::uint32_t size() const { return last - first; }
  };

  StateIndex(int numPredicates, int numObjects);

  /// Indexes `s` (which must outlive the use) and invalidates the caches of the previous state.
  void reset(const State& s);

  int words() const { return words_; }  // 64-bit words per object bitset
  std::uint32_t count(PredicateId p) const { return predBegin_[p + 1] - predBegin_[p]; }
  Range all(PredicateId p) const { return {nullptr, predBegin_[p], predBegin_[p + 1]}; }
  Atom atom(const Range& r, std::uint32_t k) const { return atoms_[r.indices ? r.indices[k] : k]; }

  /// Membership: a search in the bucket of the atom's first argument (a few atoms, mostly).
  bool holds(Atom a) {
    const Range r = firstArgRange(a.predicate(), a.arg(0));
    const Atom* b = atoms_ + r.first;
    const Atom* e = atoms_ + r.last;
    if (r.size() <= 8) return std::find(b, e, a) != e;
    return std::binary_search(b, e, a);
  }

  /// Objects at argument `pos` of the atoms of `p` (`words()` words).
  const std::uint64_t* projection(PredicateId p, int pos) {
    const size_t s = slot(p, pos);
    if (projStamp_[s] != stamp_) buildProjection(p, pos);
    return proj_.data() + s * words_;
  }
  /// How many distinct objects occur at argument `pos` of `p`.
  std::uint32_t distinct(PredicateId p, int pos) {
    projection(p, pos);
    return projCount_[slot(p, pos)];
  }

  /// The atoms of `p` whose argument `pos` is `v`.
  Range lookup(PredicateId p, int pos, ObjectId v) {
    if (pos == 0) return firstArgRange(p, v);
    const size_t s = slot(p, pos);
    if (csrStamp_[s] != stamp_) buildCsr(p, pos);
    const std::uint32_t* off = csrOffsets_.data() + s * (numObjects_ + 1);
    return {csrEntries_.data() + static_cast<size_t>(pos) * csrCapacity_ + predBegin_[p], off[v],
            off[v + 1]};
  }

 private:
  static size_t slot(PredicateId p, int pos) { return static_cast<size_t>(p) * kMaxArity + pos; }
  // Atoms of `p` are sorted by their first argument: a table of where each object's run starts.
  Range firstArgRange(PredicateId p, ObjectId v) {
    if (firstStamp_[p] != stamp_) buildFirst(p);
    const std::uint32_t* off = firstOff_.data() + static_cast<size_t>(p) * (numObjects_ + 1);
    return {nullptr, off[v], off[v + 1]};
  }
  void buildFirst(PredicateId p);
  void buildProjection(PredicateId p, int pos);
  void buildCsr(PredicateId p, int pos);

  int numPredicates_ = 0;
  int numObjects_ = 0;
  int words_ = 1;
  const Atom* atoms_ = nullptr;
  std::uint32_t numAtoms_ = 0;
  std::uint32_t stamp_ = 0;                // caches are valid while their stamp equals this
  std::vector<std::uint32_t> predBegin_;   // numPredicates + 1
  std::vector<std::uint32_t> projStamp_;   // per slot
  std::vector<std::uint64_t> proj_;        // per slot: `words_` words
  std::vector<std::uint32_t> projCount_;   // per slot
  std::vector<std::uint32_t> firstStamp_;  // per predicate
  std::vector<std::uint32_t> firstOff_;    // per predicate: numObjects + 1 atom positions
  std::vector<std::uint32_t> csrStamp_;    // per slot (positions >= 1 only)
  std::vector<std::uint32_t> csrOffsets_;  // per slot: numObjects + 1 bucket offsets
  std::vector<std::uint32_t> csrEntries_;  // per position: atom positions, bucketed by value
  std::uint32_t csrCapacity_ = 0;          // atoms per position in csrEntries_
  std::vector<std::uint32_t> cursor_;      // numObjects
};

}  // namespace lgp::logic::detail
