// The general join: the remaining positive literals joined by backtracking over the atoms of
// the state index, cheapest step first (grounder.hpp, step 4), for schemas the bit join does not
// take (a ternary join literal, a lazy predicate) or with GrounderOptions::bitJoins off.
#include <algorithm>
#include <limits>

#include "grounder_impl.hpp"

namespace lgp::logic {

using detail::Role;

// The general join (filter() has passed).
void Grounder::Impl::groundGeneral(const CompiledAction& a) {
  plan(a);
  if (numSteps == 0) {  // no parameters: the ground literals were all there was to test
    emit();
    return;
  }
  descend(0);
}

// The inputs of the cost estimates, once per action and state (the greedy loop below only
// compares them): per join literal the atoms of its predicate or of a constant's bucket, and
// per variable position the average bucket once that variable is bound; per parameter the
// number of candidates.
void Grounder::Impl::prepareEstimates(const CompiledAction& a) {
  for (size_t j = 0; j < a.join.size(); ++j) {
    const CompiledLiteral& l = a.join[j];
    const std::uint32_t count = index.count(l.predicate);
    std::uint32_t base = count;
    for (int i = 0; i < l.arity; ++i) {
      joinAvg[j][i] = std::numeric_limits<std::uint32_t>::max();
      if (l.var[i] < 0) {
        base = std::min(base, index.lookup(l.predicate, i, l.constant[i]).size());
      } else {
        const std::uint32_t d = std::max<std::uint32_t>(1, index.distinct(l.predicate, i));
        joinAvg[j][i] = (count + d - 1) / d;
      }
    }
    joinBase[j] = base;
  }
  for (int v = 0; v < a.numParameters; ++v) varCount[v] = popcount<0>(v);
}

// Expected matches of join literal j given the bound parameters: the smallest (average)
// bucket over its bound positions, or all atoms of its predicate.
std::uint32_t Grounder::Impl::estimate(const CompiledAction& a, size_t j,
                                       std::uint16_t bound) const {
  const CompiledLiteral& l = a.join[j];
  std::uint32_t best = joinBase[j];
  for (int i = 0; i < l.arity; ++i) {
    if (l.var[i] >= 0 && (bound >> l.var[i] & 1u)) best = std::min(best, joinAvg[j][i]);
  }
  return best;
}

// Step 4: a greedy order, cheapest step first, with each check placed after the step that
// binds its last variable.
void Grounder::Impl::plan(const CompiledAction& a) {
  prepareEstimates(a);
  const std::uint16_t all = static_cast<std::uint16_t>((1u << a.numParameters) - 1);
  std::uint16_t bound = 0;
  std::fill_n(usedJoin.begin(), a.join.size(), 0);
  std::fill_n(usedMulti.begin(), a.multi.size(), 0);
  numSteps = 0;
  std::uint32_t nChecks = 0;
  while (bound != all) {
    int bestJoin = -1, bestVar = -1;
    std::uint32_t bestCost = std::numeric_limits<std::uint32_t>::max();
    for (size_t j = 0; j < a.join.size(); ++j) {
      if (usedJoin[j]) continue;
      const std::uint32_t e = estimate(a, j, bound);
      if (e < bestCost) {
        bestCost = e;
        bestJoin = static_cast<int>(j);
      }
    }
    for (int v = 0; v < a.numParameters; ++v) {
      if (bound >> v & 1u) continue;
      const std::uint32_t e = varCount[v];
      if (e < bestCost) {
        bestCost = e;
        bestVar = v;
        bestJoin = -1;
      }
    }
    detail::Step& s = steps[numSteps++];
    if (bestJoin >= 0) {
      const CompiledLiteral& l = a.join[bestJoin];
      usedJoin[bestJoin] = 1;
      s.literal = &l;
      s.var = -1;
      std::uint16_t local = bound;
      for (int i = 0; i < l.arity; ++i) {
        if (l.var[i] < 0 || (bound >> l.var[i] & 1u)) {
          s.role[i] = Role::kBound;
        } else if (local >> l.var[i] & 1u) {
          s.role[i] = Role::kRepeat;
        } else {
          s.role[i] = Role::kFree;
          local |= static_cast<std::uint16_t>(1u << l.var[i]);
        }
      }
      bound = local;
    } else {
      s.literal = nullptr;
      s.var = bestVar;
      bound |= static_cast<std::uint16_t>(1u << bestVar);
    }
    s.checkBegin = nChecks;
    for (size_t j = 0; j < a.join.size(); ++j) {
      if (!usedJoin[j] && (a.join[j].varMask & ~bound) == 0) {
        usedJoin[j] = 1;
        checks[nChecks++] = &a.join[j];
      }
    }
    for (size_t j = 0; j < a.multi.size(); ++j) {
      if (!usedMulti[j] && (a.multi[j].varMask & ~bound) == 0) {
        usedMulti[j] = 1;
        checks[nChecks++] = &a.multi[j];
      }
    }
    s.checkEnd = nChecks;
  }
}

bool Grounder::Impl::passes(const detail::Step& s) {
  for (std::uint32_t c = s.checkBegin; c < s.checkEnd; ++c) {
    if (!satisfied(*checks[c])) return false;
  }
  return true;
}

// Binds the free positions of `s.literal` from atom `a`; false if it does not match.
bool Grounder::Impl::match(const detail::Step& s, Atom a) {
  const CompiledLiteral& l = *s.literal;
  for (int i = 0; i < l.arity; ++i) {
    const ObjectId v = a.arg(i);
    switch (s.role[i]) {
      case Role::kBound:
        if (v != value(l, i)) return false;
        break;
      case Role::kFree:
        if (!test(candidates(l.var[i]), v)) return false;
        bind[l.var[i]] = v;
        break;
      case Role::kRepeat:
        if (v != bind[l.var[i]]) return false;
        break;
    }
  }
  return true;
}

void Grounder::Impl::descend(int depth) {
  if (depth == numSteps) {
    emit();
    return;
  }
  const detail::Step& s = steps[depth];
  if (!s.literal) {
    const std::uint64_t* c = candidates(s.var);
    for (int w = 0; w < words; ++w) {
      for (std::uint64_t bits = c[w]; bits; bits &= bits - 1) {
        bind[s.var] = static_cast<ObjectId>(w * 64 + std::countr_zero(bits));
        if (passes(s)) descend(depth + 1);
      }
    }
    return;
  }
  const CompiledLiteral& l = *s.literal;
  // Match against the smallest bucket of a bound position, or all atoms of the predicate.
  detail::StateIndex::Range r = index.all(l.predicate);
  for (int i = 0; i < l.arity && r.size() > 0; ++i) {
    if (s.role[i] != Role::kBound) continue;
    const detail::StateIndex::Range b = index.lookup(l.predicate, i, value(l, i));
    if (b.size() < r.size()) r = b;
  }
  index.any(r, [&](Atom a) {
    if (match(s, a) && passes(s)) descend(depth + 1);
    return false;
  });
}

}  // namespace lgp::logic
