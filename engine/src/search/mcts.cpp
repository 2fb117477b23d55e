#include "lgp/search/mcts.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <future>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <unordered_set>
#include <utility>

#include "lgp/core/stats.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/search/rollout.hpp"
#include "lgp/search/worker_pool.hpp"

namespace lgp::search {

namespace {

// Seed streams of deriveSeed: one Rng per iteration (tree policy and rollout), one seed per
// evaluated state.
constexpr uint64_t kIterationStream = 1;
constexpr uint64_t kEvaluationStream = 2;

}  // namespace

const char* modeName(Mode mode) { return mode == Mode::kMcts ? "mcts" : "random"; }

bool parseMode(const std::string& name, Mode* mode) {
  if (name == "mcts") {
    *mode = Mode::kMcts;
  } else if (name == "random") {
    *mode = Mode::kRandom;
  } else {
    return false;
  }
  return true;
}

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::kNone:
      return "none";
    case StopReason::kIterations:
      return "iterations";
    case StopReason::kRollouts:
      return "rollouts";
    case StopReason::kSeconds:
      return "seconds";
    case StopReason::kExhausted:
      return "exhausted";
    case StopReason::kStopped:
      return "stopped";
  }
  return "none";
}

bool Options::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (mode != Mode::kMcts && mode != Mode::kRandom) return fail("mode must be mcts or random");
  if (rollouts <= 0) return fail("rollouts must be > 0, got " + std::to_string(rollouts));
  if (!(seconds > 0)) return fail("seconds must be > 0, got " + std::to_string(seconds));
  if (threads < 1 || threads > 256)
    return fail("threads must be in 1..256, got " + std::to_string(threads));
  if (maxDepth <= 0) return fail("maxDepth must be > 0, got " + std::to_string(maxDepth));
  if (!(rolloutStop >= 0 && rolloutStop < 1))
    return fail("rolloutStop must be in [0, 1), got " + std::to_string(rolloutStop));
  if (!(exploration >= 0) || !std::isfinite(exploration))
    return fail("exploration must be finite and >= 0, got " + std::to_string(exploration));
  if (!(infeasiblePenalty >= 0) || !std::isfinite(infeasiblePenalty))
    return fail("infeasiblePenalty must be finite and >= 0, got " +
                std::to_string(infeasiblePenalty));
  if (topK <= 0) return fail("topK must be > 0, got " + std::to_string(topK));
  if (cacheCapacity <= 0)
    return fail("cacheCapacity must be > 0, got " + std::to_string(cacheCapacity));
  if (maxNodes <= 0) return fail("maxNodes must be > 0, got " + std::to_string(maxNodes));
  return true;
}

uint64_t evaluationSeed(uint64_t seed, std::uint64_t stateHash) {
  return deriveSeed(seed, kEvaluationStream, stateHash);
}

bool betterCandidate(const Candidate& a, const Candidate& b) {
  if (a.evaluation.feasible != b.evaluation.feasible) return a.evaluation.feasible;
  if (a.evaluation.score != b.evaluation.score) return a.evaluation.score > b.evaluation.score;
  return a.iteration < b.iteration;
}

// One iteration between its submission (selection, expansion, rollout) and its backup.
struct Mcts::Job {
  int iteration = 0;
  std::vector<int> path;  // tree nodes from the root to the deepest node of the sequence
  std::vector<logic::GroundAction> actions;  // the whole sequence: tree part, then rollout
  logic::State finalState;
  int slot = -1;          // cache slot (-1: not cached)
  bool cacheHit = false;  // the slot was made by an earlier iteration
  bool inlineResult = false;
  Evaluation result;               // computed inline (threads == 1)
  std::future<Evaluation> future;  // computed on the pool
};

struct Mcts::Impl {
  explicit Impl(const logic::Problem& problem) : ws(problem), root(problem.initialState()) {}
  RolloutWorkspace ws;
  logic::State root;
  std::unique_ptr<WorkerPool> pool;  // threads > 1 only
  std::deque<Job> pending;
  std::vector<double> level1Times;   // per solve
  std::vector<double> rolloutTimes;  // per iteration
  double vmin = std::numeric_limits<double>::infinity();
  double vmax = -std::numeric_limits<double>::infinity();
  double secondsBefore = 0.0;  // of earlier run() calls
  const Stopwatch* runClock = nullptr;

  // Scratch of the tree policy.
  std::vector<logic::GroundAction> applicable;
  logic::State next;
};

Mcts::Mcts(const logic::Problem& problem, Evaluator evaluator, const Options& options)
    : problem_(problem),
      evaluator_(std::move(evaluator)),
      options_(options),
      requested_(options),
      cache_(static_cast<size_t>(std::max(1, options.cacheCapacity))),
      impl_(std::make_unique<Impl>(problem)) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("search options: " + why);
  if (!evaluator_) throw std::invalid_argument("search: no evaluator");
  if (options_.threads > 1) impl_->pool = std::make_unique<WorkerPool>(options_.threads);
}

Mcts::~Mcts() {
  // Pending pool tasks reference evaluator_: finish them before the members go.
  if (impl_) {
    for (Job& j : impl_->pending)
      if (j.future.valid()) j.future.wait();
    impl_->pool.reset();
  }
}

void Mcts::setOptions(const Options& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("search options: " + why);
  assert(impl_->pending.empty());
  requested_ = options;
  options_.rollouts = options.rollouts;
  options_.seconds = options.seconds;
  options_.exploration = options.exploration;
  options_.infeasiblePenalty = options.infeasiblePenalty;
  options_.topK = options.topK;
  if (options.threads != options_.threads) {
    options_.threads = options.threads;
    impl_->pool.reset();
    if (options_.threads > 1) impl_->pool = std::make_unique<WorkerPool>(options_.threads);
  }
  if (static_cast<int>(candidates_.size()) > options_.topK)
    candidates_.resize(static_cast<size_t>(options_.topK));
}

void Mcts::reset() {
  assert(impl_->pending.empty());
  const int oldThreads = options_.threads;
  options_ = requested_;
  tree_.clear();
  cache_ = EvaluationCache(static_cast<size_t>(options_.cacheCapacity));
  counters_ = Counters();
  candidates_.clear();
  lastStop_ = StopReason::kNone;
  auto pool = std::move(impl_->pool);
  impl_ = std::make_unique<Impl>(problem_);
  if (options_.threads == oldThreads) impl_->pool = std::move(pool);
  if (options_.threads > 1 && !impl_->pool)
    impl_->pool = std::make_unique<WorkerPool>(options_.threads);
}

Counters Mcts::counters() const {
  Counters c = counters_;
  c.nodes = tree_.size();
  c.cacheEntries = static_cast<int>(cache_.size());
  c.exhausted = tree_.root().exhausted && options_.mode == Mode::kMcts;
  c.seconds = impl_->secondsBefore + (impl_->runClock ? impl_->runClock->seconds() : 0.0);
  c.level1MedianSeconds = median(impl_->level1Times);
  c.level1MaxSeconds = impl_->level1Times.empty() ? 0.0
                                                  : *std::max_element(impl_->level1Times.begin(),
                                                                      impl_->level1Times.end());
  c.rolloutMedianSeconds = median(impl_->rolloutTimes);
  c.rolloutMaxSeconds = impl_->rolloutTimes.empty() ? 0.0
                                                    : *std::max_element(impl_->rolloutTimes.begin(),
                                                                        impl_->rolloutTimes.end());
  return c;
}

bool Mcts::finished() const {
  return counters_.iterations >= options_.rollouts ||
         (options_.mode == Mode::kMcts && tree_.root().exhausted) ||
         impl_->secondsBefore >= options_.seconds;
}

Report Mcts::report() const {
  Report r;
  r.stop = lastStop_;
  r.counters = counters();
  r.candidates = candidates_;
  std::ostringstream m;
  m << stopReasonName(lastStop_) << ": " << r.counters.iterations << " iterations, "
    << r.counters.evaluations << " level-1 solves, " << r.counters.cacheHits << " cache hits";
  if (const Candidate* b = r.best())
    m << "; best score " << b->evaluation.score << (b->evaluation.feasible ? "" : " (infeasible)");
  else
    m << "; nothing evaluated";
  r.message = m.str();
  return r;
}

void Mcts::submitIteration(Job& job) {
  Impl& s = *impl_;
  Stopwatch clock;
  Rng rng(deriveSeed(options_.seed, kIterationStream, static_cast<uint64_t>(job.iteration)));
  logic::State state = s.root;
  job.path.assign(1, 0);

  // Expansion of a node: its distinct successor states, one action each, in grounding order.
  auto expand = [&](int id, const logic::State& st) {
    Node& n = tree_.node(id);
    n.expanded = true;
    n.untried.clear();
    if (n.depth >= options_.maxDepth) {
      n.terminal = true;
      return;
    }
    s.ws.grounder.applicable(st, s.applicable);
    std::unordered_set<logic::State> seen;
    for (const logic::GroundAction& a : s.applicable) {
      logic::apply(problem_, a, st, s.next);
      if (seen.insert(s.next).second) n.untried.push_back(a);
    }
    n.terminal = n.untried.empty();
  };

  if (options_.mode == Mode::kMcts) {
    int id = 0;
    for (;;) {
      if (!tree_.node(id).expanded) expand(id, state);
      Node& n = tree_.node(id);
      if (n.terminal) break;
      if (!n.untried.empty() && tree_.size() < options_.maxNodes) {
        const size_t k = static_cast<size_t>(rng.integer(static_cast<int>(n.untried.size())));
        const logic::GroundAction a = n.untried[k];
        n.untried[k] = n.untried.back();
        n.untried.pop_back();
        logic::apply(problem_, a, state, s.next);
        std::swap(state, s.next);
        const int child = tree_.addChild(id, a, logic::toString(problem_, a), state.hash());
        expand(child, state);
        job.path.push_back(child);
        id = child;
        break;
      }
      // UCT over the children that can still teach something. Values are normalized by the
      // range seen so far; pending rollouts count as visits worth the worst value (virtual
      // loss), so that concurrent iterations spread over the tree.
      const double range = s.vmax > s.vmin ? s.vmax - s.vmin : 0.0;
      const double parentVisits = std::max(1, n.visits + n.inFlight);
      const double logN = std::log(parentVisits);
      int bestChild = -1;
      double bestUct = -std::numeric_limits<double>::infinity();
      for (int c : n.children) {
        const Node& ch = tree_.node(c);
        if (ch.exhausted) continue;
        const int visits = ch.visits + ch.inFlight;
        double uct;
        if (visits == 0) {
          uct = std::numeric_limits<double>::infinity();
        } else {
          const double mean =
              (ch.valueSum + ch.inFlight * (std::isfinite(s.vmin) ? s.vmin : 0.0)) / visits;
          const double q = range > 0 ? (mean - s.vmin) / range : 0.5;
          uct = q + options_.exploration * std::sqrt(logN / visits);
        }
        if (uct > bestUct) {
          bestUct = uct;
          bestChild = c;
        }
      }
      if (bestChild < 0) break;  // the node limit stops growth here: roll out from this node
      logic::apply(problem_, tree_.node(bestChild).action, state, s.next);
      std::swap(state, s.next);
      job.path.push_back(bestChild);
      id = bestChild;
    }
    job.actions = tree_.actions(id);
    Node& leaf = tree_.node(id);
    if (leaf.terminal) {
      // Its value is fixed: mark it and every ancestor whose successors are all exhausted.
      leaf.exhausted = true;
      for (int p = leaf.parent; p >= 0; p = tree_.node(p).parent) {
        Node& pn = tree_.node(p);
        if (!pn.expanded || !pn.untried.empty()) break;
        const bool all = std::all_of(pn.children.begin(), pn.children.end(),
                                     [&](int c) { return tree_.node(c).exhausted; });
        if (!all) break;
        pn.exhausted = true;
      }
    } else {
      int limit = options_.maxDepth - leaf.depth;
      // A geometric rollout length: stop before each action with probability rolloutStop.
      if (options_.rolloutStop > 0) {
        int len = 0;
        while (len < limit && !(rng.uniform() < options_.rolloutStop)) ++len;
        limit = len;
      }
      const int steps = rollout(state, limit, rng, s.ws, job.actions);
      counters_.rolloutSteps += steps;
    }
  } else {
    const int steps = rollout(state, options_.maxDepth, rng, s.ws, job.actions);
    counters_.rolloutSteps += steps;
    // Record the sequence in the tree, merging prefixes that reach the same states.
    logic::State replay = s.root;
    int id = 0;
    for (const logic::GroundAction& a : job.actions) {
      logic::apply(problem_, a, replay, s.next);
      std::swap(replay, s.next);
      int child = tree_.findChild(id, replay.hash());
      if (child < 0) {
        if (tree_.size() >= options_.maxNodes) break;
        child = tree_.addChild(id, a, logic::toString(problem_, a), replay.hash());
      }
      job.path.push_back(child);
      id = child;
    }
  }
  ++counters_.rollouts;
  job.finalState = std::move(state);

  if (options_.cache) {
    job.slot = cache_.find(job.finalState);
    if (job.slot >= 0) {
      job.cacheHit = true;
      ++counters_.cacheHits;
    } else {
      job.slot = cache_.insertPending(job.finalState);
    }
  }
  s.rolloutTimes.push_back(clock.seconds());
  counters_.rolloutSeconds += s.rolloutTimes.back();
  for (int id : job.path) ++tree_.node(id).inFlight;
  if (!job.cacheHit) {
    const uint64_t seed = evaluationSeed(options_.seed, job.finalState.hash());
    if (s.pool) {
      job.future =
          s.pool->submit([this, st = job.finalState, seed] { return evaluator_(st, seed); });
    } else {
      job.result = evaluator_(job.finalState, seed);
      job.inlineResult = true;
    }
  }
}

void Mcts::backup(Job& job) {
  Impl& s = *impl_;
  Evaluation e;
  if (job.cacheHit) {
    // The iteration that made the slot was submitted earlier and backups run in submission
    // order, so the slot is ready.
    assert(cache_.ready(job.slot));
    e = cache_.evaluation(job.slot);
  } else {
    e = job.inlineResult ? std::move(job.result) : job.future.get();
    ++counters_.evaluations;
    if (e.feasible) ++counters_.feasibleEvaluations;
    counters_.level1Seconds += e.seconds;
    s.level1Times.push_back(e.seconds);
    if (job.slot >= 0) cache_.fulfil(job.slot, e);
  }
  const double value = e.score - (e.feasible ? 0.0 : options_.infeasiblePenalty);
  s.vmin = std::min(s.vmin, value);
  s.vmax = std::max(s.vmax, value);
  for (int id : job.path) {
    Node& n = tree_.node(id);
    --n.inFlight;
    ++n.visits;
    n.valueSum += value;
    LevelStats& l1 = n.levels[0];
    ++l1.evaluations;
    if (value > n.best) {
      n.best = value;
      l1.feasible = e.feasible;
      l1.cost = e.cost;
      l1.reward = e.reward;
      l1.violation = e.maxViolation();
      l1.seconds = e.seconds;
    }
  }
  ++counters_.iterations;

  // Top-K distinct final states.
  const uint64_t h = job.finalState.hash();
  const bool known = std::any_of(candidates_.begin(), candidates_.end(),
                                 [h](const Candidate& c) { return c.stateHash == h; });
  if (known) return;
  Candidate c;
  c.stateHash = h;
  c.evaluation = std::move(e);
  c.iteration = job.iteration;
  c.node = job.path.back();
  const bool full = static_cast<int>(candidates_.size()) >= options_.topK;
  if (full && !betterCandidate(c, candidates_.back())) return;
  c.actions = job.actions;
  c.actionTexts.reserve(c.actions.size());
  for (const logic::GroundAction& a : c.actions)
    c.actionTexts.push_back(logic::toString(problem_, a));
  c.facts = logic::facts(problem_, job.finalState);
  if (full) candidates_.pop_back();
  const auto at = std::upper_bound(candidates_.begin(), candidates_.end(), c, betterCandidate);
  candidates_.insert(at, std::move(c));
}

StopReason Mcts::run(int iterations, const ProgressCallback& progress) {
  Impl& s = *impl_;
  Stopwatch clock;
  s.runClock = &clock;
  const size_t window = s.pool ? static_cast<size_t>(2 * s.pool->threads()) : 1;
  int submitted = 0;
  StopReason reason = StopReason::kNone;
  auto finish = [&] {
    s.secondsBefore += clock.seconds();
    s.runClock = nullptr;
  };
  try {
    for (;;) {
      while (reason == StopReason::kNone && s.pending.size() < window) {
        if (iterations >= 0 && submitted >= iterations) {
          reason = StopReason::kIterations;
        } else if (counters_.iterations + static_cast<int>(s.pending.size()) >= options_.rollouts) {
          reason = StopReason::kRollouts;
        } else if (s.secondsBefore + clock.seconds() >= options_.seconds) {
          reason = StopReason::kSeconds;
        } else if (options_.mode == Mode::kMcts && tree_.root().exhausted) {
          reason = StopReason::kExhausted;
        } else {
          s.pending.emplace_back();
          s.pending.back().iteration =
              counters_.iterations + static_cast<int>(s.pending.size()) - 1;
          submitIteration(s.pending.back());
          ++submitted;
        }
      }
      if (s.pending.empty()) break;
      backup(s.pending.front());
      s.pending.pop_front();
      if (progress && !progress(*this) && reason == StopReason::kNone)
        reason = StopReason::kStopped;
    }
  } catch (...) {
    for (Job& j : s.pending)
      if (j.future.valid()) j.future.wait();
    s.pending.clear();
    finish();
    throw;
  }
  // A budget reached exactly as the iterations asked for ran out names the budget.
  if (reason == StopReason::kIterations || reason == StopReason::kStopped) {
    if (counters_.iterations >= options_.rollouts) reason = StopReason::kRollouts;
    if (options_.mode == Mode::kMcts && tree_.root().exhausted) reason = StopReason::kExhausted;
  }
  finish();
  lastStop_ = reason;
  return reason;
}

Options optionsFromScene(const scene::PlannerOptions& planner) {
  Options o;
  o.rollouts = planner.rollouts;
  o.seconds = planner.seconds;
  o.seed = planner.seed;
  o.threads = planner.threads;
  o.maxDepth = planner.maxDepth;
  return o;
}

Report planScene(const scene::Scene& scene, const Options& options,
                 const ProgressCallback& progress) {
  auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(scene.domain));
  const logic::Problem problem = levels::towerProblem(scene, domain);
  Mcts mcts(problem, level1Evaluator(scene, problem, searchEndSpaceSolverOptions()), options);
  mcts.run(-1, progress);
  return mcts.report();
}

}  // namespace lgp::search
