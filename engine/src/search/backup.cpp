// The backup of an evaluation into the tree, and the top-K candidates it offers to (ranking,
// one per structure).
#include <algorithm>
#include <cassert>
#include <utility>

#include "lgp/logic/domain.hpp"
#include "mcts_impl.hpp"

namespace lgp::search {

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
    counters_.lastLeaf = last;
    if (job.finalState.hash() == tree_.node(last).stateHash) {
      s.ownStateEvaluated.resize(static_cast<size_t>(tree_.size()), 0);
      s.ownStateEvaluated[static_cast<size_t>(last)] = 1;
      if (!tree_.node(last).exhausted && detail::closable(tree_, last, s.ownStateEvaluated))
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
}  // namespace lgp::search
