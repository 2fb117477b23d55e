#include "lgp/logic/grounder.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <limits>
#include <stdexcept>

#include "grounder_impl.hpp"

namespace lgp::logic {

using detail::FilterOp;
using detail::kAny;
using detail::kConstant;

namespace {

// Per predicate, for the state index.
std::vector<int> arities(const Domain& d) {
  std::vector<int> a;
  for (const Predicate& p : d.predicates()) a.push_back(p.arity());
  return a;
}

}  // namespace

Grounder::Impl::Impl(const Problem& p, GrounderOptions options)
    : problem(p), numObjects(p.numObjects()), index(arities(p.domain()), numObjects) {
  const Domain& d = p.domain();
  words = index.words();
  typeBits.assign(d.types().size() * words, 0);
  for (size_t t = 0; t < d.types().size(); ++t) {
    for (ObjectId o : p.objectsOfType(static_cast<TypeId>(t))) {
      typeBits[t * words + o / 64] |= std::uint64_t{1} << (o % 64);
    }
  }
  size_t maxSteps = 0, maxChecks = 0, maxJoin = 0, maxMulti = 0;
  for (const Action& a : d.actions()) {
    actions.push_back(detail::compileAction(p, a));
    const CompiledAction& c = actions.back();
    maxSteps = std::max(maxSteps, c.join.size() + c.numParameters);
    maxChecks = std::max(maxChecks, c.join.size() + c.multi.size());
    maxJoin = std::max(maxJoin, c.join.size());
    maxMulti = std::max(maxMulti, c.multi.size());
  }
  // From here on `actions` does not change: the compiled steps may point into it.
  for (CompiledAction& c : actions) detail::compileFilter(c, typeBits, words, index);
  if (options.bitJoins) {
    for (CompiledAction& c : actions) detail::compileBitJoin(c, index);
    shareComponents();
  }
  tmp.assign(words, 0);
  steps.resize(maxSteps + 1);
  checks.resize(maxChecks + 1);
  usedJoin.resize(maxJoin + 1);
  joinBase.resize(maxJoin + 1);
  joinAvg.resize(maxJoin + 1);
  usedMulti.resize(maxMulti + 1);
  plans.resize(actions.size());
  cand.assign(actions.size() * kMaxParameters * words, 0);
  levelBits.assign(static_cast<size_t>(kMaxParameters) * words, 0);
}

void Grounder::Impl::shareComponents() {
  std::vector<std::vector<std::uint64_t>> keys;
  for (CompiledAction& c : actions) {
    if (!c.bitJoin) continue;
    for (detail::BitComponent& bc : c.components) {
      std::vector<std::uint64_t> key = detail::componentKey(c, bc);
      const auto it = std::find(keys.begin(), keys.end(), key);
      bc.shared = static_cast<std::uint32_t>(it - keys.begin());
      if (it == keys.end()) keys.push_back(std::move(key));
    }
  }
  classes.assign(keys.size(), ComponentClass{});
  for (ComponentClass& k : classes) k.below.assign(static_cast<size_t>(numObjects) + 1, 0);
}

Atom Grounder::Impl::instantiate(const CompiledLiteral& l) const {
  std::array<ObjectId, kMaxArity> args{};
  for (int i = 0; i < l.arity; ++i) args[i] = value(l, i);
  return Atom::make(l.predicate, std::span<const ObjectId>(args.data(), l.arity));
}

// Whether atom `a` of the literal's predicate matches it, every parameter bound, a kAny
// position taking any object of its type.
bool Grounder::Impl::matchesBound(const CompiledLiteral& l, Atom a) const {
  for (int i = 0; i < l.arity; ++i) {
    const ObjectId v = a.arg(i);
    if (l.var[i] == kAny) {
      if (l.anyRestricted && !test(typeBits.data() + size_t{l.anyType[i]} * words, v)) {
        return false;
      }
    } else if (v != value(l, i)) {
      return false;
    }
  }
  return true;
}

// (exists (?o ...) atom) with every parameter bound: scan the smallest bucket of a bound
// position (all atoms of the predicate if it has none).
bool Grounder::Impl::anyHolds(const CompiledLiteral& l) {
  detail::StateIndex::Range r = index.all(l.predicate);
  for (int i = 0; i < l.arity && r.size() > 0; ++i) {
    if (l.var[i] == kAny) continue;
    const detail::StateIndex::Range b = index.lookup(l.predicate, i, value(l, i));
    if (b.size() < r.size()) r = b;
  }
  return index.any(r, [&](Atom a) { return matchesBound(l, a); });
}

bool Grounder::Impl::satisfied(const CompiledLiteral& l) {
  if (!l.equality && !l.hasAny && l.arity == 2 && index.isBinary(l.predicate)) {
    // A bit of the relation's row: no atom to pack and look up.
    return test(index.row(l.predicate, 0, value(l, 0)), value(l, 1)) != l.negated;
  }
  const bool truth = l.equality ? value(l, 0) == value(l, 1)
                     : l.hasAny ? anyHolds(l)
                                : index.holds(instantiate(l));
  return truth != l.negated;
}

// The exact set of values of the literal's one variable that make it true, into `tmp`.
const std::uint64_t* Grounder::Impl::unarySet(const CompiledLiteral& l) {
  int pos = -1, constPos = -1, n = 0;
  for (int i = 0; i < l.arity; ++i) {
    if (l.var[i] >= 0) {
      pos = pos < 0 ? i : pos;
      ++n;
    } else if (l.var[i] == kConstant && constPos < 0) {
      constPos = i;
    }
  }
  // e.g. (done ?x), or (not (exists (?o - object) (supports ?x ?o))): a projection
  if (n == 1 && constPos < 0 && !l.anyRestricted) return index.projection(l.predicate, pos);
  std::fill(tmp.begin(), tmp.end(), 0);
  const detail::StateIndex::Range r =
      constPos >= 0 ? index.lookup(l.predicate, constPos, l.constant[constPos])
                    : index.all(l.predicate);
  index.any(r, [&](Atom a) {
    const ObjectId v = a.arg(pos);
    bool ok = true;
    for (int i = 0; i < l.arity && ok; ++i) {
      if (l.var[i] >= 0) {
        ok = a.arg(i) == v;
      } else if (l.var[i] == kConstant) {
        ok = a.arg(i) == l.constant[i];
      } else {
        ok = !l.anyRestricted || test(typeBits.data() + size_t{l.anyType[i]} * words, a.arg(i));
      }
    }
    if (ok) tmp[v / 64] |= std::uint64_t{1} << (v % 64);
    return false;
  });
  return tmp.data();
}

// Step 1-2: candidate sets from types and one-variable literals, projections of the others.
bool Grounder::Impl::filter(const CompiledAction& a) {
  return words == 1 ? filterWords<1>(a) : filterWords<0>(a);
}

template <int W>
[[gnu::always_inline]] inline bool Grounder::Impl::filterWords(const CompiledAction& a) {
  for (const CompiledLiteral& l : a.ground) {
    if (!satisfied(l)) return false;
  }
  for (int v = 0; v < a.numParameters; ++v) {
    const std::uint64_t* t = a.typeBits[v];
    std::uint64_t* c = candidates<W>(v);
    for (int w = 0; w < nw<W>(); ++w) c[w] = t[w];  // mostly one word: no memmove call
  }
  for (const FilterOp& op : a.filter) {
    std::uint64_t* c = candidates<W>(op.var);
    std::uint64_t any = 0;
    switch (op.kind) {
      case FilterOp::Kind::kAnd:
        for (int w = 0; w < nw<W>(); ++w) any |= c[w] &= op.bits[w];
        break;
      case FilterOp::Kind::kAndNot:
        for (int w = 0; w < nw<W>(); ++w) any |= c[w] &= ~op.bits[w];
        break;
      case FilterOp::Kind::kProjection: {
        const std::uint64_t* s = index.projection(op.literal->predicate, op.pos);
        for (int w = 0; w < nw<W>(); ++w) any |= c[w] &= s[w];
        break;
      }
      case FilterOp::Kind::kUnary: {
        const CompiledLiteral& l = *op.literal;
        if (l.equality) {
          const ObjectId k = l.var[0] >= 0 ? l.constant[1] : l.constant[0];
          const bool had = test(c, k);
          if (!l.negated) {
            if (!had) return false;
            std::fill(c, c + nw<W>(), 0);
            c[k / 64] |= std::uint64_t{1} << (k % 64);
          } else {
            c[k / 64] &= ~(std::uint64_t{1} << (k % 64));
          }
          any = 1;  // an empty set is caught below
          break;
        }
        const std::uint64_t* s = unarySet(l);
        if (l.negated) {
          for (int w = 0; w < nw<W>(); ++w) any |= c[w] &= ~s[w];
        } else {
          for (int w = 0; w < nw<W>(); ++w) any |= c[w] &= s[w];
        }
        break;
      }
    }
    // No value left: nothing applies (the rest cannot add one).
    if (op.checkEmpty && !any) return false;
  }
  for (int v = 0; v < a.numParameters; ++v) {
    const std::uint64_t* c = candidates<W>(v);
    std::uint64_t any = 0;
    for (int w = 0; w < nw<W>(); ++w) any |= c[w];
    if (!any) return false;
  }
  return true;
}

std::uint64_t Grounder::Impl::count(std::uint16_t schema) {
  return words == 1 ? countWords<1>(schema) : countWords<0>(schema);
}

template <int W>
std::uint64_t Grounder::Impl::countWords(std::uint16_t schema) {
  const CompiledAction& a = actions[schema];
  Plan& p = plans[schema];
  p.count = 0;
  select(schema, &p.general);
  if (a.never || !filterWords<W>(a)) return 0;
  if (a.bitJoin && a.numParameters > 0) return p.count = countBitJoin(a, p);
  p.general.clear();
  groundGeneral(a);
  return p.count = p.general.size();
}

GroundAction Grounder::Impl::at(std::uint16_t schema, std::uint64_t i) {
  select(schema, nullptr);
  const Plan& p = plans[schema];
  assert(i < p.count);
  if (!current->bitJoin || current->numParameters == 0) return p.general[i];
  nthBitJoin(*current, p, i);
  GroundAction g;
  g.action = schema;
  std::copy_n(bind.begin(), current->numParameters, g.args.begin());
  return g;
}

void Grounder::Impl::ground(std::uint16_t schema, std::vector<GroundAction>& o) {
  const CompiledAction& a = actions[schema];
  select(schema, &o);
  if (a.never || !filter(a)) return;
  if (a.bitJoin && a.numParameters > 0) {
    groundBitJoin(a, plans[schema]);
  } else {
    groundGeneral(a);
  }
}

Grounder::Grounder(const Problem& problem, GrounderOptions options)
    : impl_(std::make_unique<Impl>(problem, options)) {}
Grounder::~Grounder() = default;
Grounder::Grounder(Grounder&&) noexcept = default;
Grounder& Grounder::operator=(Grounder&&) noexcept = default;

const Problem& Grounder::problem() const { return impl_->problem; }

void Grounder::currentState(State& out) { impl_->index.copyState(out); }

void Grounder::applicable(const State& state, std::vector<GroundAction>& out) {
  impl_->counted = false;
  out.clear();
  impl_->index.reset(state);
  for (size_t a = 0; a < impl_->actions.size(); ++a) {
    impl_->ground(static_cast<std::uint16_t>(a), out);
  }
}

void Grounder::Impl::advance(const GroundAction& applied) {
  Impl& im = *this;
#ifndef NDEBUG
  {
    State prev;
    im.index.copyState(prev);
    assert(isApplicable(im.problem, prev, applied) &&
           "applicableAfter: the action does not apply in the last grounded state");
  }
#endif
  // PDDL: an atom both deleted and added holds afterwards. What changes: the adds that do not
  // hold yet, the deletes that hold and are not also added (each once).
  const Action& act = im.problem.domain().actions()[applied.action];
  auto key = [&](const AtomPattern& p) {
    std::array<ObjectId, kMaxArity> args{};
    for (int i = 0; i < p.arity; ++i) {
      const Term& t = p.args[i];
      args[i] = t.isVariable() ? applied.args[t.index] : static_cast<ObjectId>(t.index);
    }
    return Atom::make(p.predicate, std::span<const ObjectId>(args.data(), p.arity));
  };
  auto contains = [](const std::vector<Atom>& v, Atom a) {
    return std::find(v.begin(), v.end(), a) != v.end();
  };
  im.adds.clear();
  im.removed.clear();
  im.added.clear();
  for (const AtomPattern& p : act.addEffects) {
    const Atom a = key(p);
    im.adds.push_back(a);
    if (!im.index.holds(a) && !contains(im.added, a)) im.added.push_back(a);
  }
  for (const AtomPattern& p : act.deleteEffects) {
    const Atom a = key(p);
    if (im.index.holds(a) && !contains(im.adds, a) && !contains(im.removed, a)) {
      im.removed.push_back(a);
    }
  }
  if (im.index.mergesAtoms()) {  // a handful each: insertion sorts
    for (std::vector<Atom>* v : {&im.removed, &im.added}) {
      for (size_t i = 1; i < v->size(); ++i) {
        const Atom c = (*v)[i];
        size_t j = i;
        for (; j > 0 && c < (*v)[j - 1]; --j) (*v)[j] = (*v)[j - 1];
        (*v)[j] = c;
      }
    }
  }
  im.index.change(im.removed, im.added);
}

void Grounder::applicableAfter(const GroundAction& applied, std::vector<GroundAction>& out) {
  impl_->advance(applied);
  impl_->counted = false;
  out.clear();
  for (size_t a = 0; a < impl_->actions.size(); ++a) {
    impl_->ground(static_cast<std::uint16_t>(a), out);
  }
}

std::size_t Grounder::Impl::countAll() {
  if (++countStamp == 0) {  // wrapped around: forget every class's count
    for (ComponentClass& k : classes) k.stamp = 0;
    countStamp = 1;
  }
  std::size_t total = 0;
  for (size_t a = 0; a < actions.size(); ++a) {
    const std::uint64_t n = count(static_cast<std::uint16_t>(a));
    if (n > std::numeric_limits<std::size_t>::max() - total) {
      throw std::overflow_error("Grounder: more applicable actions than a size_t counts");
    }
    total += n;
  }
  counted = true;
  return total;
}

std::size_t Grounder::countApplicable(const State& state) {
  impl_->index.reset(state);
  return impl_->countAll();
}

std::size_t Grounder::countApplicableAfter(const GroundAction& applied) {
  impl_->advance(applied);
  return impl_->countAll();
}

GroundAction Grounder::applicableAt(std::size_t k) {
  Impl& im = *impl_;
  if (!im.counted) throw std::logic_error("Grounder::applicableAt before countApplicable");
  for (size_t a = 0; a < im.actions.size(); ++a) {
    const std::uint64_t n = im.plans[a].count;
    if (k < n) return im.at(static_cast<std::uint16_t>(a), k);
    k -= n;
  }
  throw std::out_of_range("Grounder::applicableAt: k is not below countApplicable()");
}

std::vector<GroundAction> ground(const Problem& problem, const State& state) {
  std::vector<GroundAction> out;
  Grounder(problem).applicable(state, out);
  return out;
}

}  // namespace lgp::logic
