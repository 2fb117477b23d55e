#pragma once
// The KOMO test world: the paper's robot (scene::paperRobot: trans3 base and three ball joints)
// with a Free manipulation joint "manip" at the end effector of its hand, a table "table" (top
// at z = 0.6) holding a 0.1 m block "box", and a build table "build". Built through the scene
// (tests may depend on scene; the komo library does not).
#include <memory>
#include <vector>

#include "lgp/kin/model.hpp"
#include "lgp/komo/path.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::komo::fixtures {

struct World {
  std::shared_ptr<const kin::Model> model;  // mode 0: the box on the table
  int table = -1, build = -1, box = -1, hand = -1, manip = -1;
  std::vector<int> robotCoords;  // base and arm (15)
  std::vector<int> manipCoords;  // the manipulation joint's 7
  VecX q0;                       // initial configuration: arm straight down, manip neutral
};

inline World paperWorld() {
  scene::Scene s;
  s.name = "komo";
  scene::Table table;
  table.name = "table";
  table.size = Vec3(1.0, 1.0, 0.05);
  table.pose = Pose::translation(Vec3(0, 0, 0.575));
  scene::Table build = table;
  build.name = "build";
  build.size = Vec3(0.6, 0.6, 0.05);
  build.pose = Pose::translation(Vec3(0, 1.0, 0.575));
  build.buildSite = true;
  s.tables = {table, build};
  scene::Object box;
  box.name = "box";
  box.kind = scene::ObjectKind::kBlock;
  box.size = Vec3(0.1, 0.1, 0.1);
  box.pose = Pose::translation(Vec3(0.2, 0.1, 0.65));
  box.on = "table";
  s.objects = {box};
  s.robot = scene::paperRobot(Vec3(0, 0.3, 1.6), Vec3(-1, -1, -0.6), Vec3(1, 1, 0.4));
  const scene::EndEffector e = s.effector();
  scene::RobotLink manip;
  manip.name = "manip";
  manip.parent = e.link;
  manip.joint = kin::JointType::kFree;
  manip.origin = Pose::translation(e.point);
  s.robot.push_back(manip);

  World w;
  auto m = std::make_shared<kin::Model>(scene::buildKinematics(s));
  w.table = m->findFrame("table");
  w.build = m->findFrame("build");
  w.box = m->findFrame("box");
  w.hand = m->findFrame("hand");
  w.manip = m->findFrame("manip");
  const int mq = m->frame(w.manip).joint.qIndex;
  for (int k = 0; k < m->nq(); ++k)
    (k >= mq && k < mq + 7 ? w.manipCoords : w.robotCoords).push_back(k);
  w.q0 = m->neutralConfiguration();
  w.model = std::move(m);
  return w;
}

/// Mode models of a pick and place of the box: 1 = the box held (a fixed child of the
/// manipulation frame, origin `grasp`), 2 = the box placed in the world at `target`.
inline std::shared_ptr<const kin::Model> heldModel(const World& w, const Pose& grasp = Pose()) {
  return std::make_shared<kin::Model>(kin::reattach(*w.model, w.box, w.manip, grasp));
}
inline std::shared_ptr<const kin::Model> placedModel(const World& w, const Pose& target) {
  return std::make_shared<kin::Model>(kin::reattach(*w.model, w.box, -1, target));
}

}  // namespace lgp::komo::fixtures
