#include "lgp/search/rollout.hpp"

#include <limits>
#include <stdexcept>
#include <utility>

namespace lgp::search {

int rollout(logic::State& state, int maxSteps, Rng& rng, RolloutWorkspace& ws,
            std::vector<logic::GroundAction>& actions, bool* terminal) {
  int steps = 0;
  bool none = false;
  // The grounder last saw another rollout's end: the first step grounds from scratch (a diff
  // of the states); every later state is the last one plus an action's effects.
  logic::GroundAction last{};
  // Counting and then taking the k-th action draws exactly what indexing the list of
  // applicable actions would, without listing them.
  auto count = [&] {
    return steps == 0 ? ws.grounder.countApplicable(state) : ws.grounder.countApplicableAfter(last);
  };
  while (steps < maxSteps) {
    const std::size_t n = count();
    if (n == 0) {
      none = true;
      break;
    }
    if (n > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      throw std::overflow_error("rollout: more applicable actions than an int counts");
    }
    last = ws.grounder.applicableAt(static_cast<size_t>(rng.integer(static_cast<int>(n))));
    actions.push_back(last);
    ++steps;
  }
  // Stopped by the step limit, the grounder has not seen the last action yet.
  bool behind = !none && steps > 0;
  if (terminal && !none) {  // is the end state terminal anyway?
    none = count() == 0;
    behind = false;
  }
  if (terminal) *terminal = none;
  // The grounder applied the actions to its index: the end state is built once.
  if (behind) {
    ws.grounder.currentState(ws.scratch);
    logic::apply(ws.grounder.problem(), last, ws.scratch, state);
  } else if (steps > 0) {
    ws.grounder.currentState(state);
  }
  return steps;
}

uint64_t deriveSeed(uint64_t seed, uint64_t stream, uint64_t index) {
  // Two rounds of the splitmix64 finalizer over the combined words: distinct (stream, index)
  // pairs give unrelated seeds.
  auto mix = [](uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(mix(seed) ^ (stream * 0xd1b54a32d192ed03ULL)) ^ index);
}

}  // namespace lgp::search
