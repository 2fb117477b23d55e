// Scene value helpers: names of enumerations, queries, equality, the paper's robot.
#include "lgp/scene/scene.hpp"

#include <cassert>
#include <cmath>
#include <string>

#include "lgp/search/worker_pool.hpp"

namespace lgp::scene {

const char* objectKindName(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kBlock:
      return "block";
    case ObjectKind::kCylinder:
      return "cylinder";
    case ObjectKind::kBoard:
      return "board";
    case ObjectKind::kCup:
      return "cup";
  }
  return "?";
}

bool parseObjectKind(const std::string& name, ObjectKind* kind) {
  for (ObjectKind k :
       {ObjectKind::kBlock, ObjectKind::kCylinder, ObjectKind::kBoard, ObjectKind::kCup})
    if (name == objectKindName(k)) {
      *kind = k;
      return true;
    }
  return false;
}

const char* objectiveTypeName(ObjectiveType type) {
  switch (type) {
    case ObjectiveType::kTower:
      return "tower";
    case ObjectiveType::kCupHeight:
      return "cup_height";
  }
  return "?";
}

const char* formulationName(Formulation f) { return f == Formulation::kPaper ? "paper" : "stable"; }

double defaultDensity(ObjectKind kind) { return kind == ObjectKind::kCup ? 400.0 : 600.0; }

double Object::mass() const { return effectiveDensity() * primitiveShape().volume(); }

geom::Shape Object::primitiveShape() const {
  if (isRound()) return geom::Shape::cylinder(size.x(), size.y());
  return geom::Shape::box(size.x(), size.y(), size.z());
}

bool PlannerOptions::IsValid(std::string* why, std::string* field) const {
  auto bad = [&](const char* name, const std::string& rule) {
    if (why) *why = rule;
    if (field) *field = name;
    return false;
  };
  if (rollouts < 1) return bad("rollouts", "must be a positive integer");
  if (threads < 1 || threads > search::kMaxThreads)
    return bad("threads", "must be an integer in 1.." + std::to_string(search::kMaxThreads));
  if (!(seconds > 0) || !std::isfinite(seconds))
    return bad("seconds", "must be a positive number of seconds");
  if (maxDepth < 1) return bad("max_depth", "must be a positive integer");
  return true;
}

bool MotionSettings::IsValid(std::string* why, std::string* field) const {
  auto bad = [&](const char* name, const std::string& rule) {
    if (why) *why = rule;
    if (field) *field = name;
    return false;
  };
  if (approachSlices < 0 || approachSlices > kMaxApproachSlices)
    return bad("approach_slices", "must be an integer in 0.." + std::to_string(kMaxApproachSlices) +
                                      " (a pick or place phase of 20 slices holds 2 k + 3)");
  if (!(approachHeight >= 0 && approachHeight <= 1))
    return bad("approach_height", "must be a number of metres in [0, 1]");
  if (!(approachLateral > 0 && approachLateral <= 0.1))
    return bad("approach_lateral", "must be a number of metres per slice in (0, 0.1]");
  return true;
}

const Table& Scene::buildSite() const {
  for (const Table& t : tables)
    if (t.buildSite) return t;
  assert(false && "Scene::buildSite: the scene has no build site (validate it first)");
  return tables.front();
}

const Table* Scene::findTable(const std::string& n) const {
  for (const Table& t : tables)
    if (t.name == n) return &t;
  return nullptr;
}

const Object* Scene::findObject(const std::string& n) const {
  for (const Object& o : objects)
    if (o.name == n) return &o;
  return nullptr;
}

std::vector<const Object*> Scene::objectsOfKind(ObjectKind kind) const {
  std::vector<const Object*> out;
  for (const Object& o : objects)
    if (o.kind == kind) out.push_back(&o);
  return out;
}

int Scene::robotCoordinates() const {
  int n = 0;
  for (const RobotLink& l : robot) n += kin::jointDim(l.joint);
  return n;
}

VecX Scene::startConfiguration() const {
  VecX q(robotCoordinates());
  int k = 0;
  for (const RobotLink& l : robot) {
    const int dim = kin::jointDim(l.joint);
    if (l.start.size() == dim) {
      q.segment(k, dim) = l.start;
    } else {
      // The joint's neutral value, as kin::Model::neutralConfiguration has it.
      q.segment(k, dim).setZero();
      if (l.joint == kin::JointType::kBall) q[k] = 1;
      if (l.joint == kin::JointType::kFree) q[k + 3] = 1;
    }
    k += dim;
  }
  return q;
}

namespace {

// Exact equality: a round trip through the writer must reproduce every bit.
bool samePose(const Pose& a, const Pose& b) {
  return a.pos == b.pos && a.rot.coeffs() == b.rot.coeffs();
}

bool sameVector(const VecX& a, const VecX& b) { return a.size() == b.size() && a == b; }

}  // namespace

bool operator==(const Table& a, const Table& b) {
  return a.name == b.name && a.size == b.size && samePose(a.pose, b.pose) &&
         a.buildSite == b.buildSite;
}

bool operator==(const Object& a, const Object& b) {
  return a.name == b.name && a.kind == b.kind && a.size == b.size && samePose(a.pose, b.pose) &&
         a.on == b.on && a.mesh == b.mesh && a.density == b.density;
}

bool operator==(const Objective& a, const Objective& b) {
  return a.type == b.type && a.supportPrecision == b.supportPrecision &&
         a.spreadWeight == b.spreadWeight && a.centringWeightSingle == b.centringWeightSingle &&
         a.centringWeightSeveral == b.centringWeightSeveral && a.supportReward == b.supportReward &&
         a.depthReward == b.depthReward && a.heightReward == b.heightReward && a.cup == b.cup &&
         a.formulation == b.formulation && a.stabilityMargin == b.stabilityMargin &&
         a.clearance == b.clearance;
}

bool operator==(const LinkShape& a, const LinkShape& b) {
  return a.type == b.type && a.size == b.size && samePose(a.local, b.local) && a.mesh == b.mesh &&
         a.scale == b.scale && a.rgba == b.rgba;
}

bool operator==(const RobotLink& a, const RobotLink& b) {
  return a.name == b.name && a.parent == b.parent && a.joint == b.joint && a.axis == b.axis &&
         sameVector(a.lower, b.lower) && sameVector(a.upper, b.upper) &&
         sameVector(a.maxVelocity, b.maxVelocity) &&
         sameVector(a.maxAcceleration, b.maxAcceleration) && sameVector(a.maxEffort, b.maxEffort) &&
         samePose(a.origin, b.origin) && a.shapes == b.shapes && a.visuals == b.visuals &&
         a.jointName == b.jointName && sameVector(a.start, b.start);
}

bool operator==(const JointLimitOverride& a, const JointLimitOverride& b) {
  return a.joint == b.joint && sameVector(a.lower, b.lower) && sameVector(a.upper, b.upper) &&
         sameVector(a.velocity, b.velocity) && sameVector(a.acceleration, b.acceleration) &&
         sameVector(a.effort, b.effort);
}

bool operator==(const RobotUrdf& a, const RobotUrdf& b) {
  return a.file == b.file && samePose(a.basePose, b.basePose) && a.jointLimits == b.jointLimits;
}

bool operator==(const PlannerOptions& a, const PlannerOptions& b) {
  return a.rollouts == b.rollouts && a.seed == b.seed && a.threads == b.threads &&
         a.seconds == b.seconds && a.maxDepth == b.maxDepth;
}

bool operator==(const Obstacle& a, const Obstacle& b) {
  return a.name == b.name && a.shape == b.shape;
}

bool operator==(const MotionSettings& a, const MotionSettings& b) {
  return a.approachSlices == b.approachSlices && a.approachHeight == b.approachHeight &&
         a.approachLateral == b.approachLateral;
}

bool operator==(const Scene& a, const Scene& b) {
  return a.name == b.name && a.domain == b.domain && a.objective == b.objective &&
         a.tables == b.tables && a.objects == b.objects && a.obstacles == b.obstacles &&
         a.robot == b.robot && a.urdf == b.urdf && a.endEffector.link == b.endEffector.link &&
         a.endEffector.point == b.endEffector.point &&
         a.endEffector.rotation.coeffs() == b.endEffector.rotation.coeffs() &&
         a.disabledCollisions == b.disabledCollisions && a.planner == b.planner &&
         a.motion == b.motion;
}

std::vector<RobotLink> paperRobot(const Vec3& basePosition, const Vec3& lower, const Vec3& upper) {
  // A gantry carriage moving in x, y, z with an arm of three 0.3 m links hanging down from it:
  // the neutral posture points straight down, which is the homing posture the paper's weak
  // prior prefers (reaching from above).
  auto capsule = [](double radius, double length, double zCentre) {
    LinkShape s;
    s.type = geom::ShapeType::kCapsule;
    s.size = Vec3(radius, length, 0);
    s.local = Pose::translation(Vec3(0, 0, zCentre));
    return s;
  };
  std::vector<RobotLink> links(4);
  RobotLink& base = links[0];
  base.name = "base";
  base.parent = "world";
  base.joint = kin::JointType::kTrans3;
  base.origin = Pose::translation(basePosition);
  base.lower = lower;
  base.upper = upper;
  LinkShape carriage;
  carriage.type = geom::ShapeType::kBox;
  carriage.size = Vec3(0.2, 0.2, 0.1);
  base.shapes.push_back(carriage);

  const char* names[] = {"arm1", "arm2", "hand"};
  const double offsets[] = {-0.05, -0.3, -0.3};  // joint below the previous link's end
  for (int i = 0; i < 3; ++i) {
    RobotLink& l = links[i + 1];
    l.name = names[i];
    l.parent = links[i].name;
    l.joint = kin::JointType::kBall;
    l.origin = Pose::translation(Vec3(0, 0, offsets[i]));
    if (i < 2) {
      l.shapes.push_back(capsule(0.03, 0.24, -0.15) /* spans 0.3 m */);
    } else {
      l.shapes.push_back(capsule(0.03, 0.09, -0.075) /* spans 0.15 m */);
      LinkShape gripper;
      gripper.type = geom::ShapeType::kBox;
      gripper.size = Vec3(0.08, 0.08, 0.02);
      gripper.local = Pose::translation(Vec3(0, 0, -0.16));
      l.shapes.push_back(gripper);
    }
  }
  return links;
}

}  // namespace lgp::scene
