// The multi-bound search (docs/search.md): levels 2 and 3 inside the search. A refiner stands in
// for planner::refine here (tests/engine/planner/refine_test.cpp runs the real one): it refutes
// the candidates a test chooses, so that what the search does with a refutation is checked
// exactly. The level-1 evaluator is the real one, on generated problems.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <string>
#include <unordered_set>
#include <vector>

#include "lgp/logic/atom.hpp"
#include "lgp/planner/evaluators.hpp"
#include "search_fixtures.hpp"

namespace lgp::search {
namespace {

using test::Generated;

// Levels 2 and 3 as a refiner answers them: level 2 feasible or infeasible, level 3 feasible
// when level 2 is; `level3Fails`: level 2 feasible and level 3 infeasible.
Refinement verdict(bool pass, bool level3Fails = false) {
  if (level3Fails) {
    Refinement r = verdict(true);
    r.level3.status = LevelStatus::kInfeasible;
    r.level3.reason = "collision at slice 22: a / b (a test's refutation of the path)";
    r.level3.maxIneqViolation = 0.0016;
    return r;
  }
  Refinement r;
  r.level2.status = pass ? LevelStatus::kFeasible : LevelStatus::kInfeasible;
  r.level2.reason = pass ? "" : "collision at slice 3: a / b (a test's refutation)";
  r.level2.maxIneqViolation = pass ? 0 : 0.002;
  r.level2.seconds = 0.01;
  if (pass) r.level3.status = LevelStatus::kFeasible;
  return r;
}

// A refiner that refutes the first `refute` candidates it is asked about and passes the rest,
// remembering whom it saw.
struct ScriptedRefiner {
  int refute = 0;
  std::vector<std::uint64_t> seen;
  std::vector<bool> atBoundWhenAsked;
  Refiner make(int stopDepth) {
    return [this, stopDepth](const Candidate& c, std::chrono::steady_clock::time_point,
                             const std::atomic<bool>*) {
      seen.push_back(c.stateHash);
      atBoundWhenAsked.push_back(c.levels.level1.depth >= stopDepth);
      // The first refutation is the path's (level 3), the others the keyframes'.
      const int n = static_cast<int>(seen.size());
      return verdict(n > refute, n == 1 && refute > 0);
    };
  }
};

// The default search of a generated problem without the stop at the bound: `rollouts`
// iterations.
Options budgetOnly(const Generated& g, int rollouts) {
  Options o = planner::searchOptionsFromScene(g.scene);
  o.boundStop = false;
  o.stopDepth = 0;
  o.rollouts = rollouts;
  return o;
}

const Candidate* find(const std::vector<Candidate>& cs, std::uint64_t hash) {
  for (const Candidate& c : cs)
    if (c.stateHash == hash) return &c;
  return nullptr;
}

// The first candidate at the bound fails level 3, the second level 2: the search does not stop
// there, it goes on to another structure at the bound, and that one is the plan.
TEST(MultiBound, ARefutedCandidateAtTheBoundLetsTheSearchGoOn) {
  const Generated g(12, 100);
  const Options o = planner::searchOptionsFromScene(g.scene);
  ASSERT_GT(o.stopDepth, 0);
  // The reference: without a refiner the search stops at its first candidate at the bound.
  Mcts alone(*g.problem, g.evaluator(), o);
  ASSERT_EQ(alone.run(), StopReason::kBound);
  const int aloneIterations = alone.iterations();

  Mcts mcts(*g.problem, g.evaluator(), o);
  ScriptedRefiner script;
  script.refute = 2;
  mcts.setRefiner(script.make(o.stopDepth), 3);
  EXPECT_EQ(mcts.run(), StopReason::kBound);
  ASSERT_EQ(script.seen.size(), 3u);
  for (bool b : script.atBoundWhenAsked) EXPECT_TRUE(b);  // only candidates at the bound
  EXPECT_EQ(std::unordered_set<std::uint64_t>(script.seen.begin(), script.seen.end()).size(), 3u);
  EXPECT_GT(mcts.iterations(), aloneIterations);  // it searched on after the refutations

  const Report r = mcts.report();
  EXPECT_EQ(r.counters.refinements, 3);
  EXPECT_EQ(r.counters.refuted, 2);
  EXPECT_EQ(r.counters.levels[1].evaluations, 3);
  EXPECT_EQ(r.counters.levels[1].feasible, 2);  // the path's refutation had feasible keyframes
  EXPECT_EQ(r.counters.levels[2].evaluations, 2);
  EXPECT_EQ(r.counters.levels[2].feasible, 1);
  EXPECT_GE(r.counters.firstPlanSeconds, 0.0);
  // The plan is first; the refuted ones are kept, ranked after every unrefuted feasible one.
  ASSERT_NE(r.best(), nullptr);
  EXPECT_EQ(r.best()->stateHash, script.seen.back());
  EXPECT_TRUE(r.best()->refined);
  EXPECT_FALSE(r.best()->refuted());
  EXPECT_EQ(r.best()->levels.level1.depth, o.stopDepth);
  bool refutedSeen = false;
  for (const Candidate& c : r.candidates) {
    if (c.refuted()) refutedSeen = true;
    if (refutedSeen && c.levels.level1.feasible()) {
      EXPECT_TRUE(c.refuted());
    }
  }
  for (int i = 0; i < 2; ++i) {
    const Candidate* c = find(r.candidates, script.seen[static_cast<size_t>(i)]);
    ASSERT_NE(c, nullptr);
    EXPECT_TRUE(c->refuted());
    EXPECT_EQ(c->levels.level2.status, i == 0 ? LevelStatus::kFeasible : LevelStatus::kInfeasible);
    EXPECT_EQ(c->levels.level3.status,
              i == 0 ? LevelStatus::kInfeasible : LevelStatus::kNotRequested);
  }
}

// A verdict recorded from outside (the planner's refinement thread) reaches the candidate, the
// tree and the bound: a search that stopped at the bound with the refuted candidate can go on.
TEST(MultiBound, ARecordedRefutationIsBackedUpIntoTheTree) {
  const Generated g(12, 101);
  const Options o = planner::searchOptionsFromScene(g.scene);
  Mcts mcts(*g.problem, g.evaluator(), o);
  ASSERT_EQ(mcts.run(), StopReason::kBound);
  ASSERT_TRUE(mcts.boundReached());
  ASSERT_TRUE(mcts.finished());
  const Candidate best = mcts.candidates().front();
  ASSERT_GE(best.node, 0);
  // The tree path of the best's sequence, and its nodes' values before.
  std::vector<int> path;
  for (int id = best.node; id >= 0; id = mcts.tree().node(id).parent) path.push_back(id);
  std::vector<double> sums;
  for (int id : path) sums.push_back(mcts.tree().node(id).valueSum);

  mcts.recordRefinement(best.stateHash, verdict(false));
  EXPECT_FALSE(mcts.boundReached());
  EXPECT_FALSE(mcts.finished());
  // It ranks after every unrefuted feasible candidate (it may be the only candidate so far).
  EXPECT_TRUE(mcts.candidates().front().stateHash != best.stateHash ||
              mcts.candidates().size() == 1);
  const Candidate* refuted = find(mcts.candidates(), best.stateHash);
  ASSERT_NE(refuted, nullptr);
  EXPECT_TRUE(refuted->refuted());
  for (size_t i = 0; i < path.size(); ++i) {
    const Node& n = mcts.tree().node(path[i]);
    EXPECT_EQ(n.levels[1].evaluations, 1) << "node " << path[i];
    EXPECT_FALSE(n.levels[1].feasible);
    EXPECT_NEAR(n.levels[1].violation, 0.002, 1e-12);
    EXPECT_DOUBLE_EQ(n.valueSum, sums[i] - o.infeasiblePenalty) << "node " << path[i];
  }
  // Recorded twice, it costs the tree once.
  mcts.recordRefinement(best.stateHash, verdict(false));
  EXPECT_DOUBLE_EQ(mcts.tree().node(path.front()).valueSum, sums.front() - o.infeasiblePenalty);

  // The search goes on to another candidate at the bound (no refiner: that one stops it).
  const int before = mcts.iterations();
  EXPECT_EQ(mcts.run(), StopReason::kBound);
  EXPECT_GT(mcts.iterations(), before);
  EXPECT_NE(mcts.candidates().front().stateHash, best.stateHash);
  EXPECT_EQ(mcts.counters().refuted, 1);  // one state refuted (recorded twice)
}

// A cancelled refinement (a pause, the time budget) says nothing of the candidate.
TEST(MultiBound, ACancelledRefinementRecordsNothing) {
  const Generated g(8, 100);
  Mcts mcts(*g.problem, g.evaluator(), planner::searchOptionsFromScene(g.scene));
  ASSERT_EQ(mcts.run(), StopReason::kBound);
  const Candidate best = mcts.candidates().front();
  Refinement r = verdict(false);
  r.level2.status = LevelStatus::kFailed;
  r.level2.interrupted = true;
  EXPECT_TRUE(r.cancelled());
  EXPECT_FALSE(r.refuted());
  mcts.recordRefinement(best.stateHash, r);
  EXPECT_TRUE(mcts.boundReached());
  EXPECT_FALSE(mcts.candidates().front().refined);
  EXPECT_EQ(mcts.counters().refinements, 0);
}

// When a budget ends the search, the best candidates are refined in rank order until one
// passes or `top` were tried.
TEST(MultiBound, ABudgetEndRefinesTheBestUntilOnePasses) {
  const Generated g(12, 102);
  Options o = budgetOnly(g, 20);
  for (int refute : {1, 5}) {
    Mcts mcts(*g.problem, g.evaluator(), o);
    ScriptedRefiner script;
    script.refute = refute;
    mcts.setRefiner(script.make(1000), 3);
    EXPECT_EQ(mcts.run(), StopReason::kRollouts);
    const Report r = mcts.report();
    if (refute == 1) {
      ASSERT_EQ(script.seen.size(), 2u);
      EXPECT_EQ(r.best()->stateHash, script.seen[1]);
      EXPECT_FALSE(r.best()->refuted());
    } else {
      EXPECT_EQ(script.seen.size(), 3u);  // the top
      for (const Candidate& c : r.candidates) {
        if (c.levels.level1.feasible() && c.refined) {
          EXPECT_TRUE(c.refuted());
        }
      }
    }
    // Best level 1 first: each one asked about was the best unrefined one then.
    EXPECT_EQ(r.counters.refinements, static_cast<int>(script.seen.size()));
  }
}

// A refuted state that leaves the top K and is reached again keeps its verdict.
TEST(MultiBound, ARefutedStateThatReturnsKeepsItsVerdict) {
  const Generated g(12, 100);
  Options o = planner::searchOptionsFromScene(g.scene);
  o.topK = 1;
  Mcts mcts(*g.problem, g.evaluator(), o);
  ASSERT_EQ(mcts.run(), StopReason::kBound);
  const Candidate first = mcts.candidates().front();
  mcts.recordRefinement(first.stateHash, verdict(false));
  o.boundStop = false;
  o.stopDepth = 0;
  o.rollouts = 60;
  mcts.setOptions(o);
  mcts.run();
  // Top 1: another candidate took its place or it is still there, refuted; never unrefuted.
  const Candidate& now = mcts.candidates().front();
  if (now.stateHash == first.stateHash) {
    EXPECT_TRUE(now.refuted());
  }
}

// Diverse candidates: with the planner's structure key the top K hold one candidate per
// structure (the best of it), where without it equal cylinders swapped fill the list.
TEST(DiverseCandidates, TheTopKAreDistinctStructures) {
  const Generated g(12, 104);
  Options o = budgetOnly(g, 150);
  const StructureKey key = planner::structureKey(g.scene, *g.problem);
  auto structures = [&](const std::vector<Candidate>& cs) {
    std::unordered_set<std::uint64_t> out;
    for (const Candidate& c : cs) out.insert(key(c.finalState));
    return out.size();
  };
  Mcts plain(*g.problem, g.evaluator(), o);
  plain.run();
  Mcts diverse(*g.problem, g.evaluator(), o);
  diverse.setStructureKey(key);
  diverse.run();
  ASSERT_EQ(diverse.candidates().size(), static_cast<size_t>(o.topK));
  EXPECT_EQ(structures(diverse.candidates()), diverse.candidates().size());
  EXPECT_LT(structures(plain.candidates()), plain.candidates().size());  // twins without it
  for (const Candidate& c : diverse.candidates()) EXPECT_EQ(c.structure, key(c.finalState));
  // The best is the same structure's best: the key only thins the list out.
  EXPECT_EQ(key(diverse.candidates().front().finalState),
            key(plain.candidates().front().finalState));
}

// The key sees through interchangeable objects only: two equal cylinders swapped are one
// structure, a cylinder for a board is another.
TEST(DiverseCandidates, TheKeyIdentifiesEqualObjectsOnly) {
  const Generated g(8, 100);
  const StructureKey key = planner::structureKey(g.scene, *g.problem);
  std::vector<std::string> cylinders, boards;
  for (const scene::Object& o : g.scene.objects) {
    if (o.kind == scene::ObjectKind::kCylinder) cylinders.push_back(o.name);
    if (o.kind == scene::ObjectKind::kBoard) boards.push_back(o.name);
  }
  ASSERT_GE(cylinders.size(), 2u);
  ASSERT_GE(boards.size(), 1u);
  const logic::Problem& p = *g.problem;
  // A tower: the best final state of a short search (pillars and boards alternate in it).
  Mcts mcts(p, g.evaluator(), planner::searchOptionsFromScene(g.scene));
  mcts.run();
  const logic::State tower = mcts.candidates().front().finalState;
  // The state with two objects' names swapped in every atom.
  auto swapped = [&](const std::string& a, const std::string& b) {
    const logic::ObjectId ia = *p.findObject(a), ib = *p.findObject(b);
    std::vector<logic::Atom> atoms;
    for (const logic::Atom& x : tower.atoms()) {
      std::array<logic::ObjectId, logic::kMaxArity> args;
      for (int i = 0; i < logic::kMaxArity; ++i) {
        const logic::ObjectId o = x.arg(i);
        args[static_cast<size_t>(i)] = o == ia ? ib : o == ib ? ia : o;
      }
      atoms.push_back(logic::Atom::make(x.predicate(), args));
    }
    return logic::State(std::move(atoms));
  };
  // Every pair of equal cylinders swapped: one structure, another state (when either is used).
  const logic::State twin = swapped(cylinders[0], cylinders[1]);
  EXPECT_EQ(key(tower), key(twin));
  // A cylinder and a board swapped: what stands on what changes kind.
  for (const std::string& b : boards) {
    const logic::State mixed = swapped(cylinders[0], b);
    ASSERT_FALSE(mixed == tower);
    EXPECT_NE(key(tower), key(mixed)) << b;
  }
}

}  // namespace
}  // namespace lgp::search
