#pragma once
// The `verification` object of a plan document (docs/plan-json.md): the verdict of the physics
// verifier on one candidate's end configuration.

#include <string>

#include "lgp/physics/equilibrium.hpp"
#include "lgp/physics/options.hpp"
#include "lgp/physics/report.hpp"

namespace lgp::io {

/// `planText` (a plan document) with the top-level `verification` object of `report` set
/// (replacing one already there), as text in the same layout as io::planJson. `candidate`: the
/// index into `candidates` that was simulated (0: best). `planText` must be valid JSON.
/// `margin` (may be null): the static-equilibrium margin of the same end configuration
/// (physics/equilibrium.hpp), written as `verification.equilibrium`.
std::string withVerification(const std::string& planText, const physics::Report& report,
                             const physics::Options& options, int candidate,
                             const physics::MarginResult* margin = nullptr);

}  // namespace lgp::io
