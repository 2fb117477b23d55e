// The unifying grounder against the brute-force enumerator of all typed tuples.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

#include "lgp/core/rng.hpp"
#include "lgp/logic/grounder.hpp"
#include "logic_fixtures.hpp"

namespace lgp::logic {
namespace {

// Same actions, no duplicates; the grounder groups by schema in domain order. Returns how many.
size_t expectSameActions(const Problem& p, const State& s, Grounder& g, const std::string& what) {
  std::vector<GroundAction> got;
  g.applicable(s, got);
  for (size_t k = 1; k < got.size(); ++k) EXPECT_LE(got[k - 1].action, got[k].action) << what;
  std::vector<GroundAction> want = test::bruteForceGround(p, s);
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_TRUE(std::adjacent_find(got.begin(), got.end()) == got.end()) << what << ": duplicates";
  if (got != want) {
    std::vector<GroundAction> missing, extra;
    std::set_difference(want.begin(), want.end(), got.begin(), got.end(),
                        std::back_inserter(missing));
    std::set_difference(got.begin(), got.end(), want.begin(), want.end(),
                        std::back_inserter(extra));
    std::string msg = what + "\nstate: " + toString(p, s);
    for (const auto& a : missing) msg += "\nmissing " + toString(p, a);
    for (const auto& a : extra) msg += "\nextra   " + toString(p, a);
    ADD_FAILURE() << msg;
  }
  return want.size();
}

TEST(GrounderVsBruteForce, TowerRandomStates10To20Objects) {
  Rng rng(2015);
  int nonEmpty = 0;
  for (int problem = 0; problem < 12; ++problem) {
    // 10-20 objects in all: two tables, 3-5 levels, the rest movable.
    const int total = 10 + rng.integer(11);
    const int levels = 3 + rng.integer(3);
    test::TowerObjects n = test::randomTowerObjects(total - 2 - levels, rng);
    n.levels = levels;
    const Problem p = test::makeTowerProblem(n);
    ASSERT_EQ(p.numObjects(), total);
    Grounder g(p);
    for (int k = 0; k < 40; ++k) {
      // Sparse supports: with dense ones hardly any object is clear, so nothing would apply.
      const State s = test::randomState(p, rng, {{"supports", 0.1}});
      if (expectSameActions(
              p, s, g,
              "problem " + std::to_string(problem) + " random state " + std::to_string(k)) > 0) {
        ++nonEmpty;
      }
    }
  }
  EXPECT_GT(nonEmpty, 100);  // the comparison is not vacuous
}

TEST(GrounderVsBruteForce, TowerReachableStates) {
  Rng rng(7);
  for (int problem = 0; problem < 6; ++problem) {
    // 6-11 movables, two tables and l0..l4: 13-18 objects.
    test::TowerObjects n = test::randomTowerObjects(6 + rng.integer(6), rng);
    n.levels = 5;
    const Problem p = test::makeTowerProblem(n);
    Grounder g(p);
    std::vector<GroundAction> actions;
    State s = p.initialState();
    for (int step = 0; step < 30; ++step) {
      expectSameActions(p, s, g,
                        "problem " + std::to_string(problem) + " step " + std::to_string(step));
      g.applicable(s, actions);
      if (actions.empty()) break;
      s = apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s);
    }
  }
}

TEST(GrounderVsBruteForce, FeatureDomainRandomStates) {
  const auto d = std::make_shared<const Domain>(loadDomain(test::dataPath("features.pddl")));
  Rng rng(99);
  for (int problem = 0; problem < 10; ++problem) {
    Problem p(d);
    const char* types[] = {"item", "gadget", "thing", "object"};
    const int n = 3 + rng.integer(6);
    for (int i = 0; i < n; ++i) p.addObject(test::numbered("o", i), types[rng.integer(4)]);
    Grounder g(p);
    for (int k = 0; k < 30; ++k) {
      expectSameActions(p, test::randomState(p, rng), g,
                        "problem " + std::to_string(problem) + " state " + std::to_string(k));
    }
  }
}

TEST(GrounderVsBruteForce, BlocksWorldsRandomStates) {
  Rng rng(4);
  for (const char* file : {"blocks.pddl", "move-blocks.pddl"}) {
    const auto d = std::make_shared<const Domain>(loadDomain(test::dataPath(file)));
    for (int problem = 0; problem < 5; ++problem) {
      Problem p(d);
      const int n = 2 + rng.integer(8);
      for (int i = 0; i < n; ++i) {
        p.addObject(test::numbered("b", i), d->findType("block") ? *d->findType("block") : 0);
      }
      Grounder g(p);
      for (int k = 0; k < 30; ++k) {
        expectSameActions(p, test::randomState(p, rng), g,
                          std::string(file) + " problem " + std::to_string(problem));
      }
    }
  }
}

// The grounder updates its state index from the previously grounded state's atoms. Fed a
// sequence of states (reachable ones: a few atoms change; random ones: most change), a reused
// grounder returns exactly what a fresh one (index built from nothing) returns, in the same order.
void expectIncrementalMatchesFresh(const Problem& p, Grounder& g, const State& s,
                                   const std::string& what) {
  std::vector<GroundAction> reused, fresh;
  g.applicable(s, reused);
  Grounder(p).applicable(s, fresh);
  EXPECT_EQ(reused, fresh) << what << "\nstate: " << toString(p, s);
}

TEST(GrounderIncrementalIndex, TowerRolloutsAndJumpsMatchAFreshGrounder) {
  Rng rng(11);
  int nonEmpty = 0;
  for (int problem = 0; problem < 8; ++problem) {
    const Problem p = test::makeTowerProblem(test::randomTowerObjects(4 + rng.integer(30), rng));
    Grounder g(p);
    std::vector<GroundAction> actions;
    State s = p.initialState(), next;
    for (int step = 0; step < 60; ++step) {
      const std::string what =
          "problem " + std::to_string(problem) + " step " + std::to_string(step);
      expectIncrementalMatchesFresh(p, g, s, what);
      g.applicable(s, actions);
      nonEmpty += !actions.empty();
      if (actions.empty() || rng.bernoulli(0.1)) {
        // a jump to an unrelated state and back, or a restart, as a search switching nodes does
        expectIncrementalMatchesFresh(p, g, test::randomState(p, rng, {{"supports", 0.1}}), what);
        if (actions.empty()) s = p.initialState();
        continue;
      }
      apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s, next);
      std::swap(s, next);
    }
    expectIncrementalMatchesFresh(p, g, State(), "empty state");
    expectIncrementalMatchesFresh(p, g, p.initialState(), "initial state after the empty one");
  }
  EXPECT_GT(nonEmpty, 200);  // the comparison is not vacuous
}

TEST(GrounderIncrementalIndex, OtherDomainsMatchAFreshGrounder) {
  // features.pddl has a ternary predicate (indexed per state) beside unary and binary ones.
  Rng rng(12);
  for (const char* file : {"features.pddl", "blocks.pddl", "move-blocks.pddl"}) {
    const auto d = std::make_shared<const Domain>(loadDomain(test::dataPath(file)));
    const auto& types = d->types();
    for (int problem = 0; problem < 4; ++problem) {
      Problem p(d);
      const int n = 3 + rng.integer(7);
      for (int i = 0; i < n; ++i) {
        p.addObject(test::numbered("o", i),
                    static_cast<TypeId>(rng.integer(static_cast<int>(types.size()))));
      }
      Grounder g(p);
      std::vector<GroundAction> actions;
      State s = test::randomState(p, rng), next;
      for (int step = 0; step < 40; ++step) {
        const std::string what = std::string(file) + " problem " + std::to_string(problem) +
                                 " step " + std::to_string(step);
        expectIncrementalMatchesFresh(p, g, s, what);
        g.applicable(s, actions);
        if (actions.empty() || rng.bernoulli(0.2)) {
          s = test::randomState(p, rng);
          continue;
        }
        apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s, next);
        std::swap(s, next);
      }
    }
  }
}

// applicableAfter(next, a) updates the index from a's effects instead of comparing states. On
// long random action sequences (and after jumps, which go through applicable()) it returns
// exactly what applicable(next) of another reused grounder and of a fresh one return, in order.
void walkApplicableAfter(const Problem& p, Rng& rng, int steps, double jump, const State& start,
                         const std::function<State()>& jumpTo, const std::string& what,
                         int* nonEmpty) {
  Grounder after(p), reused(p);
  std::vector<GroundAction> got, want, fresh;
  State s = start, next;
  after.applicable(s, got);
  for (int step = 0; step < steps; ++step) {
    const std::string where = what + " step " + std::to_string(step);
    reused.applicable(s, want);
    ASSERT_EQ(got, want) << where << "\nstate: " << toString(p, s);
    if (step % 16 == 0) {
      Grounder(p).applicable(s, fresh);
      ASSERT_EQ(got, fresh) << where << "\nstate: " << toString(p, s);
    }
    *nonEmpty += !got.empty();
    if (got.empty() || rng.bernoulli(jump)) {
      s = got.empty() && rng.bernoulli(0.5) ? start : jumpTo();
      after.applicable(s, got);
      continue;
    }
    const GroundAction a = got[rng.integer(static_cast<int>(got.size()))];
    apply(p, a, s, next);
    std::swap(s, next);
    after.applicableAfter(a, got);
    {
      State built;
      after.currentState(built);
      ASSERT_EQ(built, s) << where;
    }
  }
}

TEST(GrounderApplicableAfter, TowerActionSequencesMatchApplicable) {
  Rng rng(21);
  int nonEmpty = 0;
  for (int problem = 0; problem < 12; ++problem) {
    // up to 100 objects: more than one word per object bitset
    const int n = problem < 8 ? 4 + rng.integer(30) : 65 + rng.integer(36);
    const Problem p = test::makeTowerProblem(test::randomTowerObjects(n, rng));
    walkApplicableAfter(
        p, rng, 400, 0.01, p.initialState(),
        [&] {
          return test::randomState(p, rng, {{"supports", 0.1}});
        },
        "tower problem " + std::to_string(problem), &nonEmpty);
  }
  EXPECT_GT(nonEmpty, 3000);  // the comparison is not vacuous
}

TEST(GrounderApplicableAfter, OtherDomainsActionSequencesMatchApplicable) {
  // features.pddl has a ternary predicate (indexed per state) beside unary and binary ones;
  // random start states give effects that delete absent atoms and add present ones.
  Rng rng(22);
  for (const char* file : {"features.pddl", "blocks.pddl", "move-blocks.pddl"}) {
    const auto d = std::make_shared<const Domain>(loadDomain(test::dataPath(file)));
    const auto& types = d->types();
    int nonEmpty = 0;
    for (int problem = 0; problem < 6; ++problem) {
      Problem p(d);
      const int n = 3 + rng.integer(problem < 4 ? 7 : 70);
      for (int i = 0; i < n; ++i) {
        p.addObject(test::numbered("o", i),
                    static_cast<TypeId>(rng.integer(static_cast<int>(types.size()))));
      }
      walkApplicableAfter(
          p, rng, 300, 0.02, test::randomState(p, rng), [&] { return test::randomState(p, rng); },
          std::string(file) + " problem " + std::to_string(problem), &nonEmpty);
    }
    EXPECT_GT(nonEmpty, 300) << file;
  }
}

// Schemas joined over bit relations only take the bit join (GrounderOptions::bitJoins). On the
// same states it returns exactly the actions of the general atom walk (in its own order), and
// countApplicable/applicableAt index that list without building it.
void expectBitJoinMatchesGeneral(const Problem& p, Grounder& fast, Grounder& general,
                                 const State& s, const std::string& what) {
  std::vector<GroundAction> a, b;
  fast.applicable(s, a);
  general.applicable(s, b);
  for (size_t k = 1; k < a.size(); ++k) EXPECT_LE(a[k - 1].action, a[k].action) << what;
  ASSERT_EQ(fast.countApplicable(s), a.size()) << what << "\nstate: " << toString(p, s);
  // Every k of a short list; about 200 spread over a long one (at() walks a schema per call).
  const size_t stride = std::max<size_t>(1, a.size() / 200);
  auto at = [&](size_t k) {
    ASSERT_EQ(fast.applicableAt(k), a[k]) << what << " k " << k << "\nstate: " << toString(p, s);
  };
  for (size_t k = 0; k < a.size(); k += stride) at(k);
  if (!a.empty()) at(a.size() - 1);
  ASSERT_EQ(general.countApplicable(s), b.size()) << what;
  for (size_t k = 0; k < b.size(); k += stride) ASSERT_EQ(general.applicableAt(k), b[k]) << what;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b) << what << "\nstate: " << toString(p, s);
}

TEST(GrounderBitJoin, TowerStatesMatchTheGeneralWalk) {
  Rng rng(64);
  int nonEmpty = 0;
  for (int problem = 0; problem < 12; ++problem) {
    // 2-28 movables (one word per bitset with tables and levels), then 40-60 (two words).
    const int movables = problem < 9 ? 2 + rng.integer(27) : 40 + rng.integer(21);
    const Problem p = test::makeTowerProblem(test::randomTowerObjects(movables, rng));
    ASSERT_EQ(p.numObjects() <= 64, problem < 9);
    Grounder fast(p), general(p, GrounderOptions{.bitJoins = false});
    std::vector<GroundAction> actions;
    State s = p.initialState(), next;
    for (int step = 0; step < 50; ++step) {
      const std::string what =
          "problem " + std::to_string(problem) + " step " + std::to_string(step);
      expectBitJoinMatchesGeneral(p, fast, general, s, what);
      for (double density : {0.05, 0.1, 0.3}) {
        expectBitJoinMatchesGeneral(p, fast, general,
                                    test::randomState(p, rng, {{"supports", density}}), what);
      }
      fast.applicable(s, actions);
      nonEmpty += !actions.empty();
      if (actions.empty()) {
        s = p.initialState();
        continue;
      }
      apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s, next);
      std::swap(s, next);
    }
  }
  EXPECT_GT(nonEmpty, 200);  // the comparison is not vacuous
}

TEST(GrounderBitJoin, OtherDomainsAndEdgeSizesMatchTheGeneralWalk) {
  // Mixed arities (features.pddl has a ternary predicate: its schemas take the general walk),
  // 1, 64 and 65 objects (the edges of a word).
  Rng rng(65);
  for (const char* file : {"features.pddl", "blocks.pddl", "move-blocks.pddl"}) {
    const auto d = std::make_shared<const Domain>(loadDomain(test::dataPath(file)));
    const auto& types = d->types();
    for (int n : {1, 3, 9, 40, 63, 64, 65, 130}) {
      Problem p(d);
      for (int i = 0; i < n; ++i) {
        p.addObject(test::numbered("o", i),
                    static_cast<TypeId>(rng.integer(static_cast<int>(types.size()))));
      }
      Grounder fast(p), general(p, GrounderOptions{.bitJoins = false});
      for (int k = 0; k < 30; ++k) {
        expectBitJoinMatchesGeneral(p, fast, general, test::randomState(p, rng),
                                    std::string(file) + " " + std::to_string(n) + " objects");
      }
    }
  }
}

TEST(GrounderBitJoin, RepeatedVariablesAndConstantsMatchBruteForce) {
  // (r ?x ?x), (r c ?y) and (r ?y c) are one-variable filters; (r ?x ?y) (s ?y ?z) chains two
  // masks; (not (= ?x ?z)) and (not (s ?z ?x)) are negative masks.
  const auto d = std::make_shared<const Domain>(parseDomain(R"(
    (define (domain edges)
      (:requirements :strips :typing :negative-preconditions :equality)
      (:types node)
      (:constants c - node)
      (:predicates (r ?a - node ?b - node) (s ?a - node ?b - node) (m ?a - node))
      (:action loop :parameters (?x - node ?y - node)
        :precondition (and (r ?x ?x) (s ?x ?y) (not (r ?y ?y)))
        :effect (and (m ?x)))
      (:action path :parameters (?x - node ?y - node ?z - node)
        :precondition (and (r ?x ?y) (s ?y ?z) (not (= ?x ?z)) (not (s ?z ?x)))
        :effect (and (not (r ?x ?y)) (r ?y ?z)))
      (:action fromc :parameters (?y - node ?z - node)
        :precondition (and (r c ?y) (s ?z ?y) (r ?y c) (not (m ?z)))
        :effect (and (m ?y) (not (m ?y)) (m ?z))))
  )",
                                                            "edges.pddl"));
  Rng rng(66);
  for (int n : {2, 5, 12, 30}) {
    Problem p(d);
    for (int i = 0; i < n; ++i) p.addObject(test::numbered("v", i), "node");
    Grounder fast(p), general(p, GrounderOptions{.bitJoins = false});
    for (int k = 0; k < 40; ++k) {
      const State s = test::randomState(p, rng);
      const std::string what = std::to_string(n) + " nodes, state " + std::to_string(k);
      expectBitJoinMatchesGeneral(p, fast, general, s, what);
      expectSameActions(p, s, fast, what);
    }
  }
}

// apply() merges the sorted effects into the state in place of `out`'s old atoms: against the
// set definition (deletes removed, then adds inserted), with `out` reused across states of
// every size, for arbitrary (also inapplicable) ground actions and effects that delete and add
// the same atom.
TEST(Apply, MatchesTheSetDefinitionReusingItsOutput) {
  Rng rng(67);
  const Problem p = test::makeTowerProblem(test::randomTowerObjects(12, rng));
  const Domain& d = p.domain();
  State out;
  for (int k = 0; k < 400; ++k) {
    const State s = test::randomState(p, rng, {{"supports", rng.uniform(0.0, 0.5)}});
    GroundAction a;
    a.action = static_cast<std::uint16_t>(rng.integer(static_cast<int>(d.actions().size())));
    const Action& act = d.actions()[a.action];
    for (int i = 0; i < act.numParameters(); ++i) {
      const auto objs = p.objectsOfType(act.parameterTypes[i]);
      if (!objs.empty()) a.args[i] = objs[rng.integer(static_cast<int>(objs.size()))];
    }
    std::set<Atom> want(s.atoms().begin(), s.atoms().end());
    auto inst = [&](const AtomPattern& pat) {
      std::array<ObjectId, kMaxArity> args{};
      for (int i = 0; i < pat.arity; ++i) {
        const Term& t = pat.args[i];
        args[i] = t.isVariable() ? a.args[t.index] : static_cast<ObjectId>(t.index);
      }
      return Atom::make(pat.predicate, std::span<const ObjectId>(args.data(), pat.arity));
    };
    for (const AtomPattern& e : act.deleteEffects) want.erase(inst(e));
    for (const AtomPattern& e : act.addEffects) want.insert(inst(e));
    const State expected(std::vector<Atom>(want.begin(), want.end()));
    apply(p, a, s, out);
    ASSERT_TRUE(out == expected) << "state " << k << ": " << toString(p, a);
    ASSERT_EQ(out.hash(), expected.hash());
    ASSERT_TRUE(apply(p, a, s) == expected);
  }
}

}  // namespace
}  // namespace lgp::logic
