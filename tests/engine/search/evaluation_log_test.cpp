// The evaluation log (search/evaluation_log.hpp): every visited node's best value is the value of
// the evaluation it records, that evaluation's sequence passes through the node and reaches the
// recorded final state, the cache flags say what the cache did, and reset() starts a new log.
#include "lgp/search/evaluation_log.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_set>
#include <vector>

#include "search_fixtures.hpp"

namespace lgp::search {
namespace {

using test::TowerScene;

// A synthetic level-1 evaluator that is a pure function of the final state: a score spread over
// [0, 10) by the state's hash, feasible for two thirds of the states. Cheap, so the searches
// below run thousands of iterations; deterministic, so a state evaluated again gives the value
// the search backed up.
Level1Result hashEvaluation(const EvaluationRequest& r) {
  const std::uint64_t h = r.finalState.hash();
  Level1Result e;
  e.status = h % 3 == 0 ? LevelStatus::kInfeasible : LevelStatus::kFeasible;
  e.reward =
      static_cast<double>((h >> 8) % 1000) / 100.0 + static_cast<double>(r.finalState.size());
  e.cost = static_cast<double>((h >> 20) % 100) / 1000.0;
  e.score = e.reward - e.cost;
  if (!e.feasible()) e.reason = "synthetic";
  return e;
}

double valueOf(const Level1Result& e, const Options& o) {
  return e.score - (e.feasible() ? 0.0 : o.infeasiblePenalty);
}

logic::State replay(const logic::Problem& p, const std::vector<logic::GroundAction>& actions,
                    size_t count) {
  logic::State s = p.initialState();
  for (size_t i = 0; i < count; ++i) {
    EXPECT_TRUE(logic::isApplicable(p, s, actions[i])) << "action " << i << " not applicable";
    s = logic::apply(p, actions[i], s);
  }
  return s;
}

struct LogStats {
  int leafIsDescendant = 0;  // visited nodes whose best came from a deeper node
  int withRollout = 0;       // ... whose best sequence goes on beyond the tree
  int infeasible = 0;        // ... whose best evaluation was infeasible
  int fromCache = 0;         // ... whose best came from a cache hit
};

// For every node of `m`: visited nodes name a record whose value is their best, whose final
// state (the replayed sequence) is the recorded one and evaluates to that value, and whose
// sequence passes through the node; unvisited ones name none.
void expectBestIsRecorded(const Mcts& m, const logic::Problem& p, const Evaluator& eval,
                          const std::string& what, LogStats* stats = nullptr) {
  LogStats st;
  const Tree& tree = m.tree();
  const EvaluationLog& log = m.evaluationLog();
  EXPECT_EQ(log.nodes(), tree.size()) << what;
  std::map<int, double> reevaluated;  // record -> value of the replayed state
  double top = -1e300;
  for (int id = 0; id < tree.size(); ++id) {
    const Node& n = tree.node(id);
    const std::string where = what + ", node " + std::to_string(id);
    // The log's skeleton is the tree's: the same actions from the root.
    EXPECT_EQ(log.treeActions(id), tree.actions(id)) << where;
    if (n.visits == 0) {
      EXPECT_EQ(n.bestEvaluation, -1) << where;
      continue;
    }
    ASSERT_GE(n.bestEvaluation, 0) << where;
    ASSERT_LT(n.bestEvaluation, log.size()) << where;
    std::vector<logic::GroundAction> actions;
    const EvaluationRecord r = log.record(n.bestEvaluation, &actions);
    EXPECT_EQ(r.value, n.best) << where;  // bit for bit: the value that was backed up
    EXPECT_EQ(r.stateHash, n.bestStateHash) << where;
    EXPECT_EQ(r.actions(), n.bestActions) << where;
    EXPECT_EQ(static_cast<int>(actions.size()), r.actions()) << where;
    EXPECT_EQ(r.cacheHit, n.bestFromCache) << where;
    EXPECT_EQ(r.feasible, n.levels[0].feasible) << where;
    // The leaf is the node or a descendant, and the sequence starts with the node's path.
    int up = r.leaf;
    while (up > id) up = tree.node(up).parent;
    EXPECT_EQ(up, id) << where << ": leaf " << r.leaf << " is not below it";
    EXPECT_EQ(r.depth, tree.node(r.leaf).depth) << where;
    ASSERT_GE(actions.size(), static_cast<size_t>(n.depth)) << where;
    EXPECT_EQ(replay(p, actions, static_cast<size_t>(n.depth)).hash(), n.stateHash) << where;
    // The whole sequence reaches the recorded final state, which evaluates to the node's best.
    auto it = reevaluated.find(n.bestEvaluation);
    if (it == reevaluated.end()) {
      const logic::State final = replay(p, actions, actions.size());
      EXPECT_EQ(final.hash(), r.stateHash) << where;
      EvaluationRequest q;
      q.actions = actions;
      q.finalState = final;
      q.seed = evaluationSeed(m.options().seed, final.hash());
      it = reevaluated.emplace(n.bestEvaluation, valueOf(eval(q), m.options())).first;
    }
    EXPECT_EQ(it->second, n.best) << where;
    top = std::max(top, n.best);
    st.leafIsDescendant += r.leaf != id;
    st.withRollout += !r.rollout.empty();
    st.infeasible += !r.feasible;
    st.fromCache += r.cacheHit;
  }
  // The root saw every backup: its best is the best record.
  double best = -1e300;
  for (int i = 0; i < log.size(); ++i) best = std::max(best, log.record(i).value);
  if (tree.root().visits > 0) {
    EXPECT_EQ(best, tree.root().best) << what;
    EXPECT_EQ(top, tree.root().best) << what;
  }
  // Only backups that raised a node's best are recorded.
  EXPECT_LE(log.size(), m.iterations()) << what;
  if (stats) *stats = st;
}

TEST(EvaluationLog, EveryVisitedNodesBestIsTheValueOfItsRecordedEvaluation) {
  TowerScene t("assets/scenes/tower6.yaml");
  const Evaluator eval = hashEvaluation;
  for (Mode mode : {Mode::kRandom, Mode::kMcts, Mode::kGuided}) {
    for (int threads : {1, 3}) {
      Options o;
      o.mode = mode;
      o.rollouts = 1500;
      o.seed = 5;
      o.threads = threads;
      o.boundStop = false;
      const std::string what =
          std::string(modeName(mode)) + ", " + std::to_string(threads) + " threads";
      Mcts m(*t.problem, eval, o);
      // Many iterations in pieces: the records made early stay right as the tree grows.
      m.run(100);
      expectBestIsRecorded(m, *t.problem, eval, what + ", 100 iterations");
      m.run();
      LogStats st;
      expectBestIsRecorded(m, *t.problem, eval, what, &st);
      ASSERT_GT(m.iterations(), 200) << what;
      // What the checks above covered: nodes explained by a deeper node and by rollouts, by
      // infeasible evaluations and by cache hits (random mode rolls out from the root only, and
      // guided mode prunes nodes whose own state is infeasible).
      EXPECT_GT(st.leafIsDescendant, 0) << what;
      if (mode != Mode::kRandom) {
        EXPECT_GT(st.withRollout, 0) << what;
      }
      EXPECT_GT(st.infeasible, 0) << what;
      EXPECT_GT(st.fromCache, 0) << what;
    }
  }
}

// With the real level-1 evaluator: the replayed final state, solved again with the search's
// seed, gives every node's best to the bit (a solve is a function of the state and the seed).
TEST(EvaluationLog, TheRecordedStateSolvedAgainGivesTheNodesBest) {
  TowerScene t;
  Options o;
  o.mode = Mode::kRandom;
  o.rollouts = 40;
  o.seed = 7;
  Mcts m(*t.problem, t.evaluator(), o);
  m.run();
  LogStats st;
  expectBestIsRecorded(m, *t.problem, t.evaluator(), "tower3 random", &st);
  EXPECT_GT(st.leafIsDescendant, 0);
  EXPECT_GT(st.fromCache, 0);
}

// Cache flags: a record that is not a cache hit is the first evaluation of its state among the
// records, one that is a hit has a state the evaluator solved; without the cache, nothing is a
// hit. A node's lastFromCache follows the latest backup.
TEST(EvaluationLog, CacheFlagsSayWhatTheCacheDid) {
  // tower6 rolled out to terminal states: many sequences end in the same structure.
  TowerScene t("assets/scenes/tower6.yaml");
  const logic::Problem& problem = *t.problem;
  for (bool cache : {true, false}) {
    auto solved = std::make_shared<std::unordered_set<std::uint64_t>>();
    const Evaluator eval = [solved](const EvaluationRequest& r) {
      solved->insert(r.finalState.hash());
      return hashEvaluation(r);
    };
    Options o;
    o.mode = Mode::kMcts;
    o.rollouts = 400;
    o.seed = 3;
    o.cache = cache;
    o.simplify = false;
    o.rolloutStop = 0;
    Mcts m(problem, eval, o);
    // One iteration at a time: the root's lastFromCache says whether that one hit the cache.
    int hitsSeen = 0;
    for (int i = 0; i < 400 && !m.finished(); ++i) {
      const std::int64_t before = m.counters().cacheHits;
      m.run(1);
      const bool hit = m.counters().cacheHits > before;
      hitsSeen += hit;
      ASSERT_EQ(m.tree().root().lastFromCache, hit) << "iteration " << i;
    }
    if (cache) {
      EXPECT_GT(hitsSeen, 20);
    } else {
      EXPECT_EQ(hitsSeen, 0);
    }
    const EvaluationLog& log = m.evaluationLog();
    std::map<std::uint64_t, int> firstIteration;
    for (int i = 0; i < log.size(); ++i) {
      const EvaluationRecord r = log.record(i);
      auto [it, fresh] = firstIteration.emplace(r.stateHash, r.iteration);
      if (!cache) {
        EXPECT_FALSE(r.cacheHit) << i;
        continue;
      }
      EXPECT_TRUE(solved->count(r.stateHash)) << i;
      if (!r.cacheHit) {
        EXPECT_TRUE(fresh) << "record " << i << ": solved twice";
      }
      if (!fresh) {
        EXPECT_TRUE(r.cacheHit) << "record " << i << ": its state was solved before";
      }
    }
    int hitRecords = 0;
    for (int i = 0; i < log.size(); ++i) hitRecords += log.record(i).cacheHit;
    if (cache) {
      EXPECT_GT(hitRecords, 0);
    } else {
      for (const Node& n : m.tree().nodes()) EXPECT_FALSE(n.bestFromCache || n.lastFromCache);
    }
  }
}

// reset() starts a new, empty log; a reader of the old one keeps it whole; the same seed then
// records the same evaluations for the same nodes.
TEST(EvaluationLog, ResetStartsANewLogAndTheOldOneStaysReadable) {
  TowerScene t("assets/scenes/tower6.yaml");
  Options o;
  o.mode = Mode::kMcts;
  o.rollouts = 300;
  o.seed = 9;
  o.boundStop = false;
  Mcts m(*t.problem, hashEvaluation, o);
  m.run();
  const std::shared_ptr<const EvaluationLog> old = m.sharedEvaluationLog();
  const int records = old->size(), nodes = old->nodes();
  ASSERT_GT(records, 50);
  std::vector<EvaluationRecord> before;
  std::vector<int> bestOf;
  for (int i = 0; i < records; ++i) before.push_back(old->record(i));
  for (const Node& n : m.tree().nodes()) bestOf.push_back(n.bestEvaluation);

  m.reset();
  EXPECT_NE(m.sharedEvaluationLog(), old);
  EXPECT_EQ(m.evaluationLog().size(), 0);
  EXPECT_EQ(m.evaluationLog().nodes(), 1);
  EXPECT_EQ(m.tree().root().bestEvaluation, -1);
  EXPECT_EQ(old->size(), records);  // untouched by the new search
  EXPECT_EQ(old->nodes(), nodes);

  m.run();
  expectBestIsRecorded(m, *t.problem, hashEvaluation, "after reset");
  ASSERT_EQ(m.evaluationLog().size(), records);
  for (int i = 0; i < records; ++i) {
    const EvaluationRecord r = m.evaluationLog().record(i);
    EXPECT_EQ(r.stateHash, before[static_cast<size_t>(i)].stateHash) << i;
    EXPECT_EQ(r.leaf, before[static_cast<size_t>(i)].leaf) << i;
    EXPECT_EQ(r.rollout, before[static_cast<size_t>(i)].rollout) << i;
    EXPECT_EQ(r.value, before[static_cast<size_t>(i)].value) << i;
  }
  ASSERT_EQ(m.tree().size(), static_cast<int>(bestOf.size()));
  for (int id = 0; id < m.tree().size(); ++id)
    EXPECT_EQ(m.tree().node(id).bestEvaluation, bestOf[static_cast<size_t>(id)]) << id;
}

}  // namespace
}  // namespace lgp::search
