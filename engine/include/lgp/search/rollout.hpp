#pragma once
// The purely symbolic rollout of the search (paper 4.3: "in each iteration ... we unroll full
// action sequences purely symbolically"): from a state, apply uniformly random applicable
// actions until none applies or a step limit is reached. No geometry is involved; level 1
// evaluates the final state afterwards.

#include <cstdint>
#include <vector>

#include "lgp/core/rng.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/grounder.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::search {

/// Preallocated scratch of one rollout thread (Model/Data: the Problem is the model).
struct RolloutWorkspace {
  explicit RolloutWorkspace(const logic::Problem& problem) : grounder(problem) {}
  logic::Grounder grounder;
  std::vector<logic::GroundAction> applicable;
  logic::State scratch;
  std::vector<int> picks;  // the stacking rollout's best actions of one step
};

/// Rolls `state` forward in place by at most `maxSteps` random actions, each drawn uniformly
/// from all applicable ground actions (as the 2015 code did; symmetric variants of an action
/// count separately). Appends the actions taken to `actions` and returns how many were taken;
/// `*terminal` (may be null) says whether the end state has no applicable action.
int rollout(logic::State& state, int maxSteps, Rng& rng, RolloutWorkspace& ws,
            std::vector<logic::GroundAction>& actions, bool* terminal = nullptr);

/// A seed for stream `stream`, element `index` derived from `seed` (splitmix64 mixing): the
/// search gives every rollout and every evaluation its own Rng, so their random numbers do not
/// depend on the order in which threads run them.
uint64_t deriveSeed(uint64_t seed, uint64_t stream, uint64_t index);

}  // namespace lgp::search
