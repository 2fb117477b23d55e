#include "lgp/geom/shape.hpp"

#include <algorithm>
#include <cassert>

namespace lgp::geom {

const char* shapeTypeName(ShapeType t) {
  switch (t) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kSphere:
      return "sphere";
    case ShapeType::kCapsule:
      return "capsule";
    case ShapeType::kMesh:
      return "mesh";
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
  s.type = ShapeType::kBox;
  s.size = Vec3(sx, sy, sz);
  return s;
}

Shape Shape::cylinder(double radius, double height) {
  Shape s;
  s.type = ShapeType::kCylinder;
  s.size = Vec3(radius, height, 0);
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.type = ShapeType::kSphere;
  s.size = Vec3(radius, 0, 0);
  return s;
}

Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.type = ShapeType::kCapsule;
  s.size = Vec3(radius, length, 0);
  return s;
}

Shape Shape::fromMesh(std::shared_ptr<const TriangleMesh> mesh) {
  assert(mesh);
  Shape s;
  s.type = ShapeType::kMesh;
  s.mesh = std::move(mesh);
  return s;
}

Vec3 Shape::halfExtents() const {
  switch (type) {
    case ShapeType::kBox:
      return 0.5 * size;
    case ShapeType::kCylinder:
      return Vec3(size[0], size[0], 0.5 * size[1]);
    case ShapeType::kSphere:
      return Vec3::Constant(size[0]);
    case ShapeType::kCapsule:
      return Vec3(size[0], size[0], 0.5 * size[1] + size[0]);
    case ShapeType::kMesh:
      return mesh->lower().cwiseAbs().cwiseMax(mesh->upper().cwiseAbs());
  }
  return Vec3::Zero();
}

double Shape::topHeight() const {
  if (type == ShapeType::kMesh) return mesh->upper().z();
  return halfExtents().z();
}

double Shape::bottomDepth() const {
  if (type == ShapeType::kMesh) return -mesh->lower().z();
  return halfExtents().z();
}

Vec2 Shape::supportHalfExtents() const {
  switch (type) {
    case ShapeType::kBox:
      return Vec2(0.5 * size[0], 0.5 * size[1]);
    // The inscribed square of the top disc: a conservative rectangular support area.
    case ShapeType::kCylinder:
      return Vec2::Constant(size[0] * M_SQRT1_2);
    case ShapeType::kMesh: {
      const Vec3 lo = mesh->lower(), hi = mesh->upper();
      return Vec2(0.5 * (hi.x() - lo.x()), 0.5 * (hi.y() - lo.y()));
    }
    // Spheres and capsules have no flat top.
    case ShapeType::kSphere:
    case ShapeType::kCapsule:
      return Vec2::Zero();
  }
  return Vec2::Zero();
}

double Shape::volume() const {
  switch (type) {
    case ShapeType::kBox:
      return size.prod();
    case ShapeType::kCylinder:
      return M_PI * size[0] * size[0] * size[1];
    case ShapeType::kSphere:
      return 4.0 / 3.0 * M_PI * std::pow(size[0], 3);
    case ShapeType::kCapsule:
      return M_PI * size[0] * size[0] * size[1] + 4.0 / 3.0 * M_PI * std::pow(size[0], 3);
    case ShapeType::kMesh:
      return (mesh->upper() - mesh->lower()).prod();
  }
  return 0;
}

}  // namespace lgp::geom
