// One iteration's way down and out: selection (UCT, progressive widening), expansion, the
// rollouts (uniform, stacking, random mode's), and the node closing that exhaustion rests on.
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>
#include <utility>

#include "mcts_impl.hpp"

namespace lgp::search {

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

// MCTS: a uniformly random untried successor. Guided: one of those placing an object highest
// (of those, one of the most preferred pieces).
int Mcts::pickUntried(const Node& n, Rng& rng) const {
  if (options_.mode != Mode::kGuided) return rng.integer(static_cast<int>(n.untried.size()));
  std::vector<int>& ties = impl_->ties;
  ties.clear();
  const StackingPolicy& policy = impl_->policy;
  int highest = std::numeric_limits<int>::min();
  double preferred = 0;
  for (int i = 0; i < static_cast<int>(n.untried.size()); ++i) {
    const logic::GroundAction& a = n.untried[static_cast<size_t>(i)];
    const int p = policy.priority(a);
    const double pref = policy.preference(a);
    if (p > highest || (p == highest && policy.preferred(pref, preferred))) {
      highest = p;
      preferred = pref;
      ties.clear();
    }
    if (p == highest && policy.tie(pref, preferred)) ties.push_back(i);
  }
  return ties[static_cast<size_t>(rng.integer(static_cast<int>(ties.size())))];
}

double UctTerms::score() const {
  return unvisited ? std::numeric_limits<double>::infinity() : exploitation + exploration;
}

UctTerms uctTerms(double valueSum, int visits, int inFlight, int parentVisits, int parentInFlight,
                  double valueMin, double valueMax, double exploration) {
  UctTerms t;
  const int n = visits + inFlight;
  if (n <= 0) return t;
  t.unvisited = false;
  const double range = valueMax > valueMin ? valueMax - valueMin : 0.0;
  const double mean = (valueSum + inFlight * (std::isfinite(valueMin) ? valueMin : 0.0)) / n;
  t.exploitation = range > 0 ? (mean - valueMin) / range : 0.5;
  const double logN = std::log(static_cast<double>(std::max(1, parentVisits + parentInFlight)));
  t.exploration = exploration * std::sqrt(logN / n);
  return t;
}

// UCT over the children that can still teach something (uctTerms). -1 when every child is
// exhausted.
int Mcts::selectChild(const Node& n) const {
  const Impl& s = *impl_;
  int bestChild = -1;
  double bestUct = -std::numeric_limits<double>::infinity();
  for (int c : n.children) {
    const Node& ch = tree_.node(c);
    if (ch.exhausted) continue;
    const double uct = uctTerms(ch.valueSum, ch.visits, ch.inFlight, n.visits, n.inFlight, s.vmin,
                                s.vmax, options_.exploration)
                           .score();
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

namespace detail {

bool closable(const Tree& tree, int id, const std::vector<char>& ownStateEvaluated) {
  const Node& n = tree.node(id);
  const bool own = static_cast<size_t>(id) < ownStateEvaluated.size() && ownStateEvaluated[id];
  return own && n.expanded && n.untried.empty() &&
         std::all_of(n.children.begin(), n.children.end(),
                     [&](int c) { return tree.node(c).exhausted; });
}

}  // namespace detail

// Marks a node exhausted and every ancestor that has now nothing left to learn.
void Mcts::closeNode(int id) {
  tree_.node(id).exhausted = true;
  for (int p = tree_.node(id).parent; p >= 0; p = tree_.node(p).parent) {
    if (tree_.node(p).exhausted || !detail::closable(tree_, p, impl_->ownStateEvaluated)) break;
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
    if (options_.stackingDepth > 0)
      limit = std::max(0, std::min(limit, options_.stackingDepth - n.depth));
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

}  // namespace lgp::search
