#pragma once
// Primitive shapes and triangle meshes. Every shape is centred on its own frame; cylinders and
// capsules have their axis along the local z axis (FCL's convention).

#include <memory>
#include <string>
#include <vector>

#include "lgp/core/types.hpp"

namespace lgp::geom {

enum class ShapeType { kBox, kCylinder, kSphere, kCapsule, kMesh };

/// "box", "cylinder", "sphere", "capsule", "mesh".
const char* shapeTypeName(ShapeType t);

/// A triangle mesh in its own frame (metres). Loaded with assimp (see loadMesh).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, counter-clockwise outside
  std::string source;                      // the file it came from, for messages

  /// Axis-aligned bounds of the vertices in the mesh frame.
  Vec3 lower() const;
  Vec3 upper() const;
};

struct Shape {
  ShapeType type = ShapeType::kBox;
  // Box: full extents (sx, sy, sz). Cylinder: (radius, height, 0). Sphere: (radius, 0, 0).
  // Capsule: (radius, length of the segment between the cap centres, 0). Mesh: unused (0).
  Vec3 size = Vec3::Zero();
  std::shared_ptr<const TriangleMesh> mesh;  // only for ShapeType::kMesh

  static Shape box(double sx, double sy, double sz);
  static Shape cylinder(double radius, double height);
  static Shape sphere(double radius);
  static Shape capsule(double radius, double length);
  static Shape fromMesh(std::shared_ptr<const TriangleMesh> mesh);

  /// Half extents of the axis-aligned bounding box in the shape frame (about the frame origin
  /// for primitives; meshes report max(|lower|, |upper|) per axis).
  Vec3 halfExtents() const;
  /// Height of the top face above the shape's centre (half the z extent; meshes: upper z).
  double topHeight() const;
  /// Height of the bottom face below the shape's centre, as a positive number.
  double bottomDepth() const;
  /// Half extents (x, y) of the support area of the top face: the rectangle a placed object's
  /// centre may occupy is this minus the object's own half extents.
  Vec2 supportHalfExtents() const;
  /// Volume in cubic metres (meshes: of the bounding box).
  double volume() const;
};

// The limits of a mesh file: the shipped cup is 7 KB and 192 triangles.
inline constexpr std::size_t kMaxMeshBytes = std::size_t{64} << 20;  // bytes of the file
inline constexpr std::size_t kMaxMeshTriangles = 1'000'000;          // triangles after import

/// Loads a triangle mesh (any format assimp reads: OBJ, STL, PLY, ...), triangulated, with
/// vertices joined. Throws lgp::InputError naming the file if it is not a regular file, is larger
/// than kMaxMeshBytes, is unreadable, has no triangles, more than kMaxMeshTriangles, or a vertex
/// that is not finite. `scale` multiplies every vertex.
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, double scale = 1.0);

/// The same with a factor per axis (URDF's <mesh scale="sx sy sz">): each vertex v becomes
/// (sx vx, sy vy, sz vz); a mirroring scale (negative product) flips every triangle so that it
/// stays counter-clockwise seen from outside.
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, const Vec3& scale);

/// The same for the bytes of a mesh file in memory; `formatHint` is its extension without the
/// dot ("obj"), `name` names it in messages and in TriangleMesh::source.
std::shared_ptr<const TriangleMesh> loadMeshFromMemory(const std::string& data,
                                                       const std::string& formatHint,
                                                       const std::string& name, double scale = 1.0);

}  // namespace lgp::geom
