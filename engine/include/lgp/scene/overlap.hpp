#pragma once
// Interpenetration of the bodies of a scene (tables, objects, obstacles), by the collision
// module's signed distance (FCL) behind its AABB broad phase: at the start poses (validateScene
// rejects a scene whose bodies overlap, wherever they rest) and at the end configuration of a
// plan (level 1 reports no candidate feasible while two bodies overlap, moved or not). The
// robot is left out: its start configuration is no pose a plan holds.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lgp/core/pose.hpp"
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

}  // namespace lgp::scene
