// The unifying grounder against the brute-force enumerator of all typed tuples.

#include <gtest/gtest.h>

#include <algorithm>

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

}  // namespace
}  // namespace lgp::logic
