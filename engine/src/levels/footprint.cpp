#include "footprint.hpp"

#include <cmath>

namespace lgp::levels::detail {

BodyGeometry geometryOf(const scene::Scene& scene, int body) {
  BodyGeometry g;
  const int nt = static_cast<int>(scene.tables.size());
  if (body < nt) {
    g.shape = geom::Shape::box(scene.tables[body].size.x(), scene.tables[body].size.y(),
                               scene.tables[body].size.z());
  } else {
    const scene::Object& o = scene.objects[body - nt];
    g.shape = o.primitiveShape();
    g.mass = o.mass();
  }
  g.round = g.shape.type == geom::ShapeType::kCylinder;
  g.radius = g.round ? g.shape.size[0] : 0;
  g.half = g.round ? Vec2::Constant(g.radius) : Vec2(0.5 * g.shape.size[0], 0.5 * g.shape.size[1]);
  g.top = g.shape.topHeight();
  g.bottom = g.shape.bottomDepth();
  g.area = g.round ? M_PI * g.radius * g.radius : 4 * g.half.x() * g.half.y();
  return g;
}

double pointBoxDistance(const Vec2& l, const Vec2& h, Vec2* grad) {
  const Vec2 q = l.cwiseMax(-h).cwiseMin(h);
  const Vec2 v = l - q;
  const double out = v.norm();
  if (out > 0) {
    *grad = v / out;
    return out;
  }
  const Vec2 in = h - l.cwiseAbs();  // >= 0
  const int axis = in.x() < in.y() ? 0 : 1;
  *grad = Vec2::Zero();
  (*grad)[axis] = l[axis] >= 0 ? 1.0 : -1.0;
  return -in[axis];
}

}  // namespace lgp::levels::detail
