#pragma once
// The rigid bodies the physics verifier simulates: a name, a shape, a world pose and a mass.
// Built from a scene and an end configuration (bodiesFromScene) or from the plain bodies of a
// plan document (bodiesFromViews).

#include <cstddef>
#include <string>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/geom/shape.hpp"
#include "lgp/planner/snapshot.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::physics {

struct Body {
  std::string name;
  // Box (full extents), Cylinder (radius, height; axis = the body's z axis) or Mesh (simulated
  // as the convex hull of its vertices, in the body frame). Metres.
  geom::Shape shape;
  Pose pose;          // world pose of the shape's centre (= the centre of mass), metres
  double mass = 0.0;  // kg; 0: static (a table), never moved by the simulation

  bool isStatic() const { return mass == 0.0; }
};

/// Every table and object of the scene at `poses` (tables first, then objects, in scene order,
/// as search::Level1Result::poses; empty: the scene's initial poses). Tables are static boxes;
/// every object, placed or not, is a free body of mass Object::mass() with its real shape: box,
/// cylinder, or a cup's mesh (its convex hull) where the cup has one, else its cylinder.
std::vector<Body> bodiesFromScene(const scene::Scene& scene, const std::vector<Pose>& poses = {});

/// The same from the plain bodies of a plan document (io::readPlan) or a snapshot: kind "table"
/// is static, every other body gets `mass` (kg, > 0). A body with a `mesh` file is simulated as
/// the convex hull of that mesh, loaded here. Throws lgp::InputError naming the mesh file when
/// it cannot be loaded.
std::vector<Body> bodiesFromViews(const std::vector<planner::Body>& views);

/// Why body `index` cannot be simulated or balanced, as "body 3 'cyl2': <the rule>" (a negative
/// or non-finite mass, a non-finite pose or zero quaternion, a shape without positive finite
/// extents, a mesh of fewer than 4 vertices or a non-finite one); "" when it is fine. The first
/// such body of `bodies` is what physics::simulate and physics::equilibriumMargin reject.
std::string invalidBody(const Body& body, std::size_t index);
std::string firstInvalidBody(const std::vector<Body>& bodies);

}  // namespace lgp::physics
