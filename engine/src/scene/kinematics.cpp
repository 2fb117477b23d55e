// The kinematic model of a scene: tables, the support tree of the objects, the robot chain.
#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "lgp/scene/scene.hpp"

namespace lgp::scene {
namespace {

geom::Shape linkShape(const LinkShape& s) {
  switch (s.type) {
    case geom::ShapeType::kBox:
      return geom::Shape::box(s.size.x(), s.size.y(), s.size.z());
    case geom::ShapeType::kCylinder:
      return geom::Shape::cylinder(s.size.x(), s.size.y());
    case geom::ShapeType::kSphere:
      return geom::Shape::sphere(s.size.x());
    case geom::ShapeType::kCapsule:
      return geom::Shape::capsule(s.size.x(), s.size.y());
    case geom::ShapeType::kMesh:
      return geom::Shape::fromMesh(s.meshData ? s.meshData : geom::loadMesh(s.mesh, s.scale));
  }
  return geom::Shape();
}

geom::Shape objectShape(const Object& o) {
  if (o.kind == ObjectKind::kCup && !o.mesh.empty())
    return geom::Shape::fromMesh(o.meshData ? o.meshData : geom::loadMesh(o.mesh));
  return o.primitiveShape();
}

}  // namespace

EndEffector defaultEndEffector(const std::vector<RobotLink>& links) {
  EndEffector e;
  if (links.empty()) return e;
  const RobotLink& last = links.back();
  e.link = last.name;
  // The lowest point of the link's shapes along its z axis: each shape's bounding box in its
  // own frame, turned into the link frame (extent along z = sum_j |R(2, j)| h_j).
  double lowest = 0.0;
  for (const LinkShape& s : last.shapes) {
    const Vec3 h = linkShape(s).halfExtents();
    const Mat3 R = s.local.rotationMatrix();
    const double extent = R.row(2).cwiseAbs().dot(h);
    lowest = std::min(lowest, s.local.pos.z() - extent);
  }
  e.point = Vec3(0, 0, lowest);
  return e;
}

EndEffector Scene::effector() const {
  return endEffector.link.empty() ? defaultEndEffector(robot) : endEffector;
}

kin::Model buildKinematics(const Scene& scene) {
  kin::Model model;
  std::unordered_map<std::string, int> frameOf;
  std::unordered_map<std::string, Pose> worldPose;

  for (const Table& t : scene.tables) {
    kin::Frame f;
    f.name = t.name;
    f.origin = t.pose;
    f.shapes.push_back({geom::Shape::box(t.size.x(), t.size.y(), t.size.z()), Pose()});
    frameOf[t.name] = model.addFrame(std::move(f));
    worldPose[t.name] = t.pose;
  }

  for (const Obstacle& o : scene.obstacles) {
    kin::Frame f;
    f.name = o.name;
    f.origin = o.shape.local;
    f.shapes.push_back({linkShape(o.shape), Pose()});
    model.addFrame(std::move(f));
  }

  // Objects in order of their depth in the support tree (stable: scene order within a level),
  // so that each one's supporter precedes it.
  const int n = static_cast<int>(scene.objects.size());
  std::unordered_map<std::string, int> objectIndex;
  for (int i = 0; i < n; ++i) objectIndex[scene.objects[i].name] = i;
  std::vector<int> depth(n, 0);
  for (int i = 0; i < n; ++i)
    for (auto it = objectIndex.find(scene.objects[i].on); it != objectIndex.end() && depth[i] <= n;
         it = objectIndex.find(scene.objects[it->second].on))
      ++depth[i];
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] < depth[b]; });
  for (int i : order) {
    const Object& o = scene.objects[i];
    kin::Frame f;
    f.name = o.name;
    f.parent = frameOf.at(o.on);
    f.origin = worldPose.at(o.on).inverse() * o.pose;
    f.shapes.push_back({objectShape(o), Pose()});
    frameOf[o.name] = model.addFrame(std::move(f));
    worldPose[o.name] = o.pose;
  }

  for (const RobotLink& l : scene.robot) {
    kin::Frame f;
    f.name = l.name;
    f.parent = l.parent == "world" ? -1 : frameOf.at(l.parent);
    f.origin = l.origin;
    f.joint.type = l.joint;
    f.joint.axis = l.axis;
    f.joint.lower = l.lower;
    f.joint.upper = l.upper;
    f.joint.maxVelocity = l.maxVelocity;
    f.joint.maxAcceleration = l.maxAcceleration;
    // Collision geometry only: RobotLink::visuals are for drawing, never collided.
    for (const LinkShape& s : l.shapes) f.shapes.push_back({linkShape(s), s.local});
    frameOf[l.name] = model.addFrame(std::move(f));
  }
  return model;
}

}  // namespace lgp::scene
