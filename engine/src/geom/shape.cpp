#include "lgp/geom/shape.hpp"

#include <algorithm>
#include <cassert>

namespace lgp::geom {

const char* shapeTypeName(ShapeType t) {
  switch (t) {
    case ShapeType::Box: return "box";
    case ShapeType::Cylinder: return "cylinder";
    case ShapeType::Sphere: return "sphere";
    case ShapeType::Capsule: return "capsule";
    case ShapeType::Mesh: return "mesh";
  }
  return "?";
}

Vec3 TriangleMesh::lower() const {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  for (const Vec3& v : vertices) lo = lo.cwiseMin(v);
  return vertices.empty() ? Vec3::Zero() : lo;
}

Vec3 TriangleMesh::upper() const {
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  for (const Vec3& v : vertices) hi = hi.cwiseMax(v);
  return vertices.empty() ? Vec3::Zero() : hi;
}

Shape Shape::box(double sx, double sy, double sz) {
  Shape s;
  s.type = ShapeType::Box;
  s.size = Vec3(sx, sy, sz);
  return s;
}

Shape Shape::cylinder(double radius, double height) {
  Shape s;
  s.type = ShapeType::Cylinder;
  s.size = Vec3(radius, height, 0);
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.type = ShapeType::Sphere;
  s.size = Vec3(radius, 0, 0);
  return s;
}

Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.type = ShapeType::Capsule;
  s.size = Vec3(radius, length, 0);
  return s;
}

Shape Shape::fromMesh(std::shared_ptr<const TriangleMesh> mesh) {
  assert(mesh);
  Shape s;
  s.type = ShapeType::Mesh;
  s.mesh = std::move(mesh);
  return s;
}

Vec3 Shape::halfExtents() const {
  switch (type) {
    case ShapeType::Box: return 0.5 * size;
    case ShapeType::Cylinder: return Vec3(size[0], size[0], 0.5 * size[1]);
    case ShapeType::Sphere: return Vec3::Constant(size[0]);
    case ShapeType::Capsule: return Vec3(size[0], size[0], 0.5 * size[1] + size[0]);
    case ShapeType::Mesh: return mesh->lower().cwiseAbs().cwiseMax(mesh->upper().cwiseAbs());
  }
  return Vec3::Zero();
}

double Shape::topHeight() const {
  if (type == ShapeType::Mesh) return mesh->upper().z();
  return halfExtents().z();
}

double Shape::bottomDepth() const {
  if (type == ShapeType::Mesh) return -mesh->lower().z();
  return halfExtents().z();
}

Vec2 Shape::supportHalfExtents() const {
  switch (type) {
    case ShapeType::Box: return Vec2(0.5 * size[0], 0.5 * size[1]);
    // The inscribed square of the top disc: a conservative rectangular support area.
    case ShapeType::Cylinder: return Vec2::Constant(size[0] * M_SQRT1_2);
    case ShapeType::Mesh: {
      const Vec3 lo = mesh->lower(), hi = mesh->upper();
      return Vec2(0.5 * (hi.x() - lo.x()), 0.5 * (hi.y() - lo.y()));
    }
    // Spheres and capsules have no flat top.
    case ShapeType::Sphere:
    case ShapeType::Capsule: return Vec2::Zero();
  }
  return Vec2::Zero();
}

double Shape::volume() const {
  switch (type) {
    case ShapeType::Box: return size.prod();
    case ShapeType::Cylinder: return M_PI * size[0] * size[0] * size[1];
    case ShapeType::Sphere: return 4.0 / 3.0 * M_PI * std::pow(size[0], 3);
    case ShapeType::Capsule:
      return M_PI * size[0] * size[0] * size[1] + 4.0 / 3.0 * M_PI * std::pow(size[0], 3);
    case ShapeType::Mesh: return (mesh->upper() - mesh->lower()).prod();
  }
  return 0;
}

}  // namespace lgp::geom
