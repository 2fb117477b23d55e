#include "lgp/levels/reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lgp::levels {

double Reach::excess(const Vec3& p) const {
  if (!bounded) return -std::numeric_limits<double>::infinity();
  const Vec3 d = p - p.cwiseMax(lower).cwiseMin(upper);
  return d.norm() - radius;
}

Reach reachOf(const scene::Scene& scene) {
  Reach r;
  const scene::EndEffector e = scene.effector();
  if (e.link.empty()) {
    r.why = "the scene has no robot";
    return r;
  }
  // The chain from the world to the end-effector link.
  std::vector<const scene::RobotLink*> chain;
  for (std::string name = e.link; name != "world";) {
    auto it = std::find_if(scene.robot.begin(), scene.robot.end(),
                           [&](const scene::RobotLink& l) { return l.name == name; });
    if (it == scene.robot.end()) {
      r.why = "the end effector's link is not on a chain to the world";
      return r;
    }
    chain.insert(chain.begin(), &*it);
    name = it->parent;
  }
  // The stage: the box of positions reachable through translational joints at the root, with the
  // frame's rotation still constant (R). Axis-aligned boxes are turned by R into their bounding
  // box, which is exact for the axis-aligned stages of both shipped robots.
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  auto rotateBox = [&](const Vec3& a, const Vec3& b) {
    // Box [a, b] in the current frame's coordinates, to world offsets.
    const Vec3 c = R * ((a + b) / 2), h = R.cwiseAbs() * ((b - a) / 2);
    lo += c - h;
    hi += c + h;
  };
  size_t i = 0;
  bool rotating = false;
  double radius = 0.0;
  for (; i < chain.size(); ++i) {
    const scene::RobotLink& l = *chain[i];
    if (!rotating) {
      lo += R * l.origin.pos;
      hi += R * l.origin.pos;
      R = R * l.origin.rotationMatrix();
    } else {
      radius += l.origin.pos.norm();
    }
    const bool limited = l.lower.size() > 0;
    switch (l.joint) {
      case kin::JointType::kFixed:
        break;
      case kin::JointType::kTrans3:
      case kin::JointType::kPrismatic:
      case kin::JointType::kTransXYPhi: {
        if (!limited) {
          r.why = "link '" + l.name + "' has a " + kin::jointTypeName(l.joint) +
                  " joint without limits";
          return r;
        }
        Vec3 a = Vec3::Zero(), b = Vec3::Zero();
        if (l.joint == kin::JointType::kTrans3) {
          a = l.lower;
          b = l.upper;
        } else if (l.joint == kin::JointType::kPrismatic) {
          const Vec3 ax = l.axis.normalized();
          a = (ax * l.lower[0]).cwiseMin(ax * l.upper[0]);
          b = (ax * l.lower[0]).cwiseMax(ax * l.upper[0]);
        } else {
          a = Vec3(l.lower[0], l.lower[1], 0);
          b = Vec3(l.upper[0], l.upper[1], 0);
        }
        if (!rotating) {
          rotateBox(a, b);
        } else {
          radius += std::max(a.norm(), b.norm());
        }
        if (l.joint == kin::JointType::kTransXYPhi) rotating = true;  // the yaw turns the rest
        break;
      }
      case kin::JointType::kHinge:
      case kin::JointType::kBall:
        rotating = true;
        break;
      case kin::JointType::kFree:
        r.why = "link '" + l.name + "' has a free joint";
        return r;
    }
  }
  // The end-effector point under the top grasp: the manipulation frame's z axis upright, turned
  // about z only (R_grasp = Rz), so the link is turned by Rz * rotation^-1 and the point sits
  // o.z above the link origin at |o.xy| from its vertical, o = rotation^-1 * point. Without any
  // rotating joint the link keeps R, and the point is a fixed offset.
  if (rotating) {
    const Vec3 o = e.rotation.inverse() * e.point;
    lo.z() += o.z();
    hi.z() += o.z();
    radius += o.head<2>().norm();
  } else {
    lo += R * e.point;
    hi += R * e.point;
  }
  r.bounded = std::isfinite(radius) && lo.allFinite() && hi.allFinite();
  r.lower = lo;
  r.upper = hi;
  r.radius = radius;
  if (!r.bounded) r.why = "the chain's offsets are not finite";
  return r;
}

}  // namespace lgp::levels
