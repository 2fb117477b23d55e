#pragma once
// Internal to the collision module: what Data holds, and the functions collision.cpp (the one
// file that includes FCL) offers the FCL-free files. No FCL type appears here either.

#include <memory>
#include <utility>
#include <vector>

#include "lgp/collision/collision.hpp"

namespace lgp::collision {

namespace detail {

struct BroadPhase;  // FCL objects and the dynamic AABB tree of one Data (collision.cpp)
struct BroadPhaseDeleter {
  void operator()(BroadPhase* p) const;
};

}  // namespace detail

struct Data::Workspace {
  const Model* model = nullptr;
  uint64_t revision = 0;   // model.revision() when this Data was made
  std::vector<Pose> pose;  // world pose of each shape centre, metres
  std::unique_ptr<detail::BroadPhase, detail::BroadPhaseDeleter> broad;
  std::vector<std::pair<int, int>> candidates;  // broad-phase output, a < b
  kin::Jacobian jacA, jacB;                     // witness-point Jacobians (3 x k)
  std::vector<int> posA, posB;                  // where jacA / jacB columns land in the union
};

namespace detail {

/// Builds the FCL geometry of every shape of `model` (its shapes must already be filled in).
std::shared_ptr<const Model::Backend> makeBackend(const Model& model);

/// FCL collision objects of the active shapes, registered in a dynamic AABB tree.
std::unique_ptr<BroadPhase, BroadPhaseDeleter> makeBroadPhase(const Model& model);

/// Pairs (a < b) of active shapes whose world AABBs, each inflated by margin / 2, overlap.
/// Unsorted, unfiltered (the caller applies Model::isPairAllowed).
void broadPhasePairs(const Model& model, Data::Workspace& ws, double margin,
                     std::vector<std::pair<int, int>>& pairs);

/// Signed distance by FCL's libccd GJK / EPA for any pair of shapes (spheres and capsules as a
/// point / segment core plus radius). Fills every field of *out.
void convexSignedDistance(const Model& model, const Data::Workspace& ws, int a, int b,
                          DistanceResult* out);

}  // namespace detail
}  // namespace lgp::collision
