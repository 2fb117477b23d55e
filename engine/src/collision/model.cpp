// collision::Model (shape index and pair filter) and collision::Data construction. The FCL side
// of both lives in collision.cpp.

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

#include "workspace.hpp"

namespace lgp::collision {

namespace {

uint64_t pairKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

void checkShape(const kin::Frame& frame, int index, const geom::Shape& s) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("collision::Model: frame '" + frame.name + "' shape " +
                                std::to_string(index) + " (" + geom::shapeTypeName(s.type) +
                                "): " + what);
  };
  switch (s.type) {
    case geom::ShapeType::kBox:
      if (!positiveFinite(s.size.x()) || !positiveFinite(s.size.y()) || !positiveFinite(s.size.z()))
        fail("extents must be positive");
      break;
    case geom::ShapeType::kCylinder:
      if (!positiveFinite(s.size[0]) || !positiveFinite(s.size[1]))
        fail("radius and height must be positive");
      break;
    case geom::ShapeType::kSphere:
      if (!positiveFinite(s.size[0])) fail("radius must be positive");
      break;
    case geom::ShapeType::kCapsule:
      // A capsule of zero length is a sphere.
      if (!positiveFinite(s.size[0]) || !(std::isfinite(s.size[1]) && s.size[1] >= 0.0))
        fail("radius must be positive and length non-negative");
      break;
    case geom::ShapeType::kMesh:
      if (!s.mesh || s.mesh->vertices.empty()) fail("mesh has no vertices");
      for (const Vec3& v : s.mesh->vertices)
        if (!v.allFinite()) fail("mesh has a non-finite vertex");
      break;
  }
}

}  // namespace

bool ProximityOptions::IsValid(std::string* why) const {
  if (!(std::isfinite(margin) && margin >= 0.0)) {
    if (why) *why = "margin must be finite and >= 0 (metres), got " + std::to_string(margin);
    return false;
  }
  return true;
}

Model::Model() = default;
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

Model::Model(const kin::Model& kinModel) {
  frameShapes_.resize(kinModel.numFrames());
  frameParent_.resize(kinModel.numFrames());
  for (int f = 0; f < kinModel.numFrames(); ++f) {
    const kin::Frame& frame = kinModel.frame(f);
    frameParent_[f] = frame.parent;
    for (int j = 0; j < static_cast<int>(frame.shapes.size()); ++j) {
      checkShape(frame, j, frame.shapes[j].shape);
      frameShapes_[f].push_back(static_cast<int>(shapes_.size()));
      shapes_.push_back(Entry{ShapeId{f, j}, frame.shapes[j].shape, frame.shapes[j].local});
    }
  }
  active_.assign(shapes_.size(), 1);
  backend_ = detail::makeBackend(*this);
}

int Model::shapeIndex(int frame, int shapeInFrame) const {
  if (frame < 0 || frame >= static_cast<int>(frameShapes_.size())) return -1;
  const std::vector<int>& s = frameShapes_[frame];
  return shapeInFrame >= 0 && shapeInFrame < static_cast<int>(s.size()) ? s[shapeInFrame] : -1;
}

const std::vector<int>& Model::shapesOfFrame(int frame) const {
  assert(frame >= 0 && frame < static_cast<int>(frameShapes_.size()));
  return frameShapes_[frame];
}

void Model::excludePair(int shapeA, int shapeB) {
  assert(shapeA >= 0 && shapeA < numShapes() && shapeB >= 0 && shapeB < numShapes());
  excludedShapePairs_.insert(pairKey(shapeA, shapeB));
}

void Model::excludeFramePair(int frameA, int frameB) {
  assert(frameA >= 0 && frameA < static_cast<int>(frameShapes_.size()));
  assert(frameB >= 0 && frameB < static_cast<int>(frameShapes_.size()));
  excludedFramePairs_.insert(pairKey(frameA, frameB));
}

void Model::excludeAdjacentFrames() {
  for (int f = 0; f < static_cast<int>(frameParent_.size()); ++f)
    if (frameParent_[f] >= 0) excludeFramePair(f, frameParent_[f]);
}

void Model::setActiveShapes(const std::vector<int>& shapes) {
  active_.assign(shapes_.size(), 0);
  for (int s : shapes) {
    assert(s >= 0 && s < numShapes());
    active_[s] = 1;
  }
  ++revision_;
}

void Model::activateAllShapes() {
  active_.assign(shapes_.size(), 1);
  ++revision_;
}

bool Model::isPairAllowed(int a, int b) const {
  if (a == b || !active_[a] || !active_[b]) return false;
  const int fa = shapes_[a].id.frame, fb = shapes_[b].id.frame;
  if (fa == fb) return false;
  if (!excludedShapePairs_.empty() && excludedShapePairs_.count(pairKey(a, b))) return false;
  if (!excludedFramePairs_.empty() && excludedFramePairs_.count(pairKey(fa, fb))) return false;
  return true;
}

int Model::numAllowedPairs() const {
  int n = 0;
  for (int a = 0; a < numShapes(); ++a)
    for (int b = a + 1; b < numShapes(); ++b) n += isPairAllowed(a, b);
  return n;
}

Data::Data() = default;
Data::~Data() = default;
Data::Data(Data&&) noexcept = default;
Data& Data::operator=(Data&&) noexcept = default;

Data::Data(const Model& model) : ws_(std::make_unique<Workspace>()) {
  ws_->model = &model;
  ws_->revision = model.revision();
  ws_->pose.assign(model.numShapes(), Pose());
  ws_->broad = detail::makeBroadPhase(model);
}

const Pose& Data::worldPose(int shape) const { return ws_->pose[shape]; }

}  // namespace lgp::collision
