#include "lgp/planner/snapshot.hpp"

#include <cassert>
#include <stdexcept>

#include "lgp/kin/data.hpp"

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
    b.shape = geom::ShapeType::kBox;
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
  if (!scene.robot.empty()) {
    // A chain of the robot's links alone, built as buildKinematics builds them (the robot's
    // coordinates come first there, and tables and objects have none), so q is the scene's
    // robot configuration.
    auto kinematics = std::make_shared<kin::Model>();
    std::vector<int> linkFrames;
    for (const scene::RobotLink& link : scene.robot) {
      kin::Frame f;
      f.name = link.name;
      f.parent = link.parent == "world" ? -1 : kinematics->findFrame(link.parent);
      f.origin = link.origin;
      f.joint.type = link.joint;
      f.joint.axis = link.axis;
      f.joint.lower = link.lower;
      f.joint.upper = link.upper;
      linkFrames.push_back(kinematics->addFrame(std::move(f)));
      m->robot.links.push_back(link.name);
      m->robot.joints.push_back(link.jointName);
      // What a person sees of the link: its visuals (a URDF's meshes and colours), else what
      // collides.
      for (const scene::LinkShape& ls : link.visuals.empty() ? link.shapes : link.visuals) {
        RobotShape rs;
        rs.link = static_cast<int>(m->robot.links.size()) - 1;
        rs.shape = ls.type;
        rs.size = ls.size;
        rs.local = ls.local;
        rs.mesh = ls.mesh;
        rs.scale = ls.scale;
        rs.rgba = ls.rgba;
        m->robot.shapes.push_back(std::move(rs));
      }
    }
    m->robot.home = scene.startConfiguration();  // robot.start (neutral where it gives none)
    m->robot.kinematics = std::move(kinematics);
  }
  return m;
}

std::vector<Pose> robotShapePoses(const SceneModel& model, const VecX& q) {
  const RobotModel& robot = model.robot;
  if (!robot.kinematics) return {};
  const VecX& at = q.size() == 0 ? robot.home : q;
  if (at.size() != robot.home.size())
    throw std::invalid_argument("robotShapePoses: q has " + std::to_string(at.size()) +
                                " coordinates, the robot " + std::to_string(robot.home.size()));
  kin::Data data(*robot.kinematics);
  kin::forward(*robot.kinematics, data, at);
  std::vector<Pose> out;
  out.reserve(robot.shapes.size());
  for (const RobotShape& s : robot.shapes) out.push_back(data.pose[s.link] * s.local);
  return out;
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
