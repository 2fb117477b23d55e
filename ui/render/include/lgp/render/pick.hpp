#pragma once
// CPU picking: which draw item does a ray hit first. Exact for the analytic primitives, so
// double-click-to-centre lands on the visible surface; meshes use their triangles when the
// DrawList carries the MeshData, else their bounding box.

#include <optional>

#include "lgp/render/camera.hpp"
#include "lgp/render/draw_list.hpp"

namespace lgp::render {

struct Hit {
  int id = -1;                                      // DrawItem::id of the hit item
  int index = -1;                                   // index of the item in DrawList::items
  float distance = 0;                               // along the ray, metres
  Eigen::Vector3f point = Eigen::Vector3f::Zero();  // world frame, metres
};

/// Ray against one item; distance along the ray of the first hit in front of the origin.
std::optional<float> intersect(const DrawItem& item, const Ray& ray,
                               const MeshData* mesh = nullptr);

/// The nearest item the ray hits (ghosts included), or nullopt.
std::optional<Hit> pick(const DrawList& scene, const Ray& ray);

}  // namespace lgp::render
