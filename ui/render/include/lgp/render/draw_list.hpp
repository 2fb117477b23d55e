#pragma once
// What the renderer draws: a flat list of shapes with poses, colours and styles. Plain values,
// built by the UI from a planner snapshot each frame; the renderer knows no planner types.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace lgp::render {

/// A triangle mesh in its own frame (metres). Uploaded once with Renderer::addMesh.
struct MeshData {
  std::vector<Eigen::Vector3f> vertices;   // local frame, metres
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, counter-clockwise = outside
};

enum class Primitive { kBox, kCylinder, kSphere, kCapsule, kMesh };

/// Solid: opaque, lit, shadowed. Ghost: translucent (colour alpha, default 0.35 when alpha is 1),
/// no depth write, drawn after solids. Selected: opaque with a bright rim highlight. Flagged:
/// opaque with a red tint and rim (the bodies of a violated constraint, a body that fell).
enum class Style { kSolid, kGhost, kSelected, kFlagged };

struct DrawItem {
  Primitive primitive = Primitive::kBox;
  /// Box: full extents (x, y, z). Cylinder: (radius, height, 0), axis local z, centred.
  /// Sphere: (radius, 0, 0). Capsule: (radius, segment length between cap centres, 0), axis
  /// local z, centred. Mesh: per-axis scale of the mesh vertices, normally (1, 1, 1). Metres.
  Eigen::Vector3f size = Eigen::Vector3f::Ones();
  int mesh = -1;  // Renderer::addMesh id, Primitive::kMesh only
  Eigen::Vector3f position = Eigen::Vector3f::Zero();               // world frame, metres, z up
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();     // local to world
  Eigen::Vector4f colour = Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.f);  // linear RGBA, 0..1
  Style style = Style::kSolid;
  int id = -1;  // caller's id, returned by pick(); not interpreted by the renderer
  /// A hint: the item moves from one render to the next (an animation). The renderer keeps the
  /// shadow map of the other items and draws only the moving ones' shadows again.
  bool moving = false;

  /// Local-to-world transform (rotation then translation; size is not included).
  Eigen::Affine3f pose() const;
};

/// The axis-aligned world bounds of a set of items (empty() when there are none).
struct Bounds {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(1e30f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(-1e30f);
  bool empty() const { return (min.array() > max.array()).any(); }
  Eigen::Vector3f centre() const { return 0.5f * (min + max); }
  Eigen::Vector3f extent() const { return max - min; }
  void extend(const Eigen::Vector3f& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

/// An item's bounding box in its own frame, size applied (meshes need their MeshData: pass it,
/// or nullptr to use the unit cube centred at the origin, scaled by size).
Bounds localBounds(const DrawItem& item, const MeshData* mesh = nullptr);

/// Lines drawn flat (unlit, unshadowed) after the solids and the ground, `width` pixels wide
/// whatever the distance: trails, contact markers. Not picked, not part of bounds().
struct LineSet {
  std::vector<Eigen::Vector3f> points;  // world frame, metres
  bool strip = true;  // true: consecutive points joined; false: pairs (0-1, 2-3, ...) as segments
  Eigen::Vector4f colour = Eigen::Vector4f(1.f, 1.f, 1.f, 1.f);  // linear RGBA, 0..1
  float width = 2.f;                                             // pixels, >= 1
  bool onTop = false;  // drawn without the depth test (markers that must show through bodies)
};

struct DrawList {
  std::vector<DrawItem> items;
  std::vector<LineSet> lines;
  /// Meshes referenced by Primitive::kMesh items, indexed by DrawItem::mesh, for bounds() and
  /// pick() on the CPU. May be left empty; meshes then count as their scaled unit cube. The
  /// GPU copy lives in the Renderer (addMesh), which must get the same meshes in the same order.
  std::vector<const MeshData*> meshes;
  bool grid = true;       // ground grid at z = 0, fading with distance
  float gridStep = 0.1f;  // metres between minor lines; every 10th line is darker
  bool shadows = true;    // shadow map from the key light onto solids and the ground
  Eigen::Vector3f background = Eigen::Vector3f(0.18f, 0.19f, 0.22f);  // linear RGB, 0..1
  /// Direction the key light travels (world frame, need not be unit); from above, slightly side.
  Eigen::Vector3f lightDirection = Eigen::Vector3f(-0.35f, -0.25f, -1.f);

  /// World bounds of every item (empty() when items is).
  Bounds bounds() const;
};

}  // namespace lgp::render
