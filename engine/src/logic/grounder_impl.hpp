#pragma once
// Internal to the grounder: its state, shared by the three files that implement it:
// grounder.cpp (construction, literal tests, candidate filters, counting, the public API),
// atom_join.cpp (the general join, backtracking over atoms) and bit_join.cpp (the bit join).

#include <array>
#include <cstdint>
#include <vector>

#include "compiled_action.hpp"
#include "lgp/logic/grounder.hpp"
#include "state_index.hpp"

namespace lgp::logic {

namespace detail {

enum class Role : std::uint8_t { kBound, kFree, kRepeat };

// One level of the general join's backtracking: match a join literal, or enumerate one
// parameter.
struct Step {
  const CompiledLiteral* literal = nullptr;  // null: enumerate `var`
  int var = -1;
  std::array<Role, kMaxArity> role{};
  std::uint32_t checkBegin = 0, checkEnd = 0;  // literals to test once this step has bound
};

}  // namespace detail

struct Grounder::Impl {
  using CompiledAction = detail::CompiledAction;
  using CompiledLiteral = detail::CompiledLiteral;
  using BitOrder = detail::BitOrder;

  const Problem& problem;
  int numObjects = 0;
  int words = 1;  // 64-bit words per object bitset
  std::vector<CompiledAction> actions;
  std::vector<std::uint64_t> typeBits;  // per type, `words` each

  detail::StateIndex index;  // of the state being grounded

  // Per schema and state.
  std::vector<std::uint64_t> cand;  // per schema kMaxParameters bitsets (at() reads them later)
  size_t candBase = 0;              // the current schema's
  std::array<ObjectId, kMaxParameters> bind{};
  const CompiledAction* current = nullptr;
  std::uint16_t currentIndex = 0;
  std::vector<GroundAction>* out = nullptr;
  std::vector<std::uint64_t> tmp;  // one bitset (unarySet)

  // The state's choice of orders and the counts, per schema (count() prepares every schema,
  // at() reads the one it needs).
  struct Plan {
    std::array<const BitOrder*, kMaxParameters> order{};  // per component
    std::array<std::uint64_t, kMaxParameters> componentCount{};
    std::uint64_t count = 0;            // applicable actions of the schema
    std::vector<GroundAction> general;  // count() of a schema without a bit join: the list
  };
  std::vector<Plan> plans;
  bool counted = false;  // the plans are those of the indexed state (applicableAt is valid)

  // Components of different schemas with equal keys share a class, counted once per state.
  struct ComponentClass {
    std::uint64_t count = 0;
    std::uint32_t stamp = 0;           // count is for the state counted at this stamp
    std::vector<std::uint64_t> below;  // countBits' record of the top level (numObjects + 1)
  };
  std::vector<ComponentClass> classes;
  std::uint32_t countStamp = 0;                        // per countAll()
  std::array<std::uint64_t, kMaxParameters> digits{};  // at(): per component
  std::vector<std::uint64_t> levelBits;                // per level: `words` words of values

  // The general join's scratch.
  std::vector<detail::Step> steps;
  std::vector<const CompiledLiteral*> checks;
  std::vector<std::uint8_t> usedJoin, usedMulti;  // per literal: already a step or a check
  std::vector<std::uint32_t> joinBase;            // per join literal (prepareEstimates)
  std::vector<std::array<std::uint32_t, kMaxArity>> joinAvg;
  std::array<std::uint32_t, kMaxParameters> varCount{};
  int numSteps = 0;

  // advance()'s scratch: the action's add effects, what leaves and what comes.
  std::vector<Atom> adds, removed, added;

  Impl(const Problem& p, GrounderOptions options);

  // --- grounder.cpp ------------------------------------------------------------------------

  void shareComponents();
  // Makes `schema` the current one: its candidates, and where emit() writes.
  void select(std::uint16_t schema, std::vector<GroundAction>* o) {
    current = &actions[schema];
    currentIndex = schema;
    candBase = static_cast<size_t>(schema) * kMaxParameters * words;
    out = o;
  }
  std::uint64_t count(std::uint16_t schema);  // how many actions of it apply; prepares at()
  template <int W>
  std::uint64_t countWords(std::uint16_t schema);
  GroundAction at(std::uint16_t schema, std::uint64_t i);  // the i-th, in ground()'s order
  void ground(std::uint16_t schema, std::vector<GroundAction>& o);
  std::size_t countAll();
  void advance(const GroundAction& applied);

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
  template <int W>
  std::uint32_t popcount(int v) {
    const std::uint64_t* c = candidates<W>(v);
    std::uint32_t n = 0;
    for (int w = 0; w < nw<W>(); ++w) n += static_cast<std::uint32_t>(detail::popcount64(c[w]));
    return n;
  }
  static bool test(const std::uint64_t* bits, ObjectId o) {
    return (bits[o / 64] >> (o % 64)) & 1u;
  }
  ObjectId value(const CompiledLiteral& l, int i) const {
    return l.var[i] >= 0 ? bind[l.var[i]] : l.constant[i];
  }
  void emit() {
    GroundAction g;
    g.action = currentIndex;
    std::copy_n(bind.begin(), current->numParameters, g.args.begin());
    out->push_back(g);
  }

  // Literal tests with the current binding.
  Atom instantiate(const CompiledLiteral& l) const;
  bool matchesBound(const CompiledLiteral& l, Atom a) const;
  bool anyHolds(const CompiledLiteral& l);
  bool satisfied(const CompiledLiteral& l);
  const std::uint64_t* unarySet(const CompiledLiteral& l);
  // Steps 1-2: the candidates of the current schema's parameters; false if one has none.
  bool filter(const CompiledAction& a);
  template <int W>
  bool filterWords(const CompiledAction& a);

  // --- atom_join.cpp -----------------------------------------------------------------------

  // Emits every binding of the current schema (filter() has passed).
  void groundGeneral(const CompiledAction& a);
  void prepareEstimates(const CompiledAction& a);
  std::uint32_t estimate(const CompiledAction& a, size_t j, std::uint16_t bound) const;
  void plan(const CompiledAction& a);
  bool passes(const detail::Step& s);
  bool match(const detail::Step& s, Atom a);
  void descend(int depth);

  // --- bit_join.cpp ------------------------------------------------------------------------

  // The current schema's bindings (filter() has passed): counted per component into `p`,
  // the i-th of them bound (after countBitJoin), or all of them emitted.
  std::uint64_t countBitJoin(const CompiledAction& a, Plan& p);
  void nthBitJoin(const CompiledAction& a, const Plan& p, std::uint64_t i);
  void groundBitJoin(const CompiledAction& a, Plan& p);
  template <int W>
  void chooseOrders(const CompiledAction& a, Plan& p);
  template <int W>
  const std::uint64_t* levelValues(const BitOrder& o, size_t k, int base);
  bool passes(const BitOrder& o, const detail::BitLevel& L);
  template <int W>
  std::uint64_t bitCount(const std::uint64_t* m) const;
  template <int W>
  void descendBits(const Plan& p, size_t c, size_t k);
  template <int W>
  std::uint64_t countBits(const BitOrder& o, size_t k, int base, std::uint64_t* record = nullptr);
  template <int W>
  void nthBits(const BitOrder& o, size_t k, int base, std::uint64_t i,
               const std::uint64_t* recorded = nullptr);
};

}  // namespace lgp::logic
