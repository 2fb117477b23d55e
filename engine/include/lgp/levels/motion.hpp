#pragma once
// Levels 2 and 3 of the paper (section 4.2): the robot's motion that builds what level 1 proposes.
// Given an action sequence and its level-1 end configuration, level 2 optimizes the keyframes
// (one slice per pick and per place, all jointly), level 3 the full path (stepsPerPhase slices
// per pick and per place, initialized from level 2), both as KOMO paths (docs/komo.md) over
//
//   x_t = (robot configuration, manipulation joint, parking joints),
//
// the manipulation joint being the paper's free 6-DoF joint between the end effector and a
// virtual manipulation frame. The constraints (docs/komo.md, "Levels 2 and 3"): a pick makes the
// held object a fixed child of the manipulation frame, whose pose then equals the object's
// (grasp equality) with the end-effector point on the object's top face and their z axes
// aligned (the graspable region, linear in the manipulation joint's coordinates: the compliant
// gripper of the paper); while held, the manipulation joint does not move (rigid grasp); the
// last place of an object puts it at its level-1 pose; an earlier place (the object moves again
// later) parks it on its supporter through a transXYPhi parking joint that stays constant; no
// collisions within a margin; zero velocity and acceleration at every pick and place (level 3);
// control costs: squared accelerations (level 3) or squared keyframe differences (level 2), and
// a weak homing prior on the arm.

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "lgp/core/motion_record.hpp"
#include "lgp/core/pose.hpp"
#include "lgp/komo/path.hpp"
#include "lgp/levels/structure.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::levels {

/// One manipulation of an action sequence: the object an action moves and where it rests after.
struct Manipulation {
  int action = 0;          // index of the action in the sequence
  std::string actionText;  // logic::toString of it
  int body = -1;           // the moved object (Structure numbering: tables first)
  std::vector<int> from;   // its supporters before the action
  std::vector<int> to;     // after it (to[0]: the body it is placed on)
  bool last = false;       // the object's last manipulation: it ends at its level-1 pose
};

/// The manipulations of `actions` applied in turn from the problem's initial state: for each
/// action, the one object whose supporters change (levels::structureFromState before and after).
/// Throws lgp::InputError-free std::invalid_argument when an action moves no object or several
/// (the tower domain's actions move exactly one), or is not applicable.
std::vector<Manipulation> manipulations(const scene::Scene& scene, const logic::Problem& problem,
                                        const std::vector<logic::GroundAction>& actions);

/// The same final state built bottom-up: the actions stably sorted by the construction depth of
/// the object each one places (levels::constructionDepths of the final structure; objects not
/// in the construction keep their place in the order), if that order is applicable from the
/// initial state; otherwise the actions unchanged. A search may extend a low level after higher
/// ones (a pillar put on a wide board under a board already resting above it), which a robot
/// reaching from above cannot do; level 1 sees only the final state, so any order of the same
/// actions that reaches it is as good for level 1, and bottom-up is the one levels 2 and 3
/// can build.
std::vector<logic::GroundAction> bottomUpOrder(const scene::Scene& scene,
                                               const logic::Problem& problem,
                                               const std::vector<logic::GroundAction>& actions);

struct MotionOptions {
  int stepsPerPhase = 20;     // level 3: slices per pick and per place (the paper's 20)
  double dt = 0.1;            // seconds per slice (level 3; zero velocity at keyframes makes
                              // the phases' durations independent, paper 4.2)
  double margin = 0.01;       // robot links against tables and objects, metres
  double heldMargin = 0.001;  // the held object against everything else, metres (below level
                              // 1's clearance of 2 mm between neighbours)
  double homingWeight = 0.1;  // the weak prior on the arm's joints (sos scale)
  // Level 3: held objects upright on the way from pick to place, a cost on the horizontal part
  // of the manipulation frame's z axis (komo::upright, sos scale per slice; 0: none). The
  // keyframes hold them upright exactly; between them only this cost does.
  double uprightWeight = 1.0;
  double tolerance = 1e-3;   // largest constraint violation of a feasible motion (metres,
                             // radians)
  double gripInset = 0.3;    // the end-effector point stays this fraction of the top face's
                             // half size inside its edge
  int maxEvaluations = 400;  // of the solver, per level (per attempt)
  // Level 2: further attempts from perturbed starts (the arm's joints and the carriage off the
  // straight-down start by N(0, 0.1), seeded by the attempt) when a solve ends infeasible: the
  // keyframe NLP is not convex (which way the arm bends, the hand's yaw among neighbours).
  int restarts = 2;
  // Level 2: the seed of restart k is restartSeed + k (other initializations: the planner's
  // near-miss repair raises it).
  int restartSeed = 0;
  // Level 3, approach and retreat (docs/komo.md, "Approach and retreat"): over the
  // approachSlices slices of motion before each pick (the end-effector point) and place (the
  // held object) and after each pick (the held object) and place (the end-effector point), the
  // point moves along the support face's normal (world z: every support is a top face): at most
  // approachLateral sideways per slice, descending into a keyframe and rising after it; and it
  // is at least approachHeight above its keyframe height where that motion begins. Arriving, the
  // motion ends 2 slices before the keyframe (zero velocity and acceleration there are backward
  // differences: the last 3 slices are at rest). 0 slices: no such rows.
  // The defaults are the scene's (scene::MotionSettings); planner::refine takes them from the
  // scene it refines.
  int approachSlices = scene::MotionSettings().approachSlices;
  double approachHeight = scene::MotionSettings().approachHeight;    // metres
  double approachLateral = scene::MotionSettings().approachLateral;  // metres per slice
  bool collisions = true;                                            // add the non-collision rows
  /// The scene's approach rule (its `motion:` settings) in place of these options'.
  void applyScene(const scene::MotionSettings& m) {
    approachSlices = m.approachSlices;
    approachHeight = m.approachHeight;
    approachLateral = m.approachLateral;
  }
  const std::atomic<bool>* cancel = nullptr;
  // The solve stops (cancelled) after the Newton iteration that sees this time pass.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();

  bool IsValid(std::string* why) const;
};

/// A phase of a motion: reaching for an object (held = -1) or carrying it (held = the body).
struct MotionPhase {
  int manipulation = 0;     // index into the manipulations
  std::string action;       // its action text
  bool carry = false;       // false: reaching to pick; true: carrying to the place
  int held = -1;            // body held during the phase, -1 while reaching
  int first = 0, last = 0;  // slices (inclusive); the keyframe (pick or place) is `last`
};

/// The result of level 2 or level 3.
struct MotionResult {
  int level = 2;
  bool feasible = false;
  std::string reason;         // why it is infeasible (the worst term and its slice) or failed
  std::string termination;    // optim::terminationName
  double cost = 0;            // the sum of the sos terms at the end
  double maxEqViolation = 0;  // metres / radians, unscaled
  double maxIneqViolation = 0;
  double seconds = 0;  // build + solve
  int iterations = 0;  // Newton iterations
  int evaluations = 0;
  int outerIterations = 0;    // augmented-Lagrangian updates
  std::string solverSummary;  // optim::Report::summary of the solve
  double kinematicsSeconds = 0, collisionSeconds = 0, featureSeconds = 0, linearSeconds = 0;
  int variables = 0;
  int slices = 0;
  double dt = 0;
  std::vector<MotionPhase> phases;
  std::vector<int> keyframes;  // slice of each pick and place, in order
  // Per slice: the robot's configuration (scene robot coordinates), the world pose of every
  // body (tables then objects, scene order) and of the manipulation frame.
  std::vector<VecX> robot;
  std::vector<std::vector<Pose>> bodies;
  std::vector<Pose> manipulationFrame;
  std::vector<Pose> endEffector;  // the end-effector point's frame (its link turned there)
  VecX x;  // the solution, slice after slice (for warm starts and level 3's initialization)

  // What the solve leaves for the workbench (lgp::MotionRecord, core/motion_record.hpp, gives
  // each field's meaning); empty where the solver did not run or produced non-finite values.
  // Units: the precision divided out, as in maxEqViolation (metres, radians; velocity and
  // acceleration rows in differences per slice).
  std::vector<double> sliceCost;       // per slice: sum of the squared (scaled) sos terms on it
  std::vector<double> sliceViolation;  // per slice: the largest constraint violation on it
  // Per Newton iteration, every attempt in order (level 2's restarts, level 3's lifted start):
  // the cost and the largest constraint violation. The last point is the last attempt's, which
  // is the kept one unless every attempt ended infeasible.
  std::vector<double> solverCost;
  std::vector<double> solverViolation;
  // The worst constraint rows when infeasible (at most kMaxWorst, largest first; rows within a
  // hundredth of the tolerance are not listed). Multi-row terms appear once per slice (their
  // largest row); a collision row once per pair that eats into its margin (its value: how far,
  // less the row's 0.1 mm slack). Empty when feasible.
  std::vector<Violation> worst;
  // Per slice, the counted collision pairs nearest their margin (at most kMaxClosest, only
  // those within their margin + kClosestWithin), nearest first by distance - margin.
  std::vector<std::vector<ClosestPair>> closest;
  double recordSeconds = 0;  // of `seconds`: computing the fields above and `reason`

  static constexpr int kMaxWorst = 20;
  static constexpr int kMaxClosest = 4;
  static constexpr double kClosestWithin = 0.05;  // metres beyond a pair's margin
};

/// Level 2: the keyframes of `manipulations` ending in `endPoses` (level 1's poses of every body,
/// Structure numbering).
MotionResult solveKeyframes(const scene::Scene& scene,
                            const std::vector<Manipulation>& manipulations,
                            const std::vector<Pose>& endPoses,
                            const MotionOptions& options = MotionOptions());

/// Level 3: the full path, initialized by interpolating `keyframes` (a level-2 result of the same
/// manipulations; it need not be feasible).
MotionResult solvePath(const scene::Scene& scene, const std::vector<Manipulation>& manipulations,
                       const std::vector<Pose>& endPoses, const MotionResult& keyframes,
                       const MotionOptions& options = MotionOptions());

/// The KOMO path of level 2 (level = 2) or 3 (keyframes: a level-2 result) and its start, as
/// solveKeyframes / solvePath build them: for tests (finite differences of the whole problem,
/// bandwidth) and benchmarks.
struct MotionPath {
  std::shared_ptr<const komo::Path> path;
  VecX start;
};
MotionPath buildMotionPath(const scene::Scene& scene,
                           const std::vector<Manipulation>& manipulations,
                           const std::vector<Pose>& endPoses, const MotionOptions& options,
                           int level, const MotionResult* keyframes = nullptr);

}  // namespace lgp::levels
