#include "lgp/search/stacking.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lgp/logic/domain.hpp"

namespace lgp::search {

StackingPolicy::StackingPolicy(const logic::Problem& problem) : problem_(problem) {
  const logic::Domain& d = problem.domain();
  const int objects = problem.numObjects();
  levelOf_.assign(static_cast<size_t>(objects), -1);
  canCarry_.assign(static_cast<size_t>(objects), 0);
  levelParameter_.assign(d.actions().size(), -1);
  movedParameter_.assign(d.actions().size(), -1);
  const auto depth = d.findPredicate("depth");
  const auto next = d.findPredicate("next");
  const auto supports = d.findPredicate("supports");
  if (!depth || !next) return;
  depthPredicate_ = *depth;

  // Levels: the initial depth facts are level 0 (the build site's), each (next l m) one more.
  std::vector<std::pair<logic::ObjectId, logic::ObjectId>> successor;
  for (const logic::Atom& a : problem.init()) {
    if (a.predicate() == *depth) levelOf_[a.arg(1)] = 0;
    if (a.predicate() == *next) successor.emplace_back(a.arg(0), a.arg(1));
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [l, m] : successor)
      if (levelOf_[l] >= 0 && levelOf_[m] < levelOf_[l] + 1) {
        levelOf_[m] = levelOf_[l] + 1;
        changed = changed || levelOf_[m] <= objects;  // a cycle of next facts ends the propagation
      }
  }

  for (size_t k = 0; k < d.actions().size(); ++k) {
    const logic::Action& act = d.actions()[k];
    for (const logic::AtomPattern& e : act.addEffects) {
      if (e.predicate == *depth && e.args[0].isVariable() && e.args[1].isVariable()) {
        movedParameter_[k] = e.args[0].index;
        levelParameter_[k] = e.args[1].index;
      }
      // (supports ?c ?x) added: whatever ?c may be bound to can carry.
      if (supports && e.predicate == *supports && e.args[0].isVariable()) {
        const logic::TypeId t = act.parameterTypes[e.args[0].index];
        for (int o = 0; o < objects; ++o)
          if (problem.isA(static_cast<logic::ObjectId>(o), t)) canCarry_[o] = 1;
      }
    }
  }
}

int StackingPolicy::depth(const logic::GroundAction& a) const {
  const int p = levelParameter_[a.action];
  return p < 0 ? 0 : std::max(0, levelOf_[a.args[p]]);
}

int StackingPolicy::priority(const logic::GroundAction& a) const {
  const int m = movedParameter_[a.action];
  return 2 * depth(a) + (m >= 0 && canCarry_[a.args[m]] ? 1 : 0);
}

void StackingPolicy::setPreference(std::vector<double> perObject) {
  if (!perObject.empty() && perObject.size() != levelOf_.size())
    throw std::invalid_argument(
        "StackingPolicy::setPreference: " + std::to_string(perObject.size()) + " values for " +
        std::to_string(levelOf_.size()) + " objects");
  for (double v : perObject)
    if (!std::isfinite(v))
      throw std::invalid_argument("StackingPolicy::setPreference: a value is not finite");
  preference_ = std::move(perObject);
}

double StackingPolicy::preference(const logic::GroundAction& a) const {
  if (preference_.empty()) return 0.0;
  const int m = movedParameter_[a.action];
  return m < 0 ? 0.0 : preference_[a.args[m]];
}

int StackingPolicy::top(const logic::State& state) const {
  if (depthPredicate_ < 0) return 0;
  int t = 0;
  for (const logic::Atom& a : state.atoms(static_cast<logic::PredicateId>(depthPredicate_)))
    t = std::max(t, levelOf_[a.arg(1)]);
  return t;
}

int stackingRollout(logic::State& state, int maxSteps, double epsilon, const StackingPolicy& policy,
                    Rng& rng, RolloutWorkspace& ws, std::vector<logic::GroundAction>& actions,
                    bool* terminal) {
  const size_t first = actions.size();
  int steps = 0;
  int top = policy.top(state);
  bool none = false;
  bool behind = false;  // the grounder has not seen the last action taken
  std::vector<int>& best = ws.picks;
  // The last step at which a piece that cannot carry could cap the top, and that cap.
  int capStep = -1;
  int capTop = 0;
  logic::GroundAction cap{};
  while (steps < maxSteps) {
    if (steps == 0)
      ws.grounder.applicable(state, ws.applicable);
    else
      ws.grounder.applicableAfter(actions.back(), ws.applicable);
    behind = false;
    if (ws.applicable.empty()) {
      none = true;
      break;
    }
    int highest = -1;
    double preferred = 0;
    best.clear();
    for (int i = 0; i < static_cast<int>(ws.applicable.size()); ++i) {
      const logic::GroundAction& a = ws.applicable[static_cast<size_t>(i)];
      const int p = policy.priority(a);
      const double pref = policy.preference(a);
      if (p > highest || (p == highest && policy.preferred(pref, preferred))) {
        highest = p;
        preferred = pref;
        best.clear();
      }
      if (p == highest && policy.tie(pref, preferred)) best.push_back(i);
      if (p == 2 * (top + 1)) {
        capStep = steps;
        capTop = top + 1;
        cap = a;
      }
    }
    if (policy.depth(ws.applicable[static_cast<size_t>(best.front())]) <= top) break;
    const int pick = rng.uniform() < epsilon
                         ? rng.integer(static_cast<int>(ws.applicable.size()))
                         : best[static_cast<size_t>(rng.integer(static_cast<int>(best.size())))];
    const logic::GroundAction a = ws.applicable[static_cast<size_t>(pick)];
    top = std::max(top, policy.depth(a));
    actions.push_back(a);
    behind = true;
    ++steps;
  }
  const bool capped =
      std::any_of(actions.begin() + static_cast<std::ptrdiff_t>(first), actions.end(),
                  [&](const logic::GroundAction& a) { return a == cap; });
  if (capStep >= 0 && !capped && capTop >= top && capStep < maxSteps) {
    // Cap at the last opportunity instead: replay from the start state.
    actions.resize(first + static_cast<size_t>(capStep));
    actions.push_back(cap);
    steps = capStep + 1;
    const logic::Problem& problem = ws.grounder.problem();
    for (size_t i = first; i < actions.size(); ++i) {
      logic::apply(problem, actions[i], state, ws.scratch);
      std::swap(state, ws.scratch);
    }
    none = false;
  } else if (behind) {
    // The grounder's index holds the state before the last action.
    ws.grounder.currentState(ws.scratch);
    logic::apply(ws.grounder.problem(), actions.back(), ws.scratch, state);
  } else if (steps > 0) {
    ws.grounder.currentState(state);
  }
  if (terminal) {
    if (!none) none = ws.grounder.countApplicable(state) == 0;
    *terminal = none;
  }
  return steps;
}

}  // namespace lgp::search
