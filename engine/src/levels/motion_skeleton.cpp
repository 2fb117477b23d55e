// Levels 2 and 3: the builder, where each object is at each manipulation, the kinematic switches
// and the collision pair rules (motion_builder.hpp).
#include <algorithm>
#include <stdexcept>

#include "lgp/levels/structure.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/scene/overlap.hpp"
#include "motion_builder.hpp"

namespace lgp::levels::detail {

MotionBuilder::MotionBuilder(const scene::Scene& scene, const std::vector<Manipulation>& manips,
                             const std::vector<Pose>& endPoses, const MotionOptions& options,
                             int level)
    : scene_(scene),
      manips_(manips),
      end_(endPoses),
      opt_(options),
      level_(level),
      w_(buildWorld(scene, manips)) {
  const int K = static_cast<int>(manips.size());
  L_ = layoutOf(K, level == 2 ? 1 : options.stepsPerPhase);
  if (static_cast<int>(endPoses.size()) != static_cast<int>(w_.bodyFrame.size()))
    throw std::invalid_argument("levels 2/3: endPoses must hold a pose per body");
  buildPhases(level == 2 ? 1.0 : options.dt);
  auto cm = std::make_shared<collision::Model>(*w_.base);
  // Links touch the links they hang from at the joint (through shapeless links in between, as
  // a URDF's chains of single-axis joints have them), and the scene's disabled_collisions never
  // count (scene::robotPairsNotCounted, the pairs the scene's start check leaves out too);
  // bodies are never excluded: an object must not pass through the table it stood on.
  for (const auto& [a, b] : scene::robotPairsNotCounted(scene, *w_.base, w_.robotFrames))
    cm->excludeFramePair(a, b);
  path_->setCollisionModel(cm);
  buildTerms();
}

// Where manipulation k's place puts the object (a parked place: over its supporter's centre).
Pose MotionBuilder::placePose(int k) const {
  const Manipulation& m = manips_[k];
  if (m.last) return end_[m.body];
  const int s = m.to[0];
  const Pose sp = supporterPose(s, k);
  return sp * Pose::translation(Vec3(0, 0, w_.geo[s].top + w_.geo[m.body].bottom));
}

// Where the object is when manipulation k picks it.
Pose MotionBuilder::pickPose(int k) const {
  const int j = previousManipulation(manips_, k);
  if (j >= 0) return placePose(j);
  return initialPose(manips_[k].body);
}

Pose MotionBuilder::initialPose(int b) const {
  return b < static_cast<int>(scene_.tables.size()) ? scene_.tables[b].pose
                                                    : scene_.objects[b - scene_.tables.size()].pose;
}

// A supporter's pose at manipulation k: its last place before k, else where the scene put it.
Pose MotionBuilder::supporterPose(int s, int k) const {
  for (int j = k - 1; j >= 0; --j)
    if (manips_[j].body == s) return placePose(j);
  return initialPose(s);
}

void MotionBuilder::buildPhases(double dt) {
  // Switches: manipulation k's object becomes a child of the manipulation frame at its pick
  // slice, and a child of the world at its level-1 pose (last place) or of its parking frame
  // on the slice after its place. Level 2 picks at slice 0: the path starts in that mode
  // (the prefix is only the robot's start configuration, which the objects do not touch).
  std::vector<komo::Switch> switches;
  const int K = static_cast<int>(manips_.size());
  for (int k = 0; k < K; ++k) {
    const Manipulation& m = manips_[k];
    const int f = w_.bodyFrame[m.body];
    switches.push_back({L_.pick(k), f, w_.graspFrame, Pose()});
    if (L_.place(k) + 1 < L_.T)
      switches.push_back(m.last ? komo::Switch{L_.place(k) + 1, f, -1, end_[m.body]}
                                : komo::Switch{L_.place(k) + 1, f, w_.parkFrame[k], Pose()});
  }
  path_ = std::make_shared<komo::Path>(
      komo::switchedPath(w_.base, L_.T, dt, w_.start, std::move(switches)));
  // Pair rules per mode (the slices between two switches): while manipulation k holds its object,
  // the gripper (World::gripperFrames) does not count against it (they touch by construction),
  // the object touches its old and new supporters (margin 0: no penetration) and keeps
  // heldMargin from everything else. Reaching for it and just after its place, the
  // end-effector link may touch it (margin 0) and the rest of the gripper does not count.
  const Structure initial = initialStructure(scene_);
  for (int p = 0; p < path_->numModes(); ++p) {
    const int first = path_->modeBegin(p);
    komo::PairRules& rules = path_->pairRules(p);
    // What rests on what during the mode touches it (a parked object on its supporter, and
    // anything placed on a parked object): margin 0, no penetration.
    std::vector<std::vector<int>> on = initial.supporters;
    for (int k = 0; k < K; ++k)
      if (L_.place(k) < first) on[manips_[k].body] = manips_[k].to;
    for (int b = 0; b < static_cast<int>(on.size()); ++b)
      for (int s : on[b]) rules.setMargin(w_.bodyFrame[b], w_.bodyFrame[s], 0.0);
    for (int k = 0; k < K; ++k) {
      const Manipulation& m = manips_[k];
      const int obj = w_.bodyFrame[m.body];
      const bool holding = first >= L_.pick(k) && first <= L_.place(k);
      const bool reaching = first <= L_.pick(k) && (k == 0 || first > L_.place(k - 1));
      // Just released: the end effector leaves the object's top from contact.
      const bool released = first == L_.place(k) + 1;
      const auto& gripper = w_.gripperFrames;
      if (holding) {
        for (int g : gripper) rules.exclude(g, obj);
        for (int b = 0; b < static_cast<int>(w_.bodyFrame.size()); ++b)
          if (b != m.body) rules.setMargin(obj, w_.bodyFrame[b], opt_.heldMargin);
        for (int s : m.from) rules.setMargin(obj, w_.bodyFrame[s], 0.0);
        for (int s : m.to) rules.setMargin(obj, w_.bodyFrame[s], 0.0);
        for (int f : w_.robotFrames)
          if (std::find(gripper.begin(), gripper.end(), f) == gripper.end())
            rules.setMargin(obj, f, opt_.heldMargin);
      }
      if (reaching || released) {
        rules.setMargin(w_.eeFrame, obj, 0.0);
        for (size_t g = 1; g < gripper.size(); ++g) rules.exclude(gripper[g], obj);
      }
    }
  }
}

}  // namespace lgp::levels::detail
