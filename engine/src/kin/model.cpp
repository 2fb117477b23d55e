#include "lgp/kin/model.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "lgp/kin/data.hpp"

namespace lgp::kin {

int jointDim(JointType t) {
  switch (t) {
    case JointType::kFixed:
      return 0;
    case JointType::kHinge:
    case JointType::kPrismatic:
      return 1;
    case JointType::kTrans3:
    case JointType::kTransXYPhi:
      return 3;
    case JointType::kBall:
      return 4;
    case JointType::kFree:
      return 7;
  }
  return 0;
}

int jointDof(JointType t) {
  switch (t) {
    case JointType::kBall:
      return 3;
    case JointType::kFree:
      return 6;
    default:
      return jointDim(t);
  }
}

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::kFixed:
      return "fixed";
    case JointType::kHinge:
      return "hinge";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kTrans3:
      return "trans3";
    case JointType::kTransXYPhi:
      return "transXYPhi";
    case JointType::kBall:
      return "ball";
    case JointType::kFree:
      return "free";
  }
  return "?";
}

int Model::addFrame(Frame frame) {
  if (frame.name.empty()) throw std::invalid_argument("kin::Model::addFrame: empty frame name");
  if (findFrame(frame.name) >= 0)
    throw std::invalid_argument("kin::Model::addFrame: duplicate frame name '" + frame.name + "'");
  if (frame.parent < -1 || frame.parent >= numFrames())
    throw std::invalid_argument("kin::Model::addFrame: frame '" + frame.name +
                                "' has a parent that does not precede it");
  Joint& j = frame.joint;
  const int dim = jointDim(j.type);
  if (j.type == JointType::kHinge || j.type == JointType::kPrismatic) {
    const double n = j.axis.norm();
    if (!(n > 1e-12))
      throw std::invalid_argument("kin::Model::addFrame: zero joint axis on '" + frame.name + "'");
    j.axis /= n;
  }
  if ((j.lower.size() != 0 && j.lower.size() != dim) ||
      (j.upper.size() != 0 && j.upper.size() != dim) || j.lower.size() != j.upper.size())
    throw std::invalid_argument("kin::Model::addFrame: limits of '" + frame.name +
                                "' must have jointDim entries");
  for (const VecX* rate : {&j.maxVelocity, &j.maxAcceleration})
    if ((rate->size() != 0 && rate->size() != dim) ||
        (rate->size() > 0 && !(rate->array() > 0).all()) || !rate->allFinite())
      throw std::invalid_argument("kin::Model::addFrame: velocity and acceleration limits of '" +
                                  frame.name + "' must have jointDim finite entries > 0");
  j.qIndex = dim > 0 ? nq_ : -1;
  frame.origin.rot.normalize();

  std::vector<int> dofs = frame.parent >= 0 ? dofs_[frame.parent] : std::vector<int>();
  for (int k = 0; k < dim; ++k) {
    dofs.push_back(nq_ + k);
    coordFrame_.push_back(numFrames());
  }
  nq_ += dim;
  order_.push_back(numFrames());
  dofs_.push_back(std::move(dofs));
  frames_.push_back(std::move(frame));
  return numFrames() - 1;
}

int Model::findFrame(const std::string& name) const {
  for (int i = 0; i < numFrames(); ++i)
    if (frames_[i].name == name) return i;
  return -1;
}

VecX Model::neutralConfiguration() const {
  VecX q = VecX::Zero(nq_);
  for (const Frame& f : frames_) {
    if (f.joint.type == JointType::kBall) q[f.joint.qIndex] = 1.0;
    if (f.joint.type == JointType::kFree) q[f.joint.qIndex + 3] = 1.0;
  }
  return q;
}

VecX Model::lowerLimits() const {
  VecX lo = VecX::Constant(nq_, -std::numeric_limits<double>::infinity());
  for (const Frame& f : frames_)
    if (f.joint.lower.size() > 0) lo.segment(f.joint.qIndex, f.joint.lower.size()) = f.joint.lower;
  return lo;
}

VecX Model::upperLimits() const {
  VecX hi = VecX::Constant(nq_, std::numeric_limits<double>::infinity());
  for (const Frame& f : frames_)
    if (f.joint.upper.size() > 0) hi.segment(f.joint.qIndex, f.joint.upper.size()) = f.joint.upper;
  return hi;
}

VecX Model::velocityLimits() const {
  VecX v = VecX::Constant(nq_, std::numeric_limits<double>::infinity());
  for (const Frame& f : frames_)
    if (f.joint.maxVelocity.size() > 0)
      v.segment(f.joint.qIndex, f.joint.maxVelocity.size()) = f.joint.maxVelocity;
  return v;
}

VecX Model::accelerationLimits() const {
  VecX a = VecX::Constant(nq_, std::numeric_limits<double>::infinity());
  for (const Frame& f : frames_)
    if (f.joint.maxAcceleration.size() > 0)
      a.segment(f.joint.qIndex, f.joint.maxAcceleration.size()) = f.joint.maxAcceleration;
  return a;
}

bool Model::isAncestor(int a, int b) const {
  for (int i = b; i >= 0; i = frames_[i].parent)
    if (i == a) return true;
  return false;
}

int Model::numShapes() const {
  int n = 0;
  for (const Frame& f : frames_) n += static_cast<int>(f.shapes.size());
  return n;
}

namespace {

VecX neutralJointValue(JointType t) {
  VecX v = VecX::Zero(jointDim(t));
  if (t == JointType::kBall) v[0] = 1.0;
  if (t == JointType::kFree) v[3] = 1.0;
  return v;
}

}  // namespace

SwitchResult reparent(const Model& model, const VecX& q, int frame, int newParent,
                      const Joint& joint, const Pose& origin, const VecX& jointValue) {
  const int n = model.numFrames();
  if (frame < 0 || frame >= n) throw std::invalid_argument("kin::reparent: bad frame index");
  if (newParent < -1 || newParent >= n) throw std::invalid_argument("kin::reparent: bad parent");
  if (newParent >= 0 && model.isAncestor(frame, newParent))
    throw std::invalid_argument("kin::reparent: new parent '" + model.frame(newParent).name +
                                "' lies in the subtree of '" + model.frame(frame).name + "'");
  const VecX value = jointValue.size() ? jointValue : neutralJointValue(joint.type);
  if (value.size() != jointDim(joint.type))
    throw std::invalid_argument("kin::reparent: joint value has the wrong size");

  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = model.frame(i).parent;
  parent[frame] = newParent;

  // Stable topological order: each frame right after its (new) ancestors, otherwise in the old
  // order, so an unaffected model keeps its numbering.
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> placed(n, 0);
  std::vector<int> stack;
  for (int i = 0; i < n; ++i) {
    for (int k = i; k >= 0 && !placed[k]; k = parent[k]) stack.push_back(k);
    while (!stack.empty()) {
      placed[stack.back()] = 1;
      order.push_back(stack.back());
      stack.pop_back();
    }
  }

  SwitchResult out;
  out.frameMap.assign(n, -1);
  for (int k = 0; k < n; ++k) out.frameMap[order[k]] = k;
  std::vector<double> values;
  values.reserve(model.nq() + 7);
  for (int old : order) {
    Frame f = model.frame(old);
    f.parent = parent[old] >= 0 ? out.frameMap[parent[old]] : -1;
    if (old == frame) {
      f.joint = joint;
      f.origin = origin;
      for (int k = 0; k < value.size(); ++k) values.push_back(value[k]);
    } else {
      for (int k = 0; k < jointDim(f.joint.type); ++k) values.push_back(q[f.joint.qIndex + k]);
    }
    out.model.addFrame(std::move(f));
  }
  out.q = Eigen::Map<const VecX>(values.data(), static_cast<Eigen::Index>(values.size()));
  return out;
}

Model reattach(const Model& model, int frame, int newParent, const Pose& origin) {
  const int n = model.numFrames();
  if (frame < 0 || frame >= n) throw std::invalid_argument("kin::reattach: bad frame index");
  if (newParent < -1 || newParent >= n) throw std::invalid_argument("kin::reattach: bad parent");
  if (model.frame(frame).joint.type != JointType::kFixed)
    throw std::invalid_argument("kin::reattach: frame '" + model.frame(frame).name +
                                "' has a joint with coordinates; only fixed frames switch");
  if (newParent >= 0 && model.isAncestor(frame, newParent))
    throw std::invalid_argument("kin::reattach: new parent '" + model.frame(newParent).name +
                                "' lies in the subtree of '" + model.frame(frame).name + "'");
  Model out = model;
  out.frames_[frame].parent = newParent;
  out.frames_[frame].origin = origin;
  out.frames_[frame].origin.rot.normalize();
  // Depth-first from the roots, children in index order: the stable topological order.
  std::vector<std::vector<int>> children(n);
  std::vector<int> roots;
  for (int i = 0; i < n; ++i) {
    const int p = out.frames_[i].parent;
    (p >= 0 ? children[p] : roots).push_back(i);
  }
  out.order_.clear();
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    out.order_.push_back(i);
    for (auto c = children[i].rbegin(); c != children[i].rend(); ++c) stack.push_back(*c);
  }
  // A frame's coordinates: its ancestors' and its own, ascending (coordinates of a frame that
  // now hangs below a later frame can be smaller than its parent's).
  for (int i : out.order_) {
    const Frame& f = out.frames_[i];
    std::vector<int> dofs = f.parent >= 0 ? out.dofs_[f.parent] : std::vector<int>();
    for (int k = 0; k < jointDim(f.joint.type); ++k) dofs.push_back(f.joint.qIndex + k);
    std::sort(dofs.begin(), dofs.end());
    out.dofs_[i] = std::move(dofs);
  }
  return out;
}

SwitchResult reparentKeepPose(const Model& model, const VecX& q, int frame, int newParent,
                              const Joint& joint) {
  Data data(model);
  forward(model, data, q);
  const Pose parentPose = newParent >= 0 ? data.pose[newParent] : Pose();
  const Pose origin = parentPose.inverse() * data.pose[frame];
  return reparent(model, q, frame, newParent, joint, origin);
}

}  // namespace lgp::kin
