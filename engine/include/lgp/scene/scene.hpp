#pragma once
// A scene: the tower problem's tables and objects, the robot's kinematic chain, the logic domain,
// the objective and the planner options, as plain values. Read from YAML (docs/scene-format.md)
// with loadScene, written back with writeScene, turned into a kin::Model with buildKinematics.
//
// Conventions: metres, radians; world frame z up; quaternions (w, x, y, z). Every table and
// object stands upright (only a rotation about the vertical axis) and every object rests `on`
// a table or another object: its bottom touches that thing's top face.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/geom/shape.hpp"
#include "lgp/kin/model.hpp"

namespace lgp::scene {

enum class ObjectKind {
  kBlock,     // a box standing on the table: size (sx, sy, sz)
  kCylinder,  // upright cylinder: radius, height
  kBoard,     // a thin box lying flat: size (sx, sy, sz), sz the thickness
  kCup,       // upright, cylinder-like: radius, height; optionally drawn and collided as a mesh
};

/// "block", "cylinder", "board", "cup".
const char* objectKindName(ObjectKind kind);
/// True and sets *kind if `name` is one of the names above.
bool parseObjectKind(const std::string& name, ObjectKind* kind);

/// The density an object of this kind gets when its scene entry names none, kg/m^3: wood (600)
/// for blocks, cylinders and boards; 400 for a cup (a ceramic cup of about 0.2 kg in the volume of
/// its 4 cm x 10 cm cylinder).
double defaultDensity(ObjectKind kind);

/// A box table standing on the floor, fixed in the world.
struct Table {
  std::string name;
  Vec3 size = Vec3::Zero();  // full extents (sx, sy, sz), metres
  Pose pose;                 // world pose of the box centre; rotation about z only
  bool buildSite = false;    // the table the tower is assembled on (exactly one per scene)

  double topZ() const { return pose.pos.z() + 0.5 * size.z(); }  // world z of the top face
};

/// A movable object of the tower problem.
struct Object {
  std::string name;
  ObjectKind kind = ObjectKind::kBlock;
  // Block, Board: full extents (sx, sy, sz). Cylinder, Cup: (radius, height, 0). Metres.
  Vec3 size = Vec3::Zero();
  Pose pose;       // world pose of the object's centre; rotation about z only
  std::string on;  // the table or object it rests on initially (the symbolic `supports`)
  // Cup only, optional: mesh used to draw and collide the cup instead of its cylinder, in the
  // object frame (centred on the object's centre, metres). `mesh` is the resolved file path
  // (absolute after loadScene); `meshData` its loaded triangles (null until loaded).
  std::string mesh;
  std::shared_ptr<const geom::TriangleMesh> meshData;
  // Mass density, kg/m^3: mass = density x the volume of primitiveShape() (a cup: of its
  // cylinder, so a cup's default is the effective density of a thin-walled cup). 0: the kind's
  // default (defaultDensity), which is what a scene entry without `density` gets.
  double density = 0;

  bool isRound() const { return kind == ObjectKind::kCylinder || kind == ObjectKind::kCup; }
  double radius() const { return size.x(); }                         // Cylinder, Cup
  double height() const { return isRound() ? size.y() : size.z(); }  // z extent, every kind
  /// The primitive shape used for support geometry (Cup: its cylinder).
  geom::Shape primitiveShape() const;
  /// The density in effect (the kind's default when `density` is 0), kg/m^3.
  double effectiveDensity() const { return density > 0 ? density : defaultDensity(kind); }
  /// effectiveDensity() x volume of primitiveShape(), kg.
  double mass() const;
};

/// Which NLP level 1 solves (docs/end-space.md).
enum class Formulation {
  kStable,  // the paper's psi plus static stability and non-penetration with a clearance
  kPaper,   // the paper's psi alone (appendix A): the 2015 experiment's NLP
};
/// "stable", "paper".
const char* formulationName(Formulation f);

enum class ObjectiveType {
  kTower,      // the paper's: a high, stable construction (reward by depth levels)
  kCupHeight,  // the introduction's: maximise the height of the cup, stably placed
};

/// "tower", "cup_height".
const char* objectiveTypeName(ObjectiveType type);

/// The end-state objective psi(x(T)) and the reward r of the tower problem (paper, appendix A;
/// docs/scene-format.md). Weights of sum-of-squares terms multiply the residual.
struct Objective {
  ObjectiveType type = ObjectiveType::kTower;
  double supportPrecision = 10.0;      // scale of the support-area inequalities (16 per support,
                                       // 4 where the inner footprint is round)
  double spreadWeight = 0.3;           // spread of several supporters: 0.3 * (1 - d), d in m
  double centringWeightSingle = 1.0;   // object over its single supporter's centre
  double centringWeightSeveral = 0.1;  // object over its several supporters' centroid
  double supportReward = 0.2;          // reward 0.2 * n^2 per object with n supporters
  double depthReward = 10.0;           // Tower: reward per level of the highest object
  double heightReward = 50.0;          // CupHeight: reward per metre of the cup's height
  std::string cup;                     // CupHeight: the cup object; empty: the scene's only cup
  Formulation formulation = Formulation::kStable;
  // Stable: the centre of mass of every placed object with its load keeps this distance inside
  // its support region (metres, >= 0; docs/end-space.md says how it was chosen).
  double stabilityMargin = 0.01;
  // Stable: bodies at overlapping heights keep at least this footprint distance (metres, >= 0).
  double clearance = 0.002;
};

/// One shape attached to a robot link (or an obstacle's shape).
struct LinkShape {
  geom::ShapeType type = geom::ShapeType::kBox;
  // As geom::Shape::size: Box (sx, sy, sz); Cylinder (radius, height, 0); Sphere (radius, 0, 0);
  // Capsule (radius, length between cap centres, 0); Mesh unused. Metres.
  Vec3 size = Vec3::Zero();
  Pose local;        // pose of the shape centre in the link frame
  std::string mesh;  // Mesh: resolved file path; meshData its triangles (null until loaded)
  std::shared_ptr<const geom::TriangleMesh> meshData;  // already scaled by `scale`
  Vec3 scale = Vec3::Ones();  // Mesh: factor per axis of the file's vertices (> 0; URDF's scale)
  // Visuals only (RobotLink::visuals): colour r, g, b, a, each in [0, 1], from a URDF visual's
  // material or a link's `rgba`; all zero: none given (the renderer's default colour).
  Vec4 rgba = Vec4::Zero();
};

/// One link of the robot's kinematic chain: world_T_link = world_T_parent * origin * joint(q).
struct RobotLink {
  std::string name;
  std::string parent = "world";  // "world" or an earlier link
  kin::JointType joint = kin::JointType::kFixed;
  Vec3 axis = Vec3::UnitZ();  // Hinge, Prismatic: axis in the origin frame (non-zero)
  VecX lower, upper;          // optional limits, kin::jointDim(joint) entries each, or empty
  // Optional rate limits (kin::Joint::maxVelocity, maxAcceleration): jointDim entries > 0, or
  // empty. The paper's robot has none (paperRobot).
  VecX maxVelocity, maxAcceleration;
  // Optional effort limits, N (prismatic, translations) or N m (hinges), jointDim entries > 0, or
  // empty: a URDF's <limit effort>. Kept with the robot; no level uses them yet (no dynamics).
  VecX maxEffort;
  Pose origin;                     // parent-frame pose of the joint's reference frame
  std::vector<LinkShape> shapes;   // collision geometry (what levels 1-3 and validation see)
  std::vector<LinkShape> visuals;  // drawn only, never collided (a URDF's <visual>s)
  // The name of the joint that attaches this link, as a URDF names it (joints are what users
  // name: robot.joint_limits, robot.start); empty for links given in the scene without one.
  std::string jointName;
  // The start posture of this joint: jointDim values (a quaternion for ball and free joints,
  // unit length), or empty for the neutral value (zeros, identity rotations). Scene::
  // startConfiguration puts every link's in q.
  VecX start;
};

/// A shape fixed in the world that is neither a table nor an object: something the robot must
/// not collide with (the reaching benchmark's sphere). Not part of the logic problem.
struct Obstacle {
  std::string name;
  LinkShape shape;  // shape.local: world pose of the shape centre
};

/// Where the robot takes hold of an object: a point fixed in one of its links. Levels 2 and 3
/// hang the manipulation frame there (docs/komo.md); level 1 derives its reach bound from it
/// (docs/end-space.md). The paper's robot: the bottom face of the hand's gripper box.
struct EndEffector {
  std::string link;           // a robot link; empty: the default (Scene::effector)
  Vec3 point = Vec3::Zero();  // in the link frame, metres
  // The manipulation frame's orientation in the link frame. Its z axis is the grasp's up: a
  // grasp from the top holds the object below the point along -z. A URDF tool frame whose z
  // points out of the fingers (the Panda's panda_hand_tcp) is turned by pi about x.
  Quat rotation = Quat::Identity();
};

/// The default end effector of a chain: its last link, at the lowest point of that link's shapes
/// straight below the link origin (along its -z; the point (0, 0, min z of the shapes' extents)).
/// Empty link when there are no links.
EndEffector defaultEndEffector(const std::vector<RobotLink>& links);

/// Limits a scene sets on a URDF joint by its name (robot.joint_limits), like MoveIt's
/// joint_limits.yaml: each field given replaces the URDF's value or adds one (acceleration limits
/// come only from here: URDF has none). Each: empty (not given) or one number per coordinate.
struct JointLimitOverride {
  std::string joint;  // the URDF joint's name (RobotLink::jointName)
  VecX lower, upper;  // position limits, metres or radians
  VecX velocity;      // m/s or rad/s (> 0)
  VecX acceleration;  // m/s^2 or rad/s^2 (> 0)
  VecX effort;        // N or N m (> 0)
};

/// Where a robot read from a URDF file comes from (robot: {urdf: ...}). The writer writes this
/// reference back, not the links it expands to; Scene::robot holds those links (urdf.hpp).
struct RobotUrdf {
  std::string file;  // the URDF file, absolute after loadScene; empty: the robot is given as links
  // World pose of the URDF's root link; a root link named `world` is the scene's world, and
  // base_pose then places the URDF's world frame (identity by default: the scene's own).
  Pose basePose;
  std::vector<JointLimitOverride> jointLimits;  // in the order of the scene file

  bool empty() const { return file.empty(); }
};

/// Options of `lgp plan` stored with the scene, so that a saved scene runs unchanged.
struct PlannerOptions {
  int rollouts = 100;     // random rollouts (> 0)
  uint64_t seed = 0;      // seed of the one random generator
  int threads = 1;        // worker threads (1..search::kMaxThreads)
  double seconds = 60.0;  // wall-clock budget in seconds (> 0)
  int maxDepth = 100;     // maximal number of actions per rollout (> 0)

  /// False, with the rule in *why ("must be a positive integer") and the key of the first bad
  /// field as the file writes it in *field ("max_depth"); either may be null. validateScene
  /// reports it as 'planner.<field>'.
  bool IsValid(std::string* why, std::string* field = nullptr) const;
};

/// How the robot's motion (levels 2 and 3) treats this scene, stored with it (docs/scene-format.md,
/// `motion`): the approach and retreat rule of level 3 (levels::MotionOptions, docs/komo.md).
struct MotionSettings {
  // Slices of vertical motion next to each pick and place (0: no such rule). A pick or place
  // phase has 20 slices and needs 2 approachSlices + 3 of them: 0..8.
  int approachSlices = 3;
  double approachHeight = 0.05;    // metres above the keyframe where that motion begins or ends
  double approachLateral = 0.002;  // the sideways motion allowed there, metres per slice

  static constexpr int kMaxApproachSlices = 8;
  /// False, with the rule in *why and the key as the file writes it in *field (either may be
  /// null); validateScene reports it as 'motion.<field>'.
  bool IsValid(std::string* why, std::string* field = nullptr) const;
};

struct Scene {
  std::string name;
  std::string domain;  // the logic domain (PDDL) file; absolute after loadScene
  Objective objective;
  std::vector<Table> tables;
  std::vector<Object> objects;      // may be empty (a scene for motion only, e.g. reach7.yaml)
  std::vector<Obstacle> obstacles;  // optional
  std::vector<RobotLink> robot;     // in order, parents first; empty: no robot
  RobotUrdf urdf;                   // the URDF file `robot` was read from; empty: links in the file
  EndEffector endEffector;          // as written in the file; empty link: defaultEndEffector(robot)
  // Pairs of robot links whose contact never counts (the file's robot.disabled_collisions, as an
  // SRDF's disable_collisions: links that their collision shapes make touch although the real
  // links never do); added to scene::robotPairsThatTouch's.
  std::vector<std::pair<std::string, std::string>> disabledCollisions;
  PlannerOptions planner;
  MotionSettings motion;  // the file's `motion:` (absent: the defaults)

  /// The table marked as build site (the scene must be valid).
  const Table& buildSite() const;
  /// The table or object with this name, or null.
  const Table* findTable(const std::string& name) const;
  const Object* findObject(const std::string& name) const;
  /// The objects of one kind, in scene order.
  std::vector<const Object*> objectsOfKind(ObjectKind kind) const;
  /// The end effector in effect: endEffector, or defaultEndEffector(robot) when it names no link.
  EndEffector effector() const;
  /// Number of configuration coordinates of the robot (the paper's robot: 15).
  int robotCoordinates() const;
  /// The robot's start posture (robot.start): robotCoordinates() numbers in buildKinematics' q
  /// layout (the robot's coordinates come first there, link by link in scene order), each link's
  /// RobotLink::start, or its neutral value where it has none (kin::Model::
  /// neutralConfiguration). Where levels 2 and 3 set out from and the workbench draws the robot.
  VecX startConfiguration() const;
};

// Equality of every value (meshData is compared by path only): loadScene(writeScene(s)) == s.
bool operator==(const Table& a, const Table& b);
bool operator==(const Object& a, const Object& b);
bool operator==(const Objective& a, const Objective& b);
bool operator==(const LinkShape& a, const LinkShape& b);
bool operator==(const RobotLink& a, const RobotLink& b);
bool operator==(const Obstacle& a, const Obstacle& b);
bool operator==(const JointLimitOverride& a, const JointLimitOverride& b);
bool operator==(const RobotUrdf& a, const RobotUrdf& b);
bool operator==(const PlannerOptions& a, const PlannerOptions& b);
bool operator==(const MotionSettings& a, const MotionSettings& b);
bool operator==(const Scene& a, const Scene& b);

/// Reads and validates a scene file. Relative `domain:`, `mesh:` and `urdf:` paths are resolved
/// against the scene file's directory and stored absolute; meshes are loaded, a URDF robot is
/// read into Scene::robot (urdf.hpp) with its joint_limits and start applied. Throws
/// lgp::InputError
/// naming the file, the 1-based line and column, the field path (e.g. "objects[3].size") and
/// what was expected.
Scene loadScene(const std::string& path);
/// The same for YAML text that is (or will be) the file `path`: `path` names the file in
/// messages and is the base of relative paths.
Scene parseScene(const std::string& yamlText, const std::string& path);

/// Checks everything about a scene that does not need its file: names, sizes, references,
/// supports (bottom on the supporter's top face within 1 mm, centre over it), no bodies that
/// interpenetrate (by > 1 mm, any pair: overlap.hpp), one build site, robot links and a start
/// posture (startConfiguration) within the limits and clear of the bodies and itself, objective,
/// planner options. Throws lgp::InputError with the field path (no file position).
void validateScene(const Scene& scene);

/// The scene as YAML text that parseScene reads back into an equal Scene. Numbers are written
/// in their shortest exact form. With `outputPath`, file paths are written relative to its
/// directory; without, as stored. A robot from a URDF file is written as its `urdf:` reference
/// (with base_pose, joint_limits and start), not as the links it expands to.
std::string writeScene(const Scene& scene, const std::string& outputPath = "");

/// The kinematic model: every table a frame attached to the world at its pose (Fixed), then
/// every obstacle likewise (its shape at the frame origin); every
/// object a frame with a Fixed joint parented to the thing it rests on, origin = the pose
/// relative to it (parents precede children); the robot links with their joints. Shapes are
/// attached (cups with a mesh get the mesh). The robot's coordinates come first in q (objects
/// and tables have none). The scene must be valid.
kin::Model buildKinematics(const Scene& scene);

/// The paper's robot: a translational base (trans3, limits basePosition + [lower, upper]) with a
/// 3-link arm of ball joints hanging down from it (15 coordinates, 12 degrees of freedom).
/// Links "base", "arm1", "arm2", "hand".
std::vector<RobotLink> paperRobot(const Vec3& basePosition, const Vec3& lower, const Vec3& upper);

}  // namespace lgp::scene
