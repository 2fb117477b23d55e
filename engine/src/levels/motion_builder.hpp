#pragma once
// Levels 2 and 3 inside (docs/komo.md, "Levels 2 and 3"), shared by the motion*.cpp files, one
// concept each: motion_world.cpp the kinematic world (the manipulation frame, the parking
// frames) and the slice layout; motion_skeleton.cpp the builder, where each object is at each
// manipulation, the kinematic switches and the collision pair rules; motion_terms.cpp the
// terms; motion_start.cpp the starts of levels 2 and 3; motion_explain.cpp the result and its
// record; motion.cpp the manipulations of an action sequence and the entry points.

#include <memory>
#include <string>
#include <vector>

#include "footprint.hpp"
#include "lgp/komo/path.hpp"
#include "lgp/komo/solve.hpp"
#include "lgp/levels/motion.hpp"

namespace lgp::levels::detail {

using optim::TermType;

// The precision of every constraint (rai's 1e2): the augmented Lagrangian starts with the
// constraints weighted like the costs instead of far below them.
constexpr double kPrecision = 1e2;

// The collision rows less a slack: sum_p max(0, margin_p - d_p) <= slack, the slack the term's
// target. The accumulated hinge alone is never negative, so "<= 0" would hold only with
// equality, on a kink, and the augmented Lagrangian would chase it with a multiplier that never
// settles (measured: every second Newton step rejected). With the slack the constraint is
// inactive while no pair is within its margin and has a gradient where it is active: a pair may
// eat 0.1 mm into its margin (1 cm for the robot, 1 mm for a held object), which is what
// "within the margin" means.
constexpr double kCollisionSlack = 1e-4;  // metres

// The kinematic world of a motion: the scene's kinematics (tables, objects, robot), the
// manipulation frame under the end effector with its free joint, and a parking frame with a
// transXYPhi joint for every place that is not an object's last.
struct World {
  std::shared_ptr<const kin::Model> base;
  int nqRobot = 0;
  int eeFrame = -1;
  int graspFrame = -1;
  int graspQ = -1;               // first coordinate of the manipulation joint (x, y, z, quat)
  std::vector<int> bodyFrame;    // per body (Structure numbering)
  std::vector<int> robotFrames;  // frames of the robot's links
  // The gripper: the end-effector link, the robot links fixed to it (fixed joints up and down)
  // and every robot link below those (a URDF hand's fingers), eeFrame first. They all touch
  // the object they take: none counts against it from the reach to the release but eeFrame,
  // which may touch it, not enter it, while reaching and just after the place.
  std::vector<int> gripperFrames;
  std::vector<int> parkFrame;  // per manipulation: its parking frame, or -1
  std::vector<int> parkQ;      // per manipulation: the parking joint's first coordinate
  std::vector<detail::BodyGeometry> geo;
  std::vector<int> armCoords;    // robot coordinates of rotating joints (the homing prior)
  std::vector<int> robotCoords;  // 0 .. nqRobot - 1
  std::vector<int> graspCoords;  // graspQ .. graspQ + 6
  // The path's start (the prefix slices): the robot in the scene's start posture
  // (Scene::startConfiguration), the other joints neutral. The homing prior pulls the arm
  // towards it.
  VecX start;
};

World buildWorld(const scene::Scene& scene, const std::vector<Manipulation>& manips);

// The slice layout: keyframe j (pick of manipulation j / 2 when j is even, its place when odd)
// at slice key[j]; T slices.
struct Layout {
  int T = 0;
  std::vector<int> key;
  int pick(int k) const { return key[2 * k]; }
  int place(int k) const { return key[2 * k + 1]; }
};

Layout layoutOf(int manipulations, int stepsPerKeyframe);

// The pose an object has before manipulation k picks it: where the scene put it, or its parking
// frame (an earlier manipulation parked it).
int previousManipulation(const std::vector<Manipulation>& manips, int k);

// What a term of the path stands for in the record's worst rows (its komo feature's name is a
// formula with frame ids): a name for people and the bodies it concerns.
struct TermTag {
  TermTag() = default;
  TermTag(std::string n, std::vector<int> b = {}, bool pose = false)
      : name(std::move(n)), bodies(std::move(b)), poseRows(pose) {}
  std::string name;                         // "grasp", "place pose", "collision", ...
  std::vector<int> bodies;                  // Structure numbering, what the term is about
  std::vector<std::vector<int>> rowBodies;  // per row, where rows concern different bodies
  bool poseRows = false;                    // rows 0-2 a position (m), 3-5 a rotation (rad)
};

class MotionBuilder {
 public:
  MotionBuilder(const scene::Scene& scene, const std::vector<Manipulation>& manips,
                const std::vector<Pose>& endPoses, const MotionOptions& options, int level);

  const komo::Path& path() const { return *path_; }
  std::shared_ptr<const komo::Path> sharedPath() const { return path_; }
  const Layout& layout() const { return L_; }
  const World& world() const { return w_; }
  const std::vector<TermTag>& tags() const { return tags_; }  // one per path term
  // A start for level 2: each keyframe with the arm at home and the carriage over the spot, the
  // manipulation joint at the grasp of the object held.
  VecX keyframeStart() const;

  // Where manipulation k's place puts the object (a parked place: over its supporter's centre).
  Pose placePose(int k) const;

  // Where the object is when manipulation k picks it.
  Pose pickPose(int k) const;

 private:
  Pose initialPose(int b) const;

  // A supporter's pose at manipulation k: its last place before k, else where the scene put it.
  Pose supporterPose(int s, int k) const;

  void buildPhases(double dt);

  void add(komo::FeaturePtr f, TermType type, double scale, int first, int last, TermTag tag = {},
           VecX target = VecX());

  void buildTerms();

  // The approach (arriving at keyframe slice `key`) or retreat (leaving it) of a point: lateral
  // motion inside the octagon inscribed in a circle of radius approachLateral, z falling
  // (arriving) or rising (leaving), over the approachSlices slices of motion next to the
  // keyframe; and the point approachHeight above `keyZ` where they begin (arriving) or end
  // (leaving). Arriving, the motion ends 2 slices before the keyframe (the rest conditions'
  // backward differences hold the last 3 slices still). Windows are clipped to the path.
  void vertical(int frame, const Vec3& point, int key, double keyZ, bool arriving, int body,
                const char* what);

  const scene::Scene& scene_;
  const std::vector<Manipulation>& manips_;
  const std::vector<Pose>& end_;
  MotionOptions opt_;
  int level_;
  World w_;
  Layout L_;
  std::shared_ptr<komo::Path> path_;
  std::vector<TermTag> tags_;
};

// The record of a solved motion (MotionResult's sliceCost .. closest) and, when infeasible, the
// reason: one evaluation of the path at the result and one pass of near pairs, each about what
// one of the solver's ~100 evaluations costs.
void explain(const MotionBuilder& B, const MotionOptions& opt, MotionResult& r);

// The result of a solve at x (the solver stopped there with report rep).
MotionResult finish(const MotionBuilder& B, const std::vector<Manipulation>& manips,
                    const MotionOptions& opt, int level, VecX x, const komo::Report& rep,
                    double seconds);

// Level 3's start: keyframes from level 2, and between each pair three via points. The middle
// one is lifted over what lies between (the carriage's height raised by `lift` over the higher
// keyframe, within its limits) so that the interpolation does not start through the tower. The
// other two leave and reach each keyframe vertically (a fifth of the phase away, raised by the
// tallest object's height and 5 cm): a straight line from a pick to the middle dragged the held
// object sideways through its neighbours on the table (at 100 objects by 15-27 mm, deeper than
// the solver climbed out of).
VecX pathStart(const MotionBuilder& B, const MotionResult& keyframes, const MotionOptions& options,
               double lift = 0.3);

}  // namespace lgp::levels::detail
