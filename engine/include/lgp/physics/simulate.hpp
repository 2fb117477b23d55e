#pragma once
// The physics verifier: a rigid-body simulation (Bullet, double precision) of an end
// configuration under gravity, judged by how far each free body moved (docs/verify.md).

#include <vector>

#include "lgp/physics/body.hpp"
#include "lgp/physics/options.hpp"
#include "lgp/physics/report.hpp"

namespace lgp::physics {

/// Simulates `bodies` from rest at their poses for options.seconds and reports the verdict,
/// each body's motion and the sampled trajectory. Bodies may touch at zero distance (an
/// object's bottom exactly on its supporter's top) or overlap by a fraction of a millimetre;
/// such overlaps are pushed apart without adding velocity. Deterministic: the same bodies and
/// options give the same report, bit for bit (wall time aside). Bad options or bodies (negative
/// or non-finite mass, empty or non-positive sizes, a mesh without vertices, non-finite poses)
/// give Verdict::kInvalidInput with a message naming the body; nothing throws.
Report simulate(const std::vector<Body>& bodies, const Options& options = {});

}  // namespace lgp::physics
