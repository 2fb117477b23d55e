#include "lgp/levels/reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lgp::levels {

double Reach::excess(const Vec3& p) const {
  if (!bounded) return -std::numeric_limits<double>::infinity();
  const Vec3 d = p - p.cwiseMax(lower).cwiseMin(upper);
  const double dxy = std::max(0.0, d.head<2>().norm() - horizontal);
  return std::hypot(dxy, d.z()) - radius;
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
  // Where the walk is: the stage (R constant), turning about the vertical only (R known up to a
  // turn about world z: heights exact, horizontal lengths into `horizontal`), or turning freely.
  enum class Phase { kStage, kVertical, kFree } phase = Phase::kStage;
  double horizontal = 0.0, radius = 0.0;
  auto vertical = [&](const Vec3& axis) {
    const Vec3 a = (R * axis).normalized();
    return std::abs(std::abs(a.z()) - 1.0) < 1e-9;
  };
  // An offset o in the current frame.
  auto offset = [&](const Vec3& o) {
    if (phase == Phase::kStage) {
      lo += R * o;
      hi += R * o;
    } else if (phase == Phase::kVertical) {
      const Vec3 w = R * o;
      lo.z() += w.z();
      hi.z() += w.z();
      horizontal += w.head<2>().norm();
    } else {
      radius += o.norm();
    }
  };
  for (size_t i = 0; i < chain.size(); ++i) {
    const scene::RobotLink& l = *chain[i];
    offset(l.origin.pos);
    if (phase != Phase::kFree) R = R * l.origin.rotationMatrix();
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
        if (phase == Phase::kStage) {
          rotateBox(a, b);
        } else if (phase == Phase::kVertical && l.joint == kin::JointType::kPrismatic &&
                   vertical(l.axis)) {
          // A lift: its travel along the vertical, in height.
          const double s = (R * l.axis.normalized()).z();
          lo.z() += std::min(s * l.lower[0], s * l.upper[0]);
          hi.z() += std::max(s * l.lower[0], s * l.upper[0]);
        } else if (phase == Phase::kVertical) {
          // Any other travel, turned about the vertical: its largest extent, at its height
          // range (a conservative split: all of it horizontal and all of it vertical).
          const double most = std::max(a.norm(), b.norm());
          horizontal += most;
          lo.z() -= most;
          hi.z() += most;
        } else {
          radius += std::max(a.norm(), b.norm());
        }
        if (l.joint == kin::JointType::kTransXYPhi && phase != Phase::kFree)
          phase = vertical(Vec3::UnitZ()) ? Phase::kVertical : Phase::kFree;  // the yaw
        break;
      }
      case kin::JointType::kHinge:
        if (phase != Phase::kFree) phase = vertical(l.axis) ? Phase::kVertical : Phase::kFree;
        break;
      case kin::JointType::kBall:
        phase = Phase::kFree;
        break;
      case kin::JointType::kFree:
        r.why = "link '" + l.name + "' has a free joint";
        return r;
    }
  }
  // The end-effector point under the top grasp: the manipulation frame's z axis upright, turned
  // about z only (R_grasp = Rz), so the link is turned by Rz * rotation^-1 and the point sits
  // o.z above the link origin at |o.xy| from its vertical, o = rotation^-1 * point. On the stage
  // alone the link keeps R, and the point is a fixed offset.
  if (phase != Phase::kStage) {
    const Vec3 o = e.rotation.inverse() * e.point;
    lo.z() += o.z();
    hi.z() += o.z();
    horizontal += o.head<2>().norm();
  } else {
    lo += R * e.point;
    hi += R * e.point;
  }
  r.bounded =
      std::isfinite(radius) && std::isfinite(horizontal) && lo.allFinite() && hi.allFinite();
  r.lower = lo;
  r.upper = hi;
  r.horizontal = horizontal;
  r.radius = radius;
  if (!r.bounded) r.why = "the chain's offsets are not finite";
  return r;
}

}  // namespace lgp::levels
