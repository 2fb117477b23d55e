#pragma once
// Triangle geometry for the primitive shapes, generated once per Renderer, and the flat-shaded
// form of user meshes. Counter-clockwise triangles face outwards.

#include <cstdint>
#include <vector>

#include "lgp/render/draw_list.hpp"

namespace lgp::render::detail {

/// One vertex as uploaded: position, normal and the capsule shift (see mesh.vert.glsl: the
/// vertex moves by shift * u_shift, so a capsule's caps keep their radius for any length).
struct Vertex {
  float position[3];
  float normal[3];
  float shift;
};

struct Geometry {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
};

/// Unit cube [-0.5, 0.5]^3 with per-face normals; scaled by the box extents.
Geometry makeBox();
/// Radius 1, height 1 along z, centred, with caps; scaled by (r, r, h).
Geometry makeCylinder(int segments);
/// Radius 1 UV sphere; scaled by r.
Geometry makeSphere(int slices, int stacks);
/// Radius 1 hemispheres, the upper one with shift +1, the lower -1, joined by the body.
Geometry makeCapsule(int slices, int stacks);
/// Flat-shaded copy (three vertices per triangle, face normals). Throws std::invalid_argument
/// when an index is out of range.
Geometry makeFlatMesh(const MeshData& mesh);

}  // namespace lgp::render::detail
