#include "lgp/render/draw_list.hpp"

namespace lgp::render {

Eigen::Affine3f DrawItem::pose() const {
  Eigen::Affine3f T = Eigen::Affine3f::Identity();
  T.linear() = rotation.normalized().toRotationMatrix();
  T.translation() = position;
  return T;
}

Bounds localBounds(const DrawItem& item, const MeshData* mesh) {
  Bounds b;
  const Eigen::Vector3f& s = item.size;
  switch (item.primitive) {
    case Primitive::kBox:
      b.extend(-0.5f * s);
      b.extend(0.5f * s);
      break;
    case Primitive::kCylinder:
      b.extend(Eigen::Vector3f(-s.x(), -s.x(), -0.5f * s.y()));
      b.extend(Eigen::Vector3f(s.x(), s.x(), 0.5f * s.y()));
      break;
    case Primitive::kSphere:
      b.extend(Eigen::Vector3f::Constant(-s.x()));
      b.extend(Eigen::Vector3f::Constant(s.x()));
      break;
    case Primitive::kCapsule:
      b.extend(Eigen::Vector3f(-s.x(), -s.x(), -0.5f * s.y() - s.x()));
      b.extend(Eigen::Vector3f(s.x(), s.x(), 0.5f * s.y() + s.x()));
      break;
    case Primitive::kMesh:
      if (mesh && !mesh->vertices.empty()) {
        for (const Eigen::Vector3f& v : mesh->vertices) b.extend(v.cwiseProduct(s));
      } else {
        b.extend(-0.5f * s);
        b.extend(0.5f * s);
      }
      break;
  }
  return b;
}

Bounds DrawList::bounds() const {
  Bounds world;
  for (const DrawItem& item : items) {
    const MeshData* mesh = nullptr;
    if (item.primitive == Primitive::kMesh && item.mesh >= 0 &&
        item.mesh < static_cast<int>(meshes.size()))
      mesh = meshes[item.mesh];
    const Bounds local = localBounds(item, mesh);
    // Box of the rotated box: centre moves with the pose, half extents through |R|.
    const Eigen::Affine3f T = item.pose();
    const Eigen::Vector3f c = T * local.centre();
    const Eigen::Vector3f h = T.linear().cwiseAbs() * (0.5f * local.extent());
    world.extend(c - h);
    world.extend(c + h);
  }
  return world;
}

}  // namespace lgp::render
