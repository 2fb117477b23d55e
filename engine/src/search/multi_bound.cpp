// Levels 2 and 3 inside the search (docs/search.md, the multi-bound search): recorded verdicts,
// the bound over unrefuted candidates, the refinement at the bound and when a budget ends.
#include <algorithm>
#include <stdexcept>
#include <utility>

#include "mcts_impl.hpp"

namespace lgp::search {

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
}  // namespace lgp::search
