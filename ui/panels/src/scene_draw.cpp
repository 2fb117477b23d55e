#include "lgp/ui/scene_draw.hpp"

#include <algorithm>

namespace lgp::ui {

Eigen::Vector4f kindColour(const std::string& kind) {
  // Distinct hues per kind that stay apart under the renderer's lighting; the table is muted so
  // the pieces stand out against it.
  if (kind == "table") return {0.55f, 0.47f, 0.40f, 1.f};
  if (kind == "block") return {0.90f, 0.55f, 0.20f, 1.f};
  if (kind == "cylinder") return {0.25f, 0.55f, 0.90f, 1.f};
  if (kind == "board") return {0.40f, 0.75f, 0.35f, 1.f};
  if (kind == "cup") return {0.90f, 0.25f, 0.35f, 1.f};
  return {0.7f, 0.7f, 0.7f, 1.f};
}

namespace {

render::DrawItem itemOf(const planner::BodyModel& b, const Pose& pose, const MeshLookup& meshes) {
  render::DrawItem it;
  const int mesh = (!b.mesh.empty() && meshes) ? meshes(b.mesh) : -1;
  if (mesh >= 0) {
    it.primitive = render::Primitive::Mesh;
    it.mesh = mesh;
    it.size = Eigen::Vector3f::Ones();
  } else if (b.shape == geom::ShapeType::Cylinder) {
    it.primitive = render::Primitive::Cylinder;
    it.size = Eigen::Vector3f(static_cast<float>(b.size.x()), static_cast<float>(b.size.y()), 0);
  } else {
    it.primitive = render::Primitive::Box;
    it.size = b.size.cast<float>();
  }
  it.position = pose.pos.cast<float>();
  it.rotation = pose.rot.cast<float>();
  it.colour = kindColour(b.kind);
  return it;
}

bool samePose(const Pose& a, const Pose& b, double tol) {
  return (a.pos - b.pos).norm() <= tol && a.rot.angularDistance(b.rot) <= tol;
}

}  // namespace

render::DrawList sceneDrawList(const planner::SceneModel& model, const std::vector<Pose>& poses,
                               const SceneDrawOptions& options, const MeshLookup& meshes) {
  render::DrawList list;
  const std::vector<planner::BodyModel>& bodies = model.bodies;
  const size_t n = std::min(bodies.size(), poses.size());
  list.items.reserve(n * (options.ghost ? 2 : 1));
  for (size_t i = 0; i < n; ++i) {
    render::DrawItem it = itemOf(bodies[i], poses[i], meshes);
    it.id = static_cast<int>(i);
    if (static_cast<int>(i) == options.selectedBody) it.style = render::Style::Selected;
    if (std::find(options.highlight.begin(), options.highlight.end(), static_cast<int>(i)) !=
        options.highlight.end())
      it.style = render::Style::Flagged;
    list.items.push_back(it);
  }
  if (options.ghost) {
    const std::vector<Pose>& g = *options.ghost;
    for (size_t i = 0; i < std::min(g.size(), bodies.size()); ++i) {
      if (i < n && samePose(poses[i], g[i], options.ghostTolerance)) continue;
      render::DrawItem it = itemOf(bodies[i], g[i], meshes);
      it.id = static_cast<int>(bodies.size() + i);
      it.style = render::Style::Ghost;
      list.items.push_back(it);
    }
  }
  return list;
}

}  // namespace lgp::ui
