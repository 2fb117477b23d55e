#pragma once
// Interpenetration of the bodies of a scene (tables, objects, obstacles), by the collision
// module's signed distance (FCL) behind its AABB broad phase: at the start poses (validateScene
// rejects a scene whose bodies overlap, wherever they rest) and at the end configuration of a
// plan (level 1 reports no candidate feasible while two bodies overlap, moved or not). The
// robot's links are checked once, in the start posture levels 2 and 3 set out from
// (robotOverlapAtStart): the start configuration is no pose a level-1 plan holds.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/kin/model.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::scene {

/// Penetration deeper than this counts as overlap, metres: the scene format's 1 mm support
/// tolerance (an object may rest up to 1 mm into what it stands on).
constexpr double kOverlapTolerance = 1e-3;

/// Two bodies that interpenetrate. Bodies are numbered tables first, then objects (scene order,
/// as levels::Structure numbers them), then obstacles.
struct BodyOverlap {
  int bodyA = -1;  // bodyA < bodyB
  int bodyB = -1;
  double depth = 0;  // penetration depth, metres (> kOverlapTolerance)
};

/// The bodies' collision geometry, built once from a valid scene (a Model in the Model/Data
/// sense): queries make their own per-call data, so one checker may be shared between threads.
class OverlapChecker {
 public:
  explicit OverlapChecker(const Scene& scene);
  ~OverlapChecker();
  OverlapChecker(OverlapChecker&&) noexcept;
  OverlapChecker& operator=(OverlapChecker&&) noexcept;

  int numBodies() const;
  const std::string& bodyName(int body) const;

  /// The deepest overlap with tables and objects at `poses` (world frame, one per table then
  /// object; obstacles stay where the scene puts them), or nothing when no pair penetrates
  /// deeper than kOverlapTolerance. `supporters`: per table and object, the bodies it rests on
  /// (levels::Structure::supporters); those contacts are the support, not an overlap, and are
  /// skipped (face on face is where the signed distance is least reliable).
  std::optional<BodyOverlap> deepest(const std::vector<Pose>& poses,
                                     const std::vector<std::vector<int>>& supporters) const;
  /// The same at the scene's start poses and supports (`on`).
  std::optional<BodyOverlap> deepestAtStart() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The pairs of robot frames (indices into `model`, first < second) whose contact does not count,
/// as MoveIt's adjacent links: links fixed to each other through fixed joints are one rigid body
/// (a Panda's hand, fixed on link8, fixed on link7: their shapes overlap by design and never move
/// apart), and a body touches the body it hangs from at its joint, shapeless links in between
/// skipped (a URDF carriage of three prismatic joints through two shapeless links is one joint).
/// For a chain whose links all have shapes and move: each link and its parent, as before. Every
/// pair of frames of one body, and of a body and the body it touches, is listed. `robotFrames`:
/// the frames of the robot's links, in any order; one whose parent is not among them starts a
/// body.
std::vector<std::pair<int, int>> robotPairsThatTouch(const kin::Model& model,
                                                     const std::vector<int>& robotFrames);

/// robotPairsThatTouch and the scene's robot.disabled_collisions (frame pairs, first < second):
/// every pair of robot links whose contact levels 2 and 3 and the start check do not count.
/// `model` is buildKinematics(scene) or a model that extends it (frames found by name).
std::vector<std::pair<int, int>> robotPairsNotCounted(const Scene& scene, const kin::Model& model,
                                                      const std::vector<int>& robotFrames);

/// A robot link that interpenetrates a body or another link in the robot's start posture.
struct RobotOverlap {
  int link = -1;       // index into Scene::robot
  std::string other;   // the name of the table, object, obstacle or link it penetrates
  int otherLink = -1;  // index into Scene::robot when `other` is a link; -1: a body
  double depth = 0;    // penetration depth, metres (> kOverlapTolerance)
};

/// The deepest overlap of a robot link, in the start posture (Scene::startConfiguration: robot.
/// start, q = 0 where it gives none; where levels 2 and 3 begin and the workbench shows the
/// robot), with a
/// table, object or obstacle at its start pose, or with another link (but robotPairsThatTouch);
/// nothing when none is deeper than kOverlapTolerance or the scene has no robot. The scene must
/// be valid otherwise.
std::optional<RobotOverlap> robotOverlapAtStart(const Scene& scene);

}  // namespace lgp::scene
