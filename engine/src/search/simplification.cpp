// The simplification of the best candidate (docs/search.md, "Simplification and ties").
#include <algorithm>
#include <utility>

#include "mcts_impl.hpp"

namespace lgp::search {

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
}  // namespace lgp::search
