#pragma once
// The symbolic guidance of the guided search (Mode::kGuided): how high a ground action places
// its object, read off the domain's `depth` effect, and the stacking rollout that prefers the
// actions placing an object on the current top of the construction.
//
// Every action of the tower domain adds (depth X l) for the object X it places, l one level
// above its carrier's, so "higher" needs no geometry. The reward grows with the depth of the
// highest piece (10 per level against 0.2 n^2 per object), and a random rollout that spreads the
// pieces over several short towers wastes them: stacking on the top builds the alternating
// column whose depth is the bound (levels/bound.hpp).

#include <cstdint>
#include <vector>

#include "lgp/core/rng.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"
#include "lgp/search/rollout.hpp"

namespace lgp::search {

class StackingPolicy {
 public:
  /// Reads the domain's `depth`, `supports` and `next` predicates and the problem's initial
  /// `depth` and `next` facts; without them every action has depth 0 (the policy is uniform).
  /// `problem` must outlive the policy.
  explicit StackingPolicy(const logic::Problem& problem);

  /// The level the action places its object at (the level of its added `depth` atom), 0 if it
  /// adds none.
  int depth(const logic::GroundAction& a) const;
  /// 2 depth + 1 when the placed object can carry others, 2 depth when it cannot (a cup): of
  /// two actions reaching the same level, the one that lets the column grow on comes first.
  int priority(const logic::GroundAction& a) const;
  /// The deepest level of any object in `state` (the top of the highest construction).
  int top(const logic::State& state) const;

  /// Per problem object, how much placing it is preferred among actions of equal priority
  /// (the cup objective: a piece's height, so that the column of the tallest pieces comes
  /// first); empty, the default: ties are broken at random. Throws std::invalid_argument
  /// unless empty or one finite value per object.
  void setPreference(std::vector<double> perObject);
  /// The preference of the object the action places (0 without preferences).
  double preference(const logic::GroundAction& a) const;
  /// Of two actions of equal priority, whether `a` is preferred to one of preference `than`
  /// (`tie`: as much, to within 1e-9).
  bool preferred(double pa, double than) const { return pa > than + 1e-9; }
  bool tie(double pa, double than) const { return !(pa > than + 1e-9) && !(than > pa + 1e-9); }

 private:
  const logic::Problem& problem_;
  int depthPredicate_ = -1;
  std::vector<int> levelParameter_;  // per schema: the parameter bound to the added level, or -1
  std::vector<int> movedParameter_;  // per schema: the parameter of the placed object, or -1
  std::vector<int> levelOf_;         // per object: its level number, -1 if it is no level
  std::vector<char> canCarry_;       // per object: some schema may put something on it
  std::vector<double> preference_;   // per object, or empty
};

/// The stacking rollout: from `state`, at most `maxSteps` actions. Each step lists the
/// applicable actions; when none applies, or when none places an object above the current top
/// (the construction cannot grow any higher), it stops. Otherwise it takes, with probability
/// `epsilon`, a uniformly random applicable action, else one of the highest priority (of
/// those, one of the highest preference, uniform among them). A piece that cannot carry (the cup)
/// thus waits while the column grows; when the rollout stops with it unplaced, the column may have
/// outgrown every top that takes it (a cylinder on top), so the actions after the last step at
/// which it could cap the top are replaced by that cap if it reaches at least the same level.
/// Appends the actions to `actions` and returns how many were taken; `*terminal` (may be null) says
/// whether no action applies at the end.
int stackingRollout(logic::State& state, int maxSteps, double epsilon, const StackingPolicy& policy,
                    Rng& rng, RolloutWorkspace& ws, std::vector<logic::GroundAction>& actions,
                    bool* terminal = nullptr);

}  // namespace lgp::search
