#include "lgp/logic/ground_action.hpp"

#include <algorithm>
#include <cassert>

#include "lgp/core/error.hpp"
#include "sexpr.hpp"

namespace lgp::logic {

namespace {

ObjectId valueOf(const Term& t, const GroundAction& a) {
  return t.isVariable() ? a.args[t.index] : static_cast<ObjectId>(t.index);
}

Atom instantiate(const AtomPattern& p, const GroundAction& a) {
  std::array<ObjectId, kMaxArity> args{};
  for (int i = 0; i < p.arity; ++i) args[i] = valueOf(p.args[i], a);
  return Atom::make(p.predicate, std::span<const ObjectId>(args.data(), p.arity));
}

// One change to a state; deletes sort before adds of the same atom, so "delete then add"
// (PDDL semantics) falls out of a single ordered pass.
struct Change {
  Atom atom;
  bool add;
  bool operator<(const Change& o) const {
    return atom < o.atom || (atom == o.atom && !add && o.add);
  }
  bool operator==(const Change& o) const { return atom == o.atom && add == o.add; }
};

// Whether some atom of the state matches a pattern with `Any` terms (the other terms bound).
bool anyMatches(const Problem& problem, const State& state, const AtomPattern& p,
                const GroundAction& a) {
  for (Atom x : state.atoms(p.predicate)) {
    bool match = true;
    for (int i = 0; i < p.arity && match; ++i) {
      const Term& t = p.args[i];
      match =
          t.kind == Term::Kind::kAny ? problem.isA(x.arg(i), t.index) : x.arg(i) == valueOf(t, a);
    }
    if (match) return true;
  }
  return false;
}

bool hasAny(const AtomPattern& p) {
  for (int i = 0; i < p.arity; ++i) {
    if (p.args[i].kind == Term::Kind::kAny) return true;
  }
  return false;
}

}  // namespace

bool isApplicable(const Problem& problem, const State& state, const GroundAction& a) {
  const Domain& d = problem.domain();
  if (a.action >= d.actions().size()) return false;
  const Action& act = d.actions()[a.action];
  for (int i = 0; i < act.numParameters(); ++i) {
    if (a.args[i] >= problem.numObjects() || !problem.isA(a.args[i], act.parameterTypes[i])) {
      return false;
    }
  }
  for (const Literal& l : act.precondition) {
    bool truth;
    if (l.kind == Literal::Kind::kEquality) {
      truth = valueOf(l.atom.args[0], a) == valueOf(l.atom.args[1], a);
    } else if (hasAny(l.atom)) {
      truth = anyMatches(problem, state, l.atom, a);
    } else {
      truth = state.holds(instantiate(l.atom, a));
    }
    if (truth == l.negated) return false;
  }
  return true;
}

void apply(const Problem& problem, const GroundAction& a, const State& state, State& out) {
  assert(&state != &out);
  const Action& act = problem.domain().actions()[a.action];
  // Effects are a handful of atoms: keep them on the stack when they fit.
  constexpr size_t kInline = 32;
  const size_t n = act.addEffects.size() + act.deleteEffects.size();
  Change inlineBuf[kInline];
  std::vector<Change> heapBuf;
  Change* changes = inlineBuf;
  if (n > kInline) {
    heapBuf.resize(n);
    changes = heapBuf.data();
  }
  size_t k = 0;
  for (const AtomPattern& p : act.deleteEffects) changes[k++] = {instantiate(p, a), false};
  for (const AtomPattern& p : act.addEffects) changes[k++] = {instantiate(p, a), true};
  if (n <= kInline) {  // a handful: insertion sort beats std::sort's setup
    for (size_t i = 1; i < n; ++i) {
      const Change c = changes[i];
      size_t j = i;
      for (; j > 0 && c < changes[j - 1]; --j) changes[j] = changes[j - 1];
      changes[j] = c;
    }
  } else {
    std::sort(changes, changes + n);
  }
  const size_t m = static_cast<size_t>(std::unique(changes, changes + n) - changes);

  // One merge of the sorted atoms with the sorted changes, written in place into `out`'s
  // storage (grown only when the successor may be larger than any state it held before).
  std::vector<Atom>& dst = StateBuilder::atoms(out);
  const std::span<const Atom> src = state.atoms();
  const size_t bound = src.size() + act.addEffects.size();
  if (dst.size() < bound) dst.resize(bound);
  Atom* o = dst.data();
  const Atom* in = src.data();
  const Atom* const end = in + src.size();
  std::uint64_t h = state.hash();
  for (size_t c = 0; c < m; ++c) {
    const Atom x = changes[c].atom;
    while (in != end && *in < x) *o++ = *in++;
    const bool present = in != end && *in == x;
    if (present) ++in;
    if (changes[c].add) {
      *o++ = x;
      if (!present) h += atomHash(x);
    } else if (present) {
      h -= atomHash(x);
    }
  }
  while (in != end) *o++ = *in++;
  dst.resize(static_cast<size_t>(o - dst.data()));
  StateBuilder::setHash(out, h);
}

State apply(const Problem& problem, const GroundAction& a, const State& state) {
  State out;
  apply(problem, a, state, out);
  return out;
}

std::string toString(const Problem& problem, const GroundAction& a) {
  const Action& act = problem.domain().actions()[a.action];
  std::string s = "(" + act.name;
  for (int i = 0; i < act.numParameters(); ++i) s.append(" ").append(problem.objectName(a.args[i]));
  s.append(")");
  return s;
}

GroundAction parseGroundAction(const Problem& problem, std::string_view text,
                               const std::string& source, int line) {
  // Positions are relative to `text`; `line` places a one-line text inside a plan file.
  auto lineOf = [&](int l) { return line > 0 ? line + l - 1 : l; };
  detail::SExpr e;
  try {
    e = detail::parseSExpr(text, source);
  } catch (const InputError& err) {
    throw InputError(source, lineOf(err.line()), err.column(), "action", err.message());
  }
  auto fail = [&](const detail::SExpr& at, const std::string& msg) {
    throw InputError(source, lineOf(at.line), at.column, "action", msg);
  };
  if (!e.isList || e.items.empty() || !e.items[0].isSymbol()) {
    fail(e, "expected a ground action like (name obj ...), got " + detail::describe(e));
  }
  const Domain& d = problem.domain();
  auto id = d.findAction(e.items[0].text);
  if (!id) fail(e.items[0], "unknown action '" + e.items[0].text + "'");
  const Action& act = d.actions()[*id];
  const int n = static_cast<int>(e.items.size()) - 1;
  if (n != act.numParameters()) {
    fail(e, "'" + act.name + "' takes " + std::to_string(act.numParameters()) + " argument" +
                (act.numParameters() == 1 ? "" : "s") + ", got " + std::to_string(n));
  }
  GroundAction g;
  g.action = static_cast<std::uint16_t>(*id);
  for (int i = 0; i < n; ++i) {
    const detail::SExpr& arg = e.items[i + 1];
    if (arg.isList) fail(arg, "expected an object name, got " + detail::describe(arg));
    auto o = problem.findObject(arg.text);
    if (!o) fail(arg, "unknown object '" + arg.text + "'");
    if (!problem.isA(*o, act.parameterTypes[i])) {
      fail(arg, "'" + arg.text + "' is a " + d.types()[problem.objectType(*o)].name +
                    ", but parameter " + act.parameterNames[i] + " of '" + act.name +
                    "' must be a " + d.types()[act.parameterTypes[i]].name);
    }
    g.args[i] = *o;
  }
  return g;
}

}  // namespace lgp::logic
