#include "state_index.hpp"

#include <bit>
#include <cassert>

namespace lgp::logic::detail {

StateIndex::StateIndex(int numPredicates, int numObjects)
    : numPredicates_(numPredicates),
      numObjects_(numObjects),
      words_(std::max(1, (numObjects + 63) / 64)) {
  const size_t slots = static_cast<size_t>(numPredicates) * kMaxArity;
  predBegin_.assign(numPredicates + 1, 0);
  projStamp_.assign(slots, 0);
  proj_.assign(slots * words_, 0);
  projCount_.assign(slots, 0);
  csrStamp_.assign(slots, 0);
  csrOffsets_.assign(slots * (numObjects + 1), 0);
  cursor_.assign(numObjects, 0);
}

void StateIndex::reset(const State& s) {
  atoms_ = s.atoms().data();
  numAtoms_ = static_cast<std::uint32_t>(s.size());
  if (++stamp_ == 0) {  // wrapped around: invalidate explicitly
    std::fill(projStamp_.begin(), projStamp_.end(), 0);
    std::fill(csrStamp_.begin(), csrStamp_.end(), 0);
    stamp_ = 1;
  }
  std::uint32_t i = 0;
  for (int p = 0; p < numPredicates_; ++p) {
    predBegin_[p] = i;
    while (i < numAtoms_ && atoms_[i].predicate() == p) ++i;
  }
  predBegin_[numPredicates_] = numAtoms_;
  assert(i == numAtoms_ && "the state holds a predicate of another domain");
#ifndef NDEBUG
  for (std::uint32_t k = 0; k < numAtoms_; ++k) {
    for (int a = 0; a < kMaxArity; ++a) assert(atoms_[k].arg(a) < numObjects_ || numObjects_ == 0);
  }
#endif
  if (csrCapacity_ < numAtoms_) {
    csrCapacity_ = std::max<std::uint32_t>(numAtoms_, 2 * csrCapacity_);
    csrEntries_.assign(static_cast<size_t>(kMaxArity) * csrCapacity_, 0);
  }
}

StateIndex::Range StateIndex::firstArgRange(PredicateId p, ObjectId v) const {
  const Atom* b = atoms_ + predBegin_[p];
  const Atom* e = atoms_ + predBegin_[p + 1];
  const std::uint64_t lo = Atom::firstKey(p) | (std::uint64_t{v} << Atom::argShift(0));
  const std::uint64_t hi = lo + (std::uint64_t{1} << Atom::argShift(0));
  const Atom* f = std::lower_bound(b, e, Atom{lo});
  const Atom* l = std::lower_bound(f, e, Atom{hi});
  return {nullptr, static_cast<std::uint32_t>(f - atoms_), static_cast<std::uint32_t>(l - atoms_)};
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
  for (int w = 0; w < words_; ++w) n += static_cast<std::uint32_t>(std::popcount(bits[w]));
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
