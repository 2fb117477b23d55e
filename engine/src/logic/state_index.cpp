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
  firstStamp_.assign(numPredicates, 0);
  firstOff_.assign(static_cast<size_t>(numPredicates) * (numObjects + 1), 0);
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
    std::fill(firstStamp_.begin(), firstStamp_.end(), 0);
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
