#include "lgp/planner/planner.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <latch>
#include <stdexcept>
#include <utility>

#include "lgp/core/thread.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"

namespace lgp::planner {

bool Options::IsValid(std::string* why) const {
  if (!search.IsValid(why)) return false;
  if (!(publishSeconds > 0)) {
    if (why) *why = "publishSeconds must be > 0";
    return false;
  }
  if (snapshotNodes < 1) {
    if (why) *why = "snapshotNodes must be >= 1, got " + std::to_string(snapshotNodes);
    return false;
  }
  std::string r;
  if (!refine.IsValid(&r)) {
    if (why) *why = "refine: " + r;
    return false;
  }
  return true;
}

namespace {

void validate(const Options& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("planner options: " + why);
}

// A candidate's identity for the refinement: its final state and the sequence that reaches it.
std::uint64_t candidateKey(const search::Candidate& c) {
  std::uint64_t h = c.stateHash;
  for (const std::string& t : c.actionTexts)
    h = (h ^ std::hash<std::string>{}(t)) * 1099511628211ull;
  return h;
}

std::unique_ptr<const logic::Problem> buildProblem(const scene::Scene& scene) {
  auto domain = std::make_shared<const logic::Domain>(logic::loadDomain(scene.domain));
  return std::make_unique<const logic::Problem>(levels::towerProblem(scene, std::move(domain)));
}

}  // namespace

Planner::Planner(scene::Scene scene, const Options& options, EvaluatorFactory evaluator,
                 search::Refiner refiner)
    : scene_(std::make_unique<const scene::Scene>(std::move(scene))),
      customRefiner_(std::move(refiner)),
      options_(options) {
  validate(options);
  problem_ = buildProblem(*scene_);
  evaluator_ = evaluator(*scene_, *problem_);
  model_ = sceneModel(*scene_);
  mcts_ = std::make_unique<search::Mcts>(*problem_, evaluator_, options_.search);
  mcts_->setInterrupt(&cancelSolves_);
  configureSearch(*mcts_, *scene_, *problem_);
  refineOptions_ = options_.refine;
  publish();  // the idle snapshot, before any reader can ask
  // Both threads at the search's niceness (taken at construction; 0 unless the workbench lowers
  // it so its frames come first), set before the constructor returns.
  const int nice = options_.search.nice;
  std::latch started(2);
  refiner_ = std::thread([this, nice, &started] {
    setThreadNice(nice);
    started.count_down();
    refineLoop();
  });
  thread_ = std::thread([this, nice, &started] {
    setThreadNice(nice);
    started.count_down();
    loop();
  });
  started.wait();
}

Planner::~Planner() {
  {
    std::lock_guard<std::mutex> lock(commandMutex_);
    quit_ = true;
  }
  cancelSolves_ = true;
  interrupt_ = true;
  commandCv_.notify_all();
  thread_.join();
  {
    std::lock_guard<std::mutex> lock(refineMutex_);
    refineQuit_ = true;
    refineCancel_ = true;
  }
  refineCv_.notify_all();
  refiner_.join();
}

void Planner::push(Command c) {
  {
    std::lock_guard<std::mutex> lock(commandMutex_);
    // Pause, Stop and Reset do not wait for the solves in flight (they are solved again on
    // resume); other commands (options, refinement results) let them finish.
    using K = Command::Kind;
    if (c.kind == K::kPause || c.kind == K::kStop || c.kind == K::kReset) cancelSolves_ = true;
    commands_.push_back(std::move(c));
  }
  interrupt_ = true;
  commandCv_.notify_all();
}

void Planner::start() { push(Command(Command::Kind::kStart)); }
void Planner::pause() { push(Command(Command::Kind::kPause)); }
void Planner::stop() { push(Command(Command::Kind::kStop)); }
void Planner::reset() { push(Command(Command::Kind::kReset)); }

void Planner::step(int iterations) {
  if (iterations <= 0) throw std::invalid_argument("planner step: iterations must be > 0");
  Command c(Command::Kind::kStep);
  c.iterations = iterations;
  push(std::move(c));
}

void Planner::setOptions(const Options& options) {
  validate(options);
  Command c(Command::Kind::kOptions);
  c.options = options;
  push(std::move(c));
}

std::shared_ptr<const Snapshot> Planner::snapshot() const {
  std::lock_guard<std::mutex> lock(snapshotMutex_);
  return latest_;
}

std::shared_ptr<const Snapshot> Planner::waitFor(const std::function<bool(const Snapshot&)>& pred,
                                                 double timeoutSeconds) const {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeoutSeconds));
  std::shared_ptr<const Snapshot> s = snapshot();
  while (!pred(*s)) {
    std::unique_lock<std::mutex> lock(snapshotMutex_);
    const std::uint64_t seen = s->version;
    if (!snapshotCv_.wait_until(lock, deadline, [&] { return latest_->version != seen; }))
      return latest_;
    s = latest_;
  }
  return s;
}

// The search thread: wait for commands while not running; while running, run the search in
// pieces that end when a command arrives, applying commands between pieces.
void Planner::loop() {
  for (;;) {
    std::vector<Command> batch;
    {
      std::unique_lock<std::mutex> lock(commandMutex_);
      commandCv_.wait(lock,
                      [&] { return quit_ || !commands_.empty() || state_ == RunState::kRunning; });
      if (quit_) return;
      batch.swap(commands_);
      interrupt_ = false;
      cancelSolves_ = false;
    }
    try {
      for (const Command& c : batch) apply(c);
      if (state_ == RunState::kRunning) runOnce();
      if (!batch.empty() || state_ != RunState::kRunning) publish();
    } catch (const std::exception& e) {
      fail(e.what());
    } catch (...) {
      fail("unknown exception in the search");
    }
  }
}

void Planner::apply(const Command& c) {
  using K = Command::Kind;
  if (state_ == RunState::kFailed && c.kind != K::kReset && c.kind != K::kOptions) return;
  switch (c.kind) {
    case K::kStart:
      stepRemaining_ = 0;
      if (mcts_->finished()) {
        state_ = RunState::kFinished;
        finishedAtBound_ = mcts_->boundReached();
        message_ = "the budget is spent (raise it with new options, or reset)";
      } else {
        state_ = RunState::kRunning;
        message_.clear();
      }
      break;
    case K::kPause:
      if (state_ == RunState::kRunning) {
        state_ = RunState::kPaused;
        message_ = "paused";
      }
      break;
    case K::kStep:
      if (mcts_->finished()) {
        state_ = RunState::kFinished;
        finishedAtBound_ = mcts_->boundReached();
        message_ = "the budget is spent (raise it with new options, or reset)";
      } else {
        // Steps given while one runs add up: ten quick taps of S are ten iterations.
        const bool stepping = state_ == RunState::kRunning && stepRemaining_ > 0;
        stepRemaining_ = stepping ? stepRemaining_ + c.iterations : c.iterations;
        state_ = RunState::kRunning;
        message_.clear();
      }
      break;
    case K::kStop:
      state_ = RunState::kFinished;
      finishedAtBound_ = false;
      stepRemaining_ = 0;
      message_ = "stopped";
      break;
    case K::kReset: {
      std::lock_guard<std::mutex> lock(refineMutex_);
      ++refineGeneration_;
      refineQueue_.clear();
      refined_.clear();
      refineWanted_.clear();
      refineAsked_.clear();
      refineCancel_ = true;  // the running refinement ends; its result is dropped
    }
      mcts_->reset();
      state_ = RunState::kIdle;
      stepRemaining_ = 0;
      message_.clear();
      lastGood_.reset();
      break;
    case K::kOptions:
      options_.publishSeconds = c.options.publishSeconds;
      options_.snapshotNodes = c.options.snapshotNodes;
      options_.search = c.options.search;
      options_.refine = c.options.refine;
      {
        std::lock_guard<std::mutex> lock(refineMutex_);
        refineOptions_ = c.options.refine;
      }
      mcts_->setOptions(c.options.search);
      break;
    case K::kRefined:
      recordRefinements();  // the loop publishes after the batch
      break;
  }
}

void Planner::runOnce() {
  Stopwatch sincePublish;
  const search::ProgressCallback progress = [&](const search::Mcts&) {
    if (sincePublish.seconds() >= options_.publishSeconds) {
      publish();
      sincePublish.reset();
    }
    return !interrupt_.load();
  };
  const int before = mcts_->iterations();
  const search::StopReason r = mcts_->run(stepRemaining_ > 0 ? stepRemaining_ : -1, progress);
  if (stepRemaining_ > 0) {
    stepRemaining_ -= mcts_->iterations() - before;
    if (stepRemaining_ <= 0 && !search::endsSearch(r)) {
      stepRemaining_ = 0;
      state_ = RunState::kPaused;
      message_ = "paused after the step";
      return;
    }
  }
  // Otherwise kStopped by a command (applied next), or kIterations of a step still going.
  if (search::endsSearch(r)) {
    state_ = RunState::kFinished;
    finishedAtBound_ = r == search::StopReason::kBound;
    stepRemaining_ = 0;
    message_ = mcts_->report().message;
  }
}

void Planner::publish() {
  auto s = std::make_shared<Snapshot>();
  s->version = ++version_;
  s->state = state_;
  s->message = message_;
  s->sceneName = scene_->name;
  s->model = model_;
  if (state_ == RunState::kFailed && lastGood_) {
    // The search is unusable after an exception: show what it had found.
    s->options = lastGood_->options;
    s->counters = lastGood_->counters;
    s->stop = lastGood_->stop;
    s->totalNodes = lastGood_->totalNodes;
    s->nodes = lastGood_->nodes;
    s->evaluations = lastGood_->evaluations;
    s->candidates = lastGood_->candidates;
  } else if (state_ != RunState::kFailed) {
    const search::Mcts& m = *mcts_;
    s->options = m.options();
    s->counters = m.counters();
    s->stop = m.lastStop();
    const search::Tree& tree = m.tree();
    s->totalNodes = tree.size();
    s->evaluations = m.sharedEvaluationLog();
    // While the search runs, the first snapshotNodes nodes (a copy every publishSeconds);
    // paused, finished or idle, the whole tree (one copy).
    const int n =
        state_ == RunState::kRunning ? std::min(tree.size(), options_.snapshotNodes) : tree.size();
    s->nodes.reserve(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const search::Node& src = tree.node(i);
      TreeNode t;
      t.id = i;
      t.parent = src.parent;
      t.depth = src.depth;
      t.action = src.actionText;
      t.stateHash = src.stateHash;
      t.visits = src.visits;
      t.inFlight = src.inFlight;
      t.mean = src.mean();
      t.best = src.visits > 0 ? src.best : 0.0;
      t.bestEvaluation = src.bestEvaluation;
      t.bestStateHash = src.bestStateHash;
      t.bestActions = src.bestActions;
      t.bestFromCache = src.bestFromCache;
      t.lastFromCache = src.lastFromCache;
      t.children = static_cast<int>(src.children.size());
      t.untried = static_cast<int>(src.untried.size());
      t.terminal = src.terminal;
      t.exhausted = src.exhausted;
      t.levels = src.levels;
      s->nodes.push_back(std::move(t));
    }
    for (const search::Candidate& c : m.candidates()) {
      const std::vector<Pose>& poses = c.levels.level1.poses;
      s->candidates.push_back({c, poses.empty() ? model_->initialPoses : poses});
    }
    s->refining = mergeRefinements(s->candidates);
    // A verdict the search has not recorded yet (it arrived after the last command point)
    // reorders the views as the search will.
    std::stable_sort(s->candidates.begin(), s->candidates.end(),
                     [](const CandidateView& a, const CandidateView& b) {
                       return search::betterCandidate(a.candidate, b.candidate);
                     });
    {
      std::lock_guard<std::mutex> lock(refineMutex_);
      s->levels = refineOptions_.levels;
    }
    std::vector<search::Candidate> ranked;
    for (const CandidateView& v : s->candidates) ranked.push_back(v.candidate);
    s->plan = bestPlan(ranked, s->levels);
  }
  if (!s->evaluations) s->evaluations = mcts_->sharedEvaluationLog();  // failed, no good one
  if (state_ == RunState::kFailed && lastGood_) {
    s->levels = lastGood_->levels;
    s->plan = lastGood_->plan;
    s->refining = lastGood_->refining;
  }
  std::shared_ptr<const Snapshot> published = std::move(s);
  if (state_ != RunState::kFailed) lastGood_ = published;
  {
    std::lock_guard<std::mutex> lock(snapshotMutex_);
    latest_ = published;
  }
  snapshotCv_.notify_all();
}

void Planner::refineCandidate(std::uint64_t stateHash) {
  {
    std::lock_guard<std::mutex> lock(refineMutex_);
    refineAsked_.insert(stateHash);
  }
  push(Command(Command::Kind::kRefined));  // the next publication queues it
}

int Planner::mergeRefinements(std::vector<CandidateView>& candidates) {
  std::lock_guard<std::mutex> lock(refineMutex_);
  const RefineOptions& ro = refineOptions_;
  const bool automatic = ro.levels >= 2;
  if (!automatic && refineAsked_.empty()) return 0;
  int open = 0, feasible = 0;
  refineWanted_.clear();
  for (CandidateView& view : candidates) {
    search::Candidate& c = view.candidate;
    if (!c.levels.level1.feasible()) continue;
    const std::uint64_t key = candidateKey(c);
    auto it = refined_.find(key);
    // A refuted candidate is done (the search ranks it last); the next one takes its place.
    if (c.refined && c.refuted() && it != refined_.end() && it->second.done) continue;
    const bool asked = refineAsked_.count(c.stateHash) > 0;
    const bool wanted = asked || (automatic && feasible < ro.top);
    const int levels = asked ? std::max(3, ro.levels) : ro.levels;
    if (wanted) refineWanted_.insert(key);
    if (it == refined_.end() && wanted) {
      Refined fresh;
      fresh.stateHash = c.stateHash;
      it = refined_.emplace(key, std::move(fresh)).first;
      // One asked for goes first: a user is waiting for it.
      RefineJob job{key, refineGeneration_, c, levels};
      if (asked)
        refineQueue_.insert(refineQueue_.begin(), std::move(job));
      else
        refineQueue_.push_back(std::move(job));
      refineCv_.notify_one();
    }
    ++feasible;
    if (it == refined_.end()) continue;
    const Refined& r = it->second;
    if (r.result.level1.solved()) {  // a repair moved the end configuration
      c.levels.level1 = r.result.level1;
      if (!c.levels.level1.poses.empty()) view.poses = c.levels.level1.poses;
    }
    c.levels.level2 = r.result.level2;
    c.levels.level3 = r.result.level3;
    c.trajectory = r.result.trajectory;
    c.motions = {r.result.motion2, r.result.motion3};  // shared, immutable
    c.repairs = r.result.repairs;
    c.repair = r.result.repair;
    if (!r.done) {
      ++open;
      using S = search::LevelStatus;
      if (!c.levels.level2.solved()) {
        c.levels.level2.status = r.running ? S::kRunning : S::kPending;
        if (levels >= 3) c.levels.level3.status = S::kPending;
      } else if (levels >= 3 && c.levels.level2.feasible() && !c.levels.level3.solved()) {
        c.levels.level3.status = S::kRunning;
      }
    }
  }
  // The scheduler: a refinement whose candidate fell out of the best refine.top (better ones
  // came) is cancelled; its candidate is queued again should it return among them.
  for (const auto& [key, r] : refined_)
    if (r.running && !refineWanted_.count(key)) refineCancel_ = true;
  return open;
}

void Planner::recordRefinements() {
  std::vector<std::pair<std::uint64_t, Refinement>> done;
  {
    std::lock_guard<std::mutex> lock(refineMutex_);
    for (auto& [key, r] : refined_) {
      if (!r.done || r.recorded) continue;
      r.recorded = true;
      done.emplace_back(r.stateHash, r.result);
    }
  }
  for (const auto& [hash, r] : done) mcts_->recordRefinement(hash, r);
  // The candidate that stopped the search at the bound was refuted: the search goes on.
  if (state_ == RunState::kFinished && finishedAtBound_ && !mcts_->finished()) {
    state_ = RunState::kRunning;
    finishedAtBound_ = false;
    message_.clear();
  }
}

// The refinement thread: takes the queued candidates in order (best first at the time they were
// queued) and runs levels 2 and 3; after each level it asks the search thread to publish.
void Planner::refineLoop() {
  for (;;) {
    RefineJob job;
    RefineOptions ro;
    {
      std::unique_lock<std::mutex> lock(refineMutex_);
      refineCv_.wait(lock, [&] { return refineQuit_ || !refineQueue_.empty(); });
      if (refineQuit_) return;
      job = std::move(refineQueue_.front());
      refineQueue_.erase(refineQueue_.begin());
      auto it = refined_.find(job.key);
      if (it == refined_.end() || job.generation != refineGeneration_) continue;
      if (!refineWanted_.count(job.key)) {
        // Fallen out of the best while it waited: forget it (queued again should it return).
        refined_.erase(it);
        continue;
      }
      it->second.running = true;
      refineCancel_ = false;
      ro = refineOptions_;
      ro.levels = job.levels;
    }
    push(Command(Command::Kind::kRefined));
    auto store = [&](const Refinement& r, bool done) {
      std::lock_guard<std::mutex> lock(refineMutex_);
      if (job.generation != refineGeneration_) return;
      auto it = refined_.find(job.key);
      if (it == refined_.end()) return;
      it->second.result = r;
      it->second.done = done;
      it->second.running = !done;
    };
    Refinement partial;
    Refinement result;
    try {
      // After each level: its result and record (level 2's is shown while level 3 runs).
      if (customRefiner_)
        result = customRefiner_(job.candidate, std::chrono::steady_clock::time_point::max(),
                                &refineCancel_);
      else
        result = refine(*scene_, *problem_, job.candidate, ro, &refineCancel_,
                        [&](int, const Refinement& sofar) {
                          partial = sofar;
                          store(partial, false);
                          push(Command(Command::Kind::kRefined));
                        });
    } catch (const std::exception& e) {
      result = partial;
      search::LevelResult& r = result.level2.solved() ? result.level3 : result.level2;
      r.status = search::LevelStatus::kFailed;
      r.reason = e.what();
    }
    if (result.cancelled()) {
      // Cancelled by the scheduler or a reset: forgotten, so that it is queued again when it
      // returns among the best.
      std::lock_guard<std::mutex> lock(refineMutex_);
      if (job.generation == refineGeneration_) refined_.erase(job.key);
    } else {
      store(result, true);
    }
    push(Command(Command::Kind::kRefined));
  }
}

void Planner::fail(const std::string& message) {
  state_ = RunState::kFailed;
  stepRemaining_ = 0;
  message_ = message;
  // The search may be half-way through an iteration: start it over (same options) so that a
  // later reset() finds a consistent object. The failed snapshot keeps the last good tree.
  try {
    mcts_ = std::make_unique<search::Mcts>(*problem_, evaluator_, options_.search);
    mcts_->setInterrupt(&cancelSolves_);
    configureSearch(*mcts_, *scene_, *problem_);
  } catch (...) {
    // options_ were valid when set; nothing sensible is left to do but report the failure
  }
  publish();
}

}  // namespace lgp::planner
