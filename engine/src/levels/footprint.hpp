#pragma once
// Internal to level 1: the footprint geometry of upright bodies. Every table and object stands
// upright, so what level 1 compares is 2D: a body's footprint (a disc or a rectangle in its own
// centre frame), its top and bottom heights, and the contact patch where one body rests on
// another. All lengths in metres; xy in the body's own frame unless said otherwise.

#include "lgp/core/types.hpp"
#include "lgp/geom/shape.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::levels::detail {

struct BodyGeometry {
  geom::Shape shape;
  bool round = false;          // a cylinder or cup: a disc footprint
  double radius = 0;           // round bodies
  Vec2 half = Vec2::Zero();    // box bodies: half extents in x, y (round: radius, radius)
  double top = 0, bottom = 0;  // heights of the top face above / the bottom below the centre
  double area = 0;             // footprint area, m^2
  double mass = 0;             // kg (objects: Object::mass(); tables: 0, they carry but never
                               // load anything)
  double circumradius() const { return round ? radius : half.norm(); }
  // The rectangle a point may occupy on the top face (round tops: the inscribed square).
  Vec2 supportHalf() const { return round ? Vec2::Constant(radius * M_SQRT1_2) : half; }
};

/// Geometry of a body (tables first, then objects: Structure numbering).
BodyGeometry geometryOf(const scene::Scene& scene, int body);

/// Of a body resting on a supporter, the one whose footprint is the contact patch: the smaller
/// footprint (by area), which the support-area terms keep within the other's top face. Ties go
/// to the resting body.
inline int patchOwner(const BodyGeometry& body, int bodyIndex, const BodyGeometry& supporter,
                      int supporterIndex) {
  return body.area > supporter.area ? supporterIndex : bodyIndex;
}

/// Signed distance of a point l (xy in a box body's frame) to that box's footprint (half extents
/// h) and its gradient with respect to l: exact, also inside (minus the distance to the nearest
/// edge).
double pointBoxDistance(const Vec2& l, const Vec2& h, Vec2* grad);

}  // namespace lgp::levels::detail
