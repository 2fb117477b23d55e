#pragma once
// A KOMO path (docs/komo.md): T time slices x_0 .. x_{T-1} in R^nq with k = 2 and a fixed dt,
// the prefix x_{-2} = x_{-1} = the initial configuration (constants), a list of modes and the
// terms. Building a path is plain data; komo::PathProblem (problem.hpp) turns it into an
// optim::Problem and komo::solve (solve.hpp) solves it.
//
//   komo::Path path(model0, 60, 0.1, q0);              // mode 0 from slice 0
//   path.addMode(20, model1);                          // a kinematic switch at slice 20
//   path.addTerm(komo::acceleration(), optim::TermType::kSos, 1.0, 0, 59);
//   path.addTerm(komo::position(hand, Vec3::Zero(), goal), optim::TermType::kEq, 1e2, 59, 59);
//
// Modes: a mode is a run of slices between two kinematic switches, with one kinematic model (the
// word of multi-modal manipulation planning; "phase" names an action's reach or carry, a span of
// an action's time: levels::MotionPhase, Trajectory::phases). Every mode's model has the same
// frames (names, shapes, order, ids) and the same configuration layout (nq and every joint's qIndex
// and type) as mode 0; only frames with a Fixed joint may change parent and origin between modes
// (kin::reattach makes such models): that is a kinematic switch. Frame and shape ids are therefore
// the same in every mode, and one collision::Model (built from mode 0) serves them all.

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "lgp/collision/collision.hpp"
#include "lgp/kin/model.hpp"
#include "lgp/komo/feature.hpp"
#include "lgp/optim/problem.hpp"

namespace lgp::komo {

/// The paper's virtual manipulation frame (section 4.2): appends to `model` a frame `name` with
/// a Free joint (7 coordinates: translation, then quaternion) whose parent is `frame` at the
/// point `point` (metres, in frame's coordinates; e.g. the robot's end effector), without shapes
/// and without limits. Returns its index; its coordinates are coordinatesOf(model, index).
/// Throws std::invalid_argument like kin::Model::addFrame.
int addManipulationFrame(kin::Model& model, int frame, const Vec3& point,
                         const std::string& name = "manip");

/// The configuration coordinates of frame's own joint (qIndex .. qIndex + jointDim - 1; empty for
/// a Fixed joint).
std::vector<int> coordinatesOf(const kin::Model& model, int frame);

/// Per-mode collision pair rules, by frame pairs (frame ids of the path's models).
class PairRules {
 public:
  /// Never count shapes of frame a against shapes of frame b in this mode (the hand and the
  /// object it holds).
  void exclude(int frameA, int frameB);
  /// Use `margin` (metres, >= 0) for this pair instead of the feature's (0 for a pair that
  /// must touch, e.g. the hand and the object at the pick).
  void setMargin(int frameA, int frameB, double margin);

  bool excluded(int frameA, int frameB) const;
  /// The override for this pair, or `fallback` when it has none.
  double margin(int frameA, int frameB, double fallback) const;
  bool empty() const { return excluded_.empty() && margins_.empty(); }

 private:
  static uint64_t key(int a, int b);
  std::unordered_map<uint64_t, char> excluded_;
  std::unordered_map<uint64_t, double> margins_;
};

/// One term: a feature on an inclusive slice range, of one type, times a scale (precision).
struct Term {
  FeaturePtr feature;
  optim::TermType type = optim::TermType::kSos;
  double scale = 1.0;  // phi and its Jacobian are multiplied by this
  int first = 0;       // first slice, 0 <= first <= last <= T - 1
  int last = 0;        // last slice (inclusive)
  // The row values the term drives phi to (in the feature's units, before the scale): the
  // problem's rows are scale * (phi - target). Empty: zero; one entry: every row; else one per
  // row of the feature at every slice (checked when the problem is built). An inequality
  // phi <= target, e.g. a collision row allowed a slack.
  VecX target;
};

class Path {
 public:
  /// Mode 0 is `model` from slice 0 on. slices >= 1, dt > 0 (seconds), initial of size nq:
  /// the configuration of the prefix slices -2 and -1. Throws std::invalid_argument otherwise.
  Path(std::shared_ptr<const kin::Model> model, int slices, double dt, VecX initial);

  int slices() const { return T_; }
  double dt() const { return dt_; }
  int nq() const { return models_.front()->nq(); }
  /// Number of variables, slices() * nq(); slice t occupies x[t * nq, (t + 1) * nq).
  int dimension() const { return T_ * nq(); }
  const VecX& initial() const { return initial_; }

  /// Starts a new mode at slice `first` (greater than the previous mode's first, < T) with
  /// `model`, which must match mode 0 as described above (names, shapes, joints, layout; only
  /// Fixed frames may differ in parent and origin). Throws std::invalid_argument naming the
  /// first mismatch. Returns the mode index.
  int addMode(int first, std::shared_ptr<const kin::Model> model);
  int numModes() const { return static_cast<int>(models_.size()); }
  /// First slice of mode p.
  int modeBegin(int p) const { return begin_[p]; }
  /// Mode of slice t (t < 0: mode 0, the prefix).
  int modeOf(int t) const;
  const kin::Model& model(int mode) const { return *models_[mode]; }
  /// Kinematics of slice t (t < 0: mode 0).
  const kin::Model& modelAt(int t) const { return *models_[modeOf(t)]; }

  /// The collision model every mode shares. Default: built from mode 0 with
  /// collision::Model::excludeAdjacentFrames() when the first term with a collision feature is
  /// added and none was set. A given model must have been built from a model with mode 0's
  /// shapes (checked: shape count and frames).
  void setCollisionModel(std::shared_ptr<const collision::Model> model);
  /// The collision model, or null when none was set and no collision term was added.
  const std::shared_ptr<const collision::Model>& collisionModel() const { return collision_; }
  /// The pair rules of mode p (empty by default).
  PairRules& pairRules(int mode) { return rules_[mode]; }
  const PairRules& pairRules(int mode) const { return rules_[mode]; }

  /// Adds a term on slices first..last (inclusive, 0 <= first <= last < T) with its target
  /// (Term::target). scale must be finite and non-zero, the target finite. Throws
  /// std::invalid_argument otherwise.
  void addTerm(FeaturePtr feature, optim::TermType type, double scale, int first, int last,
               VecX target = VecX());
  const std::vector<Term>& terms() const { return terms_; }

  /// Joint limits of the models (kin::Model lower/upper) as box bounds of the problem:
  /// on by default.
  void setJointLimits(bool on) { jointLimits_ = on; }
  bool jointLimits() const { return jointLimits_; }

 private:
  int T_;
  double dt_;
  VecX initial_;
  std::vector<std::shared_ptr<const kin::Model>> models_;
  std::vector<int> begin_;
  std::vector<PairRules> rules_;
  std::vector<Term> terms_;
  std::shared_ptr<const collision::Model> collision_;
  bool jointLimits_ = true;
};

/// A kinematic switch (paper 4.2): from `slice` on, `frame` (a frame with a Fixed joint) hangs
/// under `parent` (-1: the world) at `relative`, its pose in the parent's frame. A grasp puts
/// an object under the manipulation frame (relative: identity, the grasp equality makes it so),
/// a place puts it under the world at its place pose.
struct Switch {
  int slice = 0;
  int frame = -1;
  int parent = -1;
  Pose relative;
};

/// The path of `base` with `switches` applied in slice order (several at one slice in the order
/// given): mode 0 is `base` after the switches at slice 0, and every later slice with switches
/// starts a mode whose model is the previous mode's, reattached (kin::reattach). Throws
/// std::invalid_argument for a slice outside 0..slices-1 and as Path and kin::reattach do.
Path switchedPath(std::shared_ptr<const kin::Model> base, int slices, double dt, VecX initial,
                  std::vector<Switch> switches);

}  // namespace lgp::komo
