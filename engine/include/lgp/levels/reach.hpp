#pragma once
// What level 1 knows of the robot: a bound on where its end effector can be when it holds an
// object from above (the grasp of levels 2 and 3, docs/komo.md: the end-effector link's z axis
// along the upright object's). Level 1 keeps every placed object's top face within it, so the
// search does not propose towers that no robot can build (docs/end-space.md, "Reach").
//
// The bound is an outer one, derived from the chain alone: the translational joints at the root
// of the chain (trans3, prismatic, and the translation of transXYPhi before any rotation) move a
// "stage" frame inside a box; then, while every joint turns about the vertical (a mobile base's
// yaw, an arm's first joint) or slides along it (a lift), each link offset keeps its height and
// adds its horizontal length to a radius about the vertical (a cylinder); every link after the
// first other rotation turns freely, so the end-effector link's origin lies within the sum of
// the later link offsets (the triangle inequality: a ball); under the top grasp the
// end-effector point hangs at its fixed height offset below that origin, turned only about z. A
// placement outside the bound is certainly unreachable; one inside it may still be, which level
// 2 decides.

#include <string>

#include "lgp/core/types.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::levels {

struct Reach {
  bool bounded = false;  // false: no robot, or a joint without limits: no bound
  // Where the end-effector point can be: within `radius` of the box [lower, upper] widened
  // horizontally by `horizontal` (the box's footprint grown by a disc of that radius, its
  // height kept; world frame, metres).
  Vec3 lower = Vec3::Zero(), upper = Vec3::Zero();
  double horizontal = 0.0;
  double radius = 0.0;
  std::string why;  // when unbounded: the reason (for docs and the inspector)

  /// Distance of a world point beyond the bound (<= 0: within it; -radius at the box).
  double excess(const Vec3& p) const;
};

/// The reach bound of the scene's robot and end effector (Scene::effector()).
Reach reachOf(const scene::Scene& scene);

}  // namespace lgp::levels
