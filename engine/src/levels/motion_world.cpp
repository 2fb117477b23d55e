// Levels 2 and 3: the kinematic world of a motion and its slice layout (motion_builder.hpp).
#include <algorithm>
#include <string>

#include "lgp/levels/symbolic.hpp"
#include "lgp/scene/scene.hpp"
#include "motion_builder.hpp"

namespace lgp::levels::detail {

World buildWorld(const scene::Scene& scene, const std::vector<Manipulation>& manips) {
  World w;
  if (scene.robot.empty()) throw std::invalid_argument("levels 2 and 3 need a robot");
  kin::Model model = scene::buildKinematics(scene);
  const scene::EndEffector ee = scene.effector();
  w.eeFrame = model.findFrame(ee.link);
  for (const scene::RobotLink& l : scene.robot) w.robotFrames.push_back(model.findFrame(l.name));
  w.nqRobot = model.nq();
  {
    // The top of the end effector's rigid group, then every robot frame below it.
    auto isRobot = [&](int f) {
      return std::find(w.robotFrames.begin(), w.robotFrames.end(), f) != w.robotFrames.end();
    };
    int top = w.eeFrame;
    while (model.frame(top).joint.type == kin::JointType::kFixed &&
           isRobot(model.frame(top).parent))
      top = model.frame(top).parent;
    w.gripperFrames.push_back(w.eeFrame);
    for (int f : w.robotFrames) {
      if (f == w.eeFrame) continue;
      for (int a = f; a >= 0 && isRobot(a); a = model.frame(a).parent)
        if (a == top) {
          w.gripperFrames.push_back(f);
          break;
        }
    }
  }
  for (int k = 0; k < w.nqRobot; ++k) {
    const kin::JointType t = model.frame(model.frameOfCoordinate(k)).joint.type;
    if (t == kin::JointType::kHinge || t == kin::JointType::kBall) w.armCoords.push_back(k);
    w.robotCoords.push_back(k);
  }
  // Names no scene can use (scene names start with a letter).
  kin::Frame grasp;
  grasp.name = "@manipulation";
  grasp.parent = w.eeFrame;
  grasp.origin = Pose(ee.point, ee.rotation);
  grasp.joint.type = kin::JointType::kFree;
  w.graspFrame = model.addFrame(grasp);
  w.graspQ = model.frame(w.graspFrame).joint.qIndex;
  for (int k = 0; k < kin::jointDim(kin::JointType::kFree); ++k)
    w.graspCoords.push_back(w.graspQ + k);

  const int n = static_cast<int>(scene.tables.size() + scene.objects.size());
  w.geo.resize(n);
  w.bodyFrame.resize(n);
  for (int b = 0; b < n; ++b) {
    w.geo[b] = detail::geometryOf(scene, b);
    w.bodyFrame[b] = model.findFrame(bodyName(scene, b));
  }
  w.parkFrame.assign(manips.size(), -1);
  w.parkQ.assign(manips.size(), -1);
  for (size_t i = 0; i < manips.size(); ++i) {
    if (manips[i].last) continue;
    const int s = manips[i].to[0];
    kin::Frame park;
    park.name = "@park" + std::to_string(i);
    park.parent = w.bodyFrame[s];
    park.origin = Pose::translation(Vec3(0, 0, w.geo[s].top + w.geo[manips[i].body].bottom));
    park.joint.type = kin::JointType::kTransXYPhi;
    w.parkFrame[i] = model.addFrame(park);
    w.parkQ[i] = model.frame(w.parkFrame[i]).joint.qIndex;
  }
  w.start = model.neutralConfiguration();
  w.start.head(w.nqRobot) = scene.startConfiguration();
  w.base = std::make_shared<const kin::Model>(std::move(model));
  return w;
}

Layout layoutOf(int manipulations, int stepsPerKeyframe) {
  Layout L;
  L.T = 2 * manipulations * stepsPerKeyframe;
  for (int j = 0; j < 2 * manipulations; ++j) L.key.push_back((j + 1) * stepsPerKeyframe - 1);
  return L;
}

// The pose an object has before manipulation k picks it: where the scene put it, or its parking
// frame (an earlier manipulation parked it).
int previousManipulation(const std::vector<Manipulation>& manips, int k) {
  for (int j = k - 1; j >= 0; --j)
    if (manips[j].body == manips[k].body) return j;
  return -1;
}

}  // namespace lgp::levels::detail
