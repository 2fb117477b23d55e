#pragma once
// KOMO features: the functions phi(x_{t-order..t}) that terms of a path attach to time slices
// (docs/komo.md). A feature is an open interface: levels and tests add their own by deriving
// from Feature. The built-in ones are made by the functions at the end of this header.
//
// A feature states its order o (0, 1 or 2: it reads the slices t-o, ..., t), its number of rows
// at a slice, and, once, the sparsity of each row (which coordinates of which of those slices
// it may depend on). Evaluation then writes phi and the Jacobian entries in exactly that
// order. The path multiplies both by the term's scale and drops entries of the prefix slices
// (t - o + j < 0 are the constant initial configuration).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "lgp/collision/collision.hpp"
#include "lgp/core/pose.hpp"
#include "lgp/kin/data.hpp"
#include "lgp/kin/features.hpp"
#include "lgp/kin/model.hpp"

namespace lgp::komo {

class PairRules;

/// A shape pair that collision features count in a mode (the problem lists them once per
/// mode: allowed by the collision model, not excluded by the mode's rules, not rigidly
/// attached to each other in the mode's kinematics).
struct CollisionPair {
  int shapeA = -1, shapeB = -1;  // flat shape indices of the collision model, shapeA < shapeB
  int frameA = -1, frameB = -1;  // their frames
  double margin = -1;            // the mode's override (metres), or negative: the feature's margin
  double radii = 0;  // sum of both shapes' bounding-sphere radii about their centres, metres
  Vec3 halfA = Vec3::Zero(), halfB = Vec3::Zero();  // half extents of each shape about its
                                                    // centre, in the shape's frame, metres
};

/// Scratch space a feature may use during evaluate (one per evaluating thread, reused: no
/// allocation per slice once the buffers have grown).
struct Scratch {
  std::array<kin::Jacobian, 4> jac;  // compact Jacobians (the built-in features use 0..3)
};

/// What a feature sees at slice t. Index j = 0..order addresses slice t - order + j (j = order is
/// slice t itself).
struct SliceView {
  int t = 0;                                 // the slice the term is evaluated at, 0..T-1
  int order = 0;                             // the feature's order
  int nq = 0;                                // configuration size (the same in every mode)
  double dt = 0;                             // seconds per slice
  int mode = 0;                              // mode of slice t
  std::array<const double*, 3> q{};          // configuration of slice t-order+j (nq values)
  std::array<const kin::Model*, 3> model{};  // that slice's mode kinematics
  std::array<const kin::Data*, 3> data{};    // forward kinematics at q[j]
  std::array<bool, 3> variable{};            // false for prefix slices (constants)
  // Collision: the path's one model (shared by all modes), a Data updated to slice t before
  // a feature with usesCollision() is evaluated, and the pair rules of slice t's mode.
  const collision::Model* collisionModel = nullptr;
  collision::Data* collisionData = nullptr;
  const PairRules* pairs = nullptr;
  const std::vector<CollisionPair>* collisionPairs = nullptr;  // counted pairs of the mode
  Scratch* scratch = nullptr;

  const kin::Model& modelAt(int j) const { return *model[j]; }
  const kin::Data& dataAt(int j) const { return *data[j]; }
};

/// The sparsity of a feature at one slice: for each row, its columns as (j, coordinate) with j
/// the clique slice (0 = t - order), ascending in (j, coordinate) within a row.
class Pattern {
 public:
  void clear(int nq) { nq_ = nq, rowStart_.clear(), cols_.clear(); }
  /// Starts the next row.
  void beginRow() { rowStart_.push_back(static_cast<int>(cols_.size())); }
  /// Adds column (slice j, coordinate k) to the current row (after beginRow).
  void add(int j, int k) { cols_.push_back(j * nq_ + k); }
  /// Adds the listed coordinates (ascending) of slice j.
  void add(int j, const std::vector<int>& coords) {
    for (int k : coords) add(j, k);
  }

  int rows() const { return static_cast<int>(rowStart_.size()); }
  int nq() const { return nq_; }
  /// Entries of row r: cols()[rowBegin(r) .. rowEnd(r)), each j * nq + k.
  int rowBegin(int r) const { return rowStart_[r]; }
  int rowEnd(int r) const { return r + 1 < rows() ? rowStart_[r + 1] : entries(); }
  const std::vector<int>& cols() const { return cols_; }
  int entries() const { return static_cast<int>(cols_.size()); }

 private:
  int nq_ = 0;
  std::vector<int> rowStart_;  // first entry of each row
  std::vector<int> cols_;      // j * nq + k per entry
};

class Feature {
 public:
  virtual ~Feature() = default;
  /// Short name for reports and error messages ("acceleration", "position(hand)").
  virtual std::string name() const = 0;
  /// 0, 1 or 2: the feature reads x_{t-order}, ..., x_t.
  virtual int order() const = 0;
  /// Fill `pattern` (cleared, nq set) with this feature's rows at slice v.t: the number of rows
  /// and each row's columns. Called once per slice when the problem is built; it may read the
  /// models (not q or data). It must not depend on the configuration: the pattern is fixed.
  virtual void pattern(const SliceView& v, Pattern& pattern) const = 0;
  /// phi (pattern.rows() values) and, when jac is not null, the Jacobian entries in pattern
  /// order (row after row), at the configurations and kinematics of v. Entries for prefix
  /// slices may hold anything: they are dropped.
  virtual void evaluate(const SliceView& v, const Pattern& pattern, double* phi,
                        double* jac) const = 0;
  /// True when evaluate needs v.collisionData updated to slice t.
  virtual bool usesCollision() const { return false; }
};

using FeaturePtr = std::shared_ptr<const Feature>;

// --- Built-in features (docs/komo.md gives each formula). `coords` lists configuration
// coordinates (indices into x_t, any order, no duplicates); empty means all nq of them.

/// (x_t - 2 x_{t-1} + x_{t-2}) / dt^2 on coords: order 2, one row per coordinate, each touching
/// exactly (t-2, k), (t-1, k), (t, k). The control cost (sos) and zero acceleration (eq).
FeaturePtr acceleration(std::vector<int> coords = {});
/// (x_t - x_{t-1}) / dt on coords: order 1. Squared velocities (sos), zero velocity (eq).
FeaturePtr velocity(std::vector<int> coords = {});
/// Rate limits as inequalities (<= 0) on the finite differences, two rows per coordinate:
/// velocityLimit: +-(x_t - x_{t-1}) / dt - limit (order 1); accelerationLimit:
/// +-(x_t - 2 x_{t-1} + x_{t-2}) / dt^2 - limit (order 2). `limits` has one entry > 0 per
/// coordinate of coords (kin::Model::velocityLimits and accelerationLimits give them).
FeaturePtr velocityLimit(std::vector<int> coords, VecX limits);
FeaturePtr accelerationLimit(std::vector<int> coords, VecX limits);
/// x_t - x_{t-1} on coords (no dt): order 1. Rigidity of the in-hand relative pose (eq on the
/// manipulation joint's coordinates while an object is held).
FeaturePtr coordinateChange(std::vector<int> coords);
/// x_t[coords] - home (home has coords.size() entries): order 0. The weak homing prior (sos).
FeaturePtr homing(std::vector<int> coords, VecX home);
/// A x_t[coords] - b (A: m x coords.size(), b: m): order 0. Linear constraints on coordinates,
/// e.g. the graspable region on the manipulation joint's translation (ineq).
FeaturePtr linear(std::vector<int> coords, MatX A, VecX b);
/// Quaternion norm |q_j|^2 - 1 of every Ball and Free joint: order 0, one row per quaternion.
/// The gauge of quaternion coordinates (their norm is free in the kinematics).
FeaturePtr quaternionNorm();
/// World position of `point` (metres, in frame's coordinates) minus `target` (world, metres):
/// order 0, 3 rows.
FeaturePtr position(int frame, Vec3 point, Vec3 target);
/// Linear bounds on the world position p_t of `point` (metres, in frame's coordinates):
/// A p_t - b, order 0, one row per row of A (m x 3, b of size m). As ineq: the approach height
/// (-e_z^T p_t + z_min <= 0).
FeaturePtr positionBound(int frame, Vec3 point, MatX A, VecX b);
/// Linear bounds on the point's displacement over one slice: A (p_t - p_{t-1}) - b, order 1,
/// each slice's position in its own mode's kinematics (metres per slice, no dt). As ineq: the
/// vertical approach and retreat (lateral motion inside a polygon of radius delta, z falling
/// or rising).
FeaturePtr displacementBound(int frame, Vec3 point, MatX A, VecX b);
/// The horizontal part of a frame's z axis in the world, (R e_z)_x and (R e_z)_y: order 0,
/// 2 rows (zero when the frame stands upright; sin of the tilt in norm). As sos on the
/// manipulation frame while carrying: held objects kept upright (level 3).
FeaturePtr upright(int frame);
/// Full world pose of a frame against `target`: [p - target.pos; log(R target.R^T)], order 0,
/// 6 rows (metres, radians).
FeaturePtr pose(int frame, Pose target);
/// Pose of frame b relative to frame a against a constant `relative` (b's pose in a's frame):
/// [R_a^T (p_b - p_a) - relative.pos; log(R_a^T R_b relative.R^T)], order 0, 6 rows. With a =
/// the manipulation frame and b = the object: the grasp equality.
FeaturePtr relativePose(int a, int b, Pose relative);
/// Non-collision: sum over the counted shape pairs of max(0, margin_p - d_p), d_p the signed
/// distance (metres) and margin_p the pair's margin (this default, or the mode's override):
/// order 0, one row per slice whose columns are all nq coordinates of slice t. Counted: pairs
/// the collision model allows, not excluded in the mode, and not rigidly attached to each
/// other in the mode (their distance is constant). Use it as ineq (<= 0) or sos.
FeaturePtr collision(double margin);

}  // namespace lgp::komo
