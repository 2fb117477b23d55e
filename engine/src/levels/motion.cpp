// Levels 2 and 3 (docs/komo.md, "Levels 2 and 3"): the KOMO path of an action sequence.
#include "lgp/levels/motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "footprint.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/core/timer.hpp"
#include "lgp/kin/data.hpp"
#include "lgp/komo/path.hpp"
#include "lgp/komo/problem.hpp"
#include "lgp/komo/solve.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/optim/report.hpp"

namespace lgp::levels {

bool MotionOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (stepsPerPhase < 2) return fail("stepsPerPhase must be >= 2");
  if (!(dt > 0) || !std::isfinite(dt)) return fail("dt must be positive");
  if (!(margin >= 0) || !(heldMargin >= 0)) return fail("margins must be >= 0");
  if (!(homingWeight >= 0)) return fail("homingWeight must be >= 0");
  if (!(tolerance > 0)) return fail("tolerance must be positive");
  if (!(gripInset >= 0 && gripInset < 1)) return fail("gripInset must be in [0, 1)");
  if (maxEvaluations < 1) return fail("maxEvaluations must be >= 1");
  if (restarts < 0) return fail("restarts must be >= 0");
  if (restartSeed < 0) return fail("restartSeed must be >= 0");
  return true;
}

std::vector<Manipulation> manipulations(const scene::Scene& scene, const logic::Problem& problem,
                                        const std::vector<logic::GroundAction>& actions) {
  std::vector<Manipulation> out;
  logic::State state = problem.initialState();
  Structure before = structureFromState(scene, problem, state);
  for (size_t i = 0; i < actions.size(); ++i) {
    if (!logic::isApplicable(problem, state, actions[i]))
      throw std::invalid_argument("manipulations: action " + std::to_string(i) + " (" +
                                  logic::toString(problem, actions[i]) + ") is not applicable");
    state = logic::apply(problem, actions[i], state);
    Structure after = structureFromState(scene, problem, state);
    int moved = -1;
    for (int b = before.numTables; b < after.numBodies(); ++b)
      if (after.supporters[b] != before.supporters[b]) {
        if (moved >= 0)
          throw std::invalid_argument("manipulations: action " + std::to_string(i) +
                                      " moves more than one object");
        moved = b;
      }
    if (moved < 0)
      throw std::invalid_argument("manipulations: action " + std::to_string(i) + " (" +
                                  logic::toString(problem, actions[i]) + ") moves no object");
    Manipulation m;
    m.action = static_cast<int>(i);
    m.actionText = logic::toString(problem, actions[i]);
    m.body = moved;
    m.from = before.supporters[moved];
    m.to = after.supporters[moved];
    out.push_back(std::move(m));
    before = std::move(after);
  }
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].last = true;
    for (size_t j = i + 1; j < out.size(); ++j)
      if (out[j].body == out[i].body) out[i].last = false;
  }
  return out;
}

std::vector<logic::GroundAction> bottomUpOrder(const scene::Scene& scene,
                                               const logic::Problem& problem,
                                               const std::vector<logic::GroundAction>& actions) {
  const std::vector<Manipulation> m = manipulations(scene, problem, actions);
  logic::State s = problem.initialState();
  for (const logic::GroundAction& a : actions) s = logic::apply(problem, a, s);
  const std::vector<int> depth = constructionDepths(scene, structureFromState(scene, problem, s));
  std::vector<int> order(actions.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  // Objects outside the construction (depth -1) sort as if at the deepest level: they go last
  // among the construction's pieces only if they were there already; keep them in place by
  // giving them the depth of the action before them.
  std::vector<int> key(actions.size());
  int previous = 0;
  for (size_t i = 0; i < actions.size(); ++i) {
    const int d = depth[m[i].body];
    key[i] = d >= 0 ? d : previous;
    previous = key[i];
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  std::vector<logic::GroundAction> out;
  logic::State t = problem.initialState();
  for (int i : order) {
    if (!logic::isApplicable(problem, t, actions[i])) return actions;
    t = logic::apply(problem, actions[i], t);
    out.push_back(actions[i]);
  }
  return out;
}

namespace {

using optim::TermType;

constexpr double kPrecision = 1e2;

// The kinematic world of a motion: the scene's kinematics (tables, objects, robot), the
// manipulation frame under the end effector with its free joint, and a parking frame with a
// transXYPhi joint for every place that is not an object's last.
struct World {
  std::shared_ptr<const kin::Model> base;
  int nqRobot = 0;
  int eeFrame = -1;
  int graspFrame = -1;
  int graspQ = -1;               // first coordinate of the manipulation joint (x, y, z, quat)
  std::vector<int> bodyFrame;    // per body (Structure numbering)
  std::vector<int> robotFrames;  // frames of the robot's links
  std::vector<int> parkFrame;    // per manipulation: its parking frame, or -1
  std::vector<int> parkQ;        // per manipulation: the parking joint's first coordinate
  std::vector<detail::BodyGeometry> geo;
  std::vector<int> armCoords;    // robot coordinates of rotating joints (the homing prior)
  std::vector<int> robotCoords;  // 0 .. nqRobot - 1
  std::vector<int> graspCoords;  // graspQ .. graspQ + 6
};

World buildWorld(const scene::Scene& scene, const std::vector<Manipulation>& manips) {
  World w;
  if (scene.robot.empty()) throw std::invalid_argument("levels 2 and 3 need a robot");
  kin::Model model = scene::buildKinematics(scene);
  const scene::EndEffector ee = scene.effector();
  w.eeFrame = model.findFrame(ee.link);
  for (const scene::RobotLink& l : scene.robot) w.robotFrames.push_back(model.findFrame(l.name));
  w.nqRobot = model.nq();
  for (int k = 0; k < w.nqRobot; ++k) {
    const kin::JointType t = model.frame(model.frameOfCoordinate(k)).joint.type;
    if (t == kin::JointType::kHinge || t == kin::JointType::kBall) w.armCoords.push_back(k);
    w.robotCoords.push_back(k);
  }
  // Names no scene can use (scene names start with a letter).
  kin::Frame grasp;
  grasp.name = "@manipulation";
  grasp.parent = w.eeFrame;
  grasp.origin = Pose::translation(ee.point);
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
  w.base = std::make_shared<const kin::Model>(std::move(model));
  return w;
}

// The slice layout: keyframe j (pick of manipulation j / 2 when j is even, its place when odd)
// at slice key[j]; T slices.
struct Layout {
  int T = 0;
  std::vector<int> key;
  int pick(int k) const { return key[2 * k]; }
  int place(int k) const { return key[2 * k + 1]; }
};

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

// The collision rows less a slack: sum_p max(0, margin_p - d_p) - slack <= 0. The accumulated
// hinge alone is never negative, so "<= 0" would hold only with equality, on a kink, and the
// augmented Lagrangian would chase it with a multiplier that never settles (measured: every
// second Newton step rejected). With the slack the constraint is inactive while no pair is
// within its margin and has a gradient where it is active: a pair may eat 0.1 mm into its
// margin (1 cm for the robot, 1 mm for a held object), which is what "within the margin" means.
class SlackedFeature final : public komo::Feature {
 public:
  SlackedFeature(komo::FeaturePtr inner, double slack) : inner_(std::move(inner)), slack_(slack) {}
  std::string name() const override { return inner_->name(); }
  int order() const override { return inner_->order(); }
  void pattern(const komo::SliceView& v, komo::Pattern& p) const override { inner_->pattern(v, p); }
  void evaluate(const komo::SliceView& v, const komo::Pattern& p, double* phi,
                double* jac) const override {
    inner_->evaluate(v, p, phi, jac);
    for (int r = 0; r < p.rows(); ++r) phi[r] -= slack_;
  }
  bool usesCollision() const override { return inner_->usesCollision(); }

 private:
  komo::FeaturePtr inner_;
  double slack_;
};

constexpr double kCollisionSlack = 1e-4;  // metres

// What a term of the path stands for in the record's worst rows (its komo feature's name is a
// formula with frame ids): a name for people and the bodies it concerns.
struct TermTag {
  TermTag() = default;
  TermTag(std::string n, std::vector<int> b = {}, bool pose = false)
      : name(std::move(n)), bodies(std::move(b)), poseRows(pose) {}
  std::string name;                         // "grasp", "place pose", "collision", ...
  std::vector<int> bodies;                  // Structure numbering, what the term is about
  std::vector<std::vector<int>> rowBodies;  // per row, where rows concern different bodies
  bool poseRows = false;                    // rows 0-2 a position (m), 3-5 a rotation (rad)
};

class MotionBuilder {
 public:
  MotionBuilder(const scene::Scene& scene, const std::vector<Manipulation>& manips,
                const std::vector<Pose>& endPoses, const MotionOptions& options, int level)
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
    // Links touch their parent links at the joint; bodies are never excluded: an object must
    // not pass through the table it stood on.
    for (int f : w_.robotFrames) {
      const int p = w_.base->frame(f).parent;
      if (p >= 0) cm->excludeFramePair(f, p);
    }
    path_->setCollisionModel(cm);
    buildTerms();
  }

  const komo::Path& path() const { return *path_; }
  std::shared_ptr<const komo::Path> sharedPath() const { return path_; }
  const Layout& layout() const { return L_; }
  const World& world() const { return w_; }
  const std::vector<TermTag>& tags() const { return tags_; }  // one per path term

  // A start for level 2: each keyframe with the arm at home and the carriage over the spot, the
  // manipulation joint at the grasp of the object held.
  VecX keyframeStart() const {
    const int nq = path_->nq();
    VecX x(path_->dimension());
    kin::Data data(*w_.base);
    const VecX q0 = w_.base->neutralConfiguration();
    kin::forward(*w_.base, data, q0);
    const Vec3 ee0 = data.pose[w_.graspFrame].pos;
    const kin::Frame& root = w_.base->frame(w_.robotFrames[0]);
    const bool stage = root.joint.type == kin::JointType::kTrans3;
    const VecX lo = w_.base->lowerLimits(), hi = w_.base->upperLimits();
    for (int t = 0; t < L_.T; ++t) {
      VecX q = q0;
      const int k = static_cast<int>(
                        std::find_if(L_.key.begin(), L_.key.end(), [&](int s) { return s >= t; }) -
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

  // Where manipulation k's place puts the object (a parked place: over its supporter's centre).
  Pose placePose(int k) const {
    const Manipulation& m = manips_[k];
    if (m.last) return end_[m.body];
    const int s = m.to[0];
    const Pose sp = supporterPose(s, k);
    return sp * Pose::translation(Vec3(0, 0, w_.geo[s].top + w_.geo[m.body].bottom));
  }
  // Where the object is when manipulation k picks it.
  Pose pickPose(int k) const {
    const int j = previousManipulation(manips_, k);
    if (j >= 0) return placePose(j);
    return initialPose(manips_[k].body);
  }

 private:
  Pose initialPose(int b) const {
    return b < static_cast<int>(scene_.tables.size())
               ? scene_.tables[b].pose
               : scene_.objects[b - scene_.tables.size()].pose;
  }
  // A supporter's pose at manipulation k: its last place before k, else where the scene put it.
  Pose supporterPose(int s, int k) const {
    for (int j = k - 1; j >= 0; --j)
      if (manips_[j].body == s) return placePose(j);
    return initialPose(s);
  }

  void buildPhases(double dt) {
    // Switches: manipulation k's object becomes a child of the manipulation frame at its pick
    // slice, and a child of the world at its level-1 pose (last place) or of its parking frame
    // on the slice after its place.
    std::map<int, std::vector<std::pair<int, int>>> events;  // slice -> (manipulation, 0 attach
                                                             // / 1 release)
    const int K = static_cast<int>(manips_.size());
    for (int k = 0; k < K; ++k) {
      events[L_.pick(k)].push_back({k, 0});
      if (L_.place(k) + 1 < L_.T) events[L_.place(k) + 1].push_back({k, 1});
    }
    std::shared_ptr<const kin::Model> model = w_.base;
    const VecX q0 = w_.base->neutralConfiguration();
    if (events.empty() || events.begin()->first > 0)
      path_ = std::make_shared<komo::Path>(model, L_.T, dt, q0);
    for (const auto& [slice, list] : events) {
      kin::Model next = *model;
      for (const auto& [k, kind] : list) {
        const int f = w_.bodyFrame[manips_[k].body];
        if (kind == 0) {
          next = kin::reattach(next, f, w_.graspFrame, Pose());
        } else if (manips_[k].last) {
          next = kin::reattach(next, f, -1, end_[manips_[k].body]);
        } else {
          next = kin::reattach(next, f, w_.parkFrame[k], Pose());
        }
      }
      model = std::make_shared<const kin::Model>(std::move(next));
      // Level 2 picks at slice 0: the path starts in that phase (the prefix is only the robot's
      // start configuration, which the kinematics of the objects do not touch).
      if (slice == 0) {
        path_ = std::make_shared<komo::Path>(model, L_.T, dt, q0);
      } else {
        path_->addPhase(slice, model);
      }
    }
    // Pair rules per phase: while manipulation k holds its object, the end-effector link does
    // not count against it (they touch by construction), the object touches its old and new
    // supporters (margin 0: no penetration) and keeps heldMargin from everything else.
    const Structure initial = initialStructure(scene_);
    for (int p = 0; p < path_->numPhases(); ++p) {
      const int first = path_->phaseBegin(p);
      komo::PairRules& rules = path_->pairRules(p);
      // What rests on what during the phase touches it (a parked object on its supporter, and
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
        if (holding) {
          rules.exclude(w_.eeFrame, obj);
          for (int b = 0; b < static_cast<int>(w_.bodyFrame.size()); ++b)
            if (b != m.body) rules.setMargin(obj, w_.bodyFrame[b], opt_.heldMargin);
          for (int s : m.from) rules.setMargin(obj, w_.bodyFrame[s], 0.0);
          for (int s : m.to) rules.setMargin(obj, w_.bodyFrame[s], 0.0);
          for (int f : w_.robotFrames)
            if (f != w_.eeFrame) rules.setMargin(obj, f, opt_.heldMargin);
        }
        if (reaching || released) rules.setMargin(w_.eeFrame, obj, 0.0);
      }
    }
  }

  void add(komo::FeaturePtr f, TermType type, double scale, int first, int last, TermTag tag = {}) {
    path_->addTerm(std::move(f), type, scale, first, last);
    tags_.push_back(std::move(tag));
  }

  void buildTerms() {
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
      const VecX q0 = w_.base->neutralConfiguration();
      VecX home(w_.armCoords.size());
      for (size_t i = 0; i < w_.armCoords.size(); ++i) home[i] = q0[w_.armCoords[i]];
      add(komo::homing(w_.armCoords, home), TermType::kSos, opt_.homingWeight, 0, T - 1,
          {"homing"});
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
      add(komo::homing({w_.graspQ, w_.graspQ + 1, w_.graspQ + 6}, VecX::Zero(3)), TermType::kSos,
          1.0, tp, tp, {"grasp prior", {m.body}});
      // Rigid while held.
      if (tq > tp)
        add(komo::coordinateChange(w_.graspCoords), TermType::kEq, P, tp + 1, tq,
            {"rigid grasp", {m.body}});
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
      add(std::make_shared<SlackedFeature>(komo::collision(opt_.margin), kCollisionSlack),
          TermType::kIneq, P, 0, T - 1, {"collision"});
  }

  const scene::Scene& scene_;
  const std::vector<Manipulation>& manips_;
  const std::vector<Pose>& end_;
  MotionOptions opt_;
  int level_;
  World w_;
  Layout L_;
  std::shared_ptr<komo::Path> path_;
  std::vector<TermTag> tags_;
};

komo::Options solverOptions(const MotionOptions& o) {
  komo::Options k;
  optim::Options& s = k.solver;
  // A hundredth of the feasibility tolerance per row: the in-hand rigidity and the parking
  // joints are chains of per-slice equalities whose errors add up over a phase.
  s.constraintTolerance = o.tolerance * 0.01 * kPrecision;
  s.gradientTolerance = 1e-3;
  s.stepTolerance = 1e-7;
  // Measured on tower12 (8 actions; keyframes and the 320-slice path): a step that lowers the
  // merit by less than 1e-3 of it ends an inner loop (3 in a row), and the Levenberg-Marquardt
  // damping starts at 1e-3 instead of 1. With damping 1 the smooth, low-frequency modes of a
  // long path (second differences: eigenvalues ~1e-3) see gradient descent and the path took
  // 400 evaluations (the cap) to a cost of 1.25; with 1e-3, 67 evaluations to 0.40. Keyframes:
  // 73 evaluations instead of 168 at the same cost (+0.02%). A tighter stall tolerance (1e-4)
  // bought 14% less cost for twice the time.
  s.costTolerance = 1e-3;
  s.damping = 1e-3;
  s.maxEvaluations = o.maxEvaluations;
  s.maxIterations = o.maxEvaluations;
  // The record's solver curve (MotionResult::solverCost): one IterationRecord per Newton step.
  s.recordTrace = true;
  s.cancel = o.cancel;
  if (o.deadline != std::chrono::steady_clock::time_point::max())
    s.callback = [deadline = o.deadline](const optim::IterationRecord&) {
      return std::chrono::steady_clock::now() >= deadline ? optim::CallbackResult::kCancel
                                                          : optim::CallbackResult::kContinue;
    };
  return k;
}

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " / ") + n;
  return out;
}

// The record of a solved motion (MotionResult's sliceCost .. closest) and, when infeasible, the
// reason: one evaluation of the path at the result and one pass of near pairs, each about what
// one of the solver's ~100 evaluations costs.
void explain(const MotionBuilder& B, const MotionOptions& opt, MotionResult& r) {
  Stopwatch watch;
  const komo::Path& path = B.path();
  const World& w = B.world();
  const std::vector<TermTag>& tags = B.tags();
  const int T = path.slices();
  komo::PathProblem problem(path);
  VecX phi;
  problem.evaluateSparse(r.x, phi, nullptr);
  const std::vector<std::vector<komo::NearPair>> near =
      problem.nearPairs(r.x, opt.margin, MotionResult::kClosestWithin);

  std::vector<int> bodyOf(static_cast<size_t>(w.base->numFrames()), -1);
  for (size_t b = 0; b < w.bodyFrame.size(); ++b) bodyOf[w.bodyFrame[b]] = static_cast<int>(b);
  auto frameName = [&](int f) { return w.base->frame(f).name; };

  r.closest.assign(T, {});
  for (int t = 0; t < T; ++t)
    for (const komo::NearPair& n : near[t]) {
      if (static_cast<int>(r.closest[t].size()) == MotionResult::kMaxClosest) break;
      ClosestPair c;
      c.a = frameName(n.pair.frameA);
      c.b = frameName(n.pair.frameB);
      c.bodyA = bodyOf[n.pair.frameA];
      c.bodyB = bodyOf[n.pair.frameB];
      c.pointA = n.result.pointA;
      c.pointB = n.result.pointB;
      c.distance = n.result.distance;
      c.margin = n.margin;
      r.closest[t].push_back(std::move(c));
    }

  // Per slice cost and violation; per (term, slice) its worst row (the one listed).
  struct Row {
    int term = 0, slice = 0, row = 0;  // row: within the term's rows at the slice
    double value = 0;                  // unscaled
  };
  std::vector<Row> rows;
  Row top{-1, -1, 0, 0.0};  // the worst row of all (the reason)
  r.sliceCost.assign(T, 0.0);
  r.sliceViolation.assign(T, 0.0);
  for (size_t i = 0; i < path.terms().size(); ++i) {
    const komo::Term& term = path.terms()[i];
    for (int t = term.first; t <= term.last; ++t) {
      const auto [first, end] = problem.rows(static_cast<int>(i), t);
      Row worst{static_cast<int>(i), t, 0, 0.0};
      for (int k = first; k < end; ++k) {
        if (term.type == TermType::kSos) r.sliceCost[t] += phi[k] * phi[k];
        if (term.type != TermType::kEq && term.type != TermType::kIneq) continue;
        // In metres / radians: the precision divided out, as for maxEqViolation.
        const double v = term.type == TermType::kEq ? std::abs(phi[k]) : std::max(0.0, phi[k]);
        const double u = v / kPrecision;
        r.sliceViolation[t] = std::max(r.sliceViolation[t], u);
        if (u > worst.value) worst.row = k - first, worst.value = u;
      }
      if (worst.value > top.value) top = worst;
      if (worst.value > 0.01 * opt.tolerance) rows.push_back(worst);
    }
  }

  auto typeName = [](TermType t) { return t == TermType::kEq ? "eq" : "ineq"; };
  auto namesOf = [&](const std::vector<int>& bodies) {
    std::vector<std::string> names;
    for (int b : bodies) names.push_back(frameName(w.bodyFrame[b]));
    return names;
  };
  auto pairEntry = [&](const komo::NearPair& n, int t, double value) {
    Violation v;
    v.term = "collision";
    v.type = "ineq";
    v.names = {frameName(n.pair.frameA), frameName(n.pair.frameB)};
    for (int f : {n.pair.frameA, n.pair.frameB})
      if (bodyOf[f] >= 0) v.bodies.push_back(bodyOf[f]);
    v.slice = t;
    v.value = value;
    v.tolerance = opt.tolerance;
    const double d = n.result.distance;
    v.label =
        "collision: " + joined(v.names) + " at slice " + std::to_string(t) + ", " +
        (d >= 0 ? format("%.1f mm inside the %g mm margin", 1e3 * (n.margin - d), 1e3 * n.margin)
                : format("%.1f mm deep (margin %g mm)", -1e3 * d, 1e3 * n.margin));
    return v;
  };
  if (!r.feasible) {
    const double listed = 0.01 * opt.tolerance;
    for (const Row& row : rows) {
      const komo::Term& term = path.terms()[row.term];
      const TermTag& tag = tags[row.term];
      if (term.feature->usesCollision()) {
        // One entry per pair of frames that eats into its margin beyond the slack (the row is
        // their sum): its deepest shape pair, the first in the near list.
        const size_t before = r.worst.size();
        for (const komo::NearPair& n : near[row.slice]) {
          const double value = n.margin - n.result.distance - kCollisionSlack;
          const bool listedAlready =
              std::any_of(near[row.slice].data(), &n, [&](const komo::NearPair& m) {
                return std::minmax(m.pair.frameA, m.pair.frameB) ==
                       std::minmax(n.pair.frameA, n.pair.frameB);
              });
          if (value > listed && !listedAlready) r.worst.push_back(pairEntry(n, row.slice, value));
        }
        if (r.worst.size() == before && !near[row.slice].empty())
          r.worst.push_back(pairEntry(near[row.slice].front(), row.slice, row.value));
        continue;
      }
      Violation v;
      v.term = tag.name;
      v.type = typeName(term.type);
      v.bodies =
          row.row < static_cast<int>(tag.rowBodies.size()) ? tag.rowBodies[row.row] : tag.bodies;
      v.names = namesOf(v.bodies);
      v.slice = row.slice;
      v.value = row.value;
      v.tolerance = opt.tolerance;
      v.label = tag.name + (v.names.empty() ? "" : ": " + joined(v.names)) + " at slice " +
                std::to_string(row.slice) + ", ";
      if (tag.poseRows && row.row < 3)
        v.label += format("%.1f mm off", 1e3 * row.value);
      else if (tag.poseRows)
        v.label += format("%.3g rad off", row.value);
      else
        v.label += format("violated by %.3g (tolerance %g)", row.value, opt.tolerance);
      r.worst.push_back(std::move(v));
    }
    std::stable_sort(r.worst.begin(), r.worst.end(),
                     [](const Violation& a, const Violation& b) { return a.value > b.value; });
    if (static_cast<int>(r.worst.size()) > MotionResult::kMaxWorst)
      r.worst.resize(MotionResult::kMaxWorst);

    // The reason: the worst row, and for a collision row the pair deepest into its margin.
    std::string what;
    if (top.term >= 0) {
      const komo::Term& term = path.terms()[top.term];
      const TermTag& tag = tags[top.term];
      what = tag.name + " at slice " + std::to_string(top.slice);
      if (term.feature->usesCollision() && !near[top.slice].empty()) {
        const komo::NearPair& n = near[top.slice].front();
        char buf[200];
        std::snprintf(buf, sizeof buf, ": %s / %s at %.4f m (margin %.4f m)",
                      frameName(n.pair.frameA).c_str(), frameName(n.pair.frameB).c_str(),
                      n.result.distance, n.margin);
        what += buf;
      } else if (!term.feature->usesCollision()) {
        const std::vector<std::string> names = namesOf(
            top.row < static_cast<int>(tag.rowBodies.size()) ? tag.rowBodies[top.row] : tag.bodies);
        if (!names.empty()) what += ": " + joined(names);
      }
    }
    const bool cancelled = r.termination == optim::terminationName(optim::Termination::kCancelled);
    r.reason = cancelled ? std::string("cancelled")
                         : what + " violated by " + format("%.3g", top.value) + " (tolerance " +
                               std::to_string(opt.tolerance) + ")";
  }
  r.recordSeconds = watch.seconds();
}

MotionResult finish(const MotionBuilder& B, const std::vector<Manipulation>& manips,
                    const MotionOptions& opt, int level, VecX x, const komo::Report& rep,
                    double seconds) {
  const komo::Path& path = B.path();
  const World& w = B.world();
  const Layout& L = B.layout();
  MotionResult r;
  r.level = level;
  r.termination = optim::terminationName(rep.solver.termination);
  r.seconds = seconds;
  r.iterations = rep.solver.iterations;
  r.evaluations = rep.solver.evaluations;
  r.outerIterations = rep.solver.outerIterations;
  r.solverSummary = rep.solver.summary();
  r.kinematicsSeconds = rep.timing.kinematics;
  r.collisionSeconds = rep.timing.collision;
  r.featureSeconds = rep.timing.features;
  r.linearSeconds = rep.solver.secondsLinear;
  r.variables = rep.variables;
  r.slices = path.slices();
  r.dt = path.dt();
  r.keyframes = L.key;
  for (const komo::TermValue& t : rep.terms) r.cost += t.cost;
  for (const optim::IterationRecord& it : rep.solver.trace) {
    r.solverCost.push_back(it.cost);
    r.solverViolation.push_back(std::max(it.maxEqViolation, it.maxIneqViolation) / kPrecision);
  }
  if (rep.terms.size() != path.terms().size()) {
    r.feasible = false;
    r.reason = "the solver did not run: " + rep.solver.message;
    r.x = std::move(x);
    return r;
  }
  if (!x.allFinite()) {
    r.feasible = false;
    r.reason = "the solver produced non-finite values (" + r.termination + ")";
    r.x = std::move(x);
    return r;
  }
  for (size_t i = 0; i < path.terms().size(); ++i) {
    const komo::Term& term = path.terms()[i];
    // In metres / radians of the configuration: the precision divided out (velocity and
    // acceleration rows are differences per slice, so their dt factors stay).
    const double v = rep.terms[i].violation / kPrecision;
    if (term.type == TermType::kEq) r.maxEqViolation = std::max(r.maxEqViolation, v);
    if (term.type == TermType::kIneq) r.maxIneqViolation = std::max(r.maxIneqViolation, v);
  }
  const bool cancelled = rep.solver.termination == optim::Termination::kCancelled;
  r.feasible =
      !cancelled && r.maxEqViolation <= opt.tolerance && r.maxIneqViolation <= opt.tolerance;
  // The reason, the worst rows and the per-slice record come from explain(), once for the kept
  // attempt.
  if (!r.feasible) r.reason = cancelled ? "cancelled" : "infeasible";
  // The trajectory.
  std::vector<int> frames = w.bodyFrame;
  frames.push_back(w.eeFrame);
  frames.push_back(w.graspFrame);
  const auto poses = komo::framePoses(path, x, frames);
  const Pose eePoint = Pose::translation(w.base->frame(w.graspFrame).origin.pos);
  const int nq = path.nq();
  r.robot.resize(path.slices());
  r.bodies.resize(path.slices());
  r.manipulationFrame.resize(path.slices());
  r.endEffector.resize(path.slices());
  for (int t = 0; t < path.slices(); ++t) {
    r.robot[t] = x.segment(t * nq, w.nqRobot);
    r.bodies[t].assign(poses[t].begin(), poses[t].end() - 2);
    r.endEffector[t] = poses[t][poses[t].size() - 2] * eePoint;
    r.manipulationFrame[t] = poses[t].back();
  }
  int start = 0;
  for (size_t k = 0; k < manips.size(); ++k) {
    MotionPhase reach{static_cast<int>(k),        manips[k].actionText, false, -1, start,
                      L.pick(static_cast<int>(k))};
    MotionPhase carry{static_cast<int>(k),
                      manips[k].actionText,
                      true,
                      manips[k].body,
                      std::min(L.pick(static_cast<int>(k)) + 1, L.place(static_cast<int>(k))),
                      L.place(static_cast<int>(k))};
    r.phases.push_back(reach);
    r.phases.push_back(carry);
    start = L.place(static_cast<int>(k)) + 1;
  }
  r.x = std::move(x);
  return r;
}

MotionResult empty(int level) {
  MotionResult r;
  r.level = level;
  r.feasible = true;
  r.termination = "converged";
  return r;
}

// Level 3's start: keyframes from level 2, and between each pair three via points. The middle
// one is lifted over what lies between (the carriage's height raised by `lift` over the higher
// keyframe, within its limits) so that the interpolation does not start through the tower. The
// other two leave and reach each keyframe vertically (a fifth of the phase away, raised by the
// tallest object's height and 5 cm): a straight line from a pick to the middle dragged the held
// object sideways through its neighbours on the table (at 100 objects by 15-27 mm, deeper than
// the solver climbed out of).
VecX pathStart(const MotionBuilder& B, const MotionResult& keyframes, const MotionOptions& options,
               double lift = 0.3) {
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

}  // namespace

MotionPath buildMotionPath(const scene::Scene& scene,
                           const std::vector<Manipulation>& manipulations,
                           const std::vector<Pose>& endPoses, const MotionOptions& options,
                           int level, const MotionResult* keyframes) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("MotionOptions: " + why);
  if (manipulations.empty()) throw std::invalid_argument("buildMotionPath: no manipulations");
  if (level != 2 && level != 3) throw std::invalid_argument("buildMotionPath: level 2 or 3");
  if (level == 3 && !keyframes)
    throw std::invalid_argument("buildMotionPath: level 3 needs keyframes");
  MotionBuilder B(scene, manipulations, endPoses, options, level);
  MotionPath out;
  out.start = level == 2 ? B.keyframeStart() : pathStart(B, *keyframes, options);
  out.path = B.sharedPath();
  return out;
}

MotionResult solveKeyframes(const scene::Scene& scene,
                            const std::vector<Manipulation>& manipulations,
                            const std::vector<Pose>& endPoses, const MotionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("MotionOptions: " + why);
  if (manipulations.empty()) return empty(2);
  Stopwatch watch;
  MotionBuilder B(scene, manipulations, endPoses, options, 2);
  const VecX start = B.keyframeStart();
  MotionResult best;
  int evaluations = 0, iterations = 0;
  std::vector<double> curveCost, curveViolation;  // every attempt's, in order
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    VecX x = start;
    if (attempt > 0) {
      Rng rng(static_cast<uint64_t>(options.restartSeed + attempt));
      const int nq = B.path().nq();
      for (int t = 0; t < B.path().slices(); ++t)
        for (int k : B.world().robotCoords) x[t * nq + k] += rng.normal(0.0, 0.1);
    }
    komo::Report rep;
    komo::solve(B.path(), solverOptions(options), x, &rep);
    MotionResult r = finish(B, manipulations, options, 2, std::move(x), rep, watch.seconds());
    evaluations += r.evaluations;
    iterations += r.iterations;
    curveCost.insert(curveCost.end(), r.solverCost.begin(), r.solverCost.end());
    curveViolation.insert(curveViolation.end(), r.solverViolation.begin(), r.solverViolation.end());
    const bool better =
        attempt == 0 || (r.feasible && !best.feasible) ||
        (!best.feasible && std::max(r.maxEqViolation, r.maxIneqViolation) <
                               std::max(best.maxEqViolation, best.maxIneqViolation));
    if (better) best = std::move(r);
    if (best.feasible || r.termination == "cancelled") break;
  }
  // The counts and the solver curve of every attempt (the time is the whole call's).
  best.evaluations = evaluations;
  best.iterations = iterations;
  best.solverCost = std::move(curveCost);
  best.solverViolation = std::move(curveViolation);
  if (static_cast<int>(best.bodies.size()) == best.slices) explain(B, options, best);
  best.seconds = watch.seconds();
  return best;
}

MotionResult solvePath(const scene::Scene& scene, const std::vector<Manipulation>& manipulations,
                       const std::vector<Pose>& endPoses, const MotionResult& keyframes,
                       const MotionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("MotionOptions: " + why);
  if (manipulations.empty()) return empty(3);
  Stopwatch watch;
  MotionBuilder B(scene, manipulations, endPoses, options, 3);
  const komo::Path& path = B.path();
  const int nq = path.nq();
  const int K2 = 2 * static_cast<int>(manipulations.size());
  if (keyframes.x.size() != static_cast<Eigen::Index>(K2) * nq)
    throw std::invalid_argument(
        "solvePath: the keyframes are not a level-2 result of these "
        "manipulations");
  // A path that ends infeasible (the start's straight lines through a neighbour left the solver
  // in a collision it could not climb out of) is tried again from a start lifted twice as high.
  MotionResult best;
  int evaluations = 0, iterations = 0;
  std::vector<double> curveCost, curveViolation;  // every attempt's, in order
  for (int attempt = 0; attempt <= std::min(1, options.restarts); ++attempt) {
    VecX x = pathStart(B, keyframes, options, attempt == 0 ? 0.3 : 0.6);
    komo::Report rep;
    komo::solve(path, solverOptions(options), x, &rep);
    MotionResult r = finish(B, manipulations, options, 3, std::move(x), rep, watch.seconds());
    evaluations += r.evaluations;
    iterations += r.iterations;
    curveCost.insert(curveCost.end(), r.solverCost.begin(), r.solverCost.end());
    curveViolation.insert(curveViolation.end(), r.solverViolation.begin(), r.solverViolation.end());
    const bool better =
        attempt == 0 || (r.feasible && !best.feasible) ||
        (!best.feasible && std::max(r.maxEqViolation, r.maxIneqViolation) <
                               std::max(best.maxEqViolation, best.maxIneqViolation));
    if (better) best = std::move(r);
    if (best.feasible || r.termination == "cancelled") break;
  }
  best.evaluations = evaluations;
  best.iterations = iterations;
  best.solverCost = std::move(curveCost);
  best.solverViolation = std::move(curveViolation);
  if (static_cast<int>(best.bodies.size()) == best.slices) explain(B, options, best);
  best.seconds = watch.seconds();
  return best;
}

}  // namespace lgp::levels
