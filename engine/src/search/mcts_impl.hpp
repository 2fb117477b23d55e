#pragma once
// Internal to the search: what the parts of Mcts share (mcts.cpp: construction, options and the
// run loop with the evaluations; tree_policy.cpp: selection, expansion, rollouts; backup.cpp:
// the backup and the top-K candidates; simplification.cpp; multi_bound.cpp: levels 2 and 3).

#include <chrono>
#include <cstdint>
#include <deque>
#include <future>
#include <limits>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "lgp/core/timer.hpp"
#include "lgp/search/mcts.hpp"
#include "lgp/search/rollout.hpp"
#include "lgp/search/stacking.hpp"
#include "lgp/search/worker_pool.hpp"

namespace lgp::search {

// Seed streams of deriveSeed: one Rng per iteration (tree policy and rollout), one seed per
// evaluated state.
inline constexpr uint64_t kIterationStream = 1;
inline constexpr uint64_t kEvaluationStream = 2;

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

namespace detail {

// Whether a node that is not terminal has nothing left to learn: its own state evaluated (a plan
// may stop at any node: exhaustion means every reachable final state was evaluated, not only
// the rollouts' ends), every successor a child, and all of them exhausted.
bool closable(const Tree& tree, int id, const std::vector<char>& ownStateEvaluated);

}  // namespace detail

}  // namespace lgp::search
