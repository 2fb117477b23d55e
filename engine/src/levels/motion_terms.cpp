// Levels 2 and 3: the terms of the path (motion_builder.hpp; docs/komo.md, "Levels 2 and 3").
#include <algorithm>
#include <cmath>
#include <numbers>

#include "motion_builder.hpp"

namespace lgp::levels::detail {

void MotionBuilder::add(komo::FeaturePtr f, TermType type, double scale, int first, int last,
                        TermTag tag, VecX target) {
  path_->addTerm(std::move(f), type, scale, first, last, std::move(target));
  tags_.push_back(std::move(tag));
}

void MotionBuilder::buildTerms() {
  // The precision of every constraint (rai's 1e2): the augmented Lagrangian starts with the
  // constraints weighted like the costs instead of far below them.
  const double P = kPrecision;
  const int T = L_.T;
  const int K = static_cast<int>(manips_.size());
  // Control costs.
  if (level_ == 2) {
    add(komo::coordinateChange(w_.robotCoords), TermType::kSos, 1.0, 0, T - 1, {"control"});
  } else {
    // Scaled by dt^2: the squared second differences themselves, so that the cost does not
    // grow as 1/dt^4 against the constraints (whose precision is 1).
    add(komo::acceleration(), TermType::kSos, opt_.dt * opt_.dt, 0, T - 1, {"control"});
    // The robot's rate limits (kin::Joint::maxVelocity, maxAcceleration: the scene's
    // `limits: {velocity, acceleration}`), on every slice, scaled as the rest conditions:
    // the finite differences themselves against the tolerance.
    const VecX vmax = w_.base->velocityLimits(), amax = w_.base->accelerationLimits();
    for (const bool velocity : {true, false}) {
      const VecX& limit = velocity ? vmax : amax;
      std::vector<int> coords;
      std::vector<double> values;
      for (int k : w_.robotCoords)
        if (std::isfinite(limit[k])) coords.push_back(k), values.push_back(limit[k]);
      if (coords.empty()) continue;
      const VecX l =
          Eigen::Map<const VecX>(values.data(), static_cast<Eigen::Index>(values.size()));
      if (velocity)
        add(komo::velocityLimit(coords, l), TermType::kIneq, P * opt_.dt, 0, T - 1,
            {"velocity limit"});
      else
        add(komo::accelerationLimit(coords, l), TermType::kIneq, P * opt_.dt * opt_.dt, 0, T - 1,
            {"acceleration limit"});
    }
  }
  if (opt_.homingWeight > 0 && !w_.armCoords.empty()) {
    const VecX q0 = w_.start;
    VecX home(w_.armCoords.size());
    for (size_t i = 0; i < w_.armCoords.size(); ++i) home[i] = q0[w_.armCoords[i]];
    add(komo::homing(w_.armCoords, home), TermType::kSos, opt_.homingWeight, 0, T - 1, {"homing"});
  }
  add(komo::quaternionNorm(), TermType::kEq, P, 0, T - 1, {"quaternion norm"});
  // Parking joints are constant over the whole path (their value is the parked pose).
  std::vector<int> parkCoords;
  TermTag parked{"parked"};
  for (int k = 0; k < K; ++k)
    if (w_.parkQ[k] >= 0)
      for (int a = 0; a < 3; ++a) {
        parkCoords.push_back(w_.parkQ[k] + a);
        parked.rowBodies.push_back({manips_[k].body, manips_[k].to[0]});
      }
  if (!parkCoords.empty() && T > 1)
    add(komo::coordinateChange(parkCoords), TermType::kEq, P, 1, T - 1, std::move(parked));

  for (int k = 0; k < K; ++k) {
    const Manipulation& m = manips_[k];
    const detail::BodyGeometry& g = w_.geo[m.body];
    const int tp = L_.pick(k), tq = L_.place(k);
    // The grasp: the manipulation frame where the object is.
    const int j = previousManipulation(manips_, k);
    if (j >= 0) {
      add(komo::relativePose(w_.parkFrame[j], w_.graspFrame, Pose()), TermType::kEq, P, tp, tp,
          {"grasp", {m.body}, true});
    } else {
      add(komo::pose(w_.graspFrame, pickPose(k)), TermType::kEq, P, tp, tp,
          {"grasp", {m.body}, true});
    }
    // The graspable region: the end-effector point on the top face, inset; z axes aligned.
    const double r = (1 - opt_.gripInset) * std::min(g.supportHalf().x(), g.supportHalf().y());
    {
      MatX A(4, 2);
      A << 1, 0, -1, 0, 0, 1, 0, -1;
      VecX b = VecX::Constant(4, r);
      add(komo::linear({w_.graspQ, w_.graspQ + 1}, A, b), TermType::kIneq, P, tp, tp,
          {"graspable region", {m.body}});
      MatX E = MatX::Identity(3, 3);
      VecX e(3);
      e << -g.top, 0, 0;
      add(komo::linear({w_.graspQ + 2, w_.graspQ + 4, w_.graspQ + 5}, E, e), TermType::kEq, P, tp,
          tp, {"grasp on top", {m.body}});
    }
    // A grasp near the top's centre, unturned, is preferred (the region leaves it free, and
    // a free direction of the Newton matrix costs the solver dozens of damped steps).
    add(komo::homing({w_.graspQ, w_.graspQ + 1, w_.graspQ + 6}, VecX::Zero(3)), TermType::kSos, 1.0,
        tp, tp, {"grasp prior", {m.body}});
    // Rigid while held, and upright on the way (level 3; the keyframes' rows hold it exactly).
    if (tq > tp)
      add(komo::coordinateChange(w_.graspCoords), TermType::kEq, P, tp + 1, tq,
          {"rigid grasp", {m.body}});
    if (level_ == 3 && opt_.uprightWeight > 0 && tq - 1 >= tp + 1)
      add(komo::upright(w_.graspFrame), TermType::kSos, opt_.uprightWeight, tp + 1, tq - 1,
          {"upright while held", {m.body}});
    // The place.
    if (m.last) {
      add(komo::pose(w_.graspFrame, end_[m.body]), TermType::kEq, P, tq, tq,
          {"place pose", {m.body}, true});
    } else {
      add(komo::relativePose(w_.parkFrame[k], w_.graspFrame, Pose()), TermType::kEq, P, tq, tq,
          {"park pose", {m.body, m.to[0]}, true});
      const int s = m.to[0];
      const Vec2 room = (w_.geo[s].supportHalf() - w_.geo[m.body].half).cwiseMax(0.0);
      MatX A(4, 2);
      A << 1, 0, -1, 0, 0, 1, 0, -1;
      VecX b(4);
      b << room.x(), room.x(), room.y(), room.y();
      add(komo::linear({w_.parkQ[k], w_.parkQ[k] + 1}, A, b), TermType::kIneq, P, tq, tq,
          {"park region", {m.body, m.to[0]}});
    }
    if (level_ == 3 && opt_.approachSlices > 0) {
      const Vec3 eePoint = w_.base->frame(w_.graspFrame).origin.pos;
      const double topZ = g.top;
      // Reaching down for the pick, lifting the object, lowering it into the place, and the
      // hand leaving upward: (frame, point, keyframe slice, its height, arriving?).
      vertical(w_.eeFrame, eePoint, tp, pickPose(k).pos.z() + topZ, true, m.body, "approach");
      vertical(w_.graspFrame, Vec3::Zero(), tp, pickPose(k).pos.z(), false, m.body, "retreat");
      vertical(w_.graspFrame, Vec3::Zero(), tq, placePose(k).pos.z(), true, m.body, "approach");
      vertical(w_.eeFrame, eePoint, tq, placePose(k).pos.z() + topZ, false, m.body, "retreat");
    }
    // At rest at the pick and the place (level 3).
    if (level_ == 3)
      for (int t : {tp, tq}) {
        add(komo::velocity(w_.robotCoords), TermType::kEq, P * opt_.dt, t, t,
            {"at rest (velocity)", {m.body}});
        add(komo::acceleration(w_.robotCoords), TermType::kEq, P * opt_.dt * opt_.dt, t, t,
            {"at rest (acceleration)", {m.body}});
      }
  }
  if (opt_.collisions)
    add(komo::collision(opt_.margin), TermType::kIneq, P, 0, T - 1, {"collision"},
        VecX::Constant(1, kCollisionSlack));
}

// The approach (arriving at keyframe slice `key`) or retreat (leaving it) of a point: lateral
// motion inside the octagon inscribed in a circle of radius approachLateral, z falling
// (arriving) or rising (leaving), over the approachSlices slices of motion next to the
// keyframe; and the point approachHeight above `keyZ` where they begin (arriving) or end
// (leaving). Arriving, the motion ends 2 slices before the keyframe (the rest conditions'
// backward differences hold the last 3 slices still). Windows are clipped to the path.
void MotionBuilder::vertical(int frame, const Vec3& point, int key, double keyZ, bool arriving,
                             int body, const char* what) {
  const int k = opt_.approachSlices;
  const int first = arriving ? key - k - 1 : key + 1;
  const int last = arriving ? key - 2 : key + k;
  const int heightSlice = arriving ? key - k - 2 : key + k;
  const double P = kPrecision;
  MatX A = MatX::Zero(9, 3);
  VecX b = VecX::Constant(9, opt_.approachLateral * std::cos(std::numbers::pi / 8));
  for (int i = 0; i < 8; ++i) {
    A(i, 0) = std::cos(i * std::numbers::pi / 4);
    A(i, 1) = std::sin(i * std::numbers::pi / 4);
  }
  A(8, 2) = arriving ? 1.0 : -1.0;  // descending into the keyframe, rising after it
  b[8] = 0.0;
  const int a = std::max(first, 0), e = std::min(last, L_.T - 1);
  if (a <= e)
    add(komo::displacementBound(frame, point, A, b), TermType::kIneq, P, a, e,
        {std::string(what) + " (vertical)", {body}});
  if (heightSlice >= 0 && heightSlice < L_.T && opt_.approachHeight > 0) {
    MatX up(1, 3);
    up << 0, 0, -1;
    add(komo::positionBound(frame, point, up, VecX::Constant(1, -(keyZ + opt_.approachHeight))),
        TermType::kIneq, P, heightSlice, heightSlice, {std::string(what) + " height", {body}});
  }
}

}  // namespace lgp::levels::detail
