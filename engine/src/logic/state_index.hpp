#pragma once
// Internal to the grounder: indices over the atoms of the state being grounded.
//
// The index keeps its own copy of the state's atoms and, on reset(), updates itself from the
// atoms that differ from the previously indexed state (a merge of the two sorted sequences), so
// grounding the successor of a rollout step costs O(atoms changed) plus one pass over the atoms
// instead of a rebuild; atoms of static predicates (next, build-site, ...) are never touched.
//
// Predicates of arity <= 2 (all of the tower domain) are kept as bit relations, updated per
// changed atom: for each (predicate, argument position) "slot" the projection (the objects
// occurring at that position, a bitset, with its size), per object the number of atoms with that
// object there, and for binary predicates per object the bitset of the other argument (a row of
// the relation and of its transpose). Lookups then walk a bitset in ascending object order:
// the same atoms, in the same (sorted) order, as the ranges of the state below.
//
// Predicates of arity 3 and 4, and every predicate of problems with more than kMaxBitObjects
// objects (where the rows would be large), are indexed lazily per state as before: on first use,
// the projection, for position 0 a contiguous range of the atoms (sorted by predicate, then arg0)
// through a per-predicate offset table, for other positions a counting-sort index (CSR).
// Nothing is allocated per state once the buffers have grown to the largest state seen.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "lgp/logic/atom.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::logic::detail {

/// Set bits of a word. Without -mpopcnt (the Debian baseline) std::popcount is a libgcc call;
/// the bit-parallel sum inlines to a dozen instructions.
inline int popcount64(std::uint64_t x) {
#if defined(__POPCNT__)
  return std::popcount(x);
#else
  x -= (x >> 1) & 0x5555555555555555ULL;
  x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fULL;
  return static_cast<int>((x * 0x0101010101010101ULL) >> 56);
#endif
}

class StateIndex {
 public:
  /// Problems with more objects index every predicate lazily (bit rows would be large).
  static constexpr int kMaxBitObjects = 1024;

  /// A sequence of atoms of one predicate, in ascending key order. Either atoms `first..last` of
  /// the indexed state, through `indices` (atom positions) when not null; or, when `bits` is not
  /// null, the atoms `base | b << shift` for every set bit b of `bits` (`words` words).
  struct Range {
    const std::uint32_t* indices = nullptr;
    std::uint32_t first = 0, last = 0;  // last - first: the number of atoms in every form
    const std::uint64_t* bits = nullptr;
    int words = 0;
    int shift = 0;
    std::uint64_t base = 0;
    std::uint32_t size() const { return last - first; }
  };

  /// `bitLimit`: the most objects for which predicates of arity <= 2 are bit relations (the
  /// lazy form above it is exercised by grounder tests on problems of more than 1024 objects).
  StateIndex(const std::vector<int>& arities, int numObjects, int bitLimit = kMaxBitObjects);

  /// Indexes (a copy of) `s`, updating from the previously indexed state.
  void reset(const State& s);
  /// Indexes the successor of the indexed state: `removed` held and goes, `added` did not hold
  /// and comes (distinct; sorted when mergesAtoms()). O(changes) updates of the bit relations; the
  /// sorted atoms are merged only when some predicate is indexed lazily from them, and otherwise
  /// rebuilt from the bit relations when asked for (atoms(), copyState(), the next reset()).
  void change(std::span<const Atom> removed, std::span<const Atom> added);
  /// Whether change() merges the sorted atoms (then `removed` and `added` must be sorted).
  bool mergesAtoms() const { return anyLazy_; }
  /// The atoms of the indexed state (sorted).
  std::span<const Atom> atoms() {
    if (stale_) rebuildAtoms();
    return atoms_;
  }
  /// The indexed state.
  void copyState(State& out);

  int words() const { return words_; }  // 64-bit words per object bitset
  /// Whether `p` is kept as a bit relation (arity 2, not lazy): row() is valid for it.
  bool isBinary(PredicateId p) const { return mode_[p] == Mode::kBinary; }
  /// For a binary (isBinary) `p`: the objects o such that the atom has `v` at `pos` and o at
  /// the other position (`words()` words).
  const std::uint64_t* row(PredicateId p, int pos, ObjectId v) const {
    return rows_.data() + rowBase_[slot(p, pos)] + size_t{v} * words_;
  }
  std::uint32_t count(PredicateId p) const { return count_[p]; }
  Range all(PredicateId p) const {
    Range r;
    r.first = predBegin_[p];
    r.last = predBegin_[p + 1];
    return r;
  }

  /// Calls `f(atom)` for each atom of `r` in order until it returns true; whether one did.
  template <class F>
  bool any(const Range& r, F&& f) const {
    if (r.size() == 0) return false;
    if (r.bits) {
      for (int w = 0; w < r.words; ++w) {
        for (std::uint64_t b = r.bits[w]; b; b &= b - 1) {
          const std::uint64_t o = static_cast<std::uint64_t>(w * 64 + std::countr_zero(b));
          if (f(Atom{r.base | (o << r.shift)})) return true;
        }
      }
      return false;
    }
    const Atom* atoms = atoms_.data();
    if (r.indices) {
      for (std::uint32_t k = r.first; k < r.last; ++k) {
        if (f(atoms[r.indices[k]])) return true;
      }
    } else {
      for (std::uint32_t k = r.first; k < r.last; ++k) {
        if (f(atoms[k])) return true;
      }
    }
    return false;
  }

  /// Membership.
  bool holds(Atom a) {
    const PredicateId p = a.predicate();
    switch (mode_[p]) {
      case Mode::kNullary:
        return count_[p] > 0;
      case Mode::kUnary:
        return test(proj_.data() + slot(p, 0) * words_, a.arg(0));
      case Mode::kBinary:
        return test(rows_.data() + rowBase_[slot(p, 0)] + size_t{a.arg(0)} * words_, a.arg(1));
      case Mode::kLazy:
        break;
    }
    // A search in the bucket of the atom's first argument (a few atoms, mostly).
    const Range r = firstArgRange(p, a.arg(0));
    const Atom* b = atoms_.data() + r.first;
    const Atom* e = atoms_.data() + r.last;
    if (r.size() <= 8) return std::find(b, e, a) != e;
    return std::binary_search(b, e, a);
  }

  /// Whether projection(p, ...) and row(p, ...) point to the same bits for every state (p is
  /// not lazy): the grounder compiles those pointers in.
  bool stableProjection(PredicateId p) const { return mode_[p] != Mode::kLazy; }
  /// Objects at argument `pos` of the atoms of `p` (`words()` words).
  const std::uint64_t* projection(PredicateId p, int pos) {
    const size_t s = slot(p, pos);
    if (mode_[p] == Mode::kLazy && projStamp_[s] != stamp_) buildProjection(p, pos);
    return proj_.data() + s * words_;
  }
  /// How many distinct objects occur at argument `pos` of `p`.
  std::uint32_t distinct(PredicateId p, int pos) {
    projection(p, pos);
    return projCount_[slot(p, pos)];
  }

  /// The atoms of `p` whose argument `pos` is `v`.
  Range lookup(PredicateId p, int pos, ObjectId v) {
    const size_t s = slot(p, pos);
    switch (mode_[p]) {
      case Mode::kNullary:
        break;
      case Mode::kUnary: {
        Range r;
        if (test(proj_.data() + s * words_, v)) {
          r.bits = &kOne;
          r.words = 1;
          r.last = 1;
          r.base = Atom::make(p, {v}).key;
        }
        return r;
      }
      case Mode::kBinary: {
        Range r;
        r.last = cnt_[s * numObjects_ + v];
        r.bits = rows_.data() + rowBase_[s] + size_t{v} * words_;
        r.words = words_;
        r.shift = Atom::argShift(1 - pos);
        r.base = Atom::firstKey(p) | (std::uint64_t{v} << Atom::argShift(pos));
        return r;
      }
      case Mode::kLazy:
        if (pos == 0) return firstArgRange(p, v);
        if (csrStamp_[s] != stamp_) buildCsr(p, pos);
        const std::uint32_t* off = csrOffsets_.data() + s * (numObjects_ + 1);
        Range r;
        r.indices = csrEntries_.data() + static_cast<size_t>(pos) * csrCapacity_ + predBegin_[p];
        r.first = off[v];
        r.last = off[v + 1];
        return r;
    }
    return Range{};
  }

 private:
  enum class Mode : std::uint8_t { kNullary, kUnary, kBinary, kLazy };
  static constexpr std::uint64_t kOne = 1;

  static size_t slot(PredicateId p, int pos) { return static_cast<size_t>(p) * kMaxArity + pos; }
  static bool test(const std::uint64_t* bits, ObjectId o) {
    return (bits[o / 64] >> (o % 64)) & 1u;
  }
  void insert(Atom a);
  void erase(Atom a);
  void finishReset();   // after atoms_ and count_ hold the new state
  void rebuildAtoms();  // atoms_ from the bit relations (no predicate is lazy)
  // Atoms of `p` are sorted by their first argument: a table of where each object's run starts.
  Range firstArgRange(PredicateId p, ObjectId v) {
    if (firstStamp_[p] != stamp_) buildFirst(p);
    const std::uint32_t* off = firstOff_.data() + static_cast<size_t>(p) * (numObjects_ + 1);
    Range r;
    r.first = off[v];
    r.last = off[v + 1];
    return r;
  }
  void buildFirst(PredicateId p);
  void buildProjection(PredicateId p, int pos);
  void buildCsr(PredicateId p, int pos);

  int numPredicates_ = 0;
  int numObjects_ = 0;
  int words_ = 1;
  std::vector<Mode> mode_;                // per predicate
  std::vector<Atom> atoms_;               // the indexed state (unless stale_)
  std::vector<Atom> merged_;              // change(): the next atoms_ when merging
  bool anyLazy_ = false;                  // some predicate is indexed lazily from atoms_
  bool stale_ = false;                    // atoms_ lags behind the bit relations
  std::uint64_t hash_ = 0;                // State::hash() of the indexed state
  std::vector<std::uint32_t> count_;      // per predicate: its atoms
  std::vector<std::uint32_t> predBegin_;  // numPredicates + 1: where each one's atoms start
  std::vector<std::uint64_t> proj_;       // per slot: `words_` words
  std::vector<std::uint32_t> projCount_;  // per slot: bits set in proj_
  // Bit relations (Unary, Binary).
  std::vector<std::uint32_t> cnt_;   // per slot and object: atoms with it at that position
  std::vector<size_t> rowBase_;      // per slot of a Binary predicate: offset into rows_
  std::vector<std::uint64_t> rows_;  // per such slot and object: `words_` words
  // Lazy indices, valid while their stamp equals stamp_.
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> projStamp_;   // per slot
  std::vector<std::uint32_t> firstStamp_;  // per predicate
  std::vector<std::uint32_t> firstOff_;    // per predicate: numObjects + 1 atom positions
  std::vector<std::uint32_t> csrStamp_;    // per slot (positions >= 1 only)
  std::vector<std::uint32_t> csrOffsets_;  // per slot: numObjects + 1 bucket offsets
  std::vector<std::uint32_t> csrEntries_;  // per position: atom positions, bucketed by value
  std::uint32_t csrCapacity_ = 0;          // atoms per position in csrEntries_
  std::vector<std::uint32_t> cursor_;      // numObjects
};

}  // namespace lgp::logic::detail
