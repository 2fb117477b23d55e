#include "lgp/physics/body.hpp"

#include <cassert>
#include <cmath>
#include <map>

#include "lgp/core/error.hpp"
#include "lgp/core/magnitudes.hpp"

namespace lgp::physics {

std::vector<Body> bodiesFromScene(const scene::Scene& scene, const std::vector<Pose>& poses) {
  const size_t n = scene.tables.size() + scene.objects.size();
  assert(poses.empty() || poses.size() == n);
  std::vector<Body> out;
  out.reserve(n);
  for (const scene::Table& t : scene.tables) {
    const Pose pose = poses.empty() ? t.pose : poses[out.size()];
    out.push_back({t.name, geom::Shape::box(t.size.x(), t.size.y(), t.size.z()), pose, 0.0});
  }
  for (const scene::Object& o : scene.objects) {
    const Pose pose = poses.empty() ? o.pose : poses[out.size()];
    const geom::Shape shape = o.meshData ? geom::Shape::fromMesh(o.meshData) : o.primitiveShape();
    out.push_back({o.name, shape, pose, o.mass()});
  }
  return out;
}

std::vector<Body> bodiesFromViews(const std::vector<planner::Body>& views) {
  // A plan lists one file per cup; load each once.
  std::map<std::string, std::shared_ptr<const geom::TriangleMesh>> meshes;
  std::vector<Body> out;
  out.reserve(views.size());
  for (const planner::Body& v : views) {
    Body b;
    b.name = v.name;
    b.pose = v.pose;
    b.mass = v.kind == "table" ? 0.0 : v.mass;
    if (!v.mesh.empty()) {
      auto& m = meshes[v.mesh];
      if (!m) m = geom::loadMesh(v.mesh);
      b.shape = geom::Shape::fromMesh(m);
    } else if (v.shape == geom::ShapeType::kCylinder) {
      b.shape = geom::Shape::cylinder(v.size.x(), v.size.y());
    } else {
      b.shape = geom::Shape::box(v.size.x(), v.size.y(), v.size.z());
    }
    out.push_back(std::move(b));
  }
  return out;
}

std::string invalidBody(const Body& b, std::size_t i) {
  const std::string who = "body " + std::to_string(i) + " '" + b.name + "': ";
  if (!(b.mass >= 0) || !std::isfinite(b.mass)) return who + "mass must be >= 0 kg";
  if (!b.pose.pos.allFinite() || !b.pose.rot.coeffs().allFinite() || b.pose.rot.norm() < 1e-9)
    return who + "the pose must be finite with a non-zero quaternion";
  // The range policy (core/magnitudes.hpp): Bullet crashed on a cylinder of radius 1e-100 and
  // overflowed to NaN with a mass of 1e308.
  if (b.mass > 0)
    if (const std::string why = magnitudes::massProblem(b.mass); !why.empty())
      return who + "the mass " + why;
  for (int k = 0; k < 3; ++k)
    if (const std::string why = magnitudes::coordinateProblem(b.pose.pos[k]); !why.empty())
      return who + "a coordinate of the position " + why;
  const Vec3& s = b.shape.size;
  const int lengths = b.shape.type == geom::ShapeType::kBox      ? 3
                      : b.shape.type == geom::ShapeType::kSphere ? 1
                      : b.shape.type == geom::ShapeType::kMesh   ? 0
                                                                 : 2;
  for (int k = 0; k < lengths; ++k)
    if (std::isfinite(s[k]) && s[k] > 0)
      if (const std::string why = magnitudes::lengthProblem(s[k]); !why.empty())
        return who + "a dimension of the shape " + why;
  switch (b.shape.type) {
    case geom::ShapeType::kBox:
      if (!(s.minCoeff() > 0) || !s.allFinite()) return who + "a box needs three positive extents";
      break;
    case geom::ShapeType::kCylinder:
    case geom::ShapeType::kCapsule:
      if (!(s.x() > 0 && s.y() > 0) || !s.allFinite())
        return who + "a cylinder or capsule needs a positive radius and height";
      break;
    case geom::ShapeType::kSphere:
      if (!(s.x() > 0) || !std::isfinite(s.x())) return who + "a sphere needs a positive radius";
      break;
    case geom::ShapeType::kMesh:
      if (!b.shape.mesh || b.shape.mesh->vertices.size() < 4)
        return who + "a mesh needs at least 4 vertices";
      for (const Vec3& v : b.shape.mesh->vertices)
        if (!v.allFinite()) return who + "a mesh vertex is not finite";
      break;
  }
  return "";
}

std::string firstInvalidBody(const std::vector<Body>& bodies) {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    std::string why = invalidBody(bodies[i], i);
    if (!why.empty()) return why;
  }
  return "";
}

}  // namespace lgp::physics
