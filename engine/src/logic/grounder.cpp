#include "lgp/logic/grounder.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <limits>
#include <stdexcept>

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

// A literal over two parameters that the bit join applies as a mask on the later one's
// candidates: (p ?x ?y) and (not (p ?x ?y)) for a bit relation p, with the row of the value of
// the earlier one; (= ?x ?y) and (not (= ?x ?y)) with its bit.
struct BitLiteral {
  enum class Kind : std::uint8_t { Holds, NotHolds, Equal, NotEqual };
  PredicateId predicate = 0;         // Holds, NotHolds
  std::array<std::int8_t, 2> var{};  // the parameters at positions 0 and 1
  Kind kind = Kind::Holds;
};

// A BitLiteral placed at the level of its later parameter.
struct BitMask {
  const std::uint64_t* rows = nullptr;  // Holds, NotHolds: the relation's rows, `words` each
  std::int8_t other = 0;                // the parameter bound at an earlier level
};

// One level of an order: a parameter, its masks and the literals tested once it is bound.
struct BitLevel {
  std::int8_t var = 0;
  // Into BitOrder::masks, by kind: Holds from maskBegin, then NotHolds from notHolds, Equal from
  // equal, NotEqual from notEqual up to maskEnd.
  std::uint8_t maskBegin = 0, notHolds = 0, equal = 0, notEqual = 0, maskEnd = 0;
  std::uint8_t checkBegin = 0, checkEnd = 0;  // into BitOrder::checks
};

// The levels of one component, starting from one of its parameters.
struct BitOrder {
  std::vector<BitLevel> levels;
  std::vector<BitMask> masks;
  std::vector<std::uint8_t> checks;  // indices into CompiledAction::multi
};

// Parameters that share no literal, directly or through others, are independent: the
// applicable actions are the product of the components' bindings.
struct BitComponent {
  std::vector<std::int8_t> vars;  // ascending
  std::vector<BitOrder> orders;   // per entry of vars: the order that starts there
  std::uint8_t levelBase = 0;     // where its levels start among the schema's (scratch rows)
  // Components of different schemas with the same literals over the same types (up to the
  // parameters' names) have the same bindings in every state, e.g. (?p ?from) of both
  // place-pillar-on-* actions: they share a class, counted once per state.
  std::uint32_t shared = 0;  // index into Grounder::Impl::classes
};

// One step of filter(), compiled against the state index: the bitsets of projections of bit
// relations and of types never move, so most steps are an AND with a fixed pointer.
struct FilterOp {
  enum class Kind : std::uint8_t {
    And,         // candidates &= bits (a positive projection, or a join literal's)
    AndNot,      // candidates &= ~bits (a negated projection)
    Unary,       // a one-variable literal evaluated per state (constants, lazy, narrow types)
    Projection,  // candidates &= a lazy predicate's projection on `pos`, built per state
  };
  Kind kind = Kind::And;
  std::int8_t var = 0;
  bool checkEmpty = false;              // an empty set ends the schema here (one-variable literals)
  std::uint8_t pos = 0;                 // Projection
  const std::uint64_t* bits = nullptr;  // And, AndNot
  const CompiledLiteral* literal = nullptr;  // Unary, Projection
};

struct CompiledAction {
  int numParameters = 0;
  std::array<TypeId, kMaxParameters> types{};
  bool never = false;                   // e.g. (not (= ?x ?x)), or a parameter type without objects
  std::vector<CompiledLiteral> ground;  // no variables: one test per state
  std::vector<CompiledLiteral> unary;   // one variable: exact candidate filters
  std::vector<CompiledLiteral> join;    // positive atoms over >= 2 variables
  std::vector<CompiledLiteral> multi;   // negative atoms, (in)equalities over >= 2 variables

  std::array<const std::uint64_t*, kMaxParameters> typeBits{};  // per parameter
  std::vector<FilterOp> filter;                                 // steps 1-2, after compileFilter()

  // The bit join (GrounderOptions::bitJoins), when every join literal is a bit relation.
  bool bitJoin = false;
  std::vector<BitComponent> components;
};

enum class Role : std::uint8_t { Bound, Free, Repeat };

// One level of the backtracking: match a join literal, or enumerate one parameter.
struct Step {
  const CompiledLiteral* literal = nullptr;  // null: enumerate `var`
  int var = -1;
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
  std::vector<CompiledAction> actions;
  std::vector<std::uint64_t> typeBits;  // per type, `words` each

  detail::StateIndex index;  // of the state being grounded

  // advance()'s scratch: the action's add effects, what leaves and what comes.
  std::vector<Atom> adds, removed, added;

  // Per-action scratch.
  std::vector<std::uint64_t> cand;  // per schema kMaxParameters bitsets (plans keep theirs)
  size_t candBase = 0;              // the current schema's
  std::vector<std::uint64_t> tmp;   // one bitset
  std::vector<Step> steps;
  std::vector<const CompiledLiteral*> checks;
  std::vector<std::uint8_t> usedJoin, usedMulti;  // per literal: already a step or a check
  std::vector<std::uint32_t> joinBase;            // per join literal (prepareEstimates)
  std::vector<std::array<std::uint32_t, kMaxArity>> joinAvg;
  std::array<std::uint32_t, kMaxParameters> varCount{};
  std::array<ObjectId, kMaxParameters> bind{};
  int numSteps = 0;
  // Per schema, the state's choice of orders and the counts (count() prepares every schema,
  // at() reads the one it needs).
  struct Plan {
    std::array<const BitOrder*, kMaxParameters> order{};  // per component
    std::array<std::uint64_t, kMaxParameters> componentCount{};
    std::uint64_t count = 0;            // applicable actions of the schema
    std::vector<GroundAction> general;  // count() of a schema without a bit join: the list
  };
  std::vector<Plan> plans;  // per schema
  struct ComponentClass {
    std::uint64_t count = 0;
    std::uint32_t stamp = 0;           // count is for the state counted at this stamp
    std::vector<std::uint64_t> below;  // countBits' record of the top level (numObjects)
  };
  std::vector<ComponentClass> classes;
  std::uint32_t countStamp = 0;                        // per countAll()
  std::array<std::uint64_t, kMaxParameters> digits{};  // at(): per component
  std::vector<std::uint64_t> levelBits;                // per level: `words` words of values to try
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
    tmp.assign(words, 0);
    steps.resize(maxSteps + 1);
    checks.resize(maxChecks + 1);
    usedJoin.resize(maxJoin + 1);
    joinBase.resize(maxJoin + 1);
    joinAvg.resize(maxJoin + 1);
    usedMulti.resize(maxMulti + 1);
    for (CompiledAction& c : actions) compileFilter(c);  // typeBits is complete
    if (options.bitJoins) {
      for (CompiledAction& c : actions) compileBitJoin(c);
      shareComponents();
    }
    plans.resize(actions.size());
    cand.assign(actions.size() * kMaxParameters * words, 0);
    levelBits.assign(static_cast<size_t>(kMaxParameters) * words, 0);
  }

  // filter()'s steps for `c`: pointers into typeBits and into the projections of the bit
  // relations, which stay where they are; per state only lazy predicates and literals with a
  // constant or a narrowed existential are evaluated. (The literals live in `c`'s vectors,
  // which never change after construction.)
  void compileFilter(CompiledAction& c) {
    for (int v = 0; v < c.numParameters; ++v) {
      c.typeBits[v] = typeBits.data() + static_cast<size_t>(c.types[v]) * words;
    }
    for (const CompiledLiteral& l : c.unary) {
      FilterOp op;
      op.var = static_cast<std::int8_t>(l.singleVar);
      op.checkEmpty = true;
      op.literal = &l;
      op.kind = FilterOp::Kind::Unary;
      int pos = -1, n = 0;
      bool constant = false;
      for (int i = 0; i < l.arity; ++i) {
        if (l.var[i] >= 0) {
          pos = pos < 0 ? i : pos;
          ++n;
        } else if (l.var[i] == kConstant) {
          constant = true;
        }
      }
      if (!l.equality && n == 1 && !constant && !l.anyRestricted &&
          index.stableProjection(l.predicate)) {
        op.kind = l.negated ? FilterOp::Kind::AndNot : FilterOp::Kind::And;
        op.bits = index.projection(l.predicate, pos);
      }
      c.filter.push_back(op);
    }
    for (const CompiledLiteral& l : c.join) {
      for (int i = 0; i < l.arity; ++i) {
        if (l.var[i] < 0) continue;
        FilterOp op;
        op.var = l.var[i];
        op.pos = static_cast<std::uint8_t>(i);
        op.literal = &l;
        if (index.stableProjection(l.predicate)) {
          op.kind = FilterOp::Kind::And;
          op.bits = index.projection(l.predicate, i);
        } else {
          op.kind = FilterOp::Kind::Projection;
        }
        c.filter.push_back(op);
      }
    }
  }

  // Whether `c` can take the bit join: every join literal a bit relation (binary, not lazy).
  // Its join and multi literals over two parameters become masks; any other multi literal
  // (a negated atom of higher arity, a negated existential) a test once its parameters are bound.
  // Per component and first parameter, the order of the rest is fixed here: always a parameter
  // with a positive literal to a bound one (its row is selective) if there is one, else one with
  // any literal to a bound one, the lowest first; so per state only the first is chosen.
  void compileBitJoin(CompiledAction& c) {
    for (const CompiledLiteral& l : c.join) {
      if (l.arity != 2 || !index.isBinary(l.predicate)) return;
    }
    std::vector<BitLiteral> lits;
    std::vector<std::uint8_t> checks;
    auto add = [&](const CompiledLiteral& l, BitLiteral::Kind kind) {
      BitLiteral b;
      b.predicate = l.predicate;
      b.var = {l.var[0], l.var[1]};
      b.kind = kind;
      lits.push_back(b);
    };
    for (const CompiledLiteral& l : c.join) add(l, BitLiteral::Kind::Holds);
    for (size_t i = 0; i < c.multi.size(); ++i) {
      const CompiledLiteral& l = c.multi[i];
      if (l.equality) {  // over two parameters: constants made it unary or ground
        add(l, l.negated ? BitLiteral::Kind::NotEqual : BitLiteral::Kind::Equal);
      } else if (l.arity == 2 && !l.hasAny && index.isBinary(l.predicate) && l.var[0] >= 0 &&
                 l.var[1] >= 0) {
        add(l, BitLiteral::Kind::NotHolds);
      } else {
        checks.push_back(static_cast<std::uint8_t>(i));
      }
    }
    c.bitJoin = true;
    const int n = c.numParameters;
    std::array<std::uint16_t, kMaxParameters> holds{}, linked{};
    for (const BitLiteral& b : lits) {
      const auto m = static_cast<std::uint16_t>(1u << b.var[0] | 1u << b.var[1]);
      for (int k = 0; k < 2; ++k) {
        linked[b.var[k]] |= m;
        if (b.kind == BitLiteral::Kind::Holds) holds[b.var[k]] |= m;
      }
    }
    for (std::uint8_t i : checks) {
      const std::uint16_t m = c.multi[i].varMask;
      for (int v = 0; v < n; ++v) {
        if (m >> v & 1u) linked[v] |= m;
      }
    }
    auto reach = [&](std::uint16_t from, const std::array<std::uint16_t, kMaxParameters>& adj) {
      std::uint16_t r = 0;
      for (std::uint16_t m = from; m; m &= m - 1) r |= adj[std::countr_zero(m)];
      return r;
    };
    std::uint16_t seen = 0;
    std::uint8_t levelBase = 0;
    for (int v = 0; v < n; ++v) {
      if (seen >> v & 1u) continue;
      std::uint16_t comp = static_cast<std::uint16_t>(1u << v);
      for (std::uint16_t grow = comp; grow;) {
        const std::uint16_t next = reach(grow, linked);
        grow = next & ~comp;
        comp |= next;
      }
      seen |= comp;
      BitComponent bc;
      bc.levelBase = levelBase;
      levelBase = static_cast<std::uint8_t>(levelBase + std::popcount(comp));
      for (std::uint16_t m = comp; m; m &= m - 1) {
        bc.vars.push_back(static_cast<std::int8_t>(std::countr_zero(m)));
      }
      for (const std::int8_t first : bc.vars) {
        BitOrder o;
        std::array<int, kMaxParameters> levelOf{};
        std::uint16_t bound = 0;
        for (int var = first; var >= 0;) {
          levelOf[var] = static_cast<int>(o.levels.size());
          BitLevel L;
          L.var = static_cast<std::int8_t>(var);
          o.levels.push_back(L);
          bound |= static_cast<std::uint16_t>(1u << var);
          const std::uint16_t rest = comp & ~bound;
          std::uint16_t pool = rest & reach(bound, holds);
          if (!pool) pool = rest & reach(bound, linked);
          if (!pool) pool = rest;
          var = pool ? std::countr_zero(pool) : -1;
        }
        for (size_t k = 0; k < o.levels.size(); ++k) {
          BitLevel& L = o.levels[k];
          L.maskBegin = static_cast<std::uint8_t>(o.masks.size());
          for (const BitLiteral::Kind kind :
               {BitLiteral::Kind::Holds, BitLiteral::Kind::NotHolds, BitLiteral::Kind::Equal,
                BitLiteral::Kind::NotEqual}) {
            const auto at = static_cast<std::uint8_t>(o.masks.size());
            if (kind == BitLiteral::Kind::NotHolds) L.notHolds = at;
            if (kind == BitLiteral::Kind::Equal) L.equal = at;
            if (kind == BitLiteral::Kind::NotEqual) L.notEqual = at;
            for (const BitLiteral& b : lits) {
              if (b.kind != kind || !(comp >> b.var[0] & 1u)) continue;
              const int l0 = levelOf[b.var[0]], l1 = levelOf[b.var[1]];
              if (static_cast<size_t>(std::max(l0, l1)) != k) continue;
              BitMask m;
              const int otherPos = l0 < l1 ? 0 : 1;
              m.other = b.var[otherPos];
              if (kind == BitLiteral::Kind::Holds || kind == BitLiteral::Kind::NotHolds) {
                m.rows = index.row(b.predicate, otherPos, 0);
              }
              o.masks.push_back(m);
            }
          }
          L.maskEnd = static_cast<std::uint8_t>(o.masks.size());
          L.checkBegin = static_cast<std::uint8_t>(o.checks.size());
          for (std::uint8_t i : checks) {
            const std::uint16_t vm = c.multi[i].varMask;
            if (!(vm & comp)) continue;
            int last = 0;
            for (std::uint16_t m = vm; m; m &= m - 1) {
              last = std::max(last, levelOf[std::countr_zero(m)]);
            }
            if (static_cast<size_t>(last) == k) o.checks.push_back(i);
          }
          L.checkEnd = static_cast<std::uint8_t>(o.checks.size());
        }
        bc.orders.push_back(std::move(o));
      }
      c.components.push_back(std::move(bc));
    }
  }

  // A key for a component: everything that determines its bindings in a state, with its
  // parameters renumbered 0.. in ascending order. Projections compare by their (fixed) bits.
  std::vector<std::uint64_t> componentKey(const CompiledAction& c, const BitComponent& bc) const {
    std::array<int, kMaxParameters> local{};
    local.fill(-1);
    for (size_t i = 0; i < bc.vars.size(); ++i) local[bc.vars[i]] = static_cast<int>(i);
    std::vector<std::uint64_t> key;
    auto literal = [&](const CompiledLiteral& l) {
      key.push_back(std::uint64_t{l.predicate} << 32 | std::uint64_t{l.arity} << 8 |
                    std::uint64_t{l.negated} << 1 | std::uint64_t{l.equality});
      for (int i = 0; i < l.arity; ++i) {
        const std::int8_t v = l.var[i];
        key.push_back(v >= 0           ? std::uint64_t(local[v])
                      : v == kConstant ? (1ull << 40) | l.constant[i]
                                       : (2ull << 40) | l.anyType[i]);
      }
    };
    key.push_back(bc.vars.size());
    for (const std::int8_t v : bc.vars) key.push_back(c.types[v]);
    for (const FilterOp& op : c.filter) {
      if (local[op.var] < 0) continue;
      key.push_back(0xF0 | static_cast<std::uint64_t>(op.kind));
      key.push_back(static_cast<std::uint64_t>(local[op.var]) << 8 | op.pos);
      key.push_back(reinterpret_cast<std::uintptr_t>(op.bits));
      if (op.literal && !op.bits) literal(*op.literal);
    }
    // The join and multi literals are all over the component's parameters or none of them.
    for (const CompiledLiteral& l : c.join) {
      if (l.var[0] >= 0 && local[l.var[0]] >= 0) literal(l);
    }
    for (const CompiledLiteral& l : c.multi) {
      if (local[std::countr_zero(l.varMask)] >= 0) literal(l);
    }
    return key;
  }

  void shareComponents() {
    std::vector<std::vector<std::uint64_t>> keys;
    for (CompiledAction& c : actions) {
      if (!c.bitJoin) continue;
      for (BitComponent& bc : c.components) {
        std::vector<std::uint64_t> key = componentKey(c, bc);
        const auto it = std::find(keys.begin(), keys.end(), key);
        bc.shared = static_cast<std::uint32_t>(it - keys.begin());
        if (it == keys.end()) keys.push_back(std::move(key));
      }
    }
    classes.assign(keys.size(), ComponentClass{});
    for (ComponentClass& k : classes) k.below.assign(static_cast<size_t>(numObjects) + 1, 0);
  }

  // --- per action ---------------------------------------------------------------------------

  // Bitset loops run over nw<W>() words: W = 1 (at most 64 objects) unrolls them, W = 0 reads
  // `words`.
  template <int W>
  int nw() const {
    return W > 0 ? W : words;
  }
  template <int W = 0>
  std::uint64_t* candidates(int v) {
    return cand.data() + candBase + static_cast<size_t>(v) * nw<W>();
  }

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
  template <int W>
  bool filter(const CompiledAction& a) {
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
        case FilterOp::Kind::And:
          for (int w = 0; w < nw<W>(); ++w) any |= c[w] &= op.bits[w];
          break;
        case FilterOp::Kind::AndNot:
          for (int w = 0; w < nw<W>(); ++w) any |= c[w] &= ~op.bits[w];
          break;
        case FilterOp::Kind::Projection: {
          const std::uint64_t* s = index.projection(op.literal->predicate, op.pos);
          for (int w = 0; w < nw<W>(); ++w) any |= c[w] &= s[w];
          break;
        }
        case FilterOp::Kind::Unary: {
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

  template <int W>
  std::uint32_t popcount(int v) {
    const std::uint64_t* c = candidates<W>(v);
    std::uint32_t n = 0;
    for (int w = 0; w < nw<W>(); ++w) n += static_cast<std::uint32_t>(detail::popcount64(c[w]));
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
    for (int v = 0; v < a.numParameters; ++v) varCount[v] = popcount<0>(v);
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

  // --- the bit join ----------------------------------------------------------------------------
  //
  // Variable at a time, as a worst-case optimal join over bitsets: each level binds one
  // parameter to the bits of its candidates masked by the rows of its literals with parameters
  // bound above it. Per component and state, the order that starts at the parameter with the
  // fewest candidates (after filter()); the rest of it was fixed by compileBitJoin. Components
  // follow each other, so a walk over all of them lists the product of their bindings in
  // lexicographic order: count() multiplies the components' counts and at() finds the k-th
  // binding by mixed-radix digits, without listing the others.

  template <int W>
  void chooseOrders(const CompiledAction& a, Plan& p) {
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
  [[gnu::always_inline]] inline const std::uint64_t* levelValues(const BitOrder& o, size_t k,
                                                                 int base) {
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

  bool passes(const BitOrder& o, const BitLevel& L) {
    for (std::uint8_t c = L.checkBegin; c < L.checkEnd; ++c) {
      if (!satisfied(current->multi[o.checks[c]])) return false;
    }
    return true;
  }

  template <int W>
  std::uint64_t bitCountN(const std::uint64_t* m) const {
    std::uint64_t n = 0;
    for (int w = 0; w < nw<W>(); ++w) n += static_cast<std::uint64_t>(detail::popcount64(m[w]));
    return n;
  }

  // Every binding of component c's levels k.. and of the components after it, emitted in order.
  template <int W>
  void descendBits(const Plan& p, size_t c, size_t k) {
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

  // The bindings of levels k.. of order `o` (the rest of one component).
  template <int W>
  // `record` (the top level only): the count below each value that passes, in order.
  std::uint64_t countBits(const BitOrder& o, size_t k, int base, std::uint64_t* record = nullptr) {
    const std::uint64_t* m = levelValues<W>(o, k, base);
    if (!m) return 0;
    const BitLevel& L = o.levels[k];
    const size_t size = o.levels.size();
    if (k + 1 == size && L.checkBegin == L.checkEnd) return bitCountN<W>(m);  // nothing to record
    // The next level the last and without tests: its count is a popcount per value here.
    const bool nextIsPopcount =
        k + 2 == size && o.levels[k + 1].checkBegin == o.levels[k + 1].checkEnd;
    std::uint64_t n = 0;
    for (int w = 0; w < nw<W>(); ++w) {
      for (std::uint64_t bits = m[w]; bits; bits &= bits - 1) {
        bind[L.var] = static_cast<ObjectId>(w * 64 + std::countr_zero(bits));
        if (!passes(o, L)) continue;
        std::uint64_t below = 1;
        if (k + 1 == size) {
        } else if (nextIsPopcount) {
          const std::uint64_t* next = levelValues<W>(o, k + 1, base);
          below = next ? bitCountN<W>(next) : 0;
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
  // order of descendBits.
  // `recorded` (the top level only): what countBits recorded there.
  template <int W>
  void nthBits(const BitOrder& o, size_t k, int base, std::uint64_t i,
               const std::uint64_t* recorded = nullptr) {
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

  // Selects schema `schema`: its plan and its candidates.
  void select(std::uint16_t schema, std::vector<GroundAction>* o) {
    current = &actions[schema];
    currentIndex = schema;
    candBase = static_cast<size_t>(schema) * kMaxParameters * words;
    out = o;
  }

  // How many actions of `schema` apply; prepares at(schema, i).
  std::uint64_t count(std::uint16_t schema) {
    return words == 1 ? count<1>(schema) : count<0>(schema);
  }
  template <int W>
  std::uint64_t count(std::uint16_t schema) {
    const CompiledAction& a = actions[schema];
    Plan& p = plans[schema];
    p.count = 0;
    select(schema, &p.general);
    if (a.never || !filter<W>(a)) return 0;
    if (!a.bitJoin || a.numParameters == 0) {
      p.general.clear();
      groundGeneral(a);
      return p.count = p.general.size();
    }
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
    return p.count = n;
  }

  // The i-th (i < count(schema)) action of `schema` in the order of ground().
  GroundAction at(std::uint16_t schema, std::uint64_t i) {
    return words == 1 ? at<1>(schema, i) : at<0>(schema, i);
  }
  template <int W>
  GroundAction at(std::uint16_t schema, std::uint64_t i) {
    select(schema, nullptr);
    const Plan& p = plans[schema];
    assert(i < p.count);
    if (!current->bitJoin || current->numParameters == 0) return p.general[i];
    const auto& comps = current->components;
    for (size_t c = comps.size(); c-- > 0;) {  // the last component is the fastest digit
      const std::uint64_t m = p.componentCount[c];
      digits[c] = i % m;
      i /= m;
    }
    for (size_t c = 0; c < comps.size(); ++c) {
      nthBits<W>(*p.order[c], 0, comps[c].levelBase, digits[c],
                 classes[comps[c].shared].below.data());
    }
    GroundAction g;
    g.action = schema;
    std::copy_n(bind.begin(), current->numParameters, g.args.begin());
    return g;
  }

  void ground(std::uint16_t schema, std::vector<GroundAction>& o) {
    if (words == 1) {
      ground<1>(schema, o);
    } else {
      ground<0>(schema, o);
    }
  }
  template <int W>
  void ground(std::uint16_t schema, std::vector<GroundAction>& o) {
    const CompiledAction& a = actions[schema];
    select(schema, &o);
    if (a.never || !filter<W>(a)) return;
    if (a.bitJoin && a.numParameters > 0) {
      chooseOrders<W>(a, plans[schema]);
      descendBits<W>(plans[schema], 0, 0);
      return;
    }
    groundGeneral(a);
  }

  void advance(const GroundAction& applied);
  std::size_t countAll();
  bool counted = false;  // the plans are those of the indexed state (applicableAt is valid)

  // The general join (filter() has passed).
  void groundGeneral(const CompiledAction& a) {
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
