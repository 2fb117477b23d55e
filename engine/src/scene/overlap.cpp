#include "lgp/scene/overlap.hpp"

#include <algorithm>
#include <stdexcept>

#include "lgp/collision/collision.hpp"
#include "lgp/kin/data.hpp"
#include "lgp/kin/model.hpp"

namespace lgp::scene {
namespace {

bool restsOn(const std::vector<std::vector<int>>& supporters, int body, int on) {
  if (body >= static_cast<int>(supporters.size())) return false;  // an obstacle
  const std::vector<int>& s = supporters[static_cast<size_t>(body)];
  return std::find(s.begin(), s.end(), on) != s.end();
}

}  // namespace

// One frame per body, attached to the world at its pose: a query sets the poses directly.
struct OverlapChecker::Impl {
  kin::Model kin;
  collision::Model collision;
  std::vector<std::string> names;
  std::vector<Pose> start;
  std::vector<std::vector<int>> startSupporters;  // per table and object: what it rests on
  int placeable = 0;                              // tables + objects: the bodies a query moves
};

OverlapChecker::OverlapChecker(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  // The shapes as the scene's kinematic model has them (cups with a mesh get the mesh).
  const kin::Model full = buildKinematics(scene);
  auto add = [&](const std::string& name, const Pose& pose) {
    kin::Frame f;
    f.name = name;
    f.origin = pose;
    f.shapes = full.frame(full.findFrame(name)).shapes;
    m.kin.addFrame(std::move(f));
    m.names.push_back(name);
    m.start.push_back(pose);
  };
  for (const Table& t : scene.tables) add(t.name, t.pose);
  for (const Object& o : scene.objects) add(o.name, o.pose);
  m.placeable = static_cast<int>(m.names.size());
  m.startSupporters.resize(static_cast<size_t>(m.placeable));
  for (size_t i = 0; i < scene.objects.size(); ++i)
    for (int b = 0; b < m.placeable; ++b)
      if (m.names[static_cast<size_t>(b)] == scene.objects[i].on)
        m.startSupporters[scene.tables.size() + i].push_back(b);
  for (const Obstacle& o : scene.obstacles) add(o.name, o.shape.local);
  m.collision = collision::Model(m.kin);
}

OverlapChecker::~OverlapChecker() = default;
OverlapChecker::OverlapChecker(OverlapChecker&&) noexcept = default;
OverlapChecker& OverlapChecker::operator=(OverlapChecker&&) noexcept = default;

int OverlapChecker::numBodies() const { return static_cast<int>(impl_->names.size()); }

const std::string& OverlapChecker::bodyName(int body) const { return impl_->names[body]; }

std::optional<BodyOverlap> OverlapChecker::deepest(
    const std::vector<Pose>& poses, const std::vector<std::vector<int>>& supporters) const {
  const Impl& m = *impl_;
  if (static_cast<int>(poses.size()) != m.placeable)
    throw std::invalid_argument("OverlapChecker::deepest: " + std::to_string(poses.size()) +
                                " poses for " + std::to_string(m.placeable) +
                                " tables and objects");
  kin::Data kd(m.kin);
  kd.pose = m.start;
  for (int i = 0; i < m.placeable; ++i) kd.pose[i] = poses[i];
  collision::Data cd(m.collision);
  collision::update(m.collision, cd, m.kin, kd);
  collision::ProximityOptions o;  // margin 0: the penetrating pairs
  std::vector<collision::Proximity> pairs;
  collision::proximities(m.collision, cd, m.kin, kd, o, pairs);
  std::optional<BodyOverlap> worst;
  for (const collision::Proximity& p : pairs) {
    const double depth = -p.result.distance;
    if (depth <= kOverlapTolerance || (worst && depth <= worst->depth)) continue;
    const int a = m.collision.frameOf(p.shapeA), b = m.collision.frameOf(p.shapeB);
    if (restsOn(supporters, a, b) || restsOn(supporters, b, a)) continue;
    worst = BodyOverlap{std::min(a, b), std::max(a, b), depth};
  }
  return worst;
}

std::optional<BodyOverlap> OverlapChecker::deepestAtStart() const {
  return deepest(std::vector<Pose>(impl_->start.begin(), impl_->start.begin() + impl_->placeable),
                 impl_->startSupporters);
}

std::vector<std::pair<int, int>> robotPairsThatTouch(const kin::Model& model,
                                                     const std::vector<int>& robotFrames) {
  const size_t n = static_cast<size_t>(model.numFrames());
  std::vector<char> isRobot(n, 0);
  for (int f : robotFrames) isRobot[static_cast<size_t>(f)] = 1;
  auto robotParent = [&](int f) {
    const int p = model.frame(f).parent;
    return p >= 0 && isRobot[static_cast<size_t>(p)] ? p : -1;
  };
  // The body of a frame: the frame itself where its joint moves or it starts the robot, else its
  // parent's body (frames fixed to each other through fixed joints are one rigid body).
  std::vector<int> body(n, -1);
  std::vector<char> bodyHasShapes(n, 0);
  for (int f : model.topologicalOrder()) {
    if (!isRobot[static_cast<size_t>(f)]) continue;
    const int p = robotParent(f);
    const bool rigid = p >= 0 && model.frame(f).joint.type == kin::JointType::kFixed;
    const int b = rigid ? body[static_cast<size_t>(p)] : f;
    body[static_cast<size_t>(f)] = b;
    if (!model.frame(f).shapes.empty()) bodyHasShapes[static_cast<size_t>(b)] = 1;
  }
  // The body a body touches at its joint: the nearest one above it with shapes (a chain of
  // shapeless links, e.g. the intermediate links of a URDF's three prismatic joints for one
  // carriage, is one joint).
  auto touched = [&](int b) {
    for (int p = robotParent(b); p >= 0; p = robotParent(body[static_cast<size_t>(p)]))
      if (bodyHasShapes[static_cast<size_t>(body[static_cast<size_t>(p)])])
        return body[static_cast<size_t>(p)];
    return -1;
  };
  std::vector<int> frames = robotFrames;
  std::sort(frames.begin(), frames.end());
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < frames.size(); ++i)
    for (size_t j = i + 1; j < frames.size(); ++j) {
      const int a = body[static_cast<size_t>(frames[i])], b = body[static_cast<size_t>(frames[j])];
      if (a == b || touched(a) == b || touched(b) == a) out.emplace_back(frames[i], frames[j]);
    }
  return out;
}

std::vector<std::pair<int, int>> robotPairsNotCounted(const Scene& scene, const kin::Model& model,
                                                      const std::vector<int>& robotFrames) {
  std::vector<std::pair<int, int>> out = robotPairsThatTouch(model, robotFrames);
  for (const auto& [a, b] : scene.disabledCollisions) {
    const int fa = model.findFrame(a), fb = model.findFrame(b);
    if (fa >= 0 && fb >= 0 && fa != fb) out.emplace_back(std::min(fa, fb), std::max(fa, fb));
  }
  return out;
}

std::optional<RobotOverlap> robotOverlapAtStart(const Scene& scene) {
  if (scene.robot.empty()) return std::nullopt;
  const kin::Model model = buildKinematics(scene);
  std::vector<int> linkOfFrame(static_cast<size_t>(model.numFrames()), -1);
  for (size_t i = 0; i < scene.robot.size(); ++i)
    linkOfFrame[static_cast<size_t>(model.findFrame(scene.robot[i].name))] = static_cast<int>(i);
  collision::Model cm(model);
  std::vector<int> robotFrames;
  for (const RobotLink& l : scene.robot) robotFrames.push_back(model.findFrame(l.name));
  for (const auto& [a, b] : robotPairsNotCounted(scene, model, robotFrames))
    cm.excludeFramePair(a, b);
  kin::Data kd(model);
  VecX q = model.neutralConfiguration();  // the robot's coordinates come first (scene.hpp)
  q.head(scene.robotCoordinates()) = scene.startConfiguration();
  kin::forward(model, kd, q);
  collision::Data cd(cm);
  collision::update(cm, cd, model, kd);
  collision::ProximityOptions o;  // margin 0: the penetrating pairs
  std::vector<collision::Proximity> pairs;
  collision::proximities(cm, cd, model, kd, o, pairs);
  std::optional<RobotOverlap> worst;
  for (const collision::Proximity& p : pairs) {
    const double depth = -p.result.distance;
    if (depth <= kOverlapTolerance || (worst && depth <= worst->depth)) continue;
    int a = cm.frameOf(p.shapeA), b = cm.frameOf(p.shapeB);
    int la = linkOfFrame[static_cast<size_t>(a)], lb = linkOfFrame[static_cast<size_t>(b)];
    if (la < 0 && lb < 0) continue;  // two bodies: validateScene's OverlapChecker
    // The link reported is the robot's one, the later of two links (the earlier is `other`).
    if (la < 0 || lb > la) std::swap(a, b), std::swap(la, lb);
    worst = RobotOverlap{la, model.frame(b).name, lb, depth};
  }
  return worst;
}

}  // namespace lgp::scene
