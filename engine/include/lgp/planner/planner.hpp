#pragma once
// The planner service: the search on a background thread, driven by commands, observed through
// immutable snapshots.
//
//   Planner p(scene);            // builds the logic problem; the thread waits, state idle
//   p.start();                   // runs until a budget is spent (state finished)
//   p.pause(); p.step(10);       // ... or is paused, or runs 10 iterations and pauses
//   auto s = p.snapshot();       // any thread, any time: the latest std::shared_ptr<const
//   Snapshot>
//   p.inspect(*s, node);         // any thread: the evaluation that gave a node its value
//
// Commands return at once: they are queued and applied by the search thread at one point of its
// loop, between iterations (pending evaluations are backed up first). The search thread owns the
// search tree alone; it publishes a new Snapshot at most every Options::publishSeconds while
// running and after every command, swapping a shared_ptr under a mutex held only for the swap.
// An exception inside the search (a failing evaluator, a bad domain surprise, bad_alloc) never
// escapes the thread: the state becomes failed with the exception's message; reset() recovers.
//
// Levels 2 and 3 run as an anytime refinement on a second thread: whenever the search thread
// publishes, the best Options::refine.top candidates that are feasible at level 1, not refuted
// and not yet refined are queued (status pending); the refinement thread solves their keyframes
// and paths one after another, best first (with the near-miss repairs of refine.hpp), and each
// result reaches the next snapshot (the refinement thread asks the search thread to publish;
// neither waits for the other beyond a mutex held to copy a few values). Finished results go
// into the search (Mcts::recordRefinement): a refuted candidate ranks after the others, the tree
// sees the verdict, and a search that stopped at the bound with it goes on (the multi-bound
// search, docs/search.md). reset() cancels the running refinement and forgets every result.

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "lgp/logic/problem.hpp"
#include "lgp/planner/evaluators.hpp"
#include "lgp/planner/refine.hpp"
#include "lgp/planner/snapshot.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/evaluation.hpp"
#include "lgp/search/mcts.hpp"

namespace lgp::planner {

struct Options {
  search::Options search;
  double publishSeconds = 0.05;  // least time between two snapshots while running, > 0
  // Tree nodes copied into a snapshot at most while the search runs (the first ones: parents
  // before children), >= 1. A snapshot of a paused, finished or idle search holds every node.
  int snapshotNodes = 20000;
  // Levels 2 and 3 of the best `refine.top` level-1-feasible candidates, on a thread of their
  // own while the search goes on (refine.levels = 1: none).
  RefineOptions refine;

  /// False, with a sentence in *why (may be null) naming the first bad field and the rule.
  bool IsValid(std::string* why) const;
};

class Planner {
 public:
  /// Loads the scene's domain and builds its logic problem on the calling thread (throws
  /// lgp::InputError for a bad domain, std::invalid_argument for invalid options), then starts
  /// the search thread, idle.
  /// `refiner` (may be empty: planner::refine with Options::refine) computes levels 2 and 3 on
  /// the refinement thread; tests inject scripted ones.
  explicit Planner(scene::Scene scene, const Options& options = Options(),
                   EvaluatorFactory evaluator = level1EvaluatorFactory(),
                   search::Refiner refiner = {});
  /// Ends the search (pending evaluations finish) and joins the thread.
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Run until a budget is spent: from idle, paused, or finished with budget left (after
  /// stop(), or after setOptions raised a budget). Ignored while failed.
  void start();
  /// Running -> paused.
  void pause();
  /// Run `iterations` (> 0) more iterations, then pause (from idle, paused or running); while
  /// an earlier step still runs, its remaining iterations and these add up.
  void step(int iterations);
  /// End the run: finished, results kept (start() may continue while budget is left).
  void stop();
  /// Discard the tree, cache and candidates: idle, with the latest options in full effect.
  void reset();
  /// New options. Budgets (rollouts, seconds), exploration, penalty, top-K, threads and the
  /// planner's own fields apply at the next command point; mode, seed, depth, cache and node
  /// limits at the next reset(). Throws std::invalid_argument when invalid.
  void setOptions(const Options& options);

  /// Levels 2 and 3 for the candidate whose final state hashes to `stateHash`
  /// (search::Candidate::stateHash), whether or not it is among the best refine.top and
  /// whatever refine.levels says: queued first, run once the refinement running now is done,
  /// never cancelled for ranking, its results in the snapshots like every refinement's. A
  /// candidate that is not (or no longer) level-1 feasible in the search is not refined; the
  /// request lasts until reset(). Any thread; returns at once.
  void refineCandidate(std::uint64_t stateHash);

  /// The latest snapshot (never null). Takes a mutex only to copy the pointer.
  std::shared_ptr<const Snapshot> snapshot() const;
  /// Waits until a published snapshot satisfies `pred` or `timeoutSeconds` pass; returns the
  /// latest snapshot either way (check it with pred again).
  std::shared_ptr<const Snapshot> waitFor(const std::function<bool(const Snapshot&)>& pred,
                                          double timeoutSeconds) const;

  /// The evaluation that gave node `node` of `snapshot` (a snapshot of this planner) its value:
  /// its final state, its whole action sequence, the seed the search solved it with, where it
  /// came from and whether it was a cache hit; also the node's own state. A node that was never
  /// evaluated (visits 0), or that is not in the snapshot, answers evaluated = false with a
  /// reason. Any thread, any time: it reads the immutable snapshot and the append-only
  /// evaluation log it shares (a mutex held to copy one record), and never waits for the
  /// search.
  NodeEvaluation inspect(const Snapshot& snapshot, int node) const;
  /// The same for the latest snapshot.
  NodeEvaluation inspect(int node) const { return inspect(*snapshot(), node); }

  const scene::Scene& scene() const { return *scene_; }
  const logic::Problem& problem() const { return *problem_; }

 private:
  struct Command {
    enum class Kind { kStart, kPause, kStep, kStop, kReset, kOptions, kRefined };
    explicit Command(Kind k) : kind(k) {}
    Kind kind;
    int iterations = 0;
    Options options;
  };
  void push(Command c);
  void loop();
  void apply(const Command& c);
  void runOnce();
  void publish();
  void fail(const std::string& message);
  void refineLoop();
  // Queues refinements of the candidates that need one and copies the results so far into
  // them; returns the number of refinements queued or running. Search thread.
  int mergeRefinements(std::vector<CandidateView>& candidates);
  // Hands the finished refinements to the search (Mcts::recordRefinement): a refuted candidate
  // at the bound lets a search that stopped there go on. Search thread.
  void recordRefinements();

  // Constant after construction; shared read-only with the search thread.
  std::unique_ptr<const scene::Scene> scene_;
  std::unique_ptr<const logic::Problem> problem_;
  search::Evaluator evaluator_;
  search::Refiner customRefiner_;            // empty: refine() with refineOptions_
  std::shared_ptr<const SceneModel> model_;  // the scene's bodies, shared by every snapshot

  // Owned by the search thread once it runs.
  std::unique_ptr<search::Mcts> mcts_;
  Options options_;
  RunState state_ = RunState::kIdle;
  std::string message_;
  int stepRemaining_ = 0;         // > 0: iterations left of a step command
  bool finishedAtBound_ = false;  // finished because a candidate reached the bound
  std::uint64_t version_ = 0;
  std::shared_ptr<const Snapshot> lastGood_;  // for the failed state's tree and candidates

  // Commands: any thread pushes, the search thread takes.
  mutable std::mutex commandMutex_;
  std::condition_variable commandCv_;
  std::vector<Command> commands_;
  bool quit_ = false;
  std::atomic<bool> interrupt_{false};  // a command or quit is waiting: return from run()
  // Pause, stop, reset or quit is waiting: the solves in flight stop (Mcts::setInterrupt).
  std::atomic<bool> cancelSolves_{false};

  // Publication.
  mutable std::mutex snapshotMutex_;
  mutable std::condition_variable snapshotCv_;
  std::shared_ptr<const Snapshot> latest_;

  // Refinement (levels 2 and 3): the search thread queues jobs and reads results, the
  // refinement thread solves them; everything below under refineMutex_.
  struct Refined {
    Refinement result;
    std::uint64_t stateHash = 0;  // the candidate's final state (Mcts::recordRefinement)
    bool running = false;
    bool done = false;
    bool recorded = false;  // handed to the search
  };
  struct RefineJob {
    std::uint64_t key = 0;
    std::uint64_t generation = 0;
    search::Candidate candidate;
    int levels = 3;  // refine.levels, or 3 for one asked for (refineCandidate)
  };
  mutable std::mutex refineMutex_;
  std::condition_variable refineCv_;
  std::vector<RefineJob> refineQueue_;
  std::unordered_map<std::uint64_t, Refined> refined_;  // by candidate key
  std::unordered_set<std::uint64_t> refineWanted_;      // keys among the best refine.top now
  std::unordered_set<std::uint64_t> refineAsked_;       // state hashes (refineCandidate)
  std::uint64_t refineGeneration_ = 0;                  // reset() starts a new one
  RefineOptions refineOptions_;                         // in effect (the search thread sets it)
  std::atomic<bool> refineCancel_{false};               // ends the running refinement
  bool refineQuit_ = false;
  std::thread refiner_;

  std::thread thread_;  // last: starts after everything above is built
};

}  // namespace lgp::planner
