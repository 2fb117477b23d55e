#pragma once
// Checking a robot path against the rules level 3 keeps (docs/komo.md, "Approach and retreat"
// and "Rate limits"), from the path alone: what `lgp verify` and `lgp bench path` report, and
// the figures a reviewer reads to trust a plan. It reads only the trajectory's values, so it
// checks what a plan document says, not what the solver meant.

#include <string>
#include <vector>

#include "lgp/core/trajectory.hpp"
#include "lgp/core/types.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::levels {

/// The rules a path is checked against.
struct MotionRules {
  // Per robot coordinate (Trajectory::slices[t].robot layout), the largest |velocity| and
  // |acceleration| (kin::Model::velocityLimits, accelerationLimits: +inf where none); empty:
  // that rule is not checked. Finite differences: (q_t - q_{t-1}) / dt and (q_t - 2 q_{t-1} +
  // q_{t-2}) / dt^2, for the slices that have them (the path's first slice has no predecessor
  // in a trajectory).
  VecX maxVelocity, maxAcceleration;
  // Held objects move vertically next to each pick and place: over the first approachSlices
  // slices after a pick and the last approachSlices + 2 before a place (the 2 resting slices
  // before a keyframe included, which a path keeps still), at most approachLateral sideways per
  // slice (metres), rising after the pick and descending into the place. 0 slices: not checked.
  // The defaults are level 3's (MotionOptions).
  int approachSlices = MotionOptions().approachSlices;
  double approachLateral = MotionOptions().approachLateral;
  // A value counts as breaking a limit when it exceeds it by more than this fraction of it (the
  // solver keeps its rows within 1e-5 of the limit; the rest is rounding in the documents).
  double slack = 0.01;
  // Vertical direction: how much a held object may move against it per slice, metres.
  double verticalSlack = 1e-5;

  bool IsValid(std::string* why) const;
};

/// One breach of a rule at one slice.
struct MotionBreach {
  int slice = 0;        // the slice whose finite difference breaks the rule
  std::string rule;     // "velocity limit", "acceleration limit", "retreat", "approach"
  int coordinate = -1;  // robot coordinate (the rate limits), else -1
  int body = -1;        // the held body (approach and retreat), else -1
  std::string action;   // the phase's action text
  double value = 0;     // |velocity| (1/s units of the coordinate), |acceleration|, or the
                        // lateral motion (metres per slice) or the wrong-way vertical motion
  double limit = 0;     // the limit it breaks
  std::string text;     // one sentence: "slice 83: coordinate 2 at 0.712 m/s (limit 0.6)"
};

struct MotionCheck {
  std::vector<MotionBreach> breaches;  // slice order; at most kMaxBreaches kept
  int breachCount = 0;                 // all of them
  // The largest ratio of |velocity| and |acceleration| to its limit over every limited
  // coordinate and slice (0 when none is limited), and the largest lateral motion per slice of
  // a held object in the approach and retreat windows (metres; 0 when there are none).
  double maxVelocityRatio = 0, maxAccelerationRatio = 0, maxLateral = 0;
  int windows = 0;  // approach and retreat windows checked

  bool ok() const { return breachCount == 0; }
  static constexpr int kMaxBreaches = 50;
};

/// Checks `path` (a level-3 trajectory: its phases reach, heldBody -1, and carry, heldBody >= 0,
/// the carry's first slice right after the pick) against `rules`.
MotionCheck checkMotion(const Trajectory& path, const MotionRules& rules);

/// The rules of a level-3 path of `scene`'s robot solved with `options`: the robot's rate
/// limits (scene::buildKinematics; the scene must be valid) and the options' approach settings.
MotionRules motionRules(const scene::Scene& scene, const MotionOptions& options);

}  // namespace lgp::levels
