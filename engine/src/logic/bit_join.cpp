// The bit join (grounder.hpp, step 3): variable at a time over the bit relations' rows, with
// counting per component and the k-th binding by mixed-radix digits.
#include <bit>
#include <cassert>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "grounder_impl.hpp"

namespace lgp::logic {

using detail::BitComponent;
using detail::BitLevel;
using detail::BitMask;

// Variable at a time, like a generic join, over bitsets: each level binds one parameter to the
// bits of its candidates masked by the rows of its literals with parameters bound above it.
// Per component and state, the order that starts at the parameter with the fewest candidates
// (after filter()); the rest of it was fixed by compileBitJoin. Components follow each other, so
// a walk over all of them lists the product of their bindings in lexicographic order:
// countBitJoin multiplies the components' counts and nthBitJoin finds the k-th binding by
// mixed-radix digits, without listing the others.

template <int W>
[[gnu::always_inline]] inline void Grounder::Impl::chooseOrders(const CompiledAction& a, Plan& p) {
  for (size_t c = 0; c < a.components.size(); ++c) {
    const BitComponent& bc = a.components[c];
    size_t best = 0;
    if (bc.vars.size() > 1) {
      std::uint32_t fewest = std::numeric_limits<std::uint32_t>::max();
      for (size_t i = 0; i < bc.vars.size(); ++i) {
        const std::uint32_t n = popcount<W>(bc.vars[i]);
        if (n < fewest) {
          fewest = n;
          best = i;
        }
      }
    }
    p.order[c] = &bc.orders[best];
  }
}

// The values of level k of order `o` to try, into row `base + k` of levelBits; null if none.
template <int W>
[[gnu::always_inline]] inline const std::uint64_t* Grounder::Impl::levelValues(const BitOrder& o,
                                                                               size_t k, int base) {
  const BitLevel& L = o.levels[k];
  std::uint64_t* m = levelBits.data() + static_cast<size_t>(base + static_cast<int>(k)) * nw<W>();
  const std::uint64_t* c = candidates<W>(L.var);
  for (int w = 0; w < nw<W>(); ++w) m[w] = c[w];
  const BitMask* mk = o.masks.data();
  for (std::uint8_t i = L.maskBegin; i < L.notHolds; ++i) {
    const std::uint64_t* r = mk[i].rows + size_t{bind[mk[i].other]} * nw<W>();
    for (int w = 0; w < nw<W>(); ++w) m[w] &= r[w];
  }
  for (std::uint8_t i = L.notHolds; i < L.equal; ++i) {
    const std::uint64_t* r = mk[i].rows + size_t{bind[mk[i].other]} * nw<W>();
    for (int w = 0; w < nw<W>(); ++w) m[w] &= ~r[w];
  }
  for (std::uint8_t i = L.equal; i < L.notEqual; ++i) {
    const ObjectId v = bind[mk[i].other];
    const std::uint64_t bit = m[v / 64] & (std::uint64_t{1} << (v % 64));
    for (int w = 0; w < nw<W>(); ++w) m[w] = 0;
    m[v / 64] = bit;
  }
  for (std::uint8_t i = L.notEqual; i < L.maskEnd; ++i) {
    const ObjectId v = bind[mk[i].other];
    m[v / 64] &= ~(std::uint64_t{1} << (v % 64));
  }
  std::uint64_t any = 0;
  for (int w = 0; w < nw<W>(); ++w) any |= m[w];
  return any ? m : nullptr;
}

bool Grounder::Impl::passes(const BitOrder& o, const BitLevel& L) {
  for (std::uint8_t c = L.checkBegin; c < L.checkEnd; ++c) {
    if (!satisfied(current->multi[o.checks[c]])) return false;
  }
  return true;
}

template <int W>
std::uint64_t Grounder::Impl::bitCount(const std::uint64_t* m) const {
  std::uint64_t n = 0;
  for (int w = 0; w < nw<W>(); ++w) n += static_cast<std::uint64_t>(detail::popcount64(m[w]));
  return n;
}

// Every binding of component c's levels k.. and of the components after it, emitted in order.
template <int W>
void Grounder::Impl::descendBits(const Plan& p, size_t c, size_t k) {
  const BitComponent& bc = current->components[c];
  const BitOrder& o = *p.order[c];
  const std::uint64_t* m = levelValues<W>(o, k, bc.levelBase);
  if (!m) return;
  const BitLevel& L = o.levels[k];
  const bool lastLevel = k + 1 == o.levels.size();
  const bool lastComponent = c + 1 == current->components.size();
  for (int w = 0; w < nw<W>(); ++w) {
    for (std::uint64_t bits = m[w]; bits; bits &= bits - 1) {
      bind[L.var] = static_cast<ObjectId>(w * 64 + std::countr_zero(bits));
      if (!passes(o, L)) continue;
      if (!lastLevel) {
        descendBits<W>(p, c, k + 1);
      } else if (!lastComponent) {
        descendBits<W>(p, c + 1, 0);
      } else {
        emit();
      }
    }
  }
}

// The bindings of levels k.. of order `o` (the rest of one component). `record` (the top level
// only): the count below each value that passes, in order, for nthBits.
template <int W>
std::uint64_t Grounder::Impl::countBits(const BitOrder& o, size_t k, int base,
                                        std::uint64_t* record) {
  const std::uint64_t* m = levelValues<W>(o, k, base);
  if (!m) return 0;
  const BitLevel& L = o.levels[k];
  const size_t size = o.levels.size();
  if (k + 1 == size && L.checkBegin == L.checkEnd) return bitCount<W>(m);  // nothing to record
  // The next level the last and without tests: its count is a popcount per value here.
  const bool nextIsPopcount =
      k + 2 == size && o.levels[k + 1].checkBegin == o.levels[k + 1].checkEnd;
  std::uint64_t n = 0;
  for (int w = 0; w < nw<W>(); ++w) {
    for (std::uint64_t bits = m[w]; bits; bits &= bits - 1) {
      bind[L.var] = static_cast<ObjectId>(w * 64 + std::countr_zero(bits));
      if (!passes(o, L)) continue;
      std::uint64_t below;
      if (k + 1 == size) {
        below = 1;
      } else if (nextIsPopcount) {
        const std::uint64_t* next = levelValues<W>(o, k + 1, base);
        below = next ? bitCount<W>(next) : 0;
      } else {
        below = countBits<W>(o, k + 1, base);
      }
      if (record) *record++ = below;
      n += below;
    }
  }
  return n;
}

// Binds levels k.. of order `o` to their i-th binding (i < countBits(o, k, base)), in the
// order of descendBits. `recorded` (the top level only): what countBits recorded there.
template <int W>
void Grounder::Impl::nthBits(const BitOrder& o, size_t k, int base, std::uint64_t i,
                             const std::uint64_t* recorded) {
  const std::uint64_t* m = levelValues<W>(o, k, base);
  assert(m);
  const BitLevel& L = o.levels[k];
  const bool last = k + 1 == o.levels.size();
  for (int w = 0; w < nw<W>(); ++w) {
    for (std::uint64_t bits = m[w]; bits; bits &= bits - 1) {
      bind[L.var] = static_cast<ObjectId>(w * 64 + std::countr_zero(bits));
      if (!passes(o, L)) continue;
      const std::uint64_t n = last ? 1 : recorded ? *recorded++ : countBits<W>(o, k + 1, base);
      if (i < n) {
        if (!last) nthBits<W>(o, k + 1, base, i);
        return;
      }
      i -= n;
    }
  }
  assert(false && "nthBits: index out of range");
}

std::uint64_t Grounder::Impl::countBitJoin(const CompiledAction& a, Plan& p) {
  auto run = [&](auto words) {
    constexpr int W = decltype(words)::value;
    chooseOrders<W>(a, p);
    std::uint64_t n = 1;
    for (size_t c = 0; c < a.components.size() && n > 0; ++c) {
      ComponentClass& k = classes[a.components[c].shared];
      if (k.stamp != countStamp) {
        k.count = countBits<W>(*p.order[c], 0, a.components[c].levelBase, k.below.data());
        k.stamp = countStamp;
      }
      const std::uint64_t m = k.count;
      p.componentCount[c] = m;
      if (m != 0 && n > std::numeric_limits<std::uint64_t>::max() / m) {
        throw std::overflow_error("Grounder: more than 2^64 applicable actions of one schema");
      }
      n *= m;
    }
    return n;
  };
  return words == 1 ? run(std::integral_constant<int, 1>{}) : run(std::integral_constant<int, 0>{});
}

void Grounder::Impl::nthBitJoin(const CompiledAction& a, const Plan& p, std::uint64_t i) {
  const auto& comps = a.components;
  for (size_t c = comps.size(); c-- > 0;) {  // the last component is the fastest digit
    const std::uint64_t m = p.componentCount[c];
    digits[c] = i % m;
    i /= m;
  }
  for (size_t c = 0; c < comps.size(); ++c) {
    const std::uint64_t* below = classes[comps[c].shared].below.data();
    if (words == 1) {
      nthBits<1>(*p.order[c], 0, comps[c].levelBase, digits[c], below);
    } else {
      nthBits<0>(*p.order[c], 0, comps[c].levelBase, digits[c], below);
    }
  }
}

void Grounder::Impl::groundBitJoin(const CompiledAction& a, Plan& p) {
  if (words == 1) {
    chooseOrders<1>(a, p);
    descendBits<1>(p, 0, 0);
  } else {
    chooseOrders<0>(a, p);
    descendBits<0>(p, 0, 0);
  }
}

}  // namespace lgp::logic
