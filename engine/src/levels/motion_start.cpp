// Levels 2 and 3: where the solves start (motion_builder.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lgp/kin/data.hpp"
#include "motion_builder.hpp"

namespace lgp::levels::detail {

// A start for level 2: each keyframe with the arm at home and the carriage over the spot, the
// manipulation joint at the grasp of the object held.
VecX MotionBuilder::keyframeStart() const {
  const int nq = path_->nq();
  VecX x(path_->dimension());
  kin::Data data(*w_.base);
  const VecX q0 = w_.start;
  kin::forward(*w_.base, data, q0);
  const Vec3 ee0 = data.pose[w_.graspFrame].pos;
  const kin::Frame& root = w_.base->frame(w_.robotFrames[0]);
  const bool stage = root.joint.type == kin::JointType::kTrans3;
  const VecX lo = w_.base->lowerLimits(), hi = w_.base->upperLimits();
  for (int t = 0; t < L_.T; ++t) {
    VecX q = q0;
    const int k =
        static_cast<int>(std::find_if(L_.key.begin(), L_.key.end(), [&](int s) { return s >= t; }) -
                         L_.key.begin()) /
        2;
    const int kk = std::min(k, static_cast<int>(manips_.size()) - 1);
    const Manipulation& m = manips_[kk];
    const bool placing = t > L_.pick(kk);
    const Pose target = placing ? placePose(kk) : pickPose(kk);
    const detail::BodyGeometry& g = w_.geo[m.body];
    const Vec3 top = target.pos + Vec3(0, 0, g.top);
    if (stage) {
      const int qi = root.joint.qIndex;
      const Vec3 d = root.origin.rotationMatrix().transpose() * (top - ee0);
      for (int a = 0; a < 3; ++a) q[qi + a] = std::clamp(d[a], lo[qi + a], hi[qi + a]);
    }
    q.segment<3>(w_.graspQ) = Vec3(0, 0, -g.top);
    q.segment<4>(w_.graspQ + 3) << 1, 0, 0, 0;
    // While carrying, the hand turned about the vertical by the object's yaw from pick to
    // place: the rigid grasp then meets the place pose's orientation from the start. Level 1
    // turns placed objects freely (at 100 objects by 60 degrees on average); a start at the
    // home yaw missed the place by as much, and the solver, turning the arm on its way, came
    // down with the hand on a neighbour of the picked object, 3.3 mm short at three rows.
    const kin::Frame& hand = w_.base->frame(w_.eeFrame);
    if (placing && hand.joint.type == kin::JointType::kBall) {
      const Quat turn = placePose(kk).rot * pickPose(kk).rot.inverse();
      const double yaw = std::atan2(2 * (turn.w() * turn.z() + turn.x() * turn.y()),
                                    1 - 2 * (turn.y() * turn.y() + turn.z() * turn.z()));
      q.segment<4>(hand.joint.qIndex) << std::cos(yaw / 2), 0, 0, std::sin(yaw / 2);
    }
    x.segment(t * nq, nq) = q;
  }
  return x;
}

// Level 3's start: keyframes from level 2, and between each pair three via points. The middle
// one is lifted over what lies between (the carriage's height raised by `lift` over the higher
// keyframe, within its limits) so that the interpolation does not start through the tower. The
// other two leave and reach each keyframe vertically (a fifth of the phase away, raised by the
// tallest object's height and 5 cm): a straight line from a pick to the middle dragged the held
// object sideways through its neighbours on the table (at 100 objects by 15-27 mm, deeper than
// the solver climbed out of).
VecX pathStart(const MotionBuilder& B, const MotionResult& keyframes, const MotionOptions& options,
               double lift) {
  const komo::Path& path = B.path();
  const int nq = path.nq();
  const int K2 = static_cast<int>(B.layout().key.size());
  if (keyframes.x.size() != static_cast<Eigen::Index>(K2) * nq)
    throw std::invalid_argument(
        "solvePath: the keyframes are not a level-2 result of these "
        "manipulations");
  std::vector<komo::Keyframe> keys;
  const World& w = B.world();
  const kin::Frame& root = w.base->frame(w.robotFrames[0]);
  const bool stage = root.joint.type == kin::JointType::kTrans3;
  const int zi = root.joint.qIndex + 2;
  const VecX hi = w.base->upperLimits();
  double tallest = 0;
  for (const detail::BodyGeometry& g : w.geo) tallest = std::max(tallest, g.top + g.bottom);
  const double clearance = std::min(tallest + 0.05, lift);
  const int S = options.stepsPerPhase;
  const int off = S / 5;
  const bool vertical = stage && off >= 1 && off < S / 2;
  VecX prev = path.initial();
  for (int j = 0; j < K2; ++j) {
    const VecX q = keyframes.x.segment(j * nq, nq);
    const int key = B.layout().key[j];
    // The manipulation joint keeps the grasp while carrying (odd j, a carry to its place).
    auto held = [&](VecX v) {
      if (j % 2 == 1) v.segment(w.graspQ, 7) = q.segment(w.graspQ, 7);
      return v;
    };
    auto raised = [&](VecX v, double h) {
      v[zi] = std::min(v[zi] + h, std::max(v[zi], hi[zi]));
      return v;
    };
    VecX mid = (prev + q) / 2;
    if (stage) mid[zi] = std::min(std::max(prev[zi], q[zi]) + lift, hi[zi]);
    // The first phase leaves the robot's start configuration, which holds nothing.
    if (vertical && j > 0) keys.push_back({key - S + off, held(raised(prev, clearance))});
    keys.push_back({key - S / 2, held(mid)});
    if (vertical) keys.push_back({key - off, held(raised(q, clearance))});
    keys.push_back({key, q});
    prev = q;
  }
  VecX x = komo::interpolate(path, keys);
  // Parking joints are constant over the path: their level-2 value everywhere (interpolating
  // from the start configuration would slide a parked object over its supporter).
  for (int q : w.parkQ)
    if (q >= 0)
      for (int t = 0; t < path.slices(); ++t) x.segment<3>(t * nq + q) = keyframes.x.segment<3>(q);
  return x;
}

}  // namespace lgp::levels::detail
