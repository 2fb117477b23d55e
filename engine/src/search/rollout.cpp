#include "lgp/search/rollout.hpp"

#include <utility>

namespace lgp::search {

int rollout(logic::State& state, int maxSteps, Rng& rng, RolloutWorkspace& ws,
            std::vector<logic::GroundAction>& actions, bool* terminal) {
  const logic::Problem& problem = ws.grounder.problem();
  int steps = 0;
  bool none = false;
  // The grounder last saw another rollout's end: the first step grounds from scratch (a diff
  // of the states); every later state is the last one plus an action's effects.
  logic::GroundAction last{};
  auto ground = [&] {
    if (steps == 0) {
      ws.grounder.applicable(state, ws.applicable);
    } else {
      ws.grounder.applicableAfter(state, last, ws.applicable);
    }
  };
  while (steps < maxSteps) {
    ground();
    if (ws.applicable.empty()) {
      none = true;
      break;
    }
    last = ws.applicable[static_cast<size_t>(rng.integer(static_cast<int>(ws.applicable.size())))];
    logic::apply(problem, last, state, ws.scratch);
    std::swap(state, ws.scratch);
    actions.push_back(last);
    ++steps;
  }
  if (terminal) {
    if (!none) {  // stopped by the step limit: is the end state terminal anyway?
      ground();
      none = ws.applicable.empty();
    }
    *terminal = none;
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
