#pragma once
// The kinematic model: a tree of frames, each attached to its parent through a constant origin
// transform followed by a joint. The Model is the constant structure, shared read-only between
// threads; per-evaluation state lives in kin::Data (data.hpp).
//
//   world_T_frame = world_T_parent * origin * joint(q)
//
// Configuration layout: each moving joint owns a contiguous block of q (jointDim coordinates)
// starting at Joint::qIndex, assigned in frame order.

#include <string>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/geom/shape.hpp"

namespace lgp::kin {

enum class JointType {
  kFixed,       // 0 coordinates
  kHinge,       // 1: rotation angle about `axis` (radians)
  kPrismatic,   // 1: translation along `axis` (metres)
  kTrans3,      // 3: (x, y, z) translation along the origin frame's axes
  kTransXYPhi,  // 3: (x, y) translation in the origin frame's xy plane, then yaw phi about its z
  kBall,        // 4: quaternion (w, x, y, z), normalized inside the kinematics
  kFree,        // 7: translation (x, y, z), then quaternion (w, x, y, z): 6 degrees of freedom
};

/// Number of configuration coordinates of a joint type (0, 1, 1, 3, 3, 4, 7).
int jointDim(JointType t);
/// "fixed", "hinge", "prismatic", "trans3", "transXYPhi", "ball", "free".
const char* jointTypeName(JointType t);
/// Degrees of freedom (Ball: 3, Free: 6, others: jointDim).
int jointDof(JointType t);

struct Joint {
  JointType type = JointType::kFixed;
  Vec3 axis = Vec3::UnitZ();  // unit axis in the origin frame (Hinge, Prismatic)
  int qIndex = -1;            // first coordinate in q; assigned by Model::addFrame
  // Optional box limits per coordinate (size jointDim, or empty for unbounded).
  VecX lower, upper;
  // Optional limits on each coordinate's rate and its rate's rate (size jointDim, entries > 0,
  // or empty for none): m/s and m/s^2 for translations, rad/s and rad/s^2 for angles, 1/s and
  // 1/s^2 for the components of a Ball or Free joint's quaternion. KOMO turns them into
  // inequalities on the path's finite differences (komo::velocityLimit, accelerationLimit).
  VecX maxVelocity, maxAcceleration;
};

/// A shape rigidly attached to a frame.
struct ShapeInstance {
  geom::Shape shape;
  Pose local;  // pose of the shape centre in the frame
};

struct Frame {
  std::string name;
  int parent = -1;  // index of the parent frame; -1: attached to the world
  Pose origin;      // parent-frame pose of the joint's reference frame
  Joint joint;
  std::vector<ShapeInstance> shapes;
};

class Model {
 public:
  /// Appends a frame. Its parent must already exist (parents precede children), the name must
  /// be unique and non-empty, a Hinge/Prismatic axis non-zero (it is normalized), and limits,
  /// if given, of size jointDim. Violations throw std::invalid_argument (callers validate
  /// user input before). Returns the new frame's index.
  int addFrame(Frame frame);

  int numFrames() const { return static_cast<int>(frames_.size()); }
  const Frame& frame(int i) const { return frames_[i]; }
  const std::vector<Frame>& frames() const { return frames_; }
  /// Index of the frame with this name, or -1.
  int findFrame(const std::string& name) const;

  /// Number of configuration coordinates.
  int nq() const { return nq_; }
  /// Configuration coordinates that move frame i (its own joint's and all ancestors'),
  /// ascending.
  const std::vector<int>& dofsOf(int i) const { return dofs_[i]; }
  /// Index of the frame whose joint owns coordinate k.
  int frameOfCoordinate(int k) const { return coordFrame_[k]; }

  /// The neutral configuration: zeros, identity quaternions.
  VecX neutralConfiguration() const;
  /// Box bounds on q (-inf/+inf where a joint has no limits).
  VecX lowerLimits() const;
  VecX upperLimits() const;
  /// Joint::maxVelocity, maxAcceleration per coordinate (+inf where a joint has none).
  VecX velocityLimits() const;
  VecX accelerationLimits() const;
  /// True if frame a is b or an ancestor of b.
  bool isAncestor(int a, int b) const;
  /// The frames in an order in which every parent precedes its children; forward kinematics
  /// runs in it. 0, 1, ..., n - 1 for a model built by addFrame; a switch by `reattach` can put a
  /// frame under a frame with a larger index (an object under the robot's hand).
  const std::vector<int>& topologicalOrder() const { return order_; }
  /// Total number of attached shapes.
  int numShapes() const;

 private:
  friend Model reattach(const Model& model, int frame, int newParent, const Pose& origin);

  std::vector<Frame> frames_;
  std::vector<int> order_;
  std::vector<std::vector<int>> dofs_;
  std::vector<int> coordFrame_;
  int nq_ = 0;
};

/// The result of a kinematic switch: a new model (frame indices may be renumbered so parents
/// still precede children) and the configuration carried over to its layout.
struct SwitchResult {
  Model model;
  VecX q;                     // configuration in the new model's layout
  std::vector<int> frameMap;  // old frame index -> new frame index
};

/// Kinematic switch: re-parent `frame` (with its subtree) under `newParent` (-1: world) through
/// `joint`, with an explicit origin (newParent-frame pose of the joint reference). The new joint's
/// coordinates start at `jointValue` (neutral when empty); every other joint keeps its value
/// from q. Throws std::invalid_argument if newParent is inside frame's subtree.
SwitchResult reparent(const Model& model, const VecX& q, int frame, int newParent,
                      const Joint& joint, const Pose& origin, const VecX& jointValue = VecX());

/// Kinematic switch that keeps every frame index and the configuration layout (KOMO's phases,
/// docs/komo.md): `frame`, which must have a Fixed joint (no coordinates), is attached to
/// `newParent` (-1: the world) with `origin` (newParent-frame pose of the frame); its subtree
/// moves with it. Throws std::invalid_argument for a bad index, a joint with coordinates, or a
/// new parent inside frame's subtree.
Model reattach(const Model& model, int frame, int newParent, const Pose& origin);

/// Kinematic switch that keeps the frame's world pose at configuration q: the origin is chosen so
/// that with the new joint at its neutral value the frame stays where it was (e.g. grasping:
/// attach an object to the gripper with a Fixed or Free joint without moving it).
SwitchResult reparentKeepPose(const Model& model, const VecX& q, int frame, int newParent,
                              const Joint& joint);

}  // namespace lgp::kin
