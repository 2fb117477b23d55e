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

std::vector<Body> bodiesAt(const scene::Scene& scene, const std::vector<Pose>& poses) {
  const size_t n = scene.tables.size() + scene.objects.size();
  assert(poses.empty() || poses.size() == n);
  std::vector<Body> out;
  out.reserve(n);
  for (const scene::Table& t : scene.tables) {
    Body b;
    b.name = t.name;
    b.kind = "table";
    b.shape = geom::ShapeType::Box;
    b.size = t.size;
    b.pose = poses.empty() ? t.pose : poses[out.size()];
    out.push_back(std::move(b));
  }
  for (const scene::Object& o : scene.objects) {
    Body b;
    b.name = o.name;
    b.kind = scene::objectKindName(o.kind);
    const geom::Shape s = o.primitiveShape();
    b.shape = s.type;
    b.size = s.size;
    b.mesh = o.mesh;
    b.pose = poses.empty() ? o.pose : poses[out.size()];
    b.mass = o.mass();
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace lgp::planner
