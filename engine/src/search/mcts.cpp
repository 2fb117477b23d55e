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
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "lgp/core/stats.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/search/rollout.hpp"
#include "lgp/search/stacking.hpp"
#include "lgp/search/worker_pool.hpp"

namespace lgp::search {

namespace {

// Seed streams of deriveSeed: one Rng per iteration (tree policy and rollout), one seed per
// evaluated state.
constexpr uint64_t kIterationStream = 1;
constexpr uint64_t kEvaluationStream = 2;

}  // namespace

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::kMcts:
      return "mcts";
    case Mode::kRandom:
      return "random";
    case Mode::kGuided:
      return "guided";
  }
  return "mcts";
}

bool parseMode(const std::string& name, Mode* mode) {
  if (name == "mcts") {
    *mode = Mode::kMcts;
  } else if (name == "random") {
    *mode = Mode::kRandom;
  } else if (name == "guided") {
    *mode = Mode::kGuided;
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
    case StopReason::kBound:
      return "bound";
    case StopReason::kStalled:
      return "stalled";
  }
  return "none";
}

bool endsSearch(StopReason r) {
  return r == StopReason::kRollouts || r == StopReason::kSeconds || r == StopReason::kExhausted ||
         r == StopReason::kBound || r == StopReason::kStalled;
}

bool Options::IsValid(std::string* why, std::string* field) const {
  auto fail = [why, field](const char* name, const std::string& rule) {
    if (why) *why = std::string(name) + " " + rule;
    if (field) *field = name;
    return false;
  };
  if (mode != Mode::kMcts && mode != Mode::kRandom && mode != Mode::kGuided)
    return fail("mode", "must be guided, mcts or random");
  if (rollouts <= 0) return fail("rollouts", "must be > 0, got " + std::to_string(rollouts));
  if (!(seconds > 0)) return fail("seconds", "must be > 0, got " + std::to_string(seconds));
  if (threads < 1 || threads > kMaxThreads)
    return fail("threads", "must be in 1.." + std::to_string(kMaxThreads) + ", got " +
                               std::to_string(threads));
  if (nice < 0 || nice > 19) return fail("nice", "must be in 0..19, got " + std::to_string(nice));
  if (maxDepth <= 0) return fail("maxDepth", "must be > 0, got " + std::to_string(maxDepth));
  if (!(rolloutStop >= 0 && rolloutStop < 1))
    return fail("rolloutStop", "must be in [0, 1), got " + std::to_string(rolloutStop));
  if (!(exploration >= 0) || !std::isfinite(exploration))
    return fail("exploration", "must be finite and >= 0, got " + std::to_string(exploration));
  if (!(infeasiblePenalty >= 0) || !std::isfinite(infeasiblePenalty))
    return fail("infeasiblePenalty",
                "must be finite and >= 0, got " + std::to_string(infeasiblePenalty));
  if (topK <= 0) return fail("topK", "must be > 0, got " + std::to_string(topK));
  if (cacheCapacity <= 0)
    return fail("cacheCapacity", "must be > 0, got " + std::to_string(cacheCapacity));
  if (maxNodes <= 0) return fail("maxNodes", "must be > 0, got " + std::to_string(maxNodes));
  if (!(stackingEpsilon >= 0 && stackingEpsilon <= 1))
    return fail("stackingEpsilon", "must be in [0, 1], got " + std::to_string(stackingEpsilon));
  if (!(widening >= 0) || !std::isfinite(widening))
    return fail("widening", "must be finite and >= 0, got " + std::to_string(widening));
  if (patience < 0) return fail("patience", "must be >= 0, got " + std::to_string(patience));
  if (stopDepth < 0) return fail("stopDepth", "must be >= 0, got " + std::to_string(stopDepth));
  if (std::isnan(stopReward)) return fail("stopReward", "must be a number or +inf");
  if (!(simplifyTolerance >= 0) || !std::isfinite(simplifyTolerance))
    return fail("simplifyTolerance",
                "must be finite and >= 0, got " + std::to_string(simplifyTolerance));
  return true;
}

uint64_t evaluationSeed(uint64_t seed, std::uint64_t stateHash) {
  return deriveSeed(seed, kEvaluationStream, stateHash);
}

bool betterCandidate(const Candidate& a, const Candidate& b) {
  const Level1Result& ea = a.levels.level1;
  const Level1Result& eb = b.levels.level1;
  const bool pa = ea.feasible() && !a.refuted(), pb = eb.feasible() && !b.refuted();
  if (pa != pb) return pa;
  if (ea.feasible() != eb.feasible()) return ea.feasible();
  if (ea.score != eb.score) return ea.score > eb.score;
  if (a.actions.size() != b.actions.size()) return a.actions.size() < b.actions.size();
  return a.iteration < b.iteration;
}

// One iteration between its submission (selection, expansion, rollout) and its backup, or one
// evaluation of the simplification.
struct Mcts::Job {
  bool simplification = false;
  int level = 1;  // the level requested: the search evaluates level 1 only
  int iteration = 0;
  std::vector<int> path;  // tree nodes from the root to the deepest node of the sequence
  std::vector<logic::GroundAction> actions;  // the whole sequence: tree part, then rollout
  int rolloutSteps = 0;                      // actions of the sequence beyond the tree
  bool ownState = false;  // the tree policy stopped at a node whose successors are all
                          // exhausted: its own state is evaluated (no rollout)
  logic::State finalState;
  std::uint64_t target = 0;  // simplification: State::hash() of the sequence it shortens
  int slot = -1;             // cache slot (-1: not cached)
  bool cacheHit = false;     // the slot was made by an earlier job
  bool inlineResult = false;
  int drop = -1;                     // simplification: the index of the action it drops
  Level1Result result;               // computed inline (threads == 1)
  std::future<Level1Result> future;  // computed on the pool
};

// The simplification of one candidate: the sequence so far, and the next action to try without.
struct Simplification {
  bool active = false;
  bool inFlight = false;
  std::vector<logic::GroundAction> actions;
  std::uint64_t hash = 0;  // of the final state of `actions`
  Level1Result evaluation;
  int iteration = 0;
  int next = -1;  // index of the next action to drop; < 0: done
};

struct Mcts::Impl {
  explicit Impl(const logic::Problem& problem)
      : ws(problem), root(problem.initialState()), policy(problem) {}
  RolloutWorkspace ws;
  logic::State root;
  StackingPolicy policy;             // guided mode
  std::unique_ptr<WorkerPool> pool;  // threads > 1 only
  std::deque<Job> pending;
  int pendingSearch = 0;             // search jobs among them
  std::vector<double> level1Times;   // per solve
  std::vector<double> rolloutTimes;  // per iteration
  double vmin = std::numeric_limits<double>::infinity();
  double vmax = -std::numeric_limits<double>::infinity();
  double secondsBefore = 0.0;  // of earlier run() calls
  const Stopwatch* runClock = nullptr;
  // Of the current run(): when Options::seconds runs out (what requests carry).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  const std::atomic<bool>* interrupt = nullptr;  // setInterrupt()
  int sinceImprovement = 0;  // iterations in a row that did not improve the best
  bool boundReached = false;
  Simplification simplification;
  std::unordered_set<std::uint64_t> superseded;  // states replaced by a shorter sequence
  // Levels 2 and 3 recorded so far, by final state (recordRefinement): a candidate that leaves
  // the top K and returns gets them again, and a refuted state's later evaluations are backed
  // up as infeasible.
  std::unordered_map<std::uint64_t, Refinement> refinements;
  std::array<std::vector<double>, 2> motionTimes;  // levels 2 and 3, per solve

  // Scratch of the tree policy.
  std::vector<logic::GroundAction> applicable;
  logic::State next;
  std::vector<int> ties;
  // Per tree node: the sequence ending at it was evaluated (its own state is a final state too:
  // a plan may stop at any node). Sized lazily; a node beyond the end is not evaluated.
  std::vector<char> ownStateEvaluated;

  double now() const { return secondsBefore + (runClock ? runClock->seconds() : 0.0); }
};

Mcts::Mcts(const logic::Problem& problem, Evaluator evaluator, const Options& options)
    : problem_(problem),
      evaluator_(std::move(evaluator)),
      options_(options),
      requested_(options),
      log_(std::make_shared<EvaluationLog>()),
      cache_(static_cast<size_t>(std::max(1, options.cacheCapacity))),
      impl_(std::make_unique<Impl>(problem)) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("search options: " + why);
  if (!evaluator_) throw std::invalid_argument("search: no evaluator");
  tree_.node(0).stateHash = impl_->root.hash();
  if (options_.threads > 1)
    impl_->pool = std::make_unique<WorkerPool>(options_.threads, options_.nice);
}

Mcts::~Mcts() {
  // Pending pool tasks reference evaluator_: finish them before the members go.
  if (impl_) {
    for (Job& j : impl_->pending)
      if (j.future.valid()) j.future.wait();
    impl_->pool.reset();
  }
}

void Mcts::setInterrupt(const std::atomic<bool>* flag) { impl_->interrupt = flag; }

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
  options_.patience = options.patience;
  options_.stopDepth = options.stopDepth;
  options_.stopReward = options.stopReward;
  if (options.threads != options_.threads) {
    options_.threads = options.threads;
    impl_->pool.reset();
    if (options_.threads > 1)
      impl_->pool = std::make_unique<WorkerPool>(options_.threads, options_.nice);
  }
  if (static_cast<int>(candidates_.size()) > options_.topK)
    candidates_.resize(static_cast<size_t>(options_.topK));
  // A raised bound or patience lets the search go on.
  updateBound();
  if (options_.patience == 0) impl_->sinceImprovement = 0;
}

void Mcts::reset() {
  assert(impl_->pending.empty());
  const int oldThreads = options_.threads;
  options_ = requested_;
  tree_.clear();
  log_ = std::make_shared<EvaluationLog>();  // readers of the old one keep it
  cache_ = EvaluationCache(static_cast<size_t>(options_.cacheCapacity));
  counters_ = Counters();
  candidates_.clear();
  lastStop_ = StopReason::kNone;
  auto pool = std::move(impl_->pool);
  const std::atomic<bool>* interrupt = impl_->interrupt;
  impl_ = std::make_unique<Impl>(problem_);
  impl_->interrupt = interrupt;
  tree_.node(0).stateHash = impl_->root.hash();
  if (options_.threads == oldThreads) impl_->pool = std::move(pool);
  if (options_.threads > 1 && !impl_->pool)
    impl_->pool = std::make_unique<WorkerPool>(options_.threads, options_.nice);
}

Counters Mcts::counters() const {
  Counters c = counters_;
  c.nodes = tree_.size();
  c.cacheEntries = static_cast<int>(cache_.size());
  c.exhausted = tree_.root().exhausted && options_.mode != Mode::kRandom;
  c.seconds = impl_->now();
  LevelCounters& l1 = c.levels[0];
  l1.medianSeconds = median(impl_->level1Times);
  l1.maxSeconds = impl_->level1Times.empty()
                      ? 0.0
                      : *std::max_element(impl_->level1Times.begin(), impl_->level1Times.end());
  for (size_t l = 0; l < 2; ++l) {
    const std::vector<double>& t = impl_->motionTimes[l];
    c.levels[l + 1].medianSeconds = median(t);
    c.levels[l + 1].maxSeconds = t.empty() ? 0.0 : *std::max_element(t.begin(), t.end());
  }
  c.rolloutMedianSeconds = median(impl_->rolloutTimes);
  c.rolloutMaxSeconds = impl_->rolloutTimes.empty() ? 0.0
                                                    : *std::max_element(impl_->rolloutTimes.begin(),
                                                                        impl_->rolloutTimes.end());
  return c;
}

bool Mcts::finished() const {
  return budgetReason(0, -1, impl_->secondsBefore) != StopReason::kNone;
}

Report Mcts::report() const {
  Report r;
  r.stop = lastStop_;
  r.counters = counters();
  r.candidates = candidates_;
  std::ostringstream m;
  m << stopReasonName(lastStop_) << ": " << r.counters.iterations << " iterations, "
    << r.counters.levels[0].evaluations << " level-1 solves, " << r.counters.cacheHits
    << " cache hits";
  if (r.counters.interrupted > 0) m << ", " << r.counters.interrupted << " stopped unfinished";
  if (const Candidate* b = r.best())
    m << "; best score " << b->levels.level1.score
      << (b->levels.level1.feasible() ? "" : " (infeasible)");
  else
    m << "; nothing evaluated";
  r.message = m.str();
  return r;
}

// ---- One iteration ---------------------------------------------------------------------------

void Mcts::submitIteration(Job& job) {
  Impl& s = *impl_;
  Stopwatch clock;
  Rng rng(deriveSeed(options_.seed, kIterationStream, static_cast<uint64_t>(job.iteration)));
  logic::State state = s.root;
  job.path.assign(1, 0);
  if (options_.mode == Mode::kRandom) {
    randomIteration(job, state, rng);
  } else {
    const int leaf = treePolicy(job, state, rng);
    defaultPolicy(job, leaf, state, rng);
  }
  ++counters_.rollouts;
  job.finalState = std::move(state);
  s.rolloutTimes.push_back(clock.seconds());
  counters_.rolloutSeconds += s.rolloutTimes.back();
  for (int id : job.path) ++tree_.node(id).inFlight;
  dispatch(job);
}

// A node's successors: its distinct successor states, one action each, in grounding order.
void Mcts::expandNode(int id, const logic::State& st) {
  Impl& s = *impl_;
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
}

// MCTS: a uniformly random untried successor. Guided: one of those placing an object highest.
int Mcts::pickUntried(const Node& n, Rng& rng) const {
  if (options_.mode != Mode::kGuided) return rng.integer(static_cast<int>(n.untried.size()));
  std::vector<int>& ties = impl_->ties;
  ties.clear();
  int highest = std::numeric_limits<int>::min();
  for (int i = 0; i < static_cast<int>(n.untried.size()); ++i) {
    const int p = impl_->policy.priority(n.untried[static_cast<size_t>(i)]);
    if (p > highest) {
      highest = p;
      ties.clear();
    }
    if (p == highest) ties.push_back(i);
  }
  return ties[static_cast<size_t>(rng.integer(static_cast<int>(ties.size())))];
}

// UCT over the children that can still teach something. Values are normalized by the range seen
// so far; pending rollouts count as visits worth the worst value (virtual loss), so that
// concurrent iterations spread over the tree. -1 when every child is exhausted.
int Mcts::selectChild(const Node& n) const {
  const Impl& s = *impl_;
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
  return bestChild;
}

// Selection and expansion: from the root down to a new child (or a terminal node, or a node the
// node limit keeps from growing). Returns that node; `state` is its state.
int Mcts::treePolicy(Job& job, logic::State& state, Rng& rng) {
  Impl& s = *impl_;
  int id = 0;
  for (;;) {
    if (!tree_.node(id).expanded) expandNode(id, state);
    Node& n = tree_.node(id);
    if (n.terminal || n.exhausted) break;
    // Progressive widening (guided): a new child only when the visits allow one more.
    const bool widen =
        options_.mode != Mode::kGuided ||
        static_cast<double>(n.children.size()) < 1.0 + options_.widening * std::sqrt(n.visits);
    const bool canGrow = !n.untried.empty() && tree_.size() < options_.maxNodes;
    const int bestChild = canGrow && widen ? -1 : selectChild(n);
    if (canGrow && (widen || bestChild < 0)) {
      const size_t k = static_cast<size_t>(pickUntried(n, rng));
      const logic::GroundAction a = n.untried[k];
      n.untried[k] = n.untried.back();
      n.untried.pop_back();
      logic::apply(problem_, a, state, s.next);
      std::swap(state, s.next);
      const int child = addChild(id, a, state.hash());
      expandNode(child, state);
      job.path.push_back(child);
      return child;
    }
    if (bestChild < 0) {
      // Every successor is a child and exhausted: what is left to learn here is the node's own
      // state (a plan stopping here), unless that was evaluated already. Otherwise the node
      // limit stops growth here: roll out from this node.
      job.ownState = n.untried.empty();
      break;
    }
    logic::apply(problem_, tree_.node(bestChild).action, state, s.next);
    std::swap(state, s.next);
    job.path.push_back(bestChild);
    id = bestChild;
  }
  return id;
}

// A new tree node, recorded in the evaluation log's skeleton too.
int Mcts::addChild(int parent, const logic::GroundAction& action, std::uint64_t stateHash) {
  const int child = tree_.addChild(parent, action, logic::toString(problem_, action), stateHash);
  log_->addNode(child, parent, action);
  return child;
}

namespace {

// Whether a node that is not terminal has nothing left to learn: its own state evaluated (a plan
// may stop at any node: exhaustion means every reachable final state was evaluated, not only
// the rollouts' ends), every successor a child, and all of them exhausted.
bool closable(const Tree& tree, int id, const std::vector<char>& ownStateEvaluated) {
  const Node& n = tree.node(id);
  const bool own = static_cast<size_t>(id) < ownStateEvaluated.size() && ownStateEvaluated[id];
  return own && n.expanded && n.untried.empty() &&
         std::all_of(n.children.begin(), n.children.end(),
                     [&](int c) { return tree.node(c).exhausted; });
}

}  // namespace

// Marks a node exhausted and every ancestor that has now nothing left to learn.
void Mcts::closeNode(int id) {
  tree_.node(id).exhausted = true;
  for (int p = tree_.node(id).parent; p >= 0; p = tree_.node(p).parent) {
    if (tree_.node(p).exhausted || !closable(tree_, p, impl_->ownStateEvaluated)) break;
    tree_.node(p).exhausted = true;
  }
}

// The rollout beyond the tree: uniform (MCTS, geometric length) or stacking (guided).
void Mcts::defaultPolicy(Job& job, int leaf, logic::State& state, Rng& rng) {
  Impl& s = *impl_;
  job.actions = tree_.actions(leaf);
  const Node& n = tree_.node(leaf);
  if (n.terminal) {
    closeNode(leaf);  // its value is fixed
    return;
  }
  if (n.exhausted) return;   // a pruned node reached through the node limit: evaluate it alone
  if (job.ownState) return;  // its successors are exhausted: evaluate the node's own state
  int limit = options_.maxDepth - n.depth;
  if (options_.mode == Mode::kGuided) {
    job.rolloutSteps =
        stackingRollout(state, limit, options_.stackingEpsilon, s.policy, rng, s.ws, job.actions);
  } else {
    // A geometric rollout length: stop before each action with probability rolloutStop.
    if (options_.rolloutStop > 0) {
      int len = 0;
      while (len < limit && !(rng.uniform() < options_.rolloutStop)) ++len;
      limit = len;
    }
    job.rolloutSteps = rollout(state, limit, rng, s.ws, job.actions);
  }
  counters_.rolloutSteps += job.rolloutSteps;
}

// Random mode: a rollout from the root, its sequence recorded in the tree (prefixes reaching the
// same states share nodes).
void Mcts::randomIteration(Job& job, logic::State& state, Rng& rng) {
  Impl& s = *impl_;
  job.rolloutSteps = rollout(state, options_.maxDepth, rng, s.ws, job.actions);
  counters_.rolloutSteps += job.rolloutSteps;
  logic::State replay = s.root;
  int id = 0;
  for (const logic::GroundAction& a : job.actions) {
    logic::apply(problem_, a, replay, s.next);
    std::swap(replay, s.next);
    int child = tree_.findChild(id, replay.hash());
    if (child < 0) {
      if (tree_.size() >= options_.maxNodes) break;
      child = addChild(id, a, replay.hash());
    }
    job.path.push_back(child);
    id = child;
  }
}

// The evaluation of a job's final state: from the cache, inline or on the pool.
void Mcts::dispatch(Job& job) {
  Impl& s = *impl_;
  // The simplification reads the cache but does not fill it: the cache holds the states the
  // search itself reached (Counters::cacheEntries = evaluations).
  if (options_.cache) {
    job.slot = cache_.find(job.finalState);
    if (job.slot >= 0) {
      job.cacheHit = true;
      if (!job.simplification) ++counters_.cacheHits;
    } else if (!job.simplification) {
      job.slot = cache_.insertPending(job.finalState);
    }
  }
  if (job.cacheHit) return;
  // A request owns its sequence, texts and state: it may run on a worker while the job's own
  // copies are reused. Only solves pay for it (not cache hits), a small cost next to the NLP.
  EvaluationRequest request;
  request.level = job.level;
  request.actions = job.actions;
  request.actionTexts.reserve(job.actions.size());
  for (const logic::GroundAction& a : job.actions)
    request.actionTexts.push_back(logic::toString(problem_, a));
  request.finalState = job.finalState;
  request.seed = evaluationSeed(options_.seed, job.finalState.hash());
  request.deadline = s.deadline;
  request.cancel = s.interrupt;
  if (s.pool) {
    job.future = s.pool->submit([this, request = std::move(request)] { return evaluate(request); });
  } else {
    job.result = evaluate(request);
    job.inlineResult = true;
  }
}

// The evaluator's answer, checked: a level-1 evaluator must solve what it is asked.
Level1Result Mcts::evaluate(const EvaluationRequest& request) const {
  Level1Result r = evaluator_(request);
  if (!r.solved())
    throw std::invalid_argument(std::string("search: the evaluator returned a level-") +
                                std::to_string(request.level) + " result with status '" +
                                levelStatusName(r.status) + "'");
  return r;
}

// ---- Simplification --------------------------------------------------------------------------

// The next shortened sequence of the candidate being simplified that is still applicable, as a
// job; false when every action has been tried.
bool Mcts::submitSimplification(Job& job) {
  Simplification& sim = impl_->simplification;
  if (!options_.simplify || !sim.active || sim.inFlight) return false;
  logic::State& state = impl_->next;
  while (sim.next >= 0) {
    const int drop = sim.next--;
    state = impl_->root;
    bool applicable = true;
    job.actions.clear();
    for (int i = 0; i < static_cast<int>(sim.actions.size()) && applicable; ++i) {
      if (i == drop) continue;
      const logic::GroundAction& a = sim.actions[static_cast<size_t>(i)];
      applicable = logic::isApplicable(problem_, state, a);
      if (applicable) {
        state = logic::apply(problem_, a, state);
        job.actions.push_back(a);
      }
    }
    if (!applicable) continue;
    job.simplification = true;
    job.drop = drop;
    job.iteration = sim.iteration;
    job.target = sim.hash;
    job.finalState = state;
    sim.inFlight = true;
    ++counters_.simplifications;
    dispatch(job);
    return true;
  }
  sim.active = false;
  return false;
}

// A shortened sequence that is not worse (feasible where the original is, a score lower by at
// most simplifyTolerance) replaces the original among the candidates, and the simplification
// starts over on it.
void Mcts::backupSimplification(Job& job, Level1Result e) {
  Impl& s = *impl_;
  Simplification& sim = s.simplification;
  sim.inFlight = false;
  if (job.target != sim.hash) return;  // the best changed meanwhile: a stale result
  const bool notWorse = (e.feasible() && !sim.evaluation.feasible()) ||
                        (e.feasible() == sim.evaluation.feasible() &&
                         e.score >= sim.evaluation.score - options_.simplifyTolerance);
  if (!notWorse) return;
  const std::uint64_t h = job.finalState.hash();
  s.superseded.insert(sim.hash);
  const std::uint64_t old = sim.hash;
  candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(),
                                   [old](const Candidate& c) { return c.stateHash == old; }),
                    candidates_.end());
  sim.actions = job.actions;
  sim.hash = h;
  sim.evaluation = e;
  sim.next = static_cast<int>(sim.actions.size()) - 1;
  offerCandidate(job, std::move(e), -1);
}

// Starts simplifying the best candidate when it is new.
void Mcts::followBest() {
  Simplification& sim = impl_->simplification;
  if (!options_.simplify || candidates_.empty()) return;
  const Candidate& b = candidates_.front();
  if (b.stateHash == sim.hash && (sim.active || !sim.actions.empty())) return;
  sim.active = true;
  sim.actions = b.actions;
  sim.hash = b.stateHash;
  sim.evaluation = b.levels.level1;
  sim.iteration = b.iteration;
  sim.next = static_cast<int>(b.actions.size()) - 1;
}

// ---- Backup ----------------------------------------------------------------------------------

// Inserts a distinct final state into the top K; true when it is there afterwards.
bool Mcts::offerCandidate(const Job& job, Level1Result e, int node) {
  const uint64_t h = job.finalState.hash();
  if (impl_->superseded.count(h)) return false;
  const bool known = std::any_of(candidates_.begin(), candidates_.end(),
                                 [h](const Candidate& c) { return c.stateHash == h; });
  if (known) return false;
  Candidate c;
  c.stateHash = h;
  c.structure = structureKey_ ? structureKey_(job.finalState) : 0;
  c.levels.level1 = std::move(e);
  c.iteration = job.iteration;
  c.node = node;
  c.actions = job.actions;
  if (const auto r = impl_->refinements.find(h); r != impl_->refinements.end())
    applyRefinement(c, r->second);
  // One candidate per structure: a better one replaces the one of its structure.
  if (structureKey_) {
    const auto twin = std::find_if(candidates_.begin(), candidates_.end(),
                                   [&c](const Candidate& x) { return x.structure == c.structure; });
    if (twin != candidates_.end()) {
      if (!betterCandidate(c, *twin)) return false;
      candidates_.erase(twin);
    }
  }
  const bool full = static_cast<int>(candidates_.size()) >= options_.topK;
  if (full && !betterCandidate(c, candidates_.back())) return false;
  c.actionTexts.reserve(c.actions.size());
  for (const logic::GroundAction& a : c.actions)
    c.actionTexts.push_back(logic::toString(problem_, a));
  c.finalState = job.finalState;
  c.facts = logic::facts(problem_, c.finalState);
  if (full) candidates_.pop_back();
  const auto at = std::upper_bound(candidates_.begin(), candidates_.end(), c, betterCandidate);
  candidates_.insert(at, std::move(c));
  return true;
}

void Mcts::backup(Job& job) {
  Impl& s = *impl_;
  const size_t level = static_cast<size_t>(job.level - 1);  // the slot this result belongs in
  Level1Result e;
  if (job.cacheHit) {
    // The job that made the slot was submitted earlier and backups run in submission order, so
    // the slot is ready.
    assert(cache_.ready(job.slot));
    e = cache_.result(job.slot);
    if (e.interrupted) {
      discard(job);
      return;
    }
  } else {
    e = job.inlineResult ? std::move(job.result) : job.future.get();
    if (e.interrupted) {
      // Cache hits already dispatched read the slot (and are discarded too); new lookups miss.
      if (job.slot >= 0) {
        cache_.fulfil(job.slot, e);
        cache_.forget(job.finalState);
      }
      discard(job);
      return;
    }
    LevelCounters& counted = counters_.levels[level];
    if (!job.simplification) {
      ++counted.evaluations;
      if (e.feasible()) ++counted.feasible;
    }
    counted.seconds += e.seconds;
    s.level1Times.push_back(e.seconds);
    if (job.slot >= 0) cache_.fulfil(job.slot, e);
  }
  if (job.simplification) {
    backupSimplification(job, std::move(e));
  } else {
    // A state that levels 2 or 3 refuted is worth as much as an infeasible one.
    const auto refined = s.refinements.find(job.finalState.hash());
    const bool refuted = refined != s.refinements.end() && refined->second.refuted();
    const double value = e.score - (e.feasible() && !refuted ? 0.0 : options_.infeasiblePenalty);
    s.vmin = std::min(s.vmin, value);
    s.vmax = std::max(s.vmax, value);
    // The evaluation is logged once, when it first raises a node's best (the leaf's, while the
    // tree grows): the inspector re-runs it for every node it explains.
    const int leafId = job.path.back();
    const int leafDepth = tree_.node(leafId).depth;
    int record = -1;
    for (int id : job.path) {
      Node& n = tree_.node(id);
      --n.inFlight;
      ++n.visits;
      n.valueSum += value;
      n.lastFromCache = job.cacheHit;
      LevelStats& stats = n.levels[level];
      ++stats.evaluations;
      if (value > n.best) {
        if (record < 0) {
          EvaluationRecord r;
          r.iteration = job.iteration;
          r.leaf = leafId;
          r.depth = leafDepth;
          r.rollout.assign(job.actions.begin() + leafDepth, job.actions.end());
          r.stateHash = job.finalState.hash();
          r.value = value;
          r.feasible = e.feasible();
          r.cacheHit = job.cacheHit;
          record = log_->add(std::move(r));
        }
        n.best = value;
        n.bestEvaluation = record;
        n.bestActions = static_cast<int>(job.actions.size());
        n.bestStateHash = job.finalState.hash();
        n.bestFromCache = job.cacheHit;
        stats.feasible = e.feasible();
        stats.cost = e.cost;
        stats.reward = e.reward;
        stats.violation = e.maxViolation();
        stats.seconds = e.seconds;
      }
    }
    ++counters_.iterations;
    const int last = job.path.back();
    if (job.finalState.hash() == tree_.node(last).stateHash) {
      s.ownStateEvaluated.resize(static_cast<size_t>(tree_.size()), 0);
      s.ownStateEvaluated[static_cast<size_t>(last)] = 1;
      if (!tree_.node(last).exhausted && closable(tree_, last, s.ownStateEvaluated))
        closeNode(last);
    }
    // Guided: extensions of an infeasible structure were measured to stay infeasible, so a tree
    // node whose own state is infeasible is never extended.
    const int leaf = job.path.back();
    if (options_.mode == Mode::kGuided && job.rolloutSteps == 0 && !e.feasible() && leaf != 0 &&
        !tree_.node(leaf).exhausted) {
      tree_.node(leaf).untried.clear();
      closeNode(leaf);
      ++counters_.pruned;
    }
    const Candidate* before = candidates_.empty() ? nullptr : &candidates_.front();
    const std::uint64_t beforeHash = before ? before->stateHash : 0;
    const bool beforeFeasible = before && before->levels.level1.feasible();
    const double beforeScore = before ? before->levels.level1.score : 0.0;
    offerCandidate(job, std::move(e), leaf);
    const Level1Result& best = candidates_.front().levels.level1;
    const bool improved = candidates_.front().stateHash != beforeHash &&
                          (!before || (best.feasible() && !beforeFeasible) ||
                           (best.feasible() == beforeFeasible && best.score > beforeScore));
    s.sinceImprovement = improved ? 0 : s.sinceImprovement + 1;
    if (improved) {
      counters_.bestSeconds = s.now();
      counters_.bestIteration = job.iteration;
    }
  }
  if (!candidates_.empty() && candidates_.front().levels.level1.feasible() &&
      counters_.firstFeasibleSeconds < 0)
    counters_.firstFeasibleSeconds = s.now();
  updateBound();
  followBest();
}

// ---- Levels 2 and 3 (the multi-bound search) -------------------------------------------------

bool Mcts::atBound(const Candidate& c) const {
  const Level1Result& e = c.levels.level1;
  return e.feasible() && !c.refuted() &&
         ((options_.stopDepth > 0 && e.depth >= options_.stopDepth) ||
          e.reward >= options_.stopReward);
}

void Mcts::updateBound() {
  impl_->boundReached = !candidates_.empty() && atBound(candidates_.front());
}

bool Mcts::boundReached() const { return impl_->boundReached; }

void Mcts::setRefiner(Refiner refiner, int top) {
  if (top < 1) throw std::invalid_argument("search: refine top must be >= 1");
  refiner_ = std::move(refiner);
  refineTop_ = top;
}

void Mcts::applyRefinement(Candidate& c, const Refinement& r) const {
  c.refined = true;
  if (r.level1.solved()) c.levels.level1 = r.level1;  // a repair moved the end configuration
  c.levels.level2 = r.level2;
  c.levels.level3 = r.level3;
  c.trajectory = r.trajectory;
  c.motions = {r.motion2, r.motion3};
  c.repairs = r.repairs;
  c.repair = r.repair;
}

// The tree nodes of a sequence, from the root, as far as the tree holds it.
std::vector<int> Mcts::treePathOf(const std::vector<logic::GroundAction>& actions) const {
  std::vector<int> path(1, 0);
  logic::State state = impl_->root;
  for (const logic::GroundAction& a : actions) {
    state = logic::apply(problem_, a, state);
    const int child = tree_.findChild(path.back(), state.hash());
    if (child < 0) break;
    path.push_back(child);
  }
  return path;
}

void Mcts::recordRefinement(std::uint64_t stateHash, const Refinement& r) {
  if (r.cancelled()) return;
  Impl& s = *impl_;
  const auto old = s.refinements.find(stateHash);
  const bool wasRefuted = old != s.refinements.end() && old->second.refuted();
  s.refinements.insert_or_assign(stateHash, r);
  const bool refuted = r.refuted();
  ++counters_.refinements;
  counters_.refuted += refuted && !wasRefuted;
  counters_.repaired += !refuted && !r.repair.empty();
  for (int level : {2, 3}) {
    const LevelResult& l = level == 2 ? r.level2 : r.level3;
    if (!l.solved() || l.interrupted) continue;
    LevelCounters& n = counters_.levels[static_cast<size_t>(level - 1)];
    ++n.evaluations;
    n.feasible += l.feasible();
    n.seconds += l.seconds;
    s.motionTimes[static_cast<size_t>(level - 2)].push_back(l.seconds);
  }
  if (!refuted && r.level2.feasible() && counters_.firstPlanSeconds < 0)
    counters_.firstPlanSeconds = s.now();
  const auto c = std::find_if(candidates_.begin(), candidates_.end(),
                              [stateHash](const Candidate& x) { return x.stateHash == stateHash; });
  if (c != candidates_.end()) {
    applyRefinement(*c, r);
    // The verdicts reach every tree node of the sequence: its levels[1], levels[2] keep the best
    // (feasible first, then the lowest cost), and a refutation lowers its mean as the backup of
    // an infeasible end would have.
    const double penalty = refuted && !wasRefuted ? options_.infeasiblePenalty : 0.0;
    if (penalty > 0) s.vmin = std::min(s.vmin, c->levels.level1.score - penalty);
    for (int id : treePathOf(c->actions)) {
      Node& n = tree_.node(id);
      if (n.visits > 0) n.valueSum -= penalty;
      for (int level : {2, 3}) {
        const LevelResult& l = level == 2 ? r.level2 : r.level3;
        if (!l.solved() || l.interrupted) continue;
        LevelStats& st = n.levels[static_cast<size_t>(level - 1)];
        const bool better = st.evaluations == 0 || (l.feasible() && !st.feasible) ||
                            (l.feasible() == st.feasible && l.cost < st.cost);
        ++st.evaluations;
        if (!better) continue;
        st.feasible = l.feasible();
        st.cost = l.cost;
        st.violation = l.maxViolation();
        st.seconds = l.seconds;
      }
    }
    std::stable_sort(candidates_.begin(), candidates_.end(), betterCandidate);
  }
  updateBound();
  followBest();
}

// Levels 2 and 3 of candidates_[index] by the refiner, recorded; false when the refinement was
// cut short (the interrupt flag, the deadline): nothing is recorded then.
bool Mcts::refineCandidate(size_t index) {
  const Candidate& c = candidates_[index];
  const std::uint64_t hash = c.stateHash;
  const Refinement r = refiner_(c, impl_->deadline, impl_->interrupt);
  if (r.cancelled()) return false;
  recordRefinement(hash, r);
  return true;
}

// The bound is reached: the best is refined until one at the bound passes every level (the
// bound then holds) or none at the bound is left (the search goes on).
void Mcts::refineAtBound() {
  Impl& s = *impl_;
  while (s.boundReached && !candidates_.front().refined) {
    if (interrupted() || s.now() >= options_.seconds) return;
    if (!refineCandidate(0)) return;
  }
}

// A budget ended the search: the best candidates not yet refined, in rank order, until one
// passes (a plan) or refineTop_ were tried. Not cut by the time budget (it has run out); the
// interrupt flag ends it.
void Mcts::refineBest() {
  const auto deadline = impl_->deadline;
  impl_->deadline = std::chrono::steady_clock::time_point::max();
  int tried = 0;
  for (size_t i = 0; i < candidates_.size() && tried < refineTop_ && !interrupted();) {
    const Candidate& c = candidates_[i];
    if (!c.levels.level1.feasible()) break;  // ranked: the rest are infeasible too
    if (c.refined && !c.refuted()) break;    // a plan
    if (c.refined) {
      ++i;
      continue;
    }
    if (!refineCandidate(i)) break;
    ++tried;
    i = 0;  // the ranking may have changed
  }
  impl_->deadline = deadline;
}

// An interrupted evaluation (the deadline or the interrupt flag): as if its job had not been
// submitted, but for the unvisited tree nodes its rollout added. A simplification tries the same
// drop again at the next run().
void Mcts::discard(Job& job) {
  ++counters_.interrupted;
  if (job.simplification) {
    Simplification& sim = impl_->simplification;
    sim.inFlight = false;
    --counters_.simplifications;
    if (job.target == sim.hash) {
      sim.active = true;
      sim.next = std::max(sim.next, job.drop);
    }
    return;
  }
  for (int id : job.path) --tree_.node(id).inFlight;
  if (job.cacheHit) --counters_.cacheHits;
  --counters_.rollouts;
  counters_.rolloutSteps -= job.rolloutSteps;
}

bool Mcts::interrupted() const {
  return impl_->interrupt && impl_->interrupt->load(std::memory_order_relaxed);
}

// Why the search must not start another iteration, or kNone. `submitted`: iterations this run()
// has started; `iterations`: the most it may start (< 0: no limit); `elapsed`: seconds of all
// run() calls.
StopReason Mcts::budgetReason(int submitted, int iterations, double elapsed) const {
  const Impl& s = *impl_;
  if (iterations >= 0 && submitted >= iterations) return StopReason::kIterations;
  if (counters_.iterations + s.pendingSearch >= options_.rollouts) return StopReason::kRollouts;
  if (elapsed >= options_.seconds) return StopReason::kSeconds;
  if (options_.mode != Mode::kRandom && tree_.root().exhausted) return StopReason::kExhausted;
  if (s.boundReached) return StopReason::kBound;
  if (options_.mode == Mode::kGuided && options_.patience > 0 &&
      s.sinceImprovement >= options_.patience)
    return StopReason::kStalled;
  return StopReason::kNone;
}

StopReason Mcts::run(int iterations, const ProgressCallback& progress) {
  Impl& s = *impl_;
  Stopwatch clock;
  s.runClock = &clock;
  const size_t window = s.pool ? static_cast<size_t>(2 * s.pool->threads()) : 1;
  // The time budget reaches into the evaluations: each request carries this deadline.
  const double left = options_.seconds - s.secondsBefore;
  s.deadline = std::chrono::steady_clock::time_point::max();
  if (std::isfinite(left) && left < 1e9)
    s.deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(std::max(0.0, left)));
  int submitted = 0;
  StopReason reason = StopReason::kNone;
  auto finish = [&] {
    s.secondsBefore += clock.seconds();
    s.runClock = nullptr;
  };
  try {
    for (;;) {
      while (s.pending.size() < window) {
        // The simplification goes first; a pause leaves it to the next run(), so that a run
        // split into several calls does the same work in the same order.
        if (reason == StopReason::kNone && interrupted()) reason = StopReason::kStopped;
        // The simplification too stops at the time budget (the plan is then not a fixed point).
        const bool inTime = s.secondsBefore + clock.seconds() < options_.seconds;
        if ((reason == StopReason::kNone || endsSearch(reason)) && inTime) {
          s.pending.emplace_back();
          if (submitSimplification(s.pending.back())) continue;
          s.pending.pop_back();
        }
        if (reason == StopReason::kNone)
          reason = budgetReason(submitted, iterations, s.secondsBefore + clock.seconds());
        if (!inTime && endsSearch(reason) && s.simplification.active)
          reason = StopReason::kSeconds;  // the budget cut the simplification short
        if (reason != StopReason::kNone) break;
        s.pending.emplace_back();
        s.pending.back().iteration = counters_.iterations + s.pendingSearch;
        ++s.pendingSearch;
        submitIteration(s.pending.back());
        ++submitted;
      }
      if (s.pending.empty()) {
        // The multi-bound search: a candidate at the bound is refined before the search stops;
        // when it is refuted the search goes on.
        if (refiner_ && reason == StopReason::kBound) {
          refineAtBound();
          if (!s.boundReached) {
            reason = interrupted()                 ? StopReason::kStopped
                     : s.now() >= options_.seconds ? StopReason::kSeconds
                                                   : StopReason::kNone;
            if (reason == StopReason::kNone) continue;
          } else if (!candidates_.front().refined) {
            reason = interrupted() ? StopReason::kStopped : StopReason::kSeconds;
          }
        }
        break;
      }
      Job& job = s.pending.front();
      if (!job.simplification) --s.pendingSearch;
      backup(job);
      s.pending.pop_front();
      if (progress && !progress(*this) && reason == StopReason::kNone)
        reason = StopReason::kStopped;
    }
  } catch (...) {
    for (Job& j : s.pending)
      if (j.future.valid()) j.future.wait();
    s.pending.clear();
    s.pendingSearch = 0;
    s.simplification.inFlight = false;
    finish();
    throw;
  }
  // A budget reached exactly as the iterations asked for ran out names the budget.
  if (reason == StopReason::kIterations || reason == StopReason::kStopped) {
    const StopReason budget = budgetReason(0, -1, -std::numeric_limits<double>::infinity());
    if (budget != StopReason::kNone &&
        !(refiner_ && budget == StopReason::kBound && !candidates_.front().refined))
      reason = budget;
  }
  if (refiner_ && endsSearch(reason) && reason != StopReason::kBound) {
    try {
      refineBest();
    } catch (...) {
      finish();
      throw;
    }
  }
  finish();
  lastStop_ = reason;
  return reason;
}

}  // namespace lgp::search
