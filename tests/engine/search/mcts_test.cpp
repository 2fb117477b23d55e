// MCTS and random rollouts on the shipped 3-object tower: the best structure is found, a seed
// reproduces a run bit for bit, the cache is used, threads and failing evaluators behave.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "lgp/scene/generator.hpp"
#include "lgp/search/worker_pool.hpp"
#include "search_fixtures.hpp"

namespace lgp::search {
namespace {

using test::TowerScene;

Options tower3Options(Mode mode, int rollouts = 100) {
  Options o;
  o.mode = mode;
  o.rollouts = rollouts;
  o.seed = 7;
  return o;
}

bool hasAction(const Candidate& c, const std::string& prefix) {
  return std::any_of(c.actionTexts.begin(), c.actionTexts.end(),
                     [&](const std::string& a) { return a.rfind(prefix, 0) == 0; });
}

// The one thread limit: kMaxThreads threads are accepted, one more is refused in words that
// name the limit.
TEST(SearchOptions, ThreadsAreLimitedToKMaxThreads) {
  EXPECT_EQ(kMaxThreads, 256);
  Options o;
  std::string why;
  o.threads = kMaxThreads;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.threads = kMaxThreads + 1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "threads must be in 1..256, got 257");
}

TEST(SearchOptions, IsValidNamesTheField) {
  Options o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.rollouts = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("rollouts"), std::string::npos) << why;
  o = Options();
  o.threads = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("threads"), std::string::npos) << why;
  o = Options();
  o.exploration = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("exploration"), std::string::npos) << why;
  o = Options();
  o.rolloutStop = 1.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("rolloutStop"), std::string::npos) << why;
  o = Options();
  o.seconds = 0;
  EXPECT_FALSE(o.IsValid(nullptr));
  Mode m;
  EXPECT_TRUE(parseMode("random", &m));
  EXPECT_EQ(m, Mode::kRandom);
  EXPECT_FALSE(parseMode("uct", &m));
}

TEST(SearchOptions, ConstructorRejectsInvalidOptions) {
  TowerScene t;
  Options o;
  o.maxDepth = 0;
  EXPECT_THROW(Mcts(*t.problem, t.evaluator(), o), std::invalid_argument);
}

TEST(Rollout, ReachesATerminalStateAndRespectsTheStepLimit) {
  TowerScene t;
  RolloutWorkspace ws(*t.problem);
  Rng rng(3);
  for (int i = 0; i < 20; ++i) {
    logic::State s = t.problem->initialState();
    std::vector<logic::GroundAction> acts;
    bool terminal = false;
    const int steps = rollout(s, 100, rng, ws, acts, &terminal);
    EXPECT_TRUE(terminal);
    EXPECT_EQ(steps, static_cast<int>(acts.size()));
    EXPECT_GE(steps, 2);  // at least both cylinders onto the build table, or one and the board
    EXPECT_LE(steps, 3);  // every object is placed at most once
    // replaying the actions reaches the same state
    logic::State replay = t.problem->initialState();
    for (const auto& a : acts) {
      ASSERT_TRUE(logic::isApplicable(*t.problem, replay, a));
      replay = logic::apply(*t.problem, a, replay);
    }
    EXPECT_EQ(replay, s);
  }
  logic::State s = t.problem->initialState();
  std::vector<logic::GroundAction> acts;
  bool terminal = true;
  EXPECT_EQ(rollout(s, 1, rng, ws, acts, &terminal), 1);
  EXPECT_FALSE(terminal);
}

// rollout() counts the applicable actions and takes the k-th without listing them, and builds
// only the end state: it must make exactly the draws of the list form below, on one and on
// several words per object bitset, ending by terminal states and by the step limit.
TEST(Rollout, DrawsWhatIndexingTheApplicableListWould) {
  for (int objects : {6, 12, 25, 60, 90}) {
    scene::GeneratorOptions g;
    g.objects = objects;
    g.seed = static_cast<uint64_t>(500 + objects);
    g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
    const scene::Scene sc = scene::generateTowerProblem(g);
    const auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(g.domain));
    const logic::Problem problem = levels::towerProblem(sc, domain);
    RolloutWorkspace ws(problem);
    logic::Grounder listed(problem);
    std::vector<logic::GroundAction> list;
    for (int r = 0; r < 24; ++r) {
      const int limit = r % 3 == 0 ? 1 + r % 5 : 1000;
      const bool askTerminal = r % 2 == 0;
      const std::string what = std::to_string(objects) + " objects, rollout " + std::to_string(r);
      // The list form.
      Rng want(deriveSeed(g.seed, 0, static_cast<uint64_t>(r)));
      logic::State ws1 = problem.initialState();
      std::vector<logic::GroundAction> wantActs;
      bool wantTerminal = false;
      while (true) {
        listed.applicable(ws1, list);
        if (list.empty()) {
          wantTerminal = true;
          break;
        }
        if (static_cast<int>(wantActs.size()) == limit) break;
        const logic::GroundAction a = list[want.integer(static_cast<int>(list.size()))];
        ws1 = logic::apply(problem, a, ws1);
        wantActs.push_back(a);
      }
      // rollout().
      Rng got(deriveSeed(g.seed, 0, static_cast<uint64_t>(r)));
      logic::State s = problem.initialState();
      std::vector<logic::GroundAction> acts;
      bool terminal = !wantTerminal;
      const int steps = rollout(s, limit, got, ws, acts, askTerminal ? &terminal : nullptr);
      ASSERT_EQ(acts, wantActs) << what;
      EXPECT_EQ(steps, static_cast<int>(acts.size())) << what;
      EXPECT_EQ(s, ws1) << what;
      if (askTerminal) {
        EXPECT_EQ(terminal, wantTerminal) << what;
      }
      EXPECT_EQ(got.integer(1000000), want.integer(1000000)) << what << ": the same draws";
    }
  }
}

TEST(Rollout, DerivedSeedsDiffer) {
  std::set<uint64_t> seeds;
  for (uint64_t stream = 0; stream < 3; ++stream)
    for (uint64_t i = 0; i < 100; ++i) seeds.insert(deriveSeed(5, stream, i));
  seeds.insert(deriveSeed(6, 0, 0));
  EXPECT_EQ(seeds.size(), 301u);
  EXPECT_EQ(deriveSeed(5, 1, 9), deriveSeed(5, 1, 9));
}

// The oracle: every terminal state of tower3 evaluated. The board on both cylinders scores
// r = 21.2; the tallest construction, cylinder - board - cylinder (depth 3, r = 30.6), scores
// higher under the paper's reward (10 per level dominates 0.2 n^2 per support).
TEST(Tower3, ExhaustiveOracle) {
  TowerScene t;
  const auto finals = t.terminalStates();
  EXPECT_GE(finals.size(), 4u);
  const Evaluator eval = t.evaluator();
  bool sawBoardOnTwo = false;
  for (const logic::State& s : finals) {
    const Level1Result e = eval(test::request(s, evaluationSeed(7, s.hash())));
    const auto st = levels::structureFromState(t.scene, *t.problem, s);
    const int board = levels::bodyIndex(t.scene, "board1");
    if (st.supporters[board].size() == 2) {
      sawBoardOnTwo = true;
      EXPECT_TRUE(e.feasible());
      EXPECT_NEAR(e.reward, 21.2, 1e-9);
      EXPECT_EQ(e.depth, 2);
      EXPECT_LT(e.cost, 0.8);
    }
  }
  EXPECT_TRUE(sawBoardOnTwo);
  Level1Result best;
  test::bestTerminalScore(t, 7, &best);
  EXPECT_EQ(best.depth, 3);
  EXPECT_NEAR(best.reward, 30 + 0.2 * 3, 1e-9);
}

TEST(Tower3, MctsFindsTheBestStructure) {
  TowerScene t;
  Level1Result oracle;
  const double best = test::bestTerminalScore(t, 7, &oracle);
  Mcts mcts(*t.problem, t.evaluator(), tower3Options(Mode::kMcts));
  const StopReason stop = mcts.run();
  const Report r = mcts.report();
  ASSERT_NE(r.best(), nullptr);
  // tower3 has few sequences: MCTS expands all of them well before 100 rollouts
  EXPECT_EQ(stop, StopReason::kExhausted) << r.message;
  EXPECT_TRUE(r.counters.exhausted);
  EXPECT_LT(r.counters.iterations, 100);
  EXPECT_TRUE(r.best()->levels.level1.feasible());
  EXPECT_DOUBLE_EQ(r.best()->levels.level1.score, best);
  EXPECT_DOUBLE_EQ(r.best()->levels.level1.reward, oracle.reward);
  EXPECT_TRUE(hasAction(*r.best(), "(place-board-on-1 board1 table cyl"));
  EXPECT_TRUE(hasAction(*r.best(), "(place-pillar-on-board cyl"));
  EXPECT_EQ(r.best()->levels.level1.poses.size(), 5u);  // 2 tables + 3 objects
  // the board-on-both-cylinders structure is among the candidates with r = 21.2
  const bool found = std::any_of(r.candidates.begin(), r.candidates.end(), [](const Candidate& c) {
    return hasAction(c, "(place-board-on-2 board1") &&
           std::abs(c.levels.level1.reward - 21.2) < 1e-9;
  });
  EXPECT_TRUE(found);
  // candidates are distinct final states, ranked
  std::set<uint64_t> hashes;
  for (const Candidate& c : r.candidates) hashes.insert(c.stateHash);
  EXPECT_EQ(hashes.size(), r.candidates.size());
  EXPECT_TRUE(std::is_sorted(r.candidates.begin(), r.candidates.end(), betterCandidate));
}

TEST(Tower3, RandomRolloutsFindTheBestStructure) {
  TowerScene t;
  const double best = test::bestTerminalScore(t, 7);
  Mcts search(*t.problem, t.evaluator(), tower3Options(Mode::kRandom, 60));
  EXPECT_EQ(search.run(), StopReason::kRollouts);
  const Report r = search.report();
  EXPECT_EQ(r.counters.iterations, 60);
  EXPECT_EQ(r.counters.rollouts, 60);
  ASSERT_NE(r.best(), nullptr);
  EXPECT_DOUBLE_EQ(r.best()->levels.level1.score, best);
  // the rollouts' sequences are recorded in the tree, sharing prefixes
  EXPECT_GT(r.counters.nodes, 4);
  EXPECT_EQ(search.tree().root().visits, 60);
  int leafVisits = 0;
  for (const Node& n : search.tree().nodes())
    if (n.children.empty()) leafVisits += n.visits;
  EXPECT_EQ(leafVisits, 60);
}

TEST(Tower3, CacheHitsAreCounted) {
  TowerScene t;
  const size_t distinct = t.terminalStates().size();
  Mcts search(*t.problem, t.evaluator(), tower3Options(Mode::kRandom, 50));
  search.run();
  const Counters c = search.counters();
  // every final state is solved once; the other iterations hit the cache
  EXPECT_LE(static_cast<size_t>(c.levels[0].evaluations), distinct);
  EXPECT_EQ(c.levels[0].evaluations, c.cacheEntries);
  EXPECT_EQ(c.cacheHits, c.iterations - c.levels[0].evaluations);
  EXPECT_GT(c.cacheHits, 30);

  Options noCache = tower3Options(Mode::kRandom, 50);
  noCache.cache = false;
  Mcts uncached(*t.problem, t.evaluator(), noCache);
  uncached.run();
  EXPECT_EQ(uncached.counters().cacheHits, 0);
  EXPECT_EQ(uncached.counters().levels[0].evaluations, 50);
  // a cache hit returns exactly what a new solve gives: the same results either way
  ASSERT_EQ(uncached.candidates().size(), search.candidates().size());
  for (size_t i = 0; i < search.candidates().size(); ++i) {
    EXPECT_EQ(uncached.candidates()[i].stateHash, search.candidates()[i].stateHash);
    EXPECT_EQ(uncached.candidates()[i].levels.level1.score,
              search.candidates()[i].levels.level1.score);
  }
}

void expectSameRun(const Mcts& a, const Mcts& b) {
  ASSERT_EQ(a.tree().size(), b.tree().size());
  for (int i = 0; i < a.tree().size(); ++i) {
    const Node& x = a.tree().node(i);
    const Node& y = b.tree().node(i);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.actionText, y.actionText);
    EXPECT_EQ(x.visits, y.visits);
    EXPECT_EQ(x.valueSum, y.valueSum);  // bit-identical, not just close
    EXPECT_EQ(x.best, y.best);
    EXPECT_EQ(x.levels[0].cost, y.levels[0].cost);
    EXPECT_EQ(x.bestEvaluation, y.bestEvaluation);  // the same evaluation explains it
    EXPECT_EQ(x.bestStateHash, y.bestStateHash);
  }
  ASSERT_EQ(a.candidates().size(), b.candidates().size());
  for (size_t i = 0; i < a.candidates().size(); ++i) {
    const Candidate& x = a.candidates()[i];
    const Candidate& y = b.candidates()[i];
    EXPECT_EQ(x.actionTexts, y.actionTexts);
    EXPECT_EQ(x.levels.level1.score, y.levels.level1.score);
    EXPECT_EQ(x.levels.level1.cost, y.levels.level1.cost);
    ASSERT_EQ(x.levels.level1.poses.size(), y.levels.level1.poses.size());
    for (size_t k = 0; k < x.levels.level1.poses.size(); ++k) {
      EXPECT_EQ(x.levels.level1.poses[k].pos, y.levels.level1.poses[k].pos);
      EXPECT_EQ(x.levels.level1.poses[k].rot.coeffs(), y.levels.level1.poses[k].rot.coeffs());
    }
  }
  EXPECT_EQ(a.counters().cacheHits, b.counters().cacheHits);
  EXPECT_EQ(a.counters().iterations, b.counters().iterations);
}

TEST(Tower3, SameSeedOneThreadIsBitIdentical) {
  TowerScene t;
  for (Mode mode : {Mode::kMcts, Mode::kRandom}) {
    Options o = tower3Options(mode, 40);
    Mcts a(*t.problem, t.evaluator(), o);
    Mcts b(*t.problem, t.evaluator(), o);
    a.run();
    // b in pieces: the same iterations in several run() calls give the same search
    b.run(7);
    b.run(13);
    b.run();
    expectSameRun(a, b);
    // a different seed explores differently (random mode: other rollouts)
    if (mode == Mode::kRandom) {
      o.seed = 8;
      Mcts c(*t.problem, t.evaluator(), o);
      c.run();
      bool differs = c.tree().size() != a.tree().size();
      for (int i = 0; !differs && i < a.tree().size(); ++i)
        differs = a.tree().node(i).visits != c.tree().node(i).visits;
      EXPECT_TRUE(differs);
    }
  }
}

// Not required, but true by construction: results are backed up in submission order, so with
// several threads a run depends on (seed, threads) only, not on timing.
TEST(Tower6, SameSeedAndThreadsReproduce) {
  TowerScene t("assets/scenes/tower6.yaml");
  Options o = tower3Options(Mode::kMcts, 80);
  o.threads = 3;
  Mcts a(*t.problem, t.evaluator(), o);
  Mcts b(*t.problem, t.evaluator(), o);
  a.run();
  b.run();
  expectSameRun(a, b);
}

TEST(Tower3, ResetRepeatsTheRun) {
  TowerScene t;
  Mcts a(*t.problem, t.evaluator(), tower3Options(Mode::kMcts, 30));
  Mcts b(*t.problem, t.evaluator(), tower3Options(Mode::kMcts, 30));
  a.run();
  b.run(5);
  b.reset();
  EXPECT_EQ(b.tree().size(), 1);
  EXPECT_EQ(b.counters().iterations, 0);
  b.run();
  expectSameRun(a, b);
}

TEST(Tower3, ThreadsFindTheSameBest) {
  TowerScene t;
  const double best = test::bestTerminalScore(t, 7);
  for (Mode mode : {Mode::kMcts, Mode::kRandom}) {
    Options o = tower3Options(mode, 60);
    o.threads = 3;
    Mcts search(*t.problem, t.evaluator(), o);
    search.run();
    const Report r = search.report();
    ASSERT_NE(r.best(), nullptr) << modeName(mode);
    EXPECT_DOUBLE_EQ(r.best()->levels.level1.score, best) << modeName(mode);
    EXPECT_EQ(search.tree().root().inFlight, 0);
    EXPECT_EQ(r.counters.cacheHits + r.counters.levels[0].evaluations, r.counters.iterations);
  }
}

TEST(Tower3, RunStopsAtTheAskedIterationsAndResumes) {
  TowerScene t;
  Mcts search(*t.problem, t.evaluator(), tower3Options(Mode::kRandom, 20));
  EXPECT_EQ(search.run(5), StopReason::kIterations);
  EXPECT_EQ(search.iterations(), 5);
  int calls = 0;
  EXPECT_EQ(search.run(-1, [&](const Mcts& m) { return ++calls < 3 && m.iterations() > 0; }),
            StopReason::kStopped);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(search.iterations(), 8);
  EXPECT_EQ(search.run(), StopReason::kRollouts);
  EXPECT_EQ(search.iterations(), 20);
  EXPECT_TRUE(search.finished());
  EXPECT_EQ(search.run(), StopReason::kRollouts);  // nothing more to do
  EXPECT_EQ(search.iterations(), 20);
  Options more = search.options();
  more.rollouts = 25;
  search.setOptions(more);
  search.run();
  EXPECT_EQ(search.iterations(), 25);
}

TEST(Tower3, SecondsBudgetStopsTheSearch) {
  TowerScene t;
  Options o = tower3Options(Mode::kRandom, 1000000);
  o.seconds = 0.2;
  // an evaluator that takes 10 ms: the budget, not the rollouts, ends the run
  Evaluator slow = [&](const EvaluationRequest& r) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return t.evaluator()(r);
  };
  o.cache = false;
  Mcts search(*t.problem, slow, o);
  EXPECT_EQ(search.run(), StopReason::kSeconds);
  EXPECT_GT(search.iterations(), 3);
  EXPECT_LT(search.iterations(), 100);
  EXPECT_GE(search.counters().seconds, 0.2);
}

// Solver options whose every Newton iteration sleeps `ms` and whose steps are bounded by 1e-6
// (the bound never grows): one solve runs to maxIterations, (its iterations) x ms, unless
// something stops it.
optim::Options slowSolverOptions(int ms) {
  optim::Options o = planner::searchEndSpaceSolverOptions();
  o.maxStep = 1e-6;
  o.stepIncrease = 1.0;
  o.infeasibleStallIterations = 1000;
  o.callback = [ms](const optim::IterationRecord&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    return optim::CallbackResult::kContinue;
  };
  return o;
}

// The time budget reaches into a solve in flight: a search whose one solve takes far longer
// than its budget returns within the budget and one Newton iteration, and the unfinished solve
// becomes no candidate (nothing evaluated), on the search thread and on the pool alike.
TEST(TimeBudget, StopsASolveInFlight) {
  TowerScene t;
  // The same solve, not slowed: it runs this many iterations; slowed by 100 ms each it would take
  // at least 10x the bound asserted below.
  optim::Options fast = slowSolverOptions(0);
  fast.callback = nullptr;
  const logic::State full = [&] {
    std::vector<logic::State> all = t.terminalStates();
    return *std::max_element(all.begin(), all.end(), [](const auto& a, const auto& b) {
      return a.atoms().size() < b.atoms().size();
    });
  }();
  const Level1Result reference =
      planner::level1Evaluator(t.scene, *t.problem, fast)(test::request(full, 1));
  const double bound = 2.0;  // s: the budget (0.2 s), one iteration (0.1 s), a loaded machine
  ASSERT_GE(reference.solverIterations * 0.1, 10 * bound) << reference.termination;

  for (int threads : {1, 2}) {
    Options o = tower3Options(Mode::kRandom, 1000);
    o.seconds = 0.2;
    o.threads = threads;
    o.maxDepth = 100;
    Mcts search(*t.problem, planner::level1Evaluator(t.scene, *t.problem, slowSolverOptions(100)),
                o);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(search.run(), StopReason::kSeconds);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(took, bound) << threads << " threads";
    const Report r = search.report();
    EXPECT_TRUE(r.candidates.empty()) << threads << " threads";
    EXPECT_EQ(r.counters.iterations, 0);
    EXPECT_EQ(r.counters.levels[0].evaluations, 0);
    EXPECT_GE(r.counters.interrupted, 1);
    EXPECT_NE(r.message.find("stopped unfinished"), std::string::npos) << r.message;
  }
}

// A request whose deadline has passed is not solved; one cancelled mid-solve is reported as
// interrupted and infeasible, never feasible.
TEST(TimeBudget, EvaluatorReportsAnInterruptedSolve) {
  TowerScene t;
  const logic::State s = t.terminalStates().front();
  EvaluationRequest late = test::request(s, 1);
  late.deadline = std::chrono::steady_clock::now();
  const Level1Result e = t.evaluator()(late);
  EXPECT_TRUE(e.interrupted);
  EXPECT_FALSE(e.feasible());
  EXPECT_EQ(e.solverIterations, 0);

  std::atomic<bool> cancel{false};
  EvaluationRequest paused = test::request(s, 1);
  paused.cancel = &cancel;
  optim::Options o = slowSolverOptions(0);
  o.callback = [&cancel](const optim::IterationRecord& it) {
    if (it.iteration == 2) cancel = true;  // a Pause during the third iteration: the last
    return optim::CallbackResult::kContinue;
  };
  const Level1Result c = planner::level1Evaluator(t.scene, *t.problem, o)(paused);
  EXPECT_TRUE(c.interrupted);
  EXPECT_FALSE(c.feasible());
  EXPECT_EQ(c.termination, "cancelled");
  EXPECT_EQ(c.solverIterations, 3);
  EXPECT_NE(c.reason.find("stopped unfinished"), std::string::npos) << c.reason;
}

// The simplification of the best plan stops at the time budget too: on random100, a sequence of
// about 100 actions, each drop a 50 ms solve that ignores the deadline would take 5 s.
TEST(TimeBudget, SimplificationStopsAtTheBudget) {
  TowerScene t("assets/scenes/random100.yaml");
  std::atomic<int> calls{0};
  Evaluator synthetic = [&calls](const EvaluationRequest& r) {
    ++calls;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    Level1Result e;
    e.status = LevelStatus::kFeasible;
    e.score = 1.0;  // every shorter sequence is as good: the scan drops action after action
    e.reward = static_cast<double>(r.actions.size());
    return e;
  };
  Options o = tower3Options(Mode::kRandom, 1);
  o.seconds = 0.3;
  Mcts search(*t.problem, synthetic, o);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(search.run(), StopReason::kSeconds);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Report r = search.report();
  ASSERT_EQ(r.candidates.size(), 1u);
  ASSERT_GE(r.candidates.front().actions.size(), 40u);  // simplification was cut short
  EXPECT_LT(took, 2.0);
  EXPECT_LT(calls.load(), 20);
  EXPECT_TRUE(r.candidates.front().levels.level1.feasible());
  EXPECT_EQ(r.counters.iterations, 1);
}

TEST(Evaluator, ExceptionPropagatesFromTheSearchThreadAndThePool) {
  TowerScene t;
  for (int threads : {1, 2}) {
    std::atomic<int> calls{0};
    Evaluator failing = [&](const EvaluationRequest&) -> Level1Result {
      if (++calls >= 3) throw std::runtime_error("solver exploded");
      Level1Result e;
      e.status = LevelStatus::kFeasible;
      return e;
    };
    Options o = tower3Options(Mode::kRandom, 50);
    o.cache = false;
    o.threads = threads;
    Mcts search(*t.problem, failing, o);
    try {
      search.run();
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "solver exploded");
    }
  }
}

// What the search asks: level 1 of the whole sequence (tree part and rollout), its final state
// and the seed of that state, on the caller's thread and on the pool alike.
TEST(Evaluator, RequestCarriesTheSequenceTheStateTheSeedAndTheLevel) {
  TowerScene t;
  for (int threads : {1, 2}) {
    std::mutex mutex;
    std::vector<EvaluationRequest> seen;
    Evaluator recording = [&](const EvaluationRequest& r) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        seen.push_back(r);
      }
      Level1Result e;
      e.status = LevelStatus::kFeasible;
      e.score = e.reward = static_cast<double>(r.actions.size());
      e.depth = static_cast<int>(r.actions.size());
      return e;
    };
    for (Mode mode : {Mode::kGuided, Mode::kMcts, Mode::kRandom}) {
      seen.clear();
      Options o = tower3Options(mode, 20);
      o.seed = 11;
      o.threads = threads;
      o.cache = false;
      o.simplify = false;
      Mcts search(*t.problem, recording, o);
      search.run();
      ASSERT_EQ(static_cast<int>(seen.size()), search.iterations()) << modeName(mode);
      for (const EvaluationRequest& r : seen) {
        EXPECT_EQ(r.level, 1);
        logic::State s = t.problem->initialState();
        ASSERT_EQ(r.actionTexts.size(), r.actions.size());
        for (size_t i = 0; i < r.actions.size(); ++i) {
          ASSERT_TRUE(logic::isApplicable(*t.problem, s, r.actions[i]));
          s = logic::apply(*t.problem, r.actions[i], s);
          EXPECT_EQ(r.actionTexts[i], logic::toString(*t.problem, r.actions[i]));
        }
        EXPECT_EQ(s, r.finalState);
        EXPECT_EQ(r.seed, evaluationSeed(11, r.finalState.hash()));
      }
    }
  }
}

// A level-1 result lands in the level-1 slots: the candidate's levels.level1, the tree nodes'
// levels[0] and the counters' levels[0]; levels 2 and 3 stay not requested and empty.
TEST(Evaluator, ResultsLandInTheLevelOneSlot) {
  TowerScene t;
  Evaluator synthetic = [&](const EvaluationRequest& r) {
    Level1Result e;
    e.status = r.actions.size() % 2 ? LevelStatus::kFeasible : LevelStatus::kInfeasible;
    e.reason = e.feasible() ? "" : "even";
    e.score = e.reward = static_cast<double>(r.actions.size());
    e.cost = 0.5;
    e.termination = "converged";
    e.solverIterations = 7;
    e.seconds = 1e-3;
    return e;
  };
  Options o = tower3Options(Mode::kMcts, 30);
  o.simplify = false;  // its solves count in the times, not in the evaluations
  Mcts search(*t.problem, synthetic, o);
  search.run();
  const Report r = search.report();
  ASSERT_FALSE(r.candidates.empty());
  for (const Candidate& c : r.candidates) {
    EXPECT_EQ(c.levels.level1.feasible(), c.actions.size() % 2 == 1);
    EXPECT_EQ(c.levels.level1.reason, c.levels.level1.feasible() ? "" : "even");
    EXPECT_EQ(c.levels.level1.score, static_cast<double>(c.actions.size()));
    EXPECT_EQ(c.levels.level1.solverIterations, 7);
    EXPECT_EQ(&c.levels.at(1), static_cast<const LevelResult*>(&c.levels.level1));
    EXPECT_EQ(c.levels.level2.status, LevelStatus::kNotRequested);
    EXPECT_EQ(c.levels.level3.status, LevelStatus::kNotRequested);
    EXPECT_FALSE(c.trajectory);
    // the final state comes with the candidate (the workbench replays nothing)
    logic::State replay = t.problem->initialState();
    for (const logic::GroundAction& a : c.actions) replay = logic::apply(*t.problem, a, replay);
    EXPECT_EQ(c.finalState, replay);
    EXPECT_EQ(c.finalState.hash(), c.stateHash);
  }
  const LevelCounters& l1 = r.counters.levels[0];
  EXPECT_EQ(l1.evaluations, r.counters.iterations - static_cast<int>(r.counters.cacheHits));
  EXPECT_GT(l1.feasible, 0);
  EXPECT_LT(l1.feasible, l1.evaluations);
  EXPECT_NEAR(l1.seconds, 1e-3 * l1.evaluations, 1e-12);
  EXPECT_EQ(l1.medianSeconds, 1e-3);
  for (int level : {1, 2}) {
    EXPECT_EQ(r.counters.levels[level].evaluations, 0);
    EXPECT_EQ(r.counters.levels[level].seconds, 0.0);
  }
  EXPECT_EQ(search.tree().root().levels[0].evaluations, r.counters.iterations);
  for (const Node& n : search.tree().nodes()) {
    EXPECT_EQ(n.levels[1].evaluations, 0);
    EXPECT_EQ(n.levels[2].evaluations, 0);
  }
}

// An evaluator that does not solve what it is asked is a programmer error.
TEST(Evaluator, UnsolvedResultIsAnError) {
  TowerScene t;
  Evaluator lazy = [](const EvaluationRequest&) { return Level1Result(); };  // not requested
  Mcts search(*t.problem, lazy, tower3Options(Mode::kMcts, 5));
  try {
    search.run();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "search: the evaluator returned a level-1 result with status 'not requested'");
  }
}

TEST(LevelStatus, NamesParseBack) {
  for (LevelStatus s : {LevelStatus::kNotRequested, LevelStatus::kPending, LevelStatus::kRunning,
                        LevelStatus::kFeasible, LevelStatus::kInfeasible, LevelStatus::kFailed}) {
    LevelStatus back = LevelStatus::kFailed;
    ASSERT_TRUE(parseLevelStatus(levelStatusName(s), &back)) << levelStatusName(s);
    EXPECT_EQ(back, s);
  }
  LevelStatus unchanged = LevelStatus::kPending;
  EXPECT_FALSE(parseLevelStatus("done", &unchanged));
  EXPECT_EQ(unchanged, LevelStatus::kPending);
  EXPECT_STREQ(levelStatusName(LevelStatus::kNotRequested), "not requested");
}

// A synthetic evaluator on tower3 where the best end is a specific, rare sequence: MCTS must
// steer towards it through backed-up values rather than stumble on it.
TEST(Mcts, UsesBackedUpValues) {
  TowerScene t;
  const auto board = *t.problem->findObject("board1");
  const auto onPred = *t.problem->domain().findPredicate("supports");
  const auto cyl1 = *t.problem->findObject("cyl1");
  Evaluator synthetic = [&](const EvaluationRequest& r) {
    const logic::State& s = r.finalState;
    Level1Result e;
    e.status = LevelStatus::kFeasible;
    // score 10 when board1 rests on cyl1 only, 1 otherwise
    const bool onCyl1 = s.holds(logic::Atom::make(onPred, {cyl1, board}));
    int supporters = 0;
    for (const auto& a : s.atoms(onPred))
      if (a.arg(1) == board) ++supporters;
    e.score = e.reward = (onCyl1 && supporters == 1) ? 10.0 : 1.0;
    return e;
  };
  Mcts search(*t.problem, synthetic, tower3Options(Mode::kMcts, 200));
  search.run();
  const Report r = search.report();
  ASSERT_NE(r.best(), nullptr);
  EXPECT_EQ(r.best()->levels.level1.score, 10.0);
  EXPECT_TRUE(hasAction(*r.best(), "(place-board-on-1 board1 table cyl1"));
  // the root's mean lies between the worst and the best value, and its best is the best
  EXPECT_EQ(search.tree().root().best, 10.0);
  EXPECT_GT(search.tree().root().mean(), 1.0);
  EXPECT_LT(search.tree().root().mean(), 10.0);
}

// tower6 (3 cylinders, 2 boards, a block): too many sequences to stumble on the best by
// chance in a few rollouts. MCTS reaches the exhaustive optimum and, by exploiting backed-up
// values, samples better sequences on average than random rollouts do. block1 starts on board2,
// so board2 moves only after block1 (only a clear object is picked up): 405 terminal states,
// and the optimum (the five-high tower, reward 51.8) needs about 400 iterations with seed 7.
TEST(Tower6, MctsReachesTheOptimumAndExploitsIt) {
  TowerScene t("assets/scenes/tower6.yaml");
  Level1Result oracle;
  const double best = test::bestTerminalScore(t, 7, &oracle);
  Mcts mcts(*t.problem, t.evaluator(), tower3Options(Mode::kMcts, 1000));
  mcts.run();
  ASSERT_NE(mcts.report().best(), nullptr);
  // the optimal structure (its reward); the geometry of a mirror-image variant may cost a
  // little more
  EXPECT_DOUBLE_EQ(mcts.report().best()->levels.level1.reward, oracle.reward);
  EXPECT_GE(mcts.report().best()->levels.level1.score, best - 0.1);
  Mcts random(*t.problem, t.evaluator(), tower3Options(Mode::kRandom, 500));
  random.run();
  ASSERT_NE(random.report().best(), nullptr);
  EXPECT_LE(random.report().best()->levels.level1.score, best);
  // the root's mean is the average value of all sampled sequences
  EXPECT_GT(mcts.tree().root().mean(), random.tree().root().mean());
}

// What rolloutStop is for: on a generated 60-object problem full rollouts place (nearly) every
// object, crowd the build table and give no feasible structure in 40 iterations; geometric
// rollouts (stop 0.1) evaluate structures of every size, find feasible ones and take fewer
// symbolic steps per rollout.
TEST(RolloutStop, FindsFeasibleStructuresWhereFullRolloutsCannot) {
  scene::GeneratorOptions g;
  g.objects = 60;
  g.seed = 5;
  g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
  const scene::Scene sc = scene::generateTowerProblem(g);
  auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(g.domain));
  const logic::Problem problem = levels::towerProblem(sc, domain);
  const Evaluator eval =
      planner::level1Evaluator(sc, problem, planner::searchEndSpaceSolverOptions());
  auto run = [&](double stop) {
    Options o;
    o.mode = Mode::kMcts;
    o.rollouts = 40;
    o.seed = 3;
    o.rolloutStop = stop;
    o.seconds = std::numeric_limits<double>::infinity();  // 40 iterations, however slow (TSan)
    Mcts mcts(problem, eval, o);
    mcts.run();
    return std::make_pair(mcts.report().counters, mcts.report().best()->levels.level1);
  };
  const auto [fullCounters, fullBest] = run(0.0);
  const auto [shortCounters, shortBest] = run(0.1);
  EXPECT_EQ(fullCounters.levels[0].feasible, 0);
  EXPECT_FALSE(fullBest.feasible());
  EXPECT_GT(shortCounters.levels[0].feasible, 10);
  EXPECT_TRUE(shortBest.feasible());
  EXPECT_GE(shortBest.depth, 3);
  EXPECT_LT(shortCounters.rolloutSteps * 3, fullCounters.rolloutSteps);
}

TEST(EvaluationCache, KeysByCanonicalState) {
  TowerScene t;
  EvaluationCache cache(2);
  const logic::State s0 = t.problem->initialState();
  // the same atoms in another order are the same key
  std::vector<logic::Atom> atoms(s0.atoms().begin(), s0.atoms().end());
  std::reverse(atoms.begin(), atoms.end());
  const logic::State same(atoms);
  EXPECT_EQ(cache.find(s0), -1);
  const int slot = cache.insertPending(s0);
  ASSERT_EQ(slot, 0);
  EXPECT_FALSE(cache.ready(slot));
  EXPECT_EQ(cache.find(same), slot);
  Level1Result e;
  e.score = 4.5;
  cache.fulfil(slot, e);
  EXPECT_TRUE(cache.ready(slot));
  EXPECT_EQ(cache.result(cache.find(same)).score, 4.5);
  EXPECT_EQ(cache.hits(), 2);
  EXPECT_EQ(cache.misses(), 1);
  // capacity
  atoms.pop_back();
  EXPECT_EQ(cache.insertPending(logic::State(atoms)), 1);
  atoms.pop_back();
  EXPECT_EQ(cache.insertPending(logic::State(atoms)), -1);
  EXPECT_EQ(cache.size(), 2u);
}

TEST(WorkerPool, RunsTasksAndCarriesExceptions) {
  WorkerPool pool(3);
  std::vector<std::future<int>> results;
  for (int i = 0; i < 20; ++i) results.push_back(pool.submit([i] { return i * i; }));
  auto failing = pool.submit([]() -> int { throw std::logic_error("task failed"); });
  for (int i = 0; i < 20; ++i) EXPECT_EQ(results[i].get(), i * i);
  EXPECT_THROW(failing.get(), std::logic_error);
  EXPECT_GE(hardwareThreads(), 1);
}

}  // namespace
}  // namespace lgp::search
