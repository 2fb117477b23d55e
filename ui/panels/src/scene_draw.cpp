#include "lgp/ui/scene_draw.hpp"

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

render::DrawItem itemOf(const planner::Body& b, const MeshLookup& meshes) {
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
  it.position = b.pose.pos.cast<float>();
  it.rotation = b.pose.rot.cast<float>();
  it.colour = kindColour(b.kind);
  return it;
}

bool samePose(const planner::Body& a, const planner::Body& b, double tol) {
  return (a.pose.pos - b.pose.pos).norm() <= tol && a.pose.rot.angularDistance(b.pose.rot) <= tol;
}

}  // namespace

render::DrawList sceneDrawList(const std::vector<planner::Body>& bodies,
                               const SceneDrawOptions& options, const MeshLookup& meshes) {
  render::DrawList list;
  list.items.reserve(bodies.size() * (options.ghost ? 2 : 1));
  for (size_t i = 0; i < bodies.size(); ++i) {
    render::DrawItem it = itemOf(bodies[i], meshes);
    it.id = static_cast<int>(i);
    if (static_cast<int>(i) == options.selectedBody) it.style = render::Style::Selected;
    list.items.push_back(it);
  }
  if (options.ghost) {
    const std::vector<planner::Body>& g = *options.ghost;
    for (size_t i = 0; i < g.size(); ++i) {
      if (i < bodies.size() && samePose(bodies[i], g[i], options.ghostTolerance)) continue;
      render::DrawItem it = itemOf(g[i], meshes);
      it.id = static_cast<int>(bodies.size() + i);
      it.style = render::Style::Ghost;
      list.items.push_back(it);
    }
  }
  return list;
}

}  // namespace lgp::ui
