#include "state_index.hpp"

#include <bit>
#include <cassert>

namespace lgp::logic::detail {

StateIndex::StateIndex(const std::vector<int>& arities, int numObjects, int bitLimit)
    : numPredicates_(static_cast<int>(arities.size())),
      numObjects_(numObjects),
      words_(std::max(1, (numObjects + 63) / 64)) {
  const size_t slots = static_cast<size_t>(numPredicates_) * kMaxArity;
  mode_.resize(numPredicates_);
  rowBase_.assign(slots, 0);
  size_t rows = 0;
  for (int p = 0; p < numPredicates_; ++p) {
    const int n = arities[p];
    mode_[p] = n == 0                           ? Mode::kNullary
               : n > 2 || numObjects > bitLimit ? Mode::kLazy
               : n == 1                         ? Mode::kUnary
                                                : Mode::kBinary;
    anyLazy_ = anyLazy_ || mode_[p] == Mode::kLazy;
    if (mode_[p] == Mode::kBinary) {
      for (int pos = 0; pos < 2; ++pos) {
        rowBase_[slot(static_cast<PredicateId>(p), pos)] = rows;
        rows += static_cast<size_t>(numObjects) * words_;
      }
    }
  }
  rows_.assign(rows, 0);
  cnt_.assign(slots * numObjects, 0);
  count_.assign(numPredicates_, 0);
  predBegin_.assign(numPredicates_ + 1, 0);
  projStamp_.assign(slots, 0);
  proj_.assign(slots * words_, 0);
  projCount_.assign(slots, 0);
  firstStamp_.assign(numPredicates_, 0);
  firstOff_.assign(static_cast<size_t>(numPredicates_) * (numObjects + 1), 0);
  csrStamp_.assign(slots, 0);
  csrOffsets_.assign(slots * (numObjects + 1), 0);
  cursor_.assign(numObjects, 0);
}

void StateIndex::insert(Atom a) {
  const PredicateId p = a.predicate();
  assert(p < numPredicates_ && "the state holds a predicate of another domain");
  ++count_[p];
  hash_ += atomHash(a);
  const Mode m = mode_[p];
  if (m == Mode::kNullary || m == Mode::kLazy) return;
  const int arity = m == Mode::kUnary ? 1 : 2;
  for (int pos = 0; pos < arity; ++pos) {
    const size_t s = slot(p, pos);
    const ObjectId v = a.arg(pos);
    assert(v < numObjects_);
    if (cnt_[s * numObjects_ + v]++ == 0) {
      proj_[s * words_ + v / 64] |= std::uint64_t{1} << (v % 64);
      ++projCount_[s];
    }
    if (m == Mode::kBinary) {
      const ObjectId o = a.arg(1 - pos);
      rows_[rowBase_[s] + size_t{v} * words_ + o / 64] |= std::uint64_t{1} << (o % 64);
    }
  }
}

void StateIndex::erase(Atom a) {
  const PredicateId p = a.predicate();
  --count_[p];
  hash_ -= atomHash(a);
  const Mode m = mode_[p];
  if (m == Mode::kNullary || m == Mode::kLazy) return;
  const int arity = m == Mode::kUnary ? 1 : 2;
  for (int pos = 0; pos < arity; ++pos) {
    const size_t s = slot(p, pos);
    const ObjectId v = a.arg(pos);
    if (--cnt_[s * numObjects_ + v] == 0) {
      proj_[s * words_ + v / 64] &= ~(std::uint64_t{1} << (v % 64));
      --projCount_[s];
    }
    if (m == Mode::kBinary) {
      const ObjectId o = a.arg(1 - pos);
      rows_[rowBase_[s] + size_t{v} * words_ + o / 64] &= ~(std::uint64_t{1} << (o % 64));
    }
  }
}

void StateIndex::reset(const State& s) {
  if (stale_) rebuildAtoms();
  // Both sequences are sorted: one merge finds the atoms that left and the ones that came.
  const std::span<const Atom> next = s.atoms();
  size_t i = 0, j = 0;
  const size_t n = atoms_.size(), m = next.size();
  while (i < n && j < m) {
    if (atoms_[i] == next[j]) {
      ++i;
      ++j;
    } else if (atoms_[i] < next[j]) {
      erase(atoms_[i++]);
    } else {
      insert(next[j++]);
    }
  }
  for (; i < n; ++i) erase(atoms_[i]);
  for (; j < m; ++j) insert(next[j]);
  atoms_.assign(next.begin(), next.end());
  finishReset();
}

void StateIndex::change(std::span<const Atom> removed, std::span<const Atom> added) {
  for (Atom a : removed) erase(a);
  for (Atom a : added) insert(a);
  if (!anyLazy_) {
    stale_ = true;
    return;
  }
  if (stale_) rebuildAtoms();  // not reached: stale_ is only ever set without lazy predicates
  // One merge: the old atoms less `removed`, with `added` (all three sorted).
  merged_.resize(atoms_.size() - removed.size() + added.size());
  Atom* o = merged_.data();
  const Atom* r = removed.data();
  const Atom* const rEnd = r + removed.size();
  const Atom* n = added.data();
  const Atom* const nEnd = n + added.size();
  for (const Atom a : atoms_) {
    if (r != rEnd && *r == a) {
      ++r;
      continue;
    }
    while (n != nEnd && *n < a) *o++ = *n++;
    *o++ = a;
  }
  while (n != nEnd) *o++ = *n++;
  assert(r == rEnd && o == merged_.data() + merged_.size());
  atoms_.swap(merged_);
  finishReset();
}

void StateIndex::rebuildAtoms() {
  // Key order: by predicate, then the first argument, then the second: the projection on
  // position 0 and each of its rows, ascending.
  atoms_.clear();
  for (int p = 0; p < numPredicates_; ++p) {
    const PredicateId id = static_cast<PredicateId>(p);
    switch (mode_[p]) {
      case Mode::kNullary:
        if (count_[p] > 0) atoms_.push_back(Atom::make(id, {}));
        break;
      case Mode::kUnary:
      case Mode::kBinary: {
        const std::uint64_t* first = proj_.data() + slot(id, 0) * words_;
        for (int w = 0; w < words_; ++w) {
          for (std::uint64_t b = first[w]; b; b &= b - 1) {
            const ObjectId x = static_cast<ObjectId>(w * 64 + std::countr_zero(b));
            if (mode_[p] == Mode::kUnary) {
              atoms_.push_back(Atom::make(id, {x}));
              continue;
            }
            const std::uint64_t* row = rows_.data() + rowBase_[slot(id, 0)] + size_t{x} * words_;
            for (int v = 0; v < words_; ++v) {
              for (std::uint64_t c = row[v]; c; c &= c - 1) {
                const ObjectId y = static_cast<ObjectId>(v * 64 + std::countr_zero(c));
                atoms_.push_back(Atom::make(id, {x, y}));
              }
            }
          }
        }
        break;
      }
      case Mode::kLazy:
        assert(false && "rebuildAtoms: a lazy predicate's atoms are only in atoms_");
        break;
    }
  }
  stale_ = false;
  finishReset();
}

void StateIndex::copyState(State& out) {
  const std::span<const Atom> a = atoms();
  std::vector<Atom>& dst = StateBuilder::atoms(out);
  dst.assign(a.begin(), a.end());
  StateBuilder::setHash(out, hash_);
  assert(out == State(std::vector<Atom>(a.begin(), a.end())));
}

void StateIndex::finishReset() {
  const size_t m = atoms_.size();
  std::uint32_t begin = 0;
  for (int p = 0; p < numPredicates_; ++p) {
    predBegin_[p] = begin;
    begin += count_[p];
  }
  predBegin_[numPredicates_] = begin;
  assert(begin == m);
#ifndef NDEBUG
  for (Atom a : atoms_) {
    for (int k = 0; k < kMaxArity; ++k) assert(a.arg(k) < numObjects_ || numObjects_ == 0);
  }
#endif
  if (++stamp_ == 0) {  // wrapped around: invalidate explicitly
    std::fill(projStamp_.begin(), projStamp_.end(), 0);
    std::fill(csrStamp_.begin(), csrStamp_.end(), 0);
    std::fill(firstStamp_.begin(), firstStamp_.end(), 0);
    stamp_ = 1;
  }
  const std::uint32_t numAtoms = static_cast<std::uint32_t>(m);
  if (csrCapacity_ < numAtoms) {
    csrCapacity_ = std::max<std::uint32_t>(numAtoms, 2 * csrCapacity_);
    csrEntries_.assign(static_cast<size_t>(kMaxArity) * csrCapacity_, 0);
  }
}

void StateIndex::buildFirst(PredicateId p) {
  firstStamp_[p] = stamp_;
  std::uint32_t* off = firstOff_.data() + static_cast<size_t>(p) * (numObjects_ + 1);
  std::uint32_t i = predBegin_[p];
  const std::uint32_t end = predBegin_[p + 1];
  for (int o = 0; o <= numObjects_; ++o) {
    off[o] = i;
    while (i < end && atoms_[i].arg(0) == o) ++i;
  }
}

void StateIndex::buildProjection(PredicateId p, int pos) {
  const size_t s = slot(p, pos);
  projStamp_[s] = stamp_;
  std::uint64_t* bits = proj_.data() + s * words_;
  std::fill(bits, bits + words_, 0);
  for (std::uint32_t i = predBegin_[p]; i < predBegin_[p + 1]; ++i) {
    const ObjectId v = atoms_[i].arg(pos);
    bits[v / 64] |= std::uint64_t{1} << (v % 64);
  }
  std::uint32_t n = 0;
  for (int w = 0; w < words_; ++w) n += static_cast<std::uint32_t>(popcount64(bits[w]));
  projCount_[s] = n;
}

void StateIndex::buildCsr(PredicateId p, int pos) {
  const size_t s = slot(p, pos);
  csrStamp_[s] = stamp_;
  std::uint32_t* off = csrOffsets_.data() + s * (numObjects_ + 1);
  std::uint32_t* entries =
      csrEntries_.data() + static_cast<size_t>(pos) * csrCapacity_ + predBegin_[p];
  std::fill(off, off + numObjects_ + 1, 0);
  for (std::uint32_t i = predBegin_[p]; i < predBegin_[p + 1]; ++i) ++off[atoms_[i].arg(pos) + 1];
  for (int o = 0; o < numObjects_; ++o) off[o + 1] += off[o];
  std::copy(off, off + numObjects_, cursor_.begin());
  for (std::uint32_t i = predBegin_[p]; i < predBegin_[p + 1]; ++i) {
    entries[cursor_[atoms_[i].arg(pos)]++] = i;
  }
}

}  // namespace lgp::logic::detail
