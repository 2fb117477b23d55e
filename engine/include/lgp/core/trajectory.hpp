#pragma once
// A robot path across kinematic switches as plain values (issue 11): what level 3 (KOMO) will
// produce for the best plan, what the plan JSON writes and reads back (`trajectory`,
// docs/plan-json.md), what the workbench animates and what the physics verifier may replay. It
// lives in core because all of them read it and none of them should depend on the others.
//
// Bodies are numbered as everywhere else: the scene's tables, then its objects, in scene order
// (the order of the level-1 end poses and of a plan document's `objects`).

#include <string>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/core/types.hpp"

namespace lgp {

/// One time slice of the path.
struct TrajectorySlice {
  double time = 0.0;         // seconds from the start of the path
  VecX robot;                // the robot's configuration (kin::Model layout)
  std::vector<Pose> bodies;  // world pose of every body's centre, metres
  Pose manipulationFrame;    // world pose of the virtual manipulation frame
};

/// The slices during which one action is executed.
struct TrajectoryPhase {
  std::string action;  // PDDL text of the action (logic::toString)
  int firstSlice = 0;  // first slice of the phase (index into Trajectory::slices)
  int lastSlice = 0;   // last slice, included (>= firstSlice)
  int heldBody = -1;   // the body in the hand during the phase, -1 none
};

struct Trajectory {
  double dt = 0.0;  // seconds between two slices of the fixed-step path, > 0 (each slice also
                    // carries its own time, so phases of other step lengths stay possible)
  std::vector<TrajectorySlice> slices;
  std::vector<TrajectoryPhase> phases;  // in time order, not overlapping

  int numSlices() const { return static_cast<int>(slices.size()); }

  /// False, with a sentence in *why (may be null) naming the first inconsistency: dt not a
  /// positive finite number; no slices; times not finite or not strictly increasing; robot
  /// configurations of different sizes or with a non-finite entry; a slice whose body count
  /// differs from `bodies` (< 0: from the first slice's); a non-finite position or a quaternion
  /// that is not of unit length within 1e-6; a phase whose slice range is empty or outside the
  /// slices, that starts before the previous one ends, or whose held body is not a body.
  bool IsValid(std::string* why, int bodies = -1) const;
};

}  // namespace lgp
