// Mcts: construction, options, counters, the evaluations (cache, inline or on the pool) and the
// run loop. The other parts: tree_policy.cpp, backup.cpp, simplification.cpp, multi_bound.cpp.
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
#include "lgp/logic/domain.hpp"
#include "mcts_impl.hpp"

namespace lgp::search {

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
  options_.stackingDepth = options.stackingDepth;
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

void Mcts::setPiecePreference(std::vector<double> perObject) {
  impl_->policy.setPreference(perObject);  // validates
  piecePreference_ = std::move(perObject);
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
  impl_->policy.setPreference(piecePreference_);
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
  c.valueMin = impl_->vmin;
  c.valueMax = impl_->vmax;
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
