#pragma once
// The end-state objective of the tower problem (paper, appendix A) as a type: which terms psi
// puts into the level-1 NLP (the formulation and its weights, from the scene's `objective:`) and
// the reward r that ranks final states. One subclass per objective type: TowerObjective (the
// paper's experiment: depth levels) and CupHeightObjective (the introduction's: lift the cup).
// docs/end-space.md describes every term.

#include <memory>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/levels/structure.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::levels {

/// The reward of a structure in its end configuration.
struct Reward {
  double reward = 0;  // r
  int depth = 0;      // h, levels: the build table 0, an object 1 + its deepest supporter's
  double height = 0;  // world z of the highest top face in the construction above the build
                      // table's top, metres
};

class Objective {
 public:
  explicit Objective(const scene::Objective& params) : params_(params) {}
  virtual ~Objective() = default;

  /// The objective for the scene's `objective.type`.
  static std::unique_ptr<const Objective> forScene(const scene::Scene& scene);

  /// "tower", "cup_height".
  virtual const char* name() const = 0;
  /// r at `poses` (world pose of every body, Structure numbering).
  virtual Reward reward(const scene::Scene& scene, const Structure& s,
                        const std::vector<Pose>& poses) const = 0;

  /// Weights and options as the scene gives them.
  const scene::Objective& params() const { return params_; }
  /// The stable formulation adds static stability and non-penetration with a clearance to the
  /// paper's psi; the paper's has neither.
  bool stability() const { return params_.formulation == scene::Formulation::kStable; }
  bool nonPenetration() const { return params_.formulation == scene::Formulation::kStable; }
  double stabilityMargin() const { return params_.stabilityMargin; }  // metres
  double clearance() const { return params_.clearance; }              // metres

 protected:
  /// Depth and height of the construction on the build site, and the support reward
  /// supportReward * sum n^2 over its objects (n: number of supporters).
  Reward construction(const scene::Scene& scene, const Structure& s, const std::vector<Pose>& poses,
                      double* supportSum) const;

 private:
  scene::Objective params_;
};

/// r = depthReward * h + supportReward * sum n^2 over the objects in the construction.
class TowerObjective final : public Objective {
 public:
  using Objective::Objective;
  const char* name() const override { return "tower"; }
  Reward reward(const scene::Scene& scene, const Structure& s,
                const std::vector<Pose>& poses) const override;
};

/// r = heightReward * (height of the cup's bottom above the build table), 0 while the cup is not
/// in the construction.
class CupHeightObjective final : public Objective {
 public:
  using Objective::Objective;
  const char* name() const override { return "cup_height"; }
  Reward reward(const scene::Scene& scene, const Structure& s,
                const std::vector<Pose>& poses) const override;
};

}  // namespace lgp::levels
