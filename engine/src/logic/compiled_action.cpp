#include "compiled_action.hpp"

#include <algorithm>
#include <bit>

namespace lgp::logic::detail {

CompiledLiteral compileLiteral(const Domain& d, const Literal& l) {
  CompiledLiteral c;
  c.predicate = l.atom.predicate;
  c.arity = l.atom.arity;
  c.negated = l.negated;
  c.equality = l.kind == Literal::Kind::kEquality;
  for (int i = 0; i < c.arity; ++i) {
    const Term& t = l.atom.args[i];
    if (t.kind == Term::Kind::kVariable) {
      c.var[i] = static_cast<std::int8_t>(t.index);
      c.varMask |= static_cast<std::uint16_t>(1u << t.index);
    } else if (t.kind == Term::Kind::kAny) {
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

CompiledAction compileAction(const Problem& problem, const Action& action) {
  const Domain& d = problem.domain();
  CompiledAction c;
  c.numParameters = action.numParameters();
  std::copy(action.parameterTypes.begin(), action.parameterTypes.end(), c.types.begin());
  for (int v = 0; v < c.numParameters; ++v) {
    c.never = c.never || problem.objectsOfType(c.types[v]).empty();  // e.g. no cup in the scene
  }
  for (const Literal& l : action.precondition) {
    CompiledLiteral cl = compileLiteral(d, l);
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
  return c;
}

void compileFilter(CompiledAction& c, const std::vector<std::uint64_t>& typeBits, int words,
                   StateIndex& index) {
  for (int v = 0; v < c.numParameters; ++v) {
    c.typeBits[v] = typeBits.data() + static_cast<size_t>(c.types[v]) * words;
  }
  for (const CompiledLiteral& l : c.unary) {
    FilterOp op;
    op.var = static_cast<std::int8_t>(l.singleVar);
    op.checkEmpty = true;
    op.literal = &l;
    op.kind = FilterOp::Kind::kUnary;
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
      op.kind = l.negated ? FilterOp::Kind::kAndNot : FilterOp::Kind::kAnd;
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
        op.kind = FilterOp::Kind::kAnd;
        op.bits = index.projection(l.predicate, i);
      } else {
        op.kind = FilterOp::Kind::kProjection;
      }
      c.filter.push_back(op);
    }
  }
}

namespace {

using Adjacency = std::array<std::uint16_t, kMaxParameters>;  // per parameter: a bitmask

std::uint16_t reach(std::uint16_t from, const Adjacency& adj) {
  std::uint16_t r = 0;
  for (std::uint16_t m = from; m; m &= m - 1) r |= adj[std::countr_zero(m)];
  return r;
}

// The order of component `comp` that starts at `first`: always a parameter with a positive
// literal to a bound one if there is one, else one with any literal to a bound one, the lowest
// first; each mask at the level of its later parameter, by kind, each test at its last one's.
BitOrder compileOrder(const CompiledAction& c, const StateIndex& index, std::uint16_t comp,
                      int first, const std::vector<BitLiteral>& lits,
                      const std::vector<std::uint8_t>& checks, const Adjacency& holds,
                      const Adjacency& linked) {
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
    for (const BitLiteral::Kind kind : {BitLiteral::Kind::kHolds, BitLiteral::Kind::kNotHolds,
                                        BitLiteral::Kind::kEqual, BitLiteral::Kind::kNotEqual}) {
      const auto at = static_cast<std::uint8_t>(o.masks.size());
      if (kind == BitLiteral::Kind::kNotHolds) L.notHolds = at;
      if (kind == BitLiteral::Kind::kEqual) L.equal = at;
      if (kind == BitLiteral::Kind::kNotEqual) L.notEqual = at;
      for (const BitLiteral& b : lits) {
        if (b.kind != kind || !(comp >> b.var[0] & 1u)) continue;
        const int l0 = levelOf[b.var[0]], l1 = levelOf[b.var[1]];
        if (static_cast<size_t>(std::max(l0, l1)) != k) continue;
        BitMask m;
        const int otherPos = l0 < l1 ? 0 : 1;
        m.other = b.var[otherPos];
        if (kind == BitLiteral::Kind::kHolds || kind == BitLiteral::Kind::kNotHolds) {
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
  return o;
}

}  // namespace

// Whether `c` can take the bit join: every join literal a bit relation (binary, not lazy).
// Its join and multi literals over two parameters become masks; any other multi literal
// (a negated atom of higher arity, a negated existential) a test once its parameters are bound.
// Per component and first parameter, the order of the rest is fixed here (compileOrder), so per
// state only the first is chosen.
void compileBitJoin(CompiledAction& c, const StateIndex& index) {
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
  for (const CompiledLiteral& l : c.join) add(l, BitLiteral::Kind::kHolds);
  for (size_t i = 0; i < c.multi.size(); ++i) {
    const CompiledLiteral& l = c.multi[i];
    if (l.equality) {  // over two parameters: constants made it unary or ground
      add(l, l.negated ? BitLiteral::Kind::kNotEqual : BitLiteral::Kind::kEqual);
    } else if (l.arity == 2 && !l.hasAny && index.isBinary(l.predicate) && l.var[0] >= 0 &&
               l.var[1] >= 0) {
      add(l, BitLiteral::Kind::kNotHolds);
    } else {
      checks.push_back(static_cast<std::uint8_t>(i));
    }
  }
  c.bitJoin = true;
  const int n = c.numParameters;
  Adjacency holds{}, linked{};
  for (const BitLiteral& b : lits) {
    const auto m = static_cast<std::uint16_t>(1u << b.var[0] | 1u << b.var[1]);
    for (int k = 0; k < 2; ++k) {
      linked[b.var[k]] |= m;
      if (b.kind == BitLiteral::Kind::kHolds) holds[b.var[k]] |= m;
    }
  }
  for (std::uint8_t i : checks) {
    const std::uint16_t m = c.multi[i].varMask;
    for (int v = 0; v < n; ++v) {
      if (m >> v & 1u) linked[v] |= m;
    }
  }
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
      bc.orders.push_back(compileOrder(c, index, comp, first, lits, checks, holds, linked));
    }
    c.components.push_back(std::move(bc));
  }
}

std::vector<std::uint64_t> componentKey(const CompiledAction& c, const BitComponent& bc) {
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
    if (local[std::countr_zero(l.varMask)] >= 0) literal(l);
  }
  for (const CompiledLiteral& l : c.multi) {
    if (local[std::countr_zero(l.varMask)] >= 0) literal(l);
  }
  return key;
}

}  // namespace lgp::logic::detail
