#pragma once
// Robots from URDF files (http://wiki.ros.org/urdf/XML), read with urdfdom into the scene's robot
// description: one RobotLink per URDF link, parents first (docs/scene-format.md, "A robot from a
// URDF file"). A scene names one with `robot: {urdf: FILE, ...}`; loadScene calls loadUrdf.
//
// The mapping keeps URDF's convention exactly: world_T_child = world_T_parent * origin *
// joint(q), the URDF joint's <origin> becoming the child RobotLink's origin and its <axis> the
// RobotLink's axis (in the joint frame, as ours).
//
//   URDF joint      RobotLink joint   coordinates        limits kept
//   revolute        hinge             1 (rad)            lower, upper, velocity, effort
//   continuous      hinge             1 (rad)            velocity, effort (no position limits)
//   prismatic       prismatic         1 (m)              lower, upper, velocity, effort
//   fixed           fixed             0
//   floating        free              7 (x, y, z, quaternion w, x, y, z)
//   planar          transXYPhi        3 (x, y in the plane normal to the axis, then the angle
//                                        about the axis); an axis other than +z puts an extra
//                                        link `<child>_plane` between parent and child, so that
//                                        the child's frame is still the URDF's
//   with <mimic>    fixed             0: kin::Model has no coupling of joints, so a mimic joint
//                                        is fixed at its mimic offset (the value it has with the
//                                        joint it mimics at 0); a Panda's second finger is fixed
//
// A <limit velocity> or effort of 0 means none (a limit of 0 would freeze the joint: URDF says
// that with a fixed joint). URDF has no acceleration limits: scenes add them (robot.joint_limits).
// <dynamics>, <calibration>, <safety_controller>, <inertial>, <transmission> and <gazebo> are
// checked where urdfdom reads them and otherwise ignored.
//
// Geometry: every <collision> becomes a RobotLink::shapes entry, every <visual> a RobotLink::
// visuals entry (drawn, never collided; with its material's rgba when it has one), at the
// element's <origin> in the link frame: box (full extents), cylinder (radius, length; along local
// z, as ours), sphere, mesh (any format the project's assimp loader reads, scaled per axis by
// `scale`). A <collision> cylinder followed by two sphere <collision>s of its radius centred at
// its end faces (URDF's usual spelling of a capsule) becomes one capsule, the same points in one
// shape. Mesh filenames:
//   package://NAME/rest   NAME is a directory searched upwards from the URDF file's directory:
//                         that directory itself when its name is NAME, or a directory NAME in it
//                         or in one of its ancestors; rest is relative to it
//   file:///abs/path      an absolute path
//   rel/path, /abs/path   relative to the URDF file's directory, or absolute
//
// The root link hangs under the scene's world at `basePose` (a fixed link, parent "world"). A
// root link named `world` is the scene's world itself (the common convention): it gets no link,
// and `basePose` places its children's origins. Link order: the order of the joints in the file,
// each link after its parent (a joint listed before its parent's joint waits for it); q's layout
// follows it.
//
// Names: link names follow the scene's rules (a letter, then letters, digits, '_' and '-'; at
// most kMaxNameLength; unique ignoring case; `world` only for the root). Joint names are any text.

#include <string>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::scene {

/// Reads the URDF file `path` into robot links, parents first (see above), meshes loaded; the
/// root link at `basePose` in the world. Every mistake is an lgp::InputError naming the file,
/// the line of the element and the element ("arm.urdf:17: joint 'j2': <limit> lower 1.2 >
/// upper 0.5"): malformed XML, a missing or unknown element or attribute urdfdom needs, a number
/// that is not one, a joint whose parent or child link does not exist, a link with two parent
/// joints, two roots or a loop, limits with lower > upper, a negative velocity or effort, a zero
/// axis, a size that is not positive, a mesh that cannot be found or loaded (naming the link and
/// the filename), a bad link name, more than kMaxRobotLinks links, a file larger than
/// kMaxUrdfBytes. Nothing is returned on an error.
std::vector<RobotLink> loadUrdf(const std::string& path, const Pose& basePose = Pose());

/// The same for the text of a URDF file: `path` names it in messages and is the base of relative
/// mesh filenames and package:// searches.
std::vector<RobotLink> parseUrdf(const std::string& xmlText, const std::string& path,
                                 const Pose& basePose = Pose());

}  // namespace lgp::scene
