#pragma once
// Shared helpers of the logic tests: tower problems as the scene mapping derives them (see the
// header comment of assets/domains/tower.pddl), random states, and a brute-force grounder.

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "lgp/core/rng.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/grounder.hpp"
#include "lgp/logic/problem.hpp"

namespace lgp::logic::test {

// "cyl3": built with += (GCC 12 warns falsely on "literal" + std::string at -O2, bug 105651).
inline std::string numbered(const char* prefix, int i) {
  std::string s = prefix;
  s += std::to_string(i);
  return s;
}

inline std::string dataPath(const std::string& name) {
  return std::string(LGP_SOURCE_DIR) + "/tests/data/logic/" + name;
}

inline std::string towerDomainPath() {
  return std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
}

inline std::shared_ptr<const Domain> towerDomain() {
  static const auto domain = std::make_shared<const Domain>(loadDomain(towerDomainPath()));
  return domain;
}

struct TowerObjects {
  int cylinders = 2;
  int blocks = 0;
  int boards = 1;
  bool cup = false;
  int levels = -1;  // l0 .. l(levels-1); -1: enough for every object (movables + 2)
};

/// table_large carries every movable object; build is the build site at depth l0.
inline Problem makeTowerProblem(const TowerObjects& n,
                                std::shared_ptr<const Domain> domain = towerDomain()) {
  Problem p(std::move(domain), "tower");
  p.addObject("table_large", "table");
  p.addObject("build", "table");
  std::vector<std::string> movables, pillars;
  for (int i = 1; i <= n.cylinders; ++i) {
    movables.push_back(numbered("cyl", i));
    pillars.push_back(movables.back());
    p.addObject(movables.back(), "cylinder");
  }
  for (int i = 1; i <= n.blocks; ++i) {
    movables.push_back(numbered("block", i));
    pillars.push_back(movables.back());
    p.addObject(movables.back(), "block");
  }
  for (int i = 1; i <= n.boards; ++i) {
    movables.push_back(numbered("board", i));
    p.addObject(movables.back(), "board");
  }
  if (n.cup) {
    movables.push_back("cup");
    p.addObject("cup", "cup");
  }
  const int levels = n.levels >= 0 ? n.levels : static_cast<int>(movables.size()) + 2;
  for (int i = 0; i < levels; ++i) p.addObject(numbered("l", i), "level");
  for (const auto& m : movables) p.addInit("supports", {"table_large", m});
  p.addInit("build-site", {"build"});
  for (const auto& q : pillars) p.addInit("free", {q});
  for (int i = 0; i + 1 < levels; ++i) {
    p.addInit("next", {numbered("l", i), numbered("l", i + 1)});
  }
  if (levels > 0) p.addInit("depth", {"build", "l0"});
  return p;
}

/// About 60% cylinders, then blocks and boards, sometimes a cup: the 2015 mix.
inline TowerObjects randomTowerObjects(int movables, Rng& rng) {
  TowerObjects n;
  n.cylinders = n.blocks = n.boards = 0;
  n.cup = movables > 3 && rng.bernoulli(0.7);
  for (int i = n.cup ? 1 : 0; i < movables; ++i) {
    const double u = rng.uniform();
    (u < 0.5 ? n.cylinders : u < 0.6 ? n.blocks : n.boards) += 1;
  }
  return n;
}

inline std::set<std::string> strings(const Problem& p, const std::vector<GroundAction>& as) {
  std::set<std::string> s;
  for (const auto& a : as) s.insert(toString(p, a));
  return s;
}

/// Test oracle: every tuple of objects of the parameters' types, kept if isApplicable.
inline std::vector<GroundAction> bruteForceGround(const Problem& p, const State& s) {
  std::vector<GroundAction> out;
  const auto& actions = p.domain().actions();
  for (size_t a = 0; a < actions.size(); ++a) {
    const Action& act = actions[a];
    const int n = act.numParameters();
    std::vector<std::span<const ObjectId>> domains;
    bool empty = false;
    for (int i = 0; i < n; ++i) {
      domains.push_back(p.objectsOfType(act.parameterTypes[i]));
      empty = empty || domains.back().empty();
    }
    if (empty) continue;
    std::vector<size_t> idx(n, 0);
    GroundAction g;
    g.action = static_cast<std::uint16_t>(a);
    for (;;) {
      for (int i = 0; i < n; ++i) g.args[i] = domains[i][idx[i]];
      if (isApplicable(p, s, g)) out.push_back(g);
      int i = n - 1;
      while (i >= 0 && ++idx[i] == domains[i].size()) idx[i--] = 0;
      if (i < 0) break;
    }
  }
  return out;
}

/// A random set of well-typed atoms: each predicate keeps each typed tuple with its own
/// probability, drawn from [0.02, 0.5] per state and multiplied by `scale[name]` (default 1).
/// (A tower state keeps (supports X Y) sparse, or hardly any object would be clear.)
inline State randomState(const Problem& p, Rng& rng,
                         const std::map<std::string, double>& scale = {}) {
  std::vector<Atom> atoms;
  const auto& preds = p.domain().predicates();
  for (size_t k = 0; k < preds.size(); ++k) {
    const Predicate& pred = preds[k];
    const auto sc = scale.find(pred.name);
    const double keep = rng.uniform(0.02, 0.5) * (sc == scale.end() ? 1.0 : sc->second);
    std::vector<std::span<const ObjectId>> domains;
    bool empty = false;
    for (TypeId t : pred.parameterTypes) {
      domains.push_back(p.objectsOfType(t));
      empty = empty || domains.back().empty();
    }
    if (empty) continue;
    std::vector<size_t> idx(pred.arity(), 0);
    std::array<ObjectId, kMaxArity> args{};
    for (;;) {
      for (int i = 0; i < pred.arity(); ++i) args[i] = domains[i][idx[i]];
      if (rng.bernoulli(keep)) {
        atoms.push_back(Atom::make(static_cast<PredicateId>(k),
                                   std::span<const ObjectId>(args.data(), pred.arity())));
      }
      int i = pred.arity() - 1;
      while (i >= 0 && ++idx[i] == domains[i].size()) idx[i--] = 0;
      if (i < 0) break;
    }
  }
  return State(std::move(atoms));
}

}  // namespace lgp::logic::test
