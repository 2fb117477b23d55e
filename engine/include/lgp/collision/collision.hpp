#pragma once
// Signed distance between the shapes of a kinematic model, with its exact Jacobian w.r.t. the
// configuration, and a broad phase for proximity queries (Model/Data, like Pinocchio's
// GeometryModel/GeometryData).
//
//   collision::Model cm(kinModel);          // once: FCL geometry, shape index, pair filter
//   cm.excludeAdjacentFrames();             // optional: a link never collides with its parent
//   collision::Data cd(cm);                 // one per thread
//   kin::forward(kinModel, kinData, q);
//   collision::update(cm, cd, kinModel, kinData);
//   collision::proximities(cm, cd, kinModel, kinData, options, out);
//
// Narrow phase: FCL 0.7's libccd GJK (separated) and EPA (penetrating) signed distance, the
// algorithm `fcl::distance` runs with GST_LIBCCD and enable_signed_distance, with fixes for
// its aborts and inaccuracies (collision.cpp). Spheres and capsules are a point / segment core
// plus a radius (closed forms between them). Meshes are treated as the convex hull of their
// vertices (decompose non-convex meshes into convex parts, one shape each). No FCL type
// appears in this header.
//
// Accuracy: between boxes, meshes, spheres and capsules, exact up to rounding (~1e-12 m).
// With a cylinder: ~1e-8 m in distance and ~1e-6 in the normal, separated, touching or
// penetrating, for more time (~5-30 us per pair instead of ~1-10 us, on the 2-core box).
//
// Sign convention: distance > 0 separated, < 0 penetrating (minus the penetration depth: the
// smallest translation of B that separates the shapes), 0 touching. normal is the unit vector
// from A to B: translating B along +normal increases the distance, through contact too, and
// pointB - pointA = distance * normal.

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/geom/shape.hpp"
#include "lgp/kin/data.hpp"
#include "lgp/kin/features.hpp"
#include "lgp/kin/model.hpp"

namespace lgp::collision {

/// Where a shape lives in the kinematic model: kinModel.frame(frame).shapes[shape].
struct ShapeId {
  int frame = -1;
  int shape = -1;
};

/// Signed distance between two shapes at the configuration of the last `update`.
struct DistanceResult {
  double distance = 0.0;        // metres; < 0: minus the penetration depth
  Vec3 pointA = Vec3::Zero();   // witness point on shape A, world frame, metres
  Vec3 pointB = Vec3::Zero();   // witness point on shape B, world frame, metres
  Vec3 normal = Vec3::UnitZ();  // unit, world frame, from A to B; where not unique (see
                                // distanceJacobian) one valid choice
};

/// One reported pair of a proximity query.
struct Proximity {
  int shapeA = -1;  // flat shape index (Model::shapeId), shapeA < shapeB
  int shapeB = -1;
  DistanceResult result;
  kin::Jacobian jacobian;  // 1 x k d(distance)/dq, filled only with ProximityOptions::jacobians
};

struct ProximityOptions {
  // Report every allowed pair with distance < margin (metres, >= 0). The broad phase inflates
  // each shape's world AABB by margin / 2, so no pair closer than the margin is missed.
  double margin = 0.0;
  bool jacobians = false;   // also fill Proximity::jacobian
  bool bruteForce = false;  // skip the broad phase: run the narrow phase on every allowed pair
                            // (the reference the broad phase is tested against)

  bool IsValid(std::string* why) const;
};

/// What one proximity query did (for tests and profiling).
struct QueryStats {
  int candidatePairs = 0;    // allowed pairs whose inflated AABBs overlap (or all, bruteForce)
  int narrowPhaseCalls = 0;  // signed-distance evaluations
  int reported = 0;          // pairs with distance < margin
};

/// The constant part: one collision geometry per shape instance of a kin::Model, a flat shape
/// index, and the pair filter. Built once; configure the filter before making Data objects and
/// before sharing the Model between threads, then treat it as read-only. Rebuild it after a
/// kinematic switch (frame indices change).
class Model {
 public:
  Model();
  /// Shapes are indexed in frame order, then in the order of each frame's `shapes`. Throws
  /// std::invalid_argument naming the frame if a shape has a non-positive or non-finite size or
  /// a mesh has no vertices (like kin::Model::addFrame: callers validate user input before).
  explicit Model(const kin::Model& kinModel);
  ~Model();
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  int numShapes() const { return static_cast<int>(shapes_.size()); }
  ShapeId shapeId(int shape) const { return shapes_[shape].id; }
  int frameOf(int shape) const { return shapes_[shape].id.frame; }
  /// Flat index of kinModel.frame(frame).shapes[shapeInFrame], or -1.
  int shapeIndex(int frame, int shapeInFrame) const;
  /// Flat indices of the shapes on a frame (empty for frames without shapes).
  const std::vector<int>& shapesOfFrame(int frame) const;
  const geom::Shape& shape(int shape) const { return shapes_[shape].shape; }
  /// Pose of the shape centre in its frame.
  const Pose& localPose(int shape) const { return shapes_[shape].local; }

  // --- Pair filter. Shapes on the same frame are never paired (their distance is constant).
  /// Never test shapes a and b against each other.
  void excludePair(int shapeA, int shapeB);
  /// Never test any shape of frame a against any shape of frame b.
  void excludeFramePair(int frameA, int frameB);
  /// excludeFramePair(f, parent(f)) for every frame with a parent (links touch their parents
  /// at the joint).
  void excludeAdjacentFrames();
  /// Restrict queries to these shapes (the others are left out of the broad phase). Makes
  /// existing Data objects stale: build new ones.
  void setActiveShapes(const std::vector<int>& shapes);
  /// Make every shape active again (also makes existing Data objects stale).
  void activateAllShapes();
  bool isActive(int shape) const { return active_[shape] != 0; }
  /// Whether proximities() may report the pair (a != b, both active, different frames, not
  /// excluded).
  bool isPairAllowed(int shapeA, int shapeB) const;
  /// Number of allowed pairs (counts every pair: O(n^2)).
  int numAllowedPairs() const;

  /// Internal: the FCL side (collision.cpp).
  struct Backend;
  const Backend& backend() const { return *backend_; }
  /// Internal: changes whenever the active set changes, so a stale Data can be detected.
  uint64_t revision() const { return revision_; }

 private:
  struct Entry {
    ShapeId id;
    geom::Shape shape;
    Pose local;
  };
  std::vector<Entry> shapes_;
  std::vector<std::vector<int>> frameShapes_;
  std::vector<int> frameParent_;
  std::vector<char> active_;
  std::unordered_set<uint64_t> excludedShapePairs_;
  std::unordered_set<uint64_t> excludedFramePairs_;
  std::shared_ptr<const Backend> backend_;
  uint64_t revision_ = 0;
};

/// The per-thread part: world poses of the shapes, the broad-phase tree, scratch buffers.
/// Made from a Model, which it points to: keep the Model alive, in place and unchanged while
/// the Data is used.
class Data {
 public:
  Data();
  explicit Data(const Model& model);
  ~Data();
  Data(Data&&) noexcept;
  Data& operator=(Data&&) noexcept;

  /// World pose of a shape centre at the last update (metres).
  const Pose& worldPose(int shape) const;

  /// Internal: FCL objects and scratch space (collision.cpp).
  struct Workspace;
  Workspace& workspace() { return *ws_; }

 private:
  std::unique_ptr<Workspace> ws_;
};

/// Sets the shapes' world poses from forward kinematics (call kin::forward first).
void update(const Model& model, Data& data, const kin::Model& kinModel, const kin::Data& kinData);

/// Signed distance between shapes a and b (flat indices, any two distinct shapes; the pair
/// filter is not consulted). Returns result->distance.
double signedDistance(const Model& model, Data& data, int shapeA, int shapeB,
                      DistanceResult* result);

/// The exact 1 x k Jacobian of the signed distance w.r.t. q, from a result of signedDistance at
/// the same configuration:
///   d(distance)/dq = normal^T (J_pB - J_pA),
/// J_pA, J_pB the Jacobians of the witness points as points fixed to their frames; the columns
/// are the union of both frames' coordinates. For convex shapes the signed distance is the
/// maximum over unit n of the gap between the shapes' projections on n, so by the envelope
/// theorem this is its exact derivative wherever it is differentiable, separated or
/// penetrating. Where it is not (parallel faces turning against each other, two directions of
/// equal penetration, coinciding sphere/capsule cores) it has a kink, and this is the derivative
/// on one side of it.
void distanceJacobian(const Model& model, Data& data, const kin::Model& kinModel,
                      const kin::Data& kinData, int shapeA, int shapeB,
                      const DistanceResult& result, kin::Jacobian* J);

/// Every allowed pair with distance < options.margin at the last update, sorted by (shapeA,
/// shapeB), with Jacobians if requested. `out` is overwritten (its storage is reused).
QueryStats proximities(const Model& model, Data& data, const kin::Model& kinModel,
                       const kin::Data& kinData, const ProximityOptions& options,
                       std::vector<Proximity>& out);

}  // namespace lgp::collision
