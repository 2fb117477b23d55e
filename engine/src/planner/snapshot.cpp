#include "lgp/planner/snapshot.hpp"

#include <cassert>

namespace lgp::planner {

const char* runStateName(RunState s) {
  switch (s) {
    case RunState::kIdle:
      return "idle";
    case RunState::kRunning:
      return "running";
    case RunState::kPaused:
      return "paused";
    case RunState::kFinished:
      return "finished";
    case RunState::kFailed:
      return "failed";
  }
  return "idle";
}

std::shared_ptr<const SceneModel> sceneModel(const scene::Scene& scene) {
  auto m = std::make_shared<SceneModel>();
  m->bodies.reserve(scene.tables.size() + scene.objects.size());
  for (const scene::Table& t : scene.tables) {
    BodyModel b;
    b.name = t.name;
    b.kind = "table";
    b.shape = geom::ShapeType::Box;
    b.size = t.size;
    m->bodies.push_back(std::move(b));
    m->initialPoses.push_back(t.pose);
  }
  m->numTables = static_cast<int>(scene.tables.size());
  for (const scene::Object& o : scene.objects) {
    BodyModel b;
    b.name = o.name;
    b.kind = scene::objectKindName(o.kind);
    const geom::Shape s = o.primitiveShape();
    b.shape = s.type;
    b.size = s.size;
    b.mesh = o.mesh;
    b.mass = o.mass();
    m->bodies.push_back(std::move(b));
    m->initialPoses.push_back(o.pose);
  }
  return m;
}

std::vector<Body> bodiesAt(const SceneModel& model, const std::vector<Pose>& poses) {
  assert(poses.empty() || static_cast<int>(poses.size()) == model.size());
  const std::vector<Pose>& at = poses.empty() ? model.initialPoses : poses;
  std::vector<Body> out(model.bodies.size());
  for (size_t i = 0; i < out.size(); ++i) {
    static_cast<BodyModel&>(out[i]) = model.bodies[i];
    out[i].pose = at[i];
  }
  return out;
}

std::vector<Body> bodiesAt(const scene::Scene& scene, const std::vector<Pose>& poses) {
  return bodiesAt(*sceneModel(scene), poses);
}

}  // namespace lgp::planner
