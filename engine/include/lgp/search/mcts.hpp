#pragma once
// Monte Carlo tree search over action sequences (paper 4.3), and the 2015 experiment's mode of
// pure random rollouts that keeps the best. One iteration:
//
//   guided: selection (UCT; progressive widening: a node gets a new child only every so many
//           visits, its most promising successor first: the one placing an object highest) ->
//           stacking rollout (search/stacking.hpp) until the construction cannot grow higher ->
//           level-1 evaluation (cached by state) -> backup; a tree node whose own state is
//           infeasible is pruned (never extended);
//   MCTS:   selection (UCT over normalized values) -> expansion of one untried successor ->
//           symbolic rollout to a terminal state or the depth limit -> level-1 evaluation of the
//           final state (cached by state) -> backup of the value along the path;
//   random: a symbolic rollout from the root -> evaluation -> its path recorded in the tree and
//           backed up.
//
// Whenever the best candidate changes, the search simplifies it before its next iteration: it
// drops one action at a time (where the rest stays applicable), re-evaluates, and keeps the
// shorter sequence when it is not worse (docs/search.md).
//
// The value of an evaluation is its score r - f, less Options::infeasiblePenalty when the end
// configuration is infeasible. Candidates (distinct final states) are ranked feasible first, then
// by score, then by fewer actions.
//
// Threads: the search itself runs on the caller's thread; with threads > 1 the evaluations run on
// a WorkerPool while the caller keeps selecting (virtual loss spreads the pending rollouts), and
// results are backed up in submission order, so a run depends on (seed, threads) but not on
// timing. With threads == 1 everything runs inline: the same seed gives bit-identical results.
// Every random choice draws from an Rng seeded from (seed, iteration); the evaluation of a state
// is seeded from (seed, state hash), so a cache hit returns exactly what a new solve would.

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lgp/core/motion_record.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/core/trajectory.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"
#include "lgp/search/evaluation.hpp"
#include "lgp/search/evaluation_cache.hpp"
#include "lgp/search/evaluation_log.hpp"
#include "lgp/search/tree.hpp"

namespace lgp::search {

enum class Mode : std::uint8_t {
  kMcts,    // UCT tree search with uniform random rollouts (paper 4.3)
  kRandom,  // pure random rollouts from the root, keep the best (the 2015 experiment)
  kGuided,  // UCT with progressive widening, stacking rollouts and pruning (the default)
};
const char* modeName(Mode mode);                      // "mcts", "random", "guided"
bool parseMode(const std::string& name, Mode* mode);  // true and sets *mode for those names

struct Options {
  Mode mode = Mode::kGuided;
  int rollouts = 100;     // iterations in total (each one rollout + evaluation), > 0
  double seconds = 60.0;  // wall-clock budget of the search (all run() calls), s, > 0 or inf
  uint64_t seed = 0;      // the one seed every random choice derives from
  int threads = 1;        // evaluation threads, 1..kMaxThreads (worker_pool.hpp); 1: inline
  // Niceness of the threads that search (the evaluation workers here; the planner's search and
  // refinement threads too), 0..19: 0 for `lgp plan`; the workbench lowers it so that its frames
  // come first on a machine with few cores (core/thread.hpp). Changes no result.
  int nice = 0;
  int maxDepth = 100;  // actions per sequence (tree path + rollout), > 0
  /// MCTS only: probability of ending a rollout before each of its actions, in [0, 1). 0 rolls
  /// out to a terminal state or maxDepth (the paper). The tower goal is an objective on the
  /// final geometry, so every state is a final state: on large problems full rollouts place
  /// every object and crowd the build site into infeasibility, while short ones (mean length
  /// 1 / rolloutStop - 1 beyond the tree) let the search evaluate structures of every size.
  double rolloutStop = 0.1;
  double exploration = 1.4142135623730951;  // UCT constant c on values normalized to [0, 1], >= 0
  double infeasiblePenalty = 20.0;          // subtracted from the score of infeasible ends, >= 0
  int topK = 10;                            // candidates kept (distinct final states), > 0
  bool cache = true;                        // reuse evaluations of equal final states
  int cacheCapacity = 100000;               // final states the cache holds at most, > 0
  int maxNodes = 1000000;  // tree nodes at most, > 0; beyond it the tree stops growing

  /// Guided only: chance that a step of the stacking rollout takes a uniformly random action
  /// instead of one placing an object on the top, in [0, 1].
  double stackingEpsilon = 0.1;
  /// Guided only: the stacking rollout ends once the sequence has this many actions (the tree
  /// path included; 0: maxDepth alone). planner::fitToScene sets the bound's depth when the
  /// robot's reach, not the pieces, decides it: a rollout that stacked every piece would end
  /// above the reach, infeasible, every time (levels/bound.hpp).
  int stackingDepth = 0;
  /// Guided only: a node may have 1 + widening sqrt(visits) children (progressive widening),
  /// >= 0; the others wait in its untried list, the highest-placing first.
  double widening = 1.0;
  /// Guided only: stop (StopReason::kStalled) after this many iterations in a row that did not
  /// improve the best candidate; 0: never.
  int patience = 0;
  /// Stop (StopReason::kBound) once a feasible candidate reaches this depth (levels; 0: never)
  /// or this reward (+inf: never): the bound of the scene's pieces (levels/bound.hpp), which
  /// planner::fitToScene sets unless boundStop is false.
  bool boundStop = true;
  int stopDepth = 0;
  double stopReward = std::numeric_limits<double>::infinity();
  /// Simplify the best candidate: drop actions whose removal keeps the sequence applicable and
  /// does not lower the score by more than simplifyTolerance (score units, >= 0).
  bool simplify = true;
  double simplifyTolerance = 1e-3;

  /// False, with a sentence in *why (may be null) naming the first bad field and the rule, and
  /// that field's name in *field (may be null; "maxDepth", ...: front ends map it to their
  /// flag). The one check of these options: `lgp plan`, the workbench and Mcts call it.
  bool IsValid(std::string* why, std::string* field = nullptr) const;
};

/// A distinct final state found by the search, with the sequence that first reached it.
struct Candidate {
  std::vector<logic::GroundAction> actions;
  std::vector<std::string> actionTexts;  // logic::toString of each, PDDL style
  std::uint64_t stateHash = 0;           // State::hash() of the final state
  std::uint64_t structure = 0;           // Mcts::setStructureKey's key of it (0: none set)
  logic::State finalState;               // the state after the last action
  std::vector<std::string> facts;        // logic::facts of it
  LevelResults levels;                   // level 1 from the search; 2 and 3 not requested yet
  int iteration = 0;                     // 0-based iteration that first reached it
  int node = -1;                         // the deepest tree node of its sequence
  // The robot's path that executes the sequence (level 3), once one is computed; the search
  // never computes one.
  std::shared_ptr<const Trajectory> trajectory;
  // What levels 2 and 3 ended at, feasible or not (motions[0]: level 2's keyframes, motions[1]:
  // level 3's path), for the workbench to animate, plot and explain; null until solved.
  std::array<std::shared_ptr<const MotionRecord>, 2> motions;
  // Levels 2 and 3 were run on it (Mcts::recordRefinement), with the near-miss repairs tried
  // (Refinement::repairs) and the one that made it pass.
  bool refined = false;
  std::vector<std::string> repairs;
  std::string repair;

  /// Level 2 or 3 ran to an infeasible or failed end (Refinement::refuted): not a plan. The
  /// search ranks it after every candidate that is feasible at level 1 and not refuted.
  bool refuted() const {
    return Refinement::refutes(levels.level2) || Refinement::refutes(levels.level3);
  }
};

/// What a final state builds, up to interchangeable objects (the planner's key: the state with
/// every object replaced by its kind and size). Two states with one key are one structure.
using StructureKey = std::function<std::uint64_t(const logic::State& finalState)>;

/// Levels 2 and 3 of a candidate that is feasible at level 1 (planner::refine is the real one).
/// Called on the search thread; should return soon after `deadline` or once `cancel` (may be
/// null) is set, with the levels cut short marked interrupted. May throw (as an Evaluator).
using Refiner = std::function<Refinement(const Candidate& candidate,
                                         std::chrono::steady_clock::time_point deadline,
                                         const std::atomic<bool>* cancel)>;

/// The seed the search passes to the Evaluator for a final state with this State::hash().
uint64_t evaluationSeed(uint64_t seed, std::uint64_t stateHash);

/// Ranking of candidates: feasible at level 1 and not refuted by level 2 or 3 first, then
/// feasible at level 1 (refuted), then higher score, then fewer actions, then earlier iteration.
bool betterCandidate(const Candidate& a, const Candidate& b);

enum class StopReason : std::uint8_t {
  kNone,        // run() has not returned yet / nothing ran
  kIterations,  // the iterations asked of this run() are done
  kRollouts,    // Options::rollouts iterations done in total
  kSeconds,     // Options::seconds elapsed
  kExhausted,   // MCTS: every action sequence has been expanded and evaluated
  kStopped,     // the caller's stop predicate returned true
  kBound,       // a feasible candidate reached Options::stopDepth or stopReward
  kStalled,     // guided: Options::patience iterations without a better candidate
};
const char* stopReasonName(StopReason r);  // "iterations", "rollouts", "seconds", ...
/// True for the reasons that end the search (a budget, exhaustion, the bound, a stall), false
/// for a pause (kIterations, kStopped, kNone): run() simplifies the best before it returns one.
bool endsSearch(StopReason r);

/// Evaluations of one geometric level and their times (solves actually run: cache hits and
/// the simplification's solves excluded from the counts, included in the times).
struct LevelCounters {
  int evaluations = 0;         // solves run (level 1: iterations - cache hits)
  int feasible = 0;            // of which feasible
  double seconds = 0.0;        // sum of the solve times (on any thread), seconds
  double medianSeconds = 0.0;  // per solve
  double maxSeconds = 0.0;
};

/// The two terms of a child's UCT score (Mcts's selection, UCB1 of Kocsis and Szepesvari): its
/// mean value normalized by the range of values backed up so far, plus
/// exploration * sqrt(ln(parent visits) / visits). Rollouts in flight count as visits worth
/// the worst value seen (virtual loss), so concurrent iterations spread over the tree. A child
/// never visited scores +infinity (it is tried first); with no range yet every mean is 0.5.
struct UctTerms {
  bool unvisited = true;
  double exploitation = 0.0;  // (mean - min) / (max - min), in [0, 1]
  double exploration = 0.0;   // exploration * sqrt(ln(max(1, parent visits)) / visits)
  double score() const;       // their sum, +infinity when unvisited
};
UctTerms uctTerms(double valueSum, int visits, int inFlight, int parentVisits, int parentInFlight,
                  double valueMin, double valueMax, double exploration);

/// Counters and timings of a search so far (plain values, cheap to copy).
struct Counters {
  int iterations = 0;             // completed iterations (each backed up one evaluation)
  int rollouts = 0;               // symbolic rollouts run (one per iteration)
  std::int64_t rolloutSteps = 0;  // actions applied by rollouts
  int nodes = 1;                  // tree nodes
  std::int64_t cacheHits = 0;     // iterations whose final state was already cached (or pending)
  int cacheEntries = 0;           // distinct final states in the cache
  // Per level (levels[0]: level 1, the only one the search runs; medians only through
  // Mcts::counters()).
  std::array<LevelCounters, kNumLevels> levels{};
  double seconds = 0.0;               // wall time spent in run() calls, seconds
  double rolloutSeconds = 0.0;        // of which in selection, expansion and symbolic rollouts
  double rolloutMedianSeconds = 0.0;  // per rollout (selection + expansion + rollout)
  double rolloutMaxSeconds = 0.0;
  bool exhausted = false;   // the MCTS tree covers the whole action space
  int simplifications = 0;  // shortened sequences evaluated by the simplification (not counted
                            // in iterations, rollouts, evaluations and cache hits)
  int pruned = 0;           // guided: tree nodes closed because their own state is infeasible
  double firstFeasibleSeconds = -1;  // run() time when the first feasible candidate came, s
  double bestSeconds = -1;           // run() time when the best candidate came, s (-1: none)
  int bestIteration = -1;            // the iteration whose backup made the current best
  int lastLeaf = -1;  // the tree node the latest backed-up iteration's path ended at (-1: none)
  // The range of the values backed up so far, which UCT normalizes by (+inf / -inf: none yet).
  double valueMin = std::numeric_limits<double>::infinity();
  double valueMax = -std::numeric_limits<double>::infinity();
  // Evaluations stopped unfinished at the time budget or by the interrupt flag
  // (Level1Result::interrupted): discarded, neither iterations nor evaluations.
  int interrupted = 0;
  // Levels 2 and 3 (recordRefinement, the refiner): candidates refined, of which refuted (a
  // level ended infeasible or failed: the search went on) and passed after a near-miss repair;
  // the run() time when the first candidate passed every level it was refined at (-1: none).
  int refinements = 0;
  int refuted = 0;
  int repaired = 0;
  double firstPlanSeconds = -1;
};

/// What a run did.
struct Report {
  StopReason stop = StopReason::kNone;
  std::string message;  // one line: why it stopped, best score
  Counters counters;
  std::vector<Candidate> candidates;  // the top-K, best first
  const Candidate* best() const { return candidates.empty() ? nullptr : &candidates.front(); }
};

class Mcts;
/// Progress: called on the search thread after each backup; return false to stop the run (it
/// then drains the pending evaluations and returns kStopped). The search may be read through
/// its const accessors.
using ProgressCallback = std::function<bool(const Mcts&)>;

class Mcts {
 public:
  /// `problem` must outlive the search. `evaluator` evaluates level-1 requests (see Evaluator).
  /// Throws std::invalid_argument when the options are not valid.
  Mcts(const logic::Problem& problem, Evaluator evaluator, const Options& options);
  ~Mcts();
  Mcts(const Mcts&) = delete;
  Mcts& operator=(const Mcts&) = delete;

  /// Runs at most `iterations` more iterations (< 0: no limit of its own) within the budgets of
  /// the options (total rollouts and seconds), until exhausted or until `progress`
  /// returns false. Pending evaluations are always finished and backed up before it returns.
  /// Exceptions of the evaluator propagate (after the workers have finished their tasks); the
  /// search is then in an unspecified but destructible state.
  StopReason run(int iterations = -1, const ProgressCallback& progress = {});

  /// A flag that another thread sets to pause (a Pause or Stop button; may be null, must
  /// outlive the search): the evaluations in flight stop within one solver iteration and are
  /// discarded (a later run() solves them again), no further one starts, and run() returns
  /// kStopped. The owner clears it before the next run().
  void setInterrupt(const std::atomic<bool>* flag);

  /// Levels 2 and 3 inside the search (the multi-bound search, docs/search.md). When the best
  /// candidate reaches the bound (Options::stopDepth / stopReward) the search refines it before
  /// it stops: the stop holds only when it passes; when it is refuted, the verdict is backed up
  /// (recordRefinement) and the search goes on. When a budget ends the search, the best
  /// candidates not yet refined are refined in rank order until one passes or `top` (> 0) were
  /// tried. Null: the search runs level 1 only (the caller may refine and record).
  void setRefiner(Refiner refiner, int top);
  /// Records levels 2 and 3 of the candidate whose final state has this hash (a Refiner's
  /// answer, or one computed elsewhere: the planner's refinement thread) and backs it up: the
  /// candidate's levels (a repair's new level 1 replaces its own), the tree nodes of its sequence
  /// (Node::levels[1], [2]; a refutation costs each of them Options::infeasiblePenalty once, and
  /// later evaluations of that state are backed up as infeasible), the counters, the ranking
  /// and the bound. A cancelled refinement (Refinement::cancelled) records nothing. Also a state
  /// no longer among the candidates: it is remembered for when it returns. Search thread only.
  void recordRefinement(std::uint64_t stateHash, const Refinement& refinement);
  /// Diverse candidates: with a key, the top K hold one candidate per structure (the best; a
  /// better one of the same structure replaces it), so that they are distinct structures, not
  /// one structure built from interchangeable pieces. Empty (the default): distinct final
  /// states. Set before the first run().
  void setStructureKey(StructureKey key) { structureKey_ = std::move(key); }
  /// The guided search's preference among pieces placed at the same level (per problem object,
  /// StackingPolicy::setPreference: the cup objective prefers the tallest pieces); empty, the
  /// default: ties at random. Kept by reset(). Set before the first run(); throws
  /// std::invalid_argument unless empty or one finite value per object.
  void setPiecePreference(std::vector<double> perObject);
  /// A feasible, not refuted candidate reaches the bound (what ends the search with kBound).
  bool boundReached() const;

  /// Budgets and exploration may change between runs (rollouts, seconds, exploration,
  /// infeasiblePenalty, topK, threads); the other fields take effect only through reset().
  /// Throws std::invalid_argument when invalid.
  void setOptions(const Options& options);
  /// Back to an empty tree, cache and counters, as newly constructed with the current options.
  void reset();

  /// The options in effect (setOptions' structural fields only after reset()).
  const Options& options() const { return options_; }
  const Tree& tree() const { return tree_; }
  /// Which evaluation gave each node its value (Node::bestEvaluation indexes it). Shared so that
  /// other threads may read it while the search appends (evaluation_log.hpp); reset() replaces
  /// it with a new, empty one and leaves the old one to its readers.
  const EvaluationLog& evaluationLog() const { return *log_; }
  std::shared_ptr<const EvaluationLog> sharedEvaluationLog() const { return log_; }
  /// Counters so far, medians included (O(iterations): not for every backup).
  Counters counters() const;
  int iterations() const { return counters_.iterations; }  // cheap
  const std::vector<Candidate>& candidates() const { return candidates_; }
  /// Counters, candidates and the reason of the last run().
  Report report() const;
  StopReason lastStop() const { return lastStop_; }
  bool finished() const;  // the rollout budget is spent or the tree is exhausted

 private:
  struct Job;
  struct Impl;
  // One search iteration: tree policy and rollout (or a random rollout), then the evaluation.
  void submitIteration(Job& job);
  int treePolicy(Job& job, logic::State& state, Rng& rng);
  void expandNode(int id, const logic::State& state);
  int pickUntried(const Node& node, Rng& rng) const;
  int selectChild(const Node& node) const;
  void closeNode(int id);
  int addChild(int parent, const logic::GroundAction& action, std::uint64_t stateHash);
  void defaultPolicy(Job& job, int leaf, logic::State& state, Rng& rng);
  void randomIteration(Job& job, logic::State& state, Rng& rng);
  void dispatch(Job& job);
  Level1Result evaluate(const EvaluationRequest& request) const;  // any thread
  // The simplification of the best candidate (docs/search.md).
  bool submitSimplification(Job& job);
  void backupSimplification(Job& job, Level1Result e);
  void followBest();
  void backup(Job& job);
  void discard(Job& job);
  bool interrupted() const;  // the setInterrupt() flag is set
  bool offerCandidate(const Job& job, Level1Result e, int node);
  bool atBound(const Candidate& c) const;
  void updateBound();
  void refineAtBound();
  void refineBest();
  bool refineCandidate(size_t index);  // false when interrupted (nothing recorded)
  void applyRefinement(Candidate& c, const Refinement& r) const;
  std::vector<int> treePathOf(const std::vector<logic::GroundAction>& actions) const;
  StopReason budgetReason(int submitted, int iterations, double elapsed) const;

  const logic::Problem& problem_;
  Evaluator evaluator_;
  Refiner refiner_;                      // may be empty: level 1 only
  StructureKey structureKey_;            // may be empty: candidates are distinct final states
  std::vector<double> piecePreference_;  // may be empty: guided ties at random
  int refineTop_ = 3;                    // candidates refined when a budget ends the search
  Options options_;                      // in effect
  Options requested_;                    // the last setOptions(); becomes options_ at reset()
  Tree tree_;
  std::shared_ptr<EvaluationLog> log_;  // never null; one per tree (reset() starts a new one)
  EvaluationCache cache_;
  Counters counters_;
  std::vector<Candidate> candidates_;
  StopReason lastStop_ = StopReason::kNone;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lgp::search
