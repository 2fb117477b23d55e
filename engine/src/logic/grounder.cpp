#include "lgp/logic/grounder.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <limits>

#include "state_index.hpp"

namespace lgp::logic {

namespace {

// A precondition literal compiled against the parameter list.
struct CompiledLiteral {
  PredicateId predicate = 0;
  std::uint8_t arity = 0;
  bool negated = false;
  bool equality = false;
  std::array<std::int8_t, kMaxArity> var{};    // parameter index, kConstant or kAny
  std::array<ObjectId, kMaxArity> constant{};  // where var == kConstant
  std::array<TypeId, kMaxArity> anyType{};     // where var == kAny: the objects it matches
  std::uint16_t varMask = 0;                   // parameters it mentions
  int singleVar = -1;                          // the one parameter, if exactly one
  bool hasAny = false;         // (not (exists (?o ...) atom)): negated, some var == kAny
  bool anyRestricted = false;  // some kAny position is narrower than the predicate's type
};

constexpr std::int8_t kConstant = -1;
constexpr std::int8_t kAny = -2;

struct CompiledAction {
  int numParameters = 0;
  std::array<TypeId, kMaxParameters> types{};
  bool never = false;                   // e.g. (not (= ?x ?x)), or a parameter type without objects
  std::vector<CompiledLiteral> ground;  // no variables: one test per state
  std::vector<CompiledLiteral> unary;   // one variable: exact candidate filters
  std::vector<CompiledLiteral> join;    // positive atoms over >= 2 variables
  std::vector<CompiledLiteral> multi;   // negative atoms, (in)equalities over >= 2 variables
};

enum class Role : std::uint8_t { Bound, Free, Repeat };

// How a join step walks its matches. General: the atoms of a range of the state index, each
// matched against the literal. For a binary predicate kept as a bit relation in a one-word
// problem (<= 64 objects), one word per step instead: OneBound, (p a ?y) or (p ?x a) with the
// other position free: the row of the bound value and the free variable's candidates;
// NoneBound, (p ?x ?y): the projection on position 0 and candidates of ?x, then per x its row
// and the candidates of ?y. Both visit exactly the matches of the general walk, in its order
// (ascending free values; for NoneBound ascending (x, y), the order of the sorted atoms).
enum class Walk : std::uint8_t { General, OneBound, NoneBound };

// One level of the backtracking: match a join literal, or enumerate one parameter.
struct Step {
  const CompiledLiteral* literal = nullptr;  // null: enumerate `var`
  int var = -1;
  Walk walk = Walk::General;
  std::uint8_t boundPos = 0;  // OneBound: the bound position (the other one is free)
  std::array<Role, kMaxArity> role{};
  std::uint32_t checkBegin = 0, checkEnd = 0;  // literals to test once this step has bound
};

CompiledLiteral compile(const Domain& d, const Literal& l) {
  CompiledLiteral c;
  c.predicate = l.atom.predicate;
  c.arity = l.atom.arity;
  c.negated = l.negated;
  c.equality = l.kind == Literal::Kind::Equality;
  for (int i = 0; i < c.arity; ++i) {
    const Term& t = l.atom.args[i];
    if (t.kind == Term::Kind::Variable) {
      c.var[i] = static_cast<std::int8_t>(t.index);
      c.varMask |= static_cast<std::uint16_t>(1u << t.index);
    } else if (t.kind == Term::Kind::Any) {
      c.var[i] = kAny;
      c.anyType[i] = t.index;
      c.hasAny = true;
      // A well-typed atom always has an object of the predicate's type at i.
      const TypeId declared = d.predicates()[c.predicate].parameterTypes[i];
      c.anyRestricted |= !d.isSubtype(declared, t.index);
    } else {
      c.var[i] = kConstant;
      c.constant[i] = static_cast<ObjectId>(t.index);
    }
  }
  if (std::popcount(c.varMask) == 1) c.singleVar = std::countr_zero(c.varMask);
  return c;
}

// Per predicate, for the state index.
std::vector<int> arities(const Domain& d) {
  std::vector<int> a;
  for (const Predicate& p : d.predicates()) a.push_back(p.arity());
  return a;
}

}  // namespace

struct Grounder::Impl {
  const Problem& problem;
  int numObjects = 0;
  int numPredicates = 0;
  int words = 1;  // 64-bit words per object bitset
  bool oneWord = false;  // one word per bitset and GrounderOptions::oneWordPaths: Walk applies
  std::vector<CompiledAction> actions;
  std::vector<std::uint64_t> typeBits;  // per type, `words` each

  detail::StateIndex index;  // of the state being grounded

  // applicableAfter's scratch.
  struct Effect {
    Atom atom;
    bool add;
    bool operator<(const Effect& o) const {
      return atom < o.atom || (atom == o.atom && !add && o.add);
    }
  };
  std::vector<Effect> effects;
  std::vector<Atom> removed, added;

  // Per-action scratch.
  std::vector<std::uint64_t> cand;  // kMaxParameters bitsets
  std::vector<std::uint64_t> tmp;   // one bitset
  std::vector<Step> steps;
  std::vector<const CompiledLiteral*> checks;
  std::vector<std::uint8_t> usedJoin, usedMulti;  // per literal: already a step or a check
  std::vector<std::uint32_t> joinBase;            // per join literal (prepareEstimates)
  std::vector<std::array<std::uint32_t, kMaxArity>> joinAvg;
  std::array<std::uint32_t, kMaxParameters> varCount{};
  std::array<ObjectId, kMaxParameters> bind{};
  int numSteps = 0;
  const CompiledAction* current = nullptr;
  std::uint16_t currentIndex = 0;
  std::vector<GroundAction>* out = nullptr;

  Impl(const Problem& p, GrounderOptions options)
      : problem(p),
        numObjects(p.numObjects()),
        numPredicates(static_cast<int>(p.domain().predicates().size())),
        index(arities(p.domain()), numObjects) {
    const Domain& d = p.domain();
    words = index.words();
    oneWord = words == 1 && options.oneWordPaths;
    typeBits.assign(d.types().size() * words, 0);
    for (size_t t = 0; t < d.types().size(); ++t) {
      for (ObjectId o : p.objectsOfType(static_cast<TypeId>(t))) {
        typeBits[t * words + o / 64] |= std::uint64_t{1} << (o % 64);
      }
    }
    size_t maxSteps = 0, maxChecks = 0, maxJoin = 0, maxMulti = 0;
    for (const Action& a : d.actions()) {
      CompiledAction c;
      c.numParameters = a.numParameters();
      std::copy(a.parameterTypes.begin(), a.parameterTypes.end(), c.types.begin());
      for (int v = 0; v < c.numParameters; ++v) {
        c.never = c.never || p.objectsOfType(c.types[v]).empty();  // e.g. no cup in the scene
      }
      for (const Literal& l : a.precondition) {
        CompiledLiteral cl = compile(d, l);
        if (cl.equality && cl.var[0] >= 0 && cl.var[0] == cl.var[1]) {
          if (cl.negated) c.never = true;  // (not (= ?x ?x)); (= ?x ?x) is always true
          continue;
        }
        if (cl.varMask == 0) {
          if (cl.equality) {
            if ((cl.constant[0] == cl.constant[1]) == cl.negated) c.never = true;
          } else {
            c.ground.push_back(cl);
          }
        } else if (cl.singleVar >= 0) {
          c.unary.push_back(cl);
        } else if (!cl.negated && !cl.equality) {
          c.join.push_back(cl);
        } else {
          c.multi.push_back(cl);
        }
      }
      maxSteps = std::max(maxSteps, c.join.size() + c.numParameters);
      maxChecks = std::max(maxChecks, c.join.size() + c.multi.size());
      maxJoin = std::max(maxJoin, c.join.size());
      maxMulti = std::max(maxMulti, c.multi.size());
      actions.push_back(std::move(c));
    }
    cand.assign(static_cast<size_t>(kMaxParameters) * words, 0);
    tmp.assign(words, 0);
    steps.resize(maxSteps + 1);
    checks.resize(maxChecks + 1);
    usedJoin.resize(maxJoin + 1);
    joinBase.resize(maxJoin + 1);
    joinAvg.resize(maxJoin + 1);
    usedMulti.resize(maxMulti + 1);
  }

  // --- per action ---------------------------------------------------------------------------

  std::uint64_t* candidates(int v) { return cand.data() + static_cast<size_t>(v) * words; }

  static bool test(const std::uint64_t* bits, ObjectId o) {
    return (bits[o / 64] >> (o % 64)) & 1u;
  }

  ObjectId value(const CompiledLiteral& l, int i) const {
    return l.var[i] >= 0 ? bind[l.var[i]] : l.constant[i];
  }

  Atom instantiate(const CompiledLiteral& l) const {
    std::array<ObjectId, kMaxArity> args{};
    for (int i = 0; i < l.arity; ++i) args[i] = value(l, i);
    return Atom::make(l.predicate, std::span<const ObjectId>(args.data(), l.arity));
  }

  // Whether atom `a` of the literal's predicate matches it, every parameter bound, a kAny
  // position taking any object of its type.
  bool matchesBound(const CompiledLiteral& l, Atom a) const {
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
  bool anyHolds(const CompiledLiteral& l) {
    detail::StateIndex::Range r = index.all(l.predicate);
    for (int i = 0; i < l.arity && r.size() > 0; ++i) {
      if (l.var[i] == kAny) continue;
      const detail::StateIndex::Range b = index.lookup(l.predicate, i, value(l, i));
      if (b.size() < r.size()) r = b;
    }
    return index.any(r, [&](Atom a) { return matchesBound(l, a); });
  }

  bool satisfied(const CompiledLiteral& l) {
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
  const std::uint64_t* unarySet(const CompiledLiteral& l) {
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
  bool filter(const CompiledAction& a) {
    for (const CompiledLiteral& l : a.ground) {
      if (!satisfied(l)) return false;
    }
    for (int v = 0; v < a.numParameters; ++v) {
      const std::uint64_t* t = typeBits.data() + static_cast<size_t>(a.types[v]) * words;
      std::uint64_t* c = candidates(v);
      for (int w = 0; w < words; ++w) c[w] = t[w];  // mostly one word: no memmove call
    }
    for (const CompiledLiteral& l : a.unary) {
      std::uint64_t* c = candidates(l.singleVar);
      if (l.equality) {
        const ObjectId k = l.var[0] >= 0 ? l.constant[1] : l.constant[0];
        const bool had = test(c, k);
        if (!l.negated) {
          if (!had) return false;
          std::fill(c, c + words, 0);
          c[k / 64] |= std::uint64_t{1} << (k % 64);
        } else {
          c[k / 64] &= ~(std::uint64_t{1} << (k % 64));
        }
        continue;
      }
      const std::uint64_t* s = unarySet(l);
      std::uint64_t any = 0;
      if (l.negated) {
        for (int w = 0; w < words; ++w) any |= c[w] &= ~s[w];
      } else {
        for (int w = 0; w < words; ++w) any |= c[w] &= s[w];
      }
      if (!any) return false;  // no value left: nothing applies (the rest cannot add one)
    }
    for (const CompiledLiteral& l : a.join) {
      for (int i = 0; i < l.arity; ++i) {
        if (l.var[i] < 0) continue;
        const std::uint64_t* s = index.projection(l.predicate, i);
        std::uint64_t* c = candidates(l.var[i]);
        for (int w = 0; w < words; ++w) c[w] &= s[w];
      }
    }
    for (int v = 0; v < a.numParameters; ++v) {
      const std::uint64_t* c = candidates(v);
      bool any = false;
      for (int w = 0; w < words && !any; ++w) any = c[w] != 0;
      if (!any) return false;
    }
    return true;
  }

  std::uint32_t popcount(int v) {
    const std::uint64_t* c = candidates(v);
    std::uint32_t n = 0;
    for (int w = 0; w < words; ++w) n += static_cast<std::uint32_t>(std::popcount(c[w]));
    return n;
  }

  // The inputs of the cost estimates, once per action and state (the greedy loop below only
  // compares them): per join literal the atoms of its predicate or of a constant's bucket, and
  // per variable position the average bucket once that variable is bound; per parameter the
  // number of candidates.
  void prepareEstimates(const CompiledAction& a) {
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
    for (int v = 0; v < a.numParameters; ++v) varCount[v] = popcount(v);
  }

  // Expected matches of join literal j given the bound parameters: the smallest (average)
  // bucket over its bound positions, or all atoms of its predicate.
  std::uint32_t estimate(const CompiledAction& a, size_t j, std::uint16_t bound) const {
    const CompiledLiteral& l = a.join[j];
    std::uint32_t best = joinBase[j];
    for (int i = 0; i < l.arity; ++i) {
      if (l.var[i] >= 0 && (bound >> l.var[i] & 1u)) best = std::min(best, joinAvg[j][i]);
    }
    return best;
  }

  // Step 3: a greedy order, cheapest step first, with each check placed after the step that
  // binds its last variable.
  void plan(const CompiledAction& a) {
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
      Step& s = steps[numSteps++];
      if (bestJoin >= 0) {
        const CompiledLiteral& l = a.join[bestJoin];
        usedJoin[bestJoin] = 1;
        s.literal = &l;
        s.var = -1;
        std::uint16_t local = bound;
        for (int i = 0; i < l.arity; ++i) {
          if (l.var[i] < 0 || (bound >> l.var[i] & 1u)) {
            s.role[i] = Role::Bound;
          } else if (local >> l.var[i] & 1u) {
            s.role[i] = Role::Repeat;
          } else {
            s.role[i] = Role::Free;
            local |= static_cast<std::uint16_t>(1u << l.var[i]);
          }
        }
        bound = local;
        s.walk = Walk::General;
        if (oneWord && l.arity == 2 && index.isBinary(l.predicate)) {
          if (s.role[0] == Role::Free && s.role[1] == Role::Free) {
            s.walk = Walk::NoneBound;
          } else if (s.role[0] != s.role[1] && s.role[0] != Role::Repeat &&
                     s.role[1] != Role::Repeat) {
            s.walk = Walk::OneBound;
            s.boundPos = s.role[0] == Role::Bound ? 0 : 1;
          }
        }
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

  bool passes(const Step& s) {
    for (std::uint32_t c = s.checkBegin; c < s.checkEnd; ++c) {
      if (!satisfied(*checks[c])) return false;
    }
    return true;
  }

  void emit() {
    GroundAction g;
    g.action = currentIndex;
    std::copy_n(bind.begin(), current->numParameters, g.args.begin());
    out->push_back(g);
  }

  // Binds the free positions of `s.literal` from atom `a`; false if it does not match.
  bool match(const Step& s, Atom a) {
    const CompiledLiteral& l = *s.literal;
    for (int i = 0; i < l.arity; ++i) {
      const ObjectId v = a.arg(i);
      switch (s.role[i]) {
        case Role::Bound:
          if (v != value(l, i)) return false;
          break;
        case Role::Free:
          if (!test(candidates(l.var[i]), v)) return false;
          bind[l.var[i]] = v;
          break;
        case Role::Repeat:
          if (v != bind[l.var[i]]) return false;
          break;
      }
    }
    return true;
  }

  void descend(int depth) {
    if (depth == numSteps) {
      emit();
      return;
    }
    const Step& s = steps[depth];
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
    if (s.walk == Walk::OneBound) {
      const int b = s.boundPos;
      const int fv = l.var[1 - b];
      std::uint64_t bits = index.row(l.predicate, b, value(l, b))[0] & candidates(fv)[0];
      for (; bits; bits &= bits - 1) {
        bind[fv] = static_cast<ObjectId>(std::countr_zero(bits));
        if (passes(s)) descend(depth + 1);
      }
      return;
    }
    if (s.walk == Walk::NoneBound) {
      const int v0 = l.var[0], v1 = l.var[1];
      const std::uint64_t c1 = candidates(v1)[0];
      for (std::uint64_t xs = index.projection(l.predicate, 0)[0] & candidates(v0)[0]; xs;
           xs &= xs - 1) {
        const ObjectId x = static_cast<ObjectId>(std::countr_zero(xs));
        bind[v0] = x;
        for (std::uint64_t ys = index.row(l.predicate, 0, x)[0] & c1; ys; ys &= ys - 1) {
          bind[v1] = static_cast<ObjectId>(std::countr_zero(ys));
          if (passes(s)) descend(depth + 1);
        }
      }
      return;
    }
    // Match against the smallest bucket of a bound position, or all atoms of the predicate.
    detail::StateIndex::Range r = index.all(l.predicate);
    for (int i = 0; i < l.arity && r.size() > 0; ++i) {
      if (s.role[i] != Role::Bound) continue;
      const detail::StateIndex::Range b = index.lookup(l.predicate, i, value(l, i));
      if (b.size() < r.size()) r = b;
    }
    index.any(r, [&](Atom a) {
      if (match(s, a) && passes(s)) descend(depth + 1);
      return false;
    });
  }

  void ground(std::uint16_t schema, std::vector<GroundAction>& o) {
    const CompiledAction& a = actions[schema];
    if (a.never || !filter(a)) return;
    current = &a;
    currentIndex = schema;
    out = &o;
    plan(a);
    if (numSteps == 0) {  // no parameters: the ground literals were all there was to test
      emit();
      return;
    }
    descend(0);
  }
};

Grounder::Grounder(const Problem& problem, GrounderOptions options)
    : impl_(std::make_unique<Impl>(problem, options)) {}
Grounder::~Grounder() = default;
Grounder::Grounder(Grounder&&) noexcept = default;
Grounder& Grounder::operator=(Grounder&&) noexcept = default;

const Problem& Grounder::problem() const { return impl_->problem; }

void Grounder::applicable(const State& state, std::vector<GroundAction>& out) {
  out.clear();
  impl_->index.reset(state);
  for (size_t a = 0; a < impl_->actions.size(); ++a) {
    impl_->ground(static_cast<std::uint16_t>(a), out);
  }
}

void Grounder::applicableAfter(const State& next, const GroundAction& applied,
                               std::vector<GroundAction>& out) {
  Impl& im = *impl_;
#ifndef NDEBUG
  {
    const State prev(std::vector<Atom>(im.index.atoms().begin(), im.index.atoms().end()));
    assert(apply(im.problem, applied, prev) == next &&
           "applicableAfter: next is not the successor of the last grounded state");
  }
#endif
  // The effects as (atom, add) keys, deletes before adds of the same atom (PDDL: an atom both
  // deleted and added holds afterwards), then per distinct atom whether it changed.
  const Action& act = im.problem.domain().actions()[applied.action];
  const size_t n = act.addEffects.size() + act.deleteEffects.size();
  im.effects.resize(n);
  Impl::Effect* e = im.effects.data();
  auto key = [&](const AtomPattern& p) {
    std::array<ObjectId, kMaxArity> args{};
    for (int i = 0; i < p.arity; ++i) {
      const Term& t = p.args[i];
      args[i] = t.isVariable() ? applied.args[t.index] : static_cast<ObjectId>(t.index);
    }
    return Atom::make(p.predicate, std::span<const ObjectId>(args.data(), p.arity));
  };
  size_t k = 0;
  for (const AtomPattern& p : act.deleteEffects) e[k++] = {key(p), false};
  for (const AtomPattern& p : act.addEffects) e[k++] = {key(p), true};
  for (size_t i = 1; i < n; ++i) {  // a handful: insertion sort
    const Impl::Effect c = e[i];
    size_t j = i;
    for (; j > 0 && c < e[j - 1]; --j) e[j] = e[j - 1];
    e[j] = c;
  }
  im.removed.clear();
  im.added.clear();
  for (size_t i = 0; i < n;) {
    size_t j = i + 1;
    while (j < n && e[j].atom == e[i].atom) ++j;
    const bool after = e[j - 1].add;  // the last of the group: an add if there is one
    if (im.index.holds(e[i].atom) != after) (after ? im.added : im.removed).push_back(e[i].atom);
    i = j;
  }
  im.index.update(next, im.removed, im.added);
  out.clear();
  for (size_t a = 0; a < im.actions.size(); ++a) im.ground(static_cast<std::uint16_t>(a), out);
}

std::vector<GroundAction> ground(const Problem& problem, const State& state) {
  std::vector<GroundAction> out;
  Grounder(problem).applicable(state, out);
  return out;
}

}  // namespace lgp::logic
